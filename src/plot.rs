//! Plots of result CSV files: chosen columns against the first (time), as PNG or SVG
//! (by the output's extension), with plotters.
//!
//! Text needs a font, which plotters' ab_glyph backend takes as bytes: DejaVu Sans is loaded
//! at run time from the system (Debian package fonts-dejavu-core). Without it the plot is
//! drawn without any text rather than not at all.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use thiserror::Error;

use crate::results::{CsvError, CsvTable};

/// Where the font is looked for, in order.
pub const FONT_PATHS: [&str; 2] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

const FAMILY: &str = "sans-serif";

#[derive(Debug, Error)]
pub enum PlotError {
    #[error(transparent)]
    Csv(#[from] CsvError),
    #[error("{path}: no column {column:?} (columns: {available})")]
    UnknownColumn {
        path: PathBuf,
        column: String,
        available: String,
    },
    #[error("{path}: the table has no rows to plot")]
    NoRows { path: PathBuf },
    #[error("{0}: the plot's extension must be .png or .svg")]
    Format(PathBuf),
    #[error("cannot draw {path}: {reason}")]
    Draw { path: PathBuf, reason: String },
}

/// Whether a font was found and registered with plotters (looked up once per process).
pub fn font_available() -> bool {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    *REGISTERED.get_or_init(|| {
        for path in FONT_PATHS {
            if let Ok(bytes) = std::fs::read(path) {
                // plotters keeps fonts for the whole process; leaking the one file once is
                // what gives it the 'static bytes it asks for.
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font(FAMILY, FontStyle::Normal, bytes).is_ok() {
                    return true;
                }
            }
        }
        false
    })
}

/// Plots `columns` of the CSV at `csv` against its first column into `output`.
pub fn plot_csv(csv: &Path, columns: &[String], output: &Path) -> Result<(), PlotError> {
    let table = CsvTable::read(csv)?;
    let mut series = Vec::new();
    for column in columns {
        let values = table
            .column(column)
            .ok_or_else(|| PlotError::UnknownColumn {
                path: csv.to_path_buf(),
                column: column.clone(),
                available: table.names.join(", "),
            })?;
        series.push((column.as_str(), values));
    }
    let x_name = table.names.first().map_or("time", String::as_str);
    let x = table.columns.first().map_or(&[][..], Vec::as_slice);
    if x.is_empty() {
        return Err(PlotError::NoRows {
            path: csv.to_path_buf(),
        });
    }
    let draw_error = |reason: String| PlotError::Draw {
        path: output.to_path_buf(),
        reason,
    };
    let text = font_available();
    let size = (1200, 700);
    let extension = output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let title = csv
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    match extension.as_deref() {
        Some("png") => {
            let root = BitMapBackend::new(output, size).into_drawing_area();
            draw(&root, &title, x_name, x, &series, text).map_err(draw_error)?;
            root.present().map_err(|e| draw_error(e.to_string()))
        }
        Some("svg") => {
            let root = SVGBackend::new(output, size).into_drawing_area();
            draw(&root, &title, x_name, x, &series, text).map_err(draw_error)?;
            root.present().map_err(|e| draw_error(e.to_string()))
        }
        _ => Err(PlotError::Format(output.to_path_buf())),
    }
}

/// The range of the finite values, widened when flat so that the axis is not empty.
fn finite_range<'a>(values: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        low = low.min(*v);
        high = high.max(*v);
    }
    if low > high {
        return (0.0, 1.0);
    }
    if low == high {
        let pad = if low == 0.0 { 1.0 } else { low.abs() * 0.1 };
        return (low - pad, high + pad);
    }
    (low, high)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_name: &str,
    x: &[f64],
    series: &[(&str, &[f64])],
    text: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let error = |e: &dyn std::fmt::Display| e.to_string();
    root.fill(&WHITE).map_err(|e| error(&e))?;
    let (x0, x1) = finite_range(x.iter());
    let (y0, y1) = finite_range(series.iter().flat_map(|(_, v)| v.iter()));
    let mut builder = ChartBuilder::on(root);
    builder.margin(20);
    if text {
        builder
            .caption(title, (FAMILY, 22))
            .x_label_area_size(45)
            .y_label_area_size(80);
    }
    let mut chart = builder
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| error(&e))?;
    if text {
        chart
            .configure_mesh()
            .x_desc(x_name)
            .label_style((FAMILY, 15))
            .draw()
            .map_err(|e| error(&e))?;
    } else {
        chart
            .plotting_area()
            .draw(&Rectangle::new([(x0, y0), (x1, y1)], BLACK.stroke_width(1)))
            .map_err(|e| error(&e))?;
    }
    for (index, (name, values)) in series.iter().enumerate() {
        let color = Palette99::pick(index).to_rgba();
        let points = x
            .iter()
            .zip(values.iter())
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (*a, *b));
        let drawn = chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))
            .map_err(|e| error(&e))?;
        if text {
            drawn
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
    }
    if text {
        chart
            .configure_series_labels()
            .label_font((FAMILY, 15))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| error(&e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_csv(dir: &Path) -> PathBuf {
        let csv = dir.join("r.csv");
        std::fs::write(
            &csv,
            "\"time\",\"x\",\"on\"\n0.0,1.0,True\n0.5,0.25,False\n1.0,nan,True\n",
        )
        .unwrap();
        csv
    }

    #[test]
    fn draws_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        let csv = sample_csv(dir.path());
        let columns = vec!["x".to_string(), "on".to_string()];
        for name in ["p.png", "p.svg"] {
            let out = dir.path().join(name);
            plot_csv(&csv, &columns, &out).unwrap();
            assert!(std::fs::metadata(&out).unwrap().len() > 100, "{name}");
        }
    }

    #[test]
    fn errors_name_the_column_and_format() {
        let dir = tempfile::tempdir().unwrap();
        let csv = sample_csv(dir.path());
        let error = plot_csv(&csv, &["nope".into()], &dir.path().join("p.png")).unwrap_err();
        assert!(error.to_string().contains("\"nope\""), "{error}");
        let error = plot_csv(&csv, &["x".into()], &dir.path().join("p.jpg")).unwrap_err();
        assert!(matches!(error, PlotError::Format(_)), "{error}");
    }

    #[test]
    fn draws_without_text_when_there_is_no_font() {
        let mut pixels = vec![0u8; 200 * 100 * 3];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (200, 100)).into_drawing_area();
            let y = [0.0, 1.0, 0.5];
            draw(
                &root,
                "t",
                "time",
                &[0.0, 1.0, 2.0],
                &[("y", &y[..])],
                false,
            )
            .unwrap();
            root.present().unwrap();
        }
        // White background with the frame and the line drawn on it.
        assert!(pixels.iter().any(|p| *p != 255));
        assert!(pixels.iter().filter(|p| **p == 255).count() > pixels.len() / 2);
    }

    #[test]
    fn flat_and_empty_ranges_are_widened() {
        assert_eq!(finite_range([2.0, 2.0].iter()), (1.8, 2.2));
        assert_eq!(finite_range([f64::NAN].iter()), (0.0, 1.0));
    }
}
