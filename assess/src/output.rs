//! What the assessment writes: `checks.csv` (one row per bridge, train and check), per bridge
//! a directory with the envelope of each check against speed (CSV and PNG: the limit as a
//! line, the resonance speeds marked, the critical train per speed) and `report.md`, and
//! `headline.md` for the README.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;
use plotters::prelude::*;

use crate::bridge::Variant;
use crate::checks::{Check, Point, Verdict, verdict};
use crate::{BridgeAssessment, TrainResult, clauses, dynamic_factor, points};

/// The columns of checks.csv (issue 10).
pub const CHECKS_HEADER: &str =
    "bridge,train,check,clause,worst_value,limit,unit,critical_speed_kmh,pass,variant,location";

/// The `pass` column of a train whose verdict does not stand (a crossing failed, or none ran
/// within the range): never `true`.
pub const NOT_ASSESSED: &str = "not_assessed";

/// The pseudo-train of the LM71 × Φ comfort deflection (A2.4.4.3.2(3)).
pub const LM71: &str = "LM71xPhi";

/// One row of checks.csv.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub bridge: String,
    pub train: String,
    pub check: Check,
    pub verdict: Verdict,
    /// False where the train's verdict does not stand ([`TrainResult::assessed`]): the row
    /// then never passes.
    pub assessed: bool,
    /// The bound whose runs give the worst value ([`merge_variants`]).
    pub variant: Variant,
}

impl Row {
    /// Passes only if the train was assessed and every point is within its limit.
    pub fn passes(&self) -> bool {
        self.assessed && self.verdict.pass
    }

    /// The `pass` column.
    pub fn pass_text(&self) -> &'static str {
        match (self.assessed, self.verdict.pass) {
            (false, _) => NOT_ASSESSED,
            (true, true) => "true",
            (true, false) => "false",
        }
    }

    /// The `location` column: the governing span, or empty where the check is not per span.
    pub fn location(&self) -> String {
        match (self.verdict.worst.span, self.check.effect()) {
            (0, _) => String::new(),
            (j, _) if self.check.at_supports() => format!("support {j}"),
            (k, None) => format!("span {k}"),
            (k, Some(e)) => format!("span {k} {}", e.name()),
        }
    }
}

/// How a train came out on a bridge.
#[derive(Debug, Clone, PartialEq)]
pub enum TrainVerdict {
    /// Every check passes.
    Pass,
    /// The failed checks, one line each.
    Fail(Vec<String>),
    /// Why the verdict does not stand.
    NotAssessed(String),
}

/// The verdict of `tr` on `a` from its `rows`, over `range`.
pub fn train_verdict(a: &BridgeAssessment, tr: &TrainResult, rows: &[Row]) -> TrainVerdict {
    let range = assessment_range(a);
    if !tr.failed.is_empty() {
        let speeds: Vec<String> = tr.failed.iter().map(|(v, _)| format!("{v}")).collect();
        let why = tr.failed.first().map_or("", |f| f.1.as_str());
        return TrainVerdict::NotAssessed(format!(
            "{} crossing(s) failed (at {} km/h; {why})",
            tr.failed.len(),
            speeds.join(", ")
        ));
    }
    if !tr.assessed(range) {
        return TrainVerdict::NotAssessed(format!(
            "no crossing ran within {:.0} to {:.0} km/h",
            range.0, range.1
        ));
    }
    let failed = failed_checks(rows, &tr.train.name);
    if failed.is_empty() {
        TrainVerdict::Pass
    } else {
        TrainVerdict::Fail(failed)
    }
}

/// The speed range of the assessment proper: 40 km/h to 1.2 × the line speed.
pub fn assessment_range(a: &BridgeAssessment) -> (f64, f64) {
    (crate::MIN_SPEED, 1.2 * a.bridge.line_speed)
}

/// Every check's verdict for every train on a bridge over `range`, then the LM71 row.
pub fn rows(a: &BridgeAssessment, range: (f64, f64)) -> Vec<Row> {
    let mut rows = Vec::new();
    for tr in &a.trains {
        let assessed = tr.assessed(range);
        let before = rows.len();
        for check in Check::ALL {
            if let Some(verdict) = verdict(&points(a, tr, check), range) {
                rows.push(Row {
                    bridge: a.bridge.name.clone(),
                    train: tr.train.name.clone(),
                    check,
                    verdict,
                    assessed,
                    variant: a.bridge.variant,
                });
            }
        }
        if rows.len() == before {
            // Nothing ran within the range: one row that says so, never a pass.
            let nothing = Point {
                speed: f64::NAN,
                value: f64::NAN,
                limit: f64::NAN,
                span: 0,
            };
            rows.push(Row {
                bridge: a.bridge.name.clone(),
                train: tr.train.name.clone(),
                check: Check::DeckAcceleration,
                verdict: Verdict {
                    worst: nothing,
                    pass: false,
                },
                assessed: false,
                variant: a.bridge.variant,
            });
        }
    }
    // The clause's own comfort deflection: LM71 × Φ at the line speed, per span.
    let line = a.bridge.line_speed;
    let lm71: Vec<Point> = a
        .lm71_phi
        .iter()
        .enumerate()
        .map(|(k, &w)| {
            let lim = clauses::deflection_limit(
                a.bridge.spans[k],
                line,
                a.bridge.spans.len(),
                a.bridge.continuous,
                a.bridge.comfort,
            );
            Point {
                speed: line,
                value: w * 1e3,
                limit: lim.delta * 1e3,
                span: k + 1,
            }
        })
        .collect();
    if let Some(verdict) = verdict(&lm71, (line, line)) {
        rows.push(Row {
            bridge: a.bridge.name.clone(),
            train: LM71.to_string(),
            check: Check::DeflectionComfort,
            verdict,
            assessed: true,
            variant: a.bridge.variant,
        });
    }
    rows
}

/// One bridge's rows over its variants (each variant's [`rows`], the nominal first): per
/// train and check the row of the worst variant (largest utilisation; EN 1991-2
/// §6.4.6.3.2–3: each check takes its bound's worst), which passes only if every variant's
/// passes and is assessed only if every variant's is.
pub fn merge_variants(per_variant: &[Vec<Row>]) -> Vec<Row> {
    let mut merged: Vec<Row> = Vec::new();
    for row in per_variant.iter().flatten() {
        let same = merged
            .iter_mut()
            .find(|m| m.train == row.train && m.check == row.check);
        let Some(m) = same else {
            merged.push(row.clone());
            continue;
        };
        let pass = m.verdict.pass && row.verdict.pass;
        let assessed = m.assessed && row.assessed;
        let (u_m, u_r) = (
            m.verdict.worst.utilisation(),
            row.verdict.worst.utilisation(),
        );
        // A NaN (nothing ran) never wins over a value.
        if u_r.is_finite() && (u_m.is_nan() || u_r > u_m) {
            m.verdict.worst = row.verdict.worst;
            m.variant = row.variant;
        }
        m.verdict.pass = pass;
        m.assessed = assessed;
    }
    merged
}

/// The report's account of the bounds of EN 1991-2 §6.4.6.3.2–3 (empty with none given):
/// each variant's mass, stiffness and first frequency, and that every check takes its worst.
pub fn variants_section(group: &[&BridgeAssessment]) -> String {
    if group.len() < 2 {
        return String::new();
    }
    let mut s = String::from(
        "\n**Bounds (EN 1991-2 §6.4.6.3.2–3).** Every train and speed ran for each variant below; \
         each check's row takes the worst of them (the `variant` column of checks.csv, named \
         beside the place in the tables when it is not the nominal bridge).\n\n\
         | variant | mass [kg/m] | E [Pa] | f1 [Hz] | f2 [Hz] |\n|---|---|---|---|---|\n",
    );
    for a in group {
        let f = |i: usize| {
            a.frequencies
                .get(i)
                .map_or("—".to_string(), |f| format!("{f:.3}"))
        };
        let _ = writeln!(
            s,
            "| {} | {} | {:.4e} | {} | {} |",
            a.bridge.variant.key(),
            a.bridge.mass,
            a.bridge.e,
            f(0),
            f(1)
        );
    }
    s
}

/// Writes `rows` as checks.csv at `path`.
pub fn write_checks(path: &Path, rows: &[Row]) -> anyhow::Result<()> {
    let mut text = format!("{CHECKS_HEADER}\n");
    for r in rows {
        let w = &r.verdict.worst;
        writeln!(
            text,
            "{},{},{},\"{}\",{},{},{},{},{},{},{}",
            r.bridge,
            r.train,
            r.check.key(),
            r.check.clause(),
            w.value,
            w.limit,
            r.check.unit(),
            w.speed,
            r.pass_text(),
            r.variant.key(),
            r.location()
        )?;
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The envelope of one check over the trains at each speed run.
struct Envelope {
    speeds: Vec<f64>,
    /// values[train][speed] (NaN where the train was not run at that speed).
    values: Vec<Vec<f64>>,
    limits: Vec<f64>,
    /// Index of the critical train (largest utilisation) per speed.
    critical: Vec<Option<usize>>,
    /// The span governing the critical train's value per speed (0: not a per-span check).
    spans: Vec<usize>,
}

fn envelope(a: &BridgeAssessment, check: Check) -> Envelope {
    let per_train: Vec<Vec<Point>> = a.trains.iter().map(|t| points(a, t, check)).collect();
    envelope_of(&per_train)
}

/// The envelope of per-train points: every speed any train ran, each train's value, and the
/// critical train only at the speeds where every train that has the check ran (the refinement
/// adds speeds for one train at a time; an envelope through them would zig-zag between the
/// trains' curves).
fn envelope_of(per_train: &[Vec<Point>]) -> Envelope {
    let mut speeds: Vec<f64> = per_train.iter().flatten().map(|p| p.speed).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    let find = |pts: &[Point], v: f64| pts.iter().find(|p| (p.speed - v).abs() < 1e-9).copied();
    let values = per_train
        .iter()
        .map(|pts| {
            speeds
                .iter()
                .map(|&v| find(pts, v).map_or(f64::NAN, |p| p.value))
                .collect()
        })
        .collect();
    let mut limits = Vec::new();
    let mut critical = Vec::new();
    let mut spans = Vec::new();
    for &v in &speeds {
        let every = per_train
            .iter()
            .filter(|pts| !pts.is_empty())
            .all(|pts| find(pts, v).is_some());
        let best = per_train
            .iter()
            .enumerate()
            .filter(|_| every)
            .filter_map(|(t, pts)| find(pts, v).map(|p| (t, p)))
            .max_by(|x, y| x.1.utilisation().total_cmp(&y.1.utilisation()));
        limits.push(best.map_or(f64::NAN, |(_, p)| p.limit));
        critical.push(best.map(|(t, _)| t));
        spans.push(best.map_or(0, |(_, p)| p.span));
    }
    Envelope {
        speeds,
        values,
        limits,
        critical,
        spans,
    }
}

/// `<check>.csv`: speed, each train's value, the limit, the critical train.
fn write_envelope(
    dir: &Path,
    a: &BridgeAssessment,
    check: Check,
    e: &Envelope,
) -> anyhow::Result<PathBuf> {
    let path = dir.join(format!("{}.csv", check.stem()));
    let mut text = String::from("speed_kmh");
    for t in &a.trains {
        write!(text, ",{}", t.train.name)?;
    }
    writeln!(text, ",limit,critical_train,governing_span")?;
    for (i, v) in e.speeds.iter().enumerate() {
        write!(text, "{v}")?;
        for values in &e.values {
            write!(text, ",{}", values[i])?;
        }
        let critical = e.critical[i].map_or("", |t| a.trains[t].train.name.as_str());
        writeln!(text, ",{},{critical},{}", e.limits[i], e.spans[i])?;
    }
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(path)
}

/// Resonance speeds to mark [km/h]: v = f_n·D/i of the critical train's coach length for
/// the deck modes up to the cut-off, i = 1…3, within the plotted speeds (modes within 3 % of
/// each other drawn once).
fn resonance_marks(
    a: &BridgeAssessment,
    train: Option<&TrainResult>,
    range: (f64, f64),
) -> Vec<(f64, String)> {
    let Some(d) = train.and_then(|t| t.train.coach_length) else {
        return Vec::new();
    };
    let mut marks: Vec<(f64, String)> = Vec::new();
    let mut last_f = 0.0;
    for (n, &f) in a.frequencies.iter().enumerate() {
        if f > a.cutoff || f < last_f * 1.03 {
            continue;
        }
        last_f = f;
        for (i, v) in clauses::resonance_speeds(f, d).into_iter().enumerate() {
            if v >= range.0 && v <= range.1 {
                marks.push((v, format!("f{}·D/{}", n + 1, i + 1)));
            }
        }
    }
    marks
}

const FAMILY: &str = "sans-serif";

/// The check's plot: the envelope over the trains, a marker per speed coloured by the
/// critical train, the limit as a dashed line, resonance speeds as grey lines; the legend in
/// its own panel to the right, clear of the data.
fn plot(path: &Path, a: &BridgeAssessment, check: Check, e: &Envelope) -> anyhow::Result<()> {
    let text = railbridge::plot::font_available();
    let root = BitMapBackend::new(path, (1400, 750)).into_drawing_area();
    let fail = |e: &dyn std::fmt::Display| anyhow::anyhow!("cannot draw {}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (chart_area, legend_area) = root.split_horizontally(1100);
    let env: Vec<f64> = (0..e.speeds.len())
        .map(|i| e.critical[i].map_or(f64::NAN, |t| e.values[t][i]))
        .collect();
    let x0 = e.speeds.first().copied().unwrap_or(0.0);
    let x1 = e.speeds.last().copied().unwrap_or(1.0).max(x0 + 1.0);
    let y_max = env
        .iter()
        .chain(e.limits.iter())
        .filter(|v| v.is_finite())
        .fold(0.0_f64, |m, v| m.max(*v));
    let y_min = if check == Check::DynamicFactor || matches!(check, Check::DesignLoadCover(_)) {
        env.iter()
            .chain(e.limits.iter())
            .filter(|v| v.is_finite())
            .fold(f64::INFINITY, |m, v| m.min(*v))
            .min(1.0)
            * 0.98
    } else {
        0.0
    };
    let y1 = if y_max > y_min {
        y_min + (y_max - y_min) * 1.08
    } else {
        y_min + 1.0
    };
    let mut builder = ChartBuilder::on(&chart_area);
    builder.margin(20);
    if text {
        builder
            .caption(
                format!("{}: {} ({})", a.bridge.title, check.title(), check.clause()),
                (FAMILY, 20),
            )
            .x_label_area_size(50)
            .y_label_area_size(80);
    }
    let mut chart = builder
        .build_cartesian_2d(x0..x1, y_min..y1)
        .map_err(|e| fail(&e))?;
    if text {
        chart
            .configure_mesh()
            .x_desc("train speed [km/h]")
            .y_desc(check.title())
            .label_style((FAMILY, 15))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    // Resonance speeds of the train critical at the worst speed.
    let worst_train = (0..e.speeds.len())
        .filter_map(|i| e.critical[i].map(|t| (t, e.values[t][i] / e.limits[i])))
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .map(|(t, _)| &a.trains[t]);
    let grey = RGBColor(150, 150, 150);
    // Labels in up to three rows under the top, each clear of the others in its row; a line
    // whose label finds no room stays unlabelled (close modes give close speeds).
    let gap = (x1 - x0) * 0.07;
    let mut rows: [Vec<f64>; 3] = Default::default();
    for (v, label) in resonance_marks(a, worst_train, (x0, x1)) {
        chart
            .draw_series(LineSeries::new([(v, y_min), (v, y1)], grey.stroke_width(1)))
            .map_err(|e| fail(&e))?;
        let free = rows
            .iter()
            .position(|row| row.iter().all(|&u| (u - v).abs() >= gap));
        if let (true, Some(r)) = (text, free) {
            rows[r].push(v);
            chart
                .draw_series([Text::new(
                    label,
                    (v, y1 - (y1 - y_min) * (0.03 + 0.045 * r as f64)),
                    (FAMILY, 17).into_font().color(&grey),
                )])
                .map_err(|e| fail(&e))?;
        }
    }
    // The end of the assessment proper, 1.2 × the line speed.
    let v_end = 1.2 * a.bridge.line_speed;
    if v_end < x1 {
        chart
            .draw_series(DashedLineSeries::new(
                [(v_end, y_min), (v_end, y1)],
                6,
                4,
                BLUE.stroke_width(1),
            ))
            .map_err(|e| fail(&e))?;
    }
    // The limit, dashed.
    let limit_points: Vec<(f64, f64)> = e
        .speeds
        .iter()
        .zip(&e.limits)
        .filter(|(_, l)| l.is_finite())
        .map(|(v, l)| (*v, *l))
        .collect();
    chart
        .draw_series(DashedLineSeries::new(
            limit_points,
            10,
            6,
            RED.stroke_width(2),
        ))
        .map_err(|e| fail(&e))?;
    // Where the limit is a span's (it changes with the governing span), say which span
    // governs, at the start of each stretch.
    let per_span = a.bridge.spans.len() > 1 && e.spans.iter().any(|&k| k > 0);
    if text && per_span {
        let mut last = 0;
        for (i, (&v, &k)) in e.speeds.iter().zip(&e.spans).enumerate() {
            if k == 0 || k == last || !e.limits[i].is_finite() {
                continue;
            }
            last = k;
            chart
                .draw_series([Text::new(
                    format!(
                        "{} {k} governs",
                        if check.at_supports() {
                            "support"
                        } else {
                            "span"
                        }
                    ),
                    (v, e.limits[i]),
                    (FAMILY, 15).into_font().color(&RED),
                )])
                .map_err(|e| fail(&e))?;
        }
    }
    // The envelope and a marker per speed in the critical train's colour.
    let line: Vec<(f64, f64)> = e
        .speeds
        .iter()
        .zip(&env)
        .filter(|(_, y)| y.is_finite())
        .map(|(v, y)| (*v, *y))
        .collect();
    chart
        .draw_series(LineSeries::new(line, BLACK.stroke_width(1)))
        .map_err(|e| fail(&e))?;
    for (i, &v) in e.speeds.iter().enumerate() {
        if let Some(t) = e.critical[i] {
            let color = Palette99::pick(t).to_rgba();
            chart
                .draw_series([Circle::new((v, env[i]), 4, color.filled())])
                .map_err(|e| fail(&e))?;
        }
    }
    // The legend panel.
    if text {
        enum Mark {
            Line(RGBAColor, u32),
            Dot(RGBAColor),
            Heading,
        }
        let mut entries = vec![
            (
                if check.at_supports() {
                    "limit (of the governing support)".to_string()
                } else if a.bridge.spans.len() > 1 {
                    "limit (of the governing span)".to_string()
                } else {
                    "limit".to_string()
                },
                Mark::Line(RED.to_rgba(), 2),
            ),
            (
                "envelope over trains".to_string(),
                Mark::Line(BLACK.to_rgba(), 1),
            ),
            (
                "resonance v = f·D/i".to_string(),
                Mark::Line(grey.to_rgba(), 1),
            ),
        ];
        if v_end < x1 {
            entries.push((
                format!("1.2 × line speed ({v_end:.0} km/h)"),
                Mark::Line(BLUE.to_rgba(), 1),
            ));
        }
        entries.push(("critical train:".to_string(), Mark::Heading));
        for (t, tr) in a.trains.iter().enumerate() {
            if e.critical.contains(&Some(t)) {
                entries.push((
                    tr.train.name.clone(),
                    Mark::Dot(Palette99::pick(t).to_rgba()),
                ));
            }
        }
        let style = (FAMILY, 15).into_font();
        for (i, (label, mark)) in entries.into_iter().enumerate() {
            let y = 40 + 26 * i as i32;
            let x_text = match mark {
                Mark::Line(color, width) => {
                    legend_area
                        .draw(&PathElement::new(
                            vec![(10, y), (35, y)],
                            color.stroke_width(width),
                        ))
                        .map_err(|e| fail(&e))?;
                    45
                }
                Mark::Dot(color) => {
                    legend_area
                        .draw(&Circle::new((22, y), 5, color.filled()))
                        .map_err(|e| fail(&e))?;
                    45
                }
                Mark::Heading => 10,
            };
            legend_area
                .draw(&Text::new(label, (x_text, y - 8), style.clone()))
                .map_err(|e| fail(&e))?;
        }
    }
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}

/// Writes a bridge's envelopes, plots and report into `dir`; returns the report's path.
pub fn write_bridge(
    dir: &Path,
    a: &BridgeAssessment,
    rows: &[Row],
    extended: &[Row],
    notes: &str,
) -> anyhow::Result<PathBuf> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut plotted = Vec::new();
    for check in Check::ALL {
        let e = envelope(a, check);
        if e.speeds.is_empty() {
            continue;
        }
        write_envelope(dir, a, check, &e)?;
        plot(&dir.join(format!("{}.png", check.stem())), a, check, &e)?;
        plotted.push(check);
    }
    let report = report(a, rows, extended, &plotted, notes);
    let path = dir.join("report.md");
    std::fs::write(&path, report).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(path)
}

fn verdict_word(pass: bool) -> &'static str {
    if pass { "pass" } else { "**fail**" }
}

fn format_value(check: Check, v: f64) -> String {
    match check {
        Check::DeflectionComfort => format!("{v:.1}"),
        Check::DeckEndRotation => format!("{v:.3e}"),
        _ => format!("{v:.3}"),
    }
}

/// Markdown table of rows.
fn table(rows: &[Row]) -> String {
    let mut t = String::from(
        "| train | check | clause | worst | limit | unit | at km/h | where | verdict |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let w = &r.verdict.worst;
        let _ = writeln!(
            t,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.train,
            r.check.label(),
            r.check.clause(),
            format_value(r.check, w.value),
            format_value(r.check, w.limit),
            r.check.unit(),
            w.speed,
            match (w.span, r.variant) {
                (0, Variant::Nominal) => "—".to_string(),
                (0, v) => format!("({})", v.key()),
                (_, Variant::Nominal) => r.location(),
                (_, v) => format!("{} ({})", r.location(), v.key()),
            },
            if r.assessed {
                verdict_word(r.verdict.pass)
            } else {
                "**not assessed**"
            }
        );
    }
    t
}

/// Whether every check of `train` passes in `rows`.
pub fn train_passes(rows: &[Row], train: &str) -> bool {
    rows.iter().filter(|r| r.train == train).all(Row::passes)
}

/// The governing failed checks of a train, for one-line verdicts.
pub fn failed_checks(rows: &[Row], train: &str) -> Vec<String> {
    rows.iter()
        .filter(|r| r.train == train && r.assessed && !r.verdict.pass)
        .map(|r| {
            format!(
                "{} {} > {}{} at {} km/h",
                r.check.label(),
                format_value(r.check, r.verdict.worst.value),
                format_value(r.check, r.verdict.worst.limit),
                unit_suffix(r.check),
                r.verdict.worst.speed
            )
        })
        .collect()
}

/// The largest effect of the low-pass filter on the midspan accelerations: (ratio filtered /
/// unfiltered at the run and span where the filter removes most, speed, train).
fn filter_effect(a: &BridgeAssessment) -> Option<(f64, f64, String, f64)> {
    let mut best: Option<(f64, f64, String, f64)> = None;
    let mut sum = 0.0;
    let mut n = 0usize;
    for tr in &a.trains {
        for r in &tr.responses {
            for (k, (&u, &f)) in r.mid_a.iter().zip(&r.mid_a_filtered).enumerate() {
                // Only spans that move noticeably (the ratio of tiny values is noise).
                let span_peak = r
                    .mid_a
                    .iter()
                    .copied()
                    .filter(|v| v.is_finite())
                    .fold(0.0, f64::max);
                if !(u.is_finite() && f.is_finite()) || u <= 0.05 * span_peak || u <= 0.0 {
                    continue;
                }
                let ratio = f / u;
                sum += ratio;
                n += 1;
                if best.as_ref().is_none_or(|b| ratio < b.0) {
                    best = Some((
                        ratio,
                        r.speed,
                        format!("{} span {}", tr.train.name, k + 1),
                        0.0,
                    ));
                }
            }
        }
    }
    best.map(|(r, v, t, _)| (r, v, t, if n > 0 { sum / n as f64 } else { f64::NAN }))
}

fn report(
    a: &BridgeAssessment,
    rows: &[Row],
    extended: &[Row],
    plotted: &[Check],
    notes: &str,
) -> String {
    let b = &a.bridge;
    let mut s = String::new();
    let _ = writeln!(s, "# Dynamic assessment: {}\n", b.title);
    let _ = writeln!(
        s,
        "EN 1991-2 §6.4.6 dynamic analysis with the verifications of EN 1990 Annex A2.4.4, by \
         `railbridge-assess` through the TrainTrackBridge FMU and the railbridge master. Bridge \
         file `{}`.\n",
        b.source.display()
    );
    let _ = writeln!(s, "## The bridge\n");
    let spans: Vec<String> = b.spans.iter().map(|x| format!("{x}")).collect();
    let _ = writeln!(
        s,
        "- spans {} m ({} m), {}\n- E I = {:.4e} N·m², mass {} kg/m, damping ξ_b = {} % (modal, see Damping)\n- {} track; \
         line speed {} km/h, so the assessment runs to 1.2 × {} = {} km/h (EN 1991-2 §6.4.6.2(1))\n\
         - track maintenance {:?}: Φ = {} (L_Φ = {} m, EN 1991-2 Table 6.2 and §6.4.5.2)\n\
         - passenger comfort level {} (b_v = {} m/s², EN 1990 Table A2.9)\n",
        spans.join(" + "),
        b.length(),
        if b.continuous {
            "continuous over the piers"
        } else {
            "a chain of simply supported spans"
        },
        b.ei(),
        b.mass,
        clauses::run_damping(b, true) * 100.0,
        b.track.name(),
        b.line_speed,
        b.line_speed,
        1.2 * b.line_speed,
        b.maintenance,
        a.phi
            .iter()
            .map(|p| format!("{p:.3}"))
            .collect::<Vec<_>>()
            .join(" / "),
        a.l_phi
            .iter()
            .map(|l| format!("{l:.1}"))
            .collect::<Vec<_>>()
            .join(" / "),
        b.comfort.name(),
        b.comfort.b_v()
    );
    let f: Vec<String> = a.frequencies.iter().map(|f| format!("{f:.3}")).collect();
    let _ = writeln!(
        s,
        "Deck natural frequencies of the model as run (Hz): {}. The deck acceleration must include \
         frequencies up to the greater of 30 Hz, 1.5 f1 and f3 (A2.4.4.2.1(4)): {:.1} Hz.\n",
        f.join(", "),
        a.cutoff
    );
    if let Some(note) = soft_deck_note(a) {
        let _ = writeln!(s, "{note}\n");
    }
    s.push_str(&clause_section(a));
    let _ = writeln!(s, "## Model of the runs\n");
    let _ = writeln!(
        s,
        "Each train's axles (HSLM: moving axle loads; real trains: 10-DOF cars) run straight on the \
         deck (`track_model = direct`), on {} m of firm track before and after the bridge; deck \
         elements {} m long (Hermite beam elements, `l_be`); Newmark \
         step {:.3} ms ({} steps per period of the {:.0} Hz cut-off), the midspan accelerations \
         recorded every {:.3} ms. Speeds every {} km/h from {} km/h; around the {} highest peaks \
         of the deck acceleration's curve and the highest of every other check's, per train, \
         v ± 2 km/h and then ± {} km/h around the best, so each peak is known to {} km/h.\n",
        a.model.approach,
        b.element_length,
        a.model.dt * 1e3,
        crate::STEPS_PER_CUTOFF_PERIOD,
        a.cutoff,
        a.model.step * 1e3,
        crate::COARSE_STEP,
        crate::MIN_SPEED,
        crate::ACCELERATION_PEAKS,
        crate::FINE_STEP,
        crate::FINE_STEP
    );
    s.push_str(notes);
    if let Some((train, coarse, fine)) = &a.convergence {
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let change = |c: f64, f: f64| (c / f - 1.0) * 100.0;
        let _ = write!(
            s,
            "\n**Convergence.** The worst deck-acceleration crossing ({train} at {} km/h) run again \
             with the Newmark step and the deck elements halved: peak deck acceleration {:.4} against \
             {:.4} m/s² ({:+.2} %), peak deflection {:.2} against {:.2} mm ({:+.3} %)",
            coarse.speed,
            max(&coarse.span_a),
            max(&fine.span_a),
            change(max(&coarse.span_a), max(&fine.span_a)),
            max(&coarse.span_w) * 1e3,
            max(&fine.span_w) * 1e3,
            change(max(&coarse.span_w), max(&fine.span_w)),
        );
        if coarse.mid_a_filtered.iter().all(|v| v.is_finite()) {
            let _ = write!(
                s,
                ", filtered midspan acceleration {:.4} against {:.4} m/s² ({:+.2} %)",
                max(&coarse.mid_a_filtered),
                max(&fine.mid_a_filtered),
                change(max(&coarse.mid_a_filtered), max(&fine.mid_a_filtered)),
            );
        }
        s.push_str(".\n");
    }
    let (v0, v1) = assessment_range(a);
    let range_text = match &a.trial {
        Some(speeds) => format!(
            "a trial at {} km/h only (`--speeds`; not the assessment's grid of {v0} to {v1} km/h, so \
             no verdict of the bridge)",
            speeds
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None => format!("{v0} to {v1} km/h"),
    };
    let _ = writeln!(s, "\n## Verdict, {range_text}\n");
    for tr in &a.trains {
        let name = &tr.train.name;
        match train_verdict(a, tr, rows) {
            TrainVerdict::Pass => {
                let _ = writeln!(s, "- {name}: every check passes.");
            }
            TrainVerdict::Fail(failed) => {
                let _ = writeln!(s, "- {name}: fails {}.", failed.join("; "));
            }
            TrainVerdict::NotAssessed(why) => {
                let _ = writeln!(
                    s,
                    "- {name}: **NOT ASSESSED**: {why}. No check of it counts as a pass."
                );
            }
        }
    }
    let lm71 = failed_checks(rows, LM71);
    let _ = writeln!(
        s,
        "- LM71 × Φ comfort deflection at the line speed: {}.\n",
        if lm71.is_empty() {
            "passes".to_string()
        } else {
            lm71.join("; ")
        }
    );
    if let Some(sentence) = lm71_sentence(a, rows) {
        let _ = writeln!(s, "{sentence}\n");
    }
    let _ = writeln!(s, "## Every check, {range_text}\n");
    s.push_str(&table(rows));
    let top = a
        .trains
        .iter()
        .flat_map(|t| t.responses.iter().map(|r| r.speed))
        .fold(0.0, f64::max);
    // The same table again only where speeds beyond the range add something.
    if extended != rows {
        let _ = writeln!(s, "\n## The same checks up to {top} km/h\n");
        s.push_str(&table(extended));
    }
    if let Some(text) = reproduction(a, rows) {
        s.push_str(&text);
    }
    let _ = writeln!(s, "\n## How each check is made\n");
    let _ = writeln!(
        s,
        "- **deck_acceleration**: the largest |acceleration| over each whole span (the FMU's \
         `span_a_max[k]`), unfiltered, against {} m/s² for {} track. Unfiltered it includes \
         every frequency the model carries, so it bounds the filtered value the clause asks for.",
        clauses::deck_acceleration_limit(b.track),
        b.track.name()
    );
    if let Some((ratio, speed, which, mean)) = filter_effect(a) {
        let _ = writeln!(
            s,
            "  The low-pass to {:.0} Hz (4th-order Butterworth forward and backward, flat to the \
             cut-off within 1 %) applied to the midspan accelerations recorded in the runs around the \
             peaks changes their peak by {:+.1} % on average over those runs and spans; at most by {:+.1} % ({which} at {speed} km/h).",
            a.cutoff,
            (mean - 1.0) * 100.0,
            (ratio - 1.0) * 100.0
        );
    }
    let _ = writeln!(
        s,
        "- **design_load_cover** (per load effect): the largest (1 + φ'_dyn + φ''/2) × the train's \
         static effect (sagging moment, hogging moment on a continuous deck, shear, deflection; \
         the train's axle loads moved across an Euler–Bernoulli model of the girder in {} m \
         steps) over the speeds and spans, divided by Φ × α × the greater of LM71 and (on a \
         continuous deck) SW/0's static effect on the same span (α = {}); at most 1, a design \
         for the static load covers the train (§6.4.6.5(3), eq. 6.15). φ'_dyn = max dynamic / \
         max static effect − 1 per span and effect, each from its own envelope (the FMU's \
         `span_w_max[k]`, `span_m_max[k]`, `span_m_min[k]`, `span_v_max[k]`) against the \
         train's static effect at the same sections (the girder meshed as the FMU's deck, an \
         axle on every node in turn), so that the peak between two nodes, which both miss \
         alike, cancels; φ'' of Annex C at \
         the line speed. The factors themselves are in dynamic_factors.csv (EN 1991-2 sets them \
         no limit; `phi_dyn_from` names the envelope each φ'_dyn comes from).",
        crate::STATIC_STEP,
        b.alpha
    );
    let _ = writeln!(
        s,
        "- **deflection_comfort**: the largest deck deflection of each span in the run against \
         δ = L / (L/δ) of Figure A2.3 at the run's speed, × {} for {} {} spans, ÷ b_v, never \
         below L/600; the LM71 × Φ row is the clause's own load (A2.4.4.3.2(3)) at the line speed. \
         Figure A2.3 stops at 120 m: {}",
        clauses::span_factor(b.spans.len(), b.continuous),
        b.spans.len(),
        if b.continuous {
            "continuous"
        } else {
            "simply supported"
        },
        if b.spans.iter().any(|&l| l > clauses::FIGURE_MAX_SPAN) {
            "longer spans are read at 120 m, and A2.4.4.3.2(6) asks for the car-body acceleration \
             of a vehicle–bridge analysis, which the car_body_acceleration rows give."
        } else {
            "every span here is within it."
        }
    );
    let _ = writeln!(
        s,
        "- **deck_end_rotation**: the FMU's `support_rotation_max[j]`, the largest kink of the \
         track under traffic at each support where it has one ({}), against {} rad at an \
         abutment (deck to embankment) and {} rad between two decks: EN 1990 A2.4.4.2.3 leaves \
         the limits to EN 1991-2 §6.5.4 (ballasted) and to the National Annex or the project \
         (direct track); the values are ENV 1991-3 G.3.1.2.3's for ballasted track, used for \
         both track types here and not confirmed against the printed standard (docs/assessment.md).",
        if b.continuous {
            "the two abutments; over a continuous pier the track does not kink"
        } else {
            "the abutments and every pier of the chain of simply supported spans"
        },
        clauses::deck_end_rotation_limit(b.track, true),
        clauses::deck_end_rotation_limit(b.track, false)
    );
    let _ = writeln!(
        s,
        "- **car_body_acceleration** (10-DOF cars only): the FMU's `train_car_a_max`, the largest \
         car-body vertical acceleration of any vehicle, against b_v = {} m/s².",
        b.comfort.b_v()
    );
    let _ = writeln!(
        s,
        "- **wheel_unloading** (10-DOF cars only; not an EN 1990 check): the FMU's \
         `unloading_max`, the largest ΔQ/Q0 of any wheel, against {} (the wheel-unloading limit \
         of EN 14363, used for running safety in train–bridge studies). The runs hold every wheel \
         on the rail (`contact_model = rigid`): a value above 1 is a wheel the rail pulls down, \
         which a real one would leave (`contact_model = hertz` shows the flight, at a Newmark \
         step fine enough for the contact's ~170 Hz, 0.5 ms or less).\n",
        clauses::UNLOADING_LIMIT
    );
    let _ = writeln!(s, "## Figures\n");
    for check in plotted {
        let _ = writeln!(
            s,
            "![{}]({}.png)\n\n{} against speed: the envelope over the trains, each point in the \
             colour of the train critical at that speed, the limit dashed, resonance speeds \
             v = f_n·D/i of the worst train grey (data: `{}.csv`).\n",
            check.title(),
            check.stem(),
            check.title(),
            check.stem()
        );
    }
    s
}

/// headline.md: per bridge and train whether every check passes (for the Wouri study: whether
/// the seed's claim, the bridge "would be able to accommodate locomotives at higher speeds
/// (220 km/h)", holds for that train), what governs, which trains were not assessed, and what
/// the verdict rests on.
pub fn headline(
    assessments: &[BridgeAssessment],
    rows: &[Row],
    runs: usize,
    wall_s: f64,
    wouri_study: bool,
) -> String {
    let mut s = String::new();
    let top: Vec<String> = assessments
        .iter()
        .map(|a| format!("{:.0}", assessment_range(a).1))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let trial = assessments.iter().find_map(|a| a.trial.as_ref());
    let scope = match trial {
        Some(speeds) => format!(
            "at {} km/h only (a `--speeds` trial, not a verdict over {:.0} km/h to 1.2 × the line \
             speed)",
            speeds
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            crate::MIN_SPEED
        ),
        None => format!(
            "from {:.0} km/h to 1.2 × the line speed ({} km/h)",
            crate::MIN_SPEED,
            top.join(" / ")
        ),
    };
    let what = if wouri_study {
        "checks the seed's claim that the bridge \"would be able to accommodate locomotives at \
         higher speeds (220 km/h)\" train by train, every EN 1990 A2.4.4 check"
    } else {
        "checks every train on each bridge, every EN 1990 A2.4.4 check"
    };
    let _ = writeln!(
        s,
        "`railbridge-assess` ({runs} crossings through the FMU, {wall_s:.0} s on this machine) \
         {what} {scope}:\n"
    );
    let column = if wouri_study {
        "claim holds?"
    } else {
        "every check passes?"
    };
    for a in assessments {
        let f1 = a.frequencies.first().copied().unwrap_or(f64::NAN);
        let _ = writeln!(s, "**{}** (f1 = {f1:.3} Hz):\n", a.bridge.title);
        let _ = writeln!(
            s,
            "| train | {column} | governing failures |\n|---|---|---|"
        );
        let bridge_rows: Vec<Row> = rows
            .iter()
            .filter(|r| r.bridge == a.bridge.name)
            .cloned()
            .collect();
        let (mut failing, mut unassessed) = (0, 0);
        for tr in &a.trains {
            let name = &tr.train.name;
            let (answer, detail) = match train_verdict(a, tr, &bridge_rows) {
                TrainVerdict::Pass => ("yes".to_string(), "—".to_string()),
                TrainVerdict::Fail(failed) => {
                    failing += 1;
                    ("**no**".to_string(), failed.join("; "))
                }
                TrainVerdict::NotAssessed(why) => {
                    unassessed += 1;
                    ("**NOT ASSESSED**".to_string(), why)
                }
            };
            let _ = writeln!(s, "| {name} | {answer} | {detail} |");
        }
        s.push('\n');
        let n = a.trains.len();
        let mut counts = format!("{failing} of {n} trains fail");
        if unassessed > 0 {
            let _ = write!(
                counts,
                "; **{unassessed} of {n} trains NOT ASSESSED** (their crossings failed or none ran \
                 in the range: no verdict, see failures.txt)"
            );
        }
        let _ = writeln!(s, "{counts}. Per check:\n\n{}", check_summary(&bridge_rows));
        if let Some(sentence) = lm71_sentence(a, &bridge_rows) {
            let _ = writeln!(s, "{sentence}\n");
        }
    }
    let softest = assessments.iter().min_by(|x, y| {
        let f1 = |a: &BridgeAssessment| a.frequencies.first().copied().unwrap_or(f64::NAN);
        f1(x).total_cmp(&f1(y))
    });
    if let Some(note) = softest.and_then(soft_deck_note) {
        let _ = writeln!(s, "{note}\n");
    }
    if wouri_study {
        let _ = writeln!(
            s,
            "![deck acceleration against speed, the seed's bridge](docs/assessment-deck-acceleration.png)"
        );
    }
    s
}

/// A list item per check over a bridge's trains: how many pass it, and the worst case.
fn check_summary(rows: &[Row]) -> String {
    let mut parts = Vec::new();
    for check in Check::ALL {
        let of: Vec<&Row> = rows
            .iter()
            .filter(|r| r.check == check && r.train != LM71 && r.assessed)
            .collect();
        let Some(worst) = of.iter().max_by(|x, y| {
            x.verdict
                .worst
                .utilisation()
                .total_cmp(&y.verdict.worst.utilisation())
        }) else {
            continue;
        };
        let passing = of.iter().filter(|r| r.passes()).count();
        let w = &worst.verdict.worst;
        parts.push(format!(
            "- {}: {passing} of {} trains pass; worst {} against {}{} ({} at {:.0} km/h)\n",
            check.label(),
            of.len(),
            format_value(check, w.value),
            format_value(check, w.limit),
            unit_suffix(check),
            worst.train,
            w.speed
        ));
    }
    parts.concat()
}

/// EN 1991-2 §6.4.6.5(3) in one sentence, effect by effect: the design takes the greater of
/// Φ × α × LM71 (or SW/0 where it governs) and (1 + φ'_dyn + φ''/2) × the real train, so a
/// bridge designed for the former covers the trains in an effect where every train's
/// `design_load_cover` row passes. From this bridge's rows (None without any).
fn lm71_sentence(a: &BridgeAssessment, rows: &[Row]) -> Option<String> {
    lm71_sentence_of(&a.bridge.name, a.bridge.alpha, rows)
}

/// [`lm71_sentence`] of bridge `bridge` (its name) with α = `alpha`.
fn lm71_sentence_of(bridge: &str, alpha: f64, rows: &[Row]) -> Option<String> {
    let (mut covered, mut exceeded) = (Vec::new(), Vec::new());
    for check in Check::ALL {
        let Check::DesignLoadCover(effect) = check else {
            continue;
        };
        let of: Vec<&Row> = (rows.iter())
            .filter(|r| r.bridge == bridge && r.check == check && r.train != LM71)
            .filter(|r| r.assessed)
            .collect();
        let Some(worst) = of.iter().max_by(|x, y| {
            (x.verdict.worst.utilisation()).total_cmp(&y.verdict.worst.utilisation())
        }) else {
            continue;
        };
        let w = &worst.verdict.worst;
        let above = of.iter().filter(|r| !r.passes()).count();
        if above == 0 {
            covered.push(format!(
                "{} (worst {:.1} %)",
                effect.name(),
                100.0 * w.value
            ));
        } else {
            exceeded.push(format!(
                "{} ({:.1} %: {} at {:.0} km/h, span {}; {above} of {} trains above)",
                effect.name(),
                100.0 * w.value,
                worst.train,
                w.speed,
                w.span,
                of.len()
            ));
        }
    }
    if covered.is_empty() && exceeded.is_empty() {
        return None;
    }
    let list = |items: &[String], last: &str| match items {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., end] => format!("{} {last} {end}", rest.join(", ")),
    };
    let answer = match (covered.is_empty(), exceeded.is_empty()) {
        (false, true) => format!("covers every train in {}", list(&covered, "and")),
        (true, false) => format!("does not cover the trains in {}", list(&exceeded, "or")),
        _ => format!(
            "covers every train in {}, not in {}",
            list(&covered, "and"),
            list(&exceeded, "or")
        ),
    };
    Some(format!(
        "Against the static design load (§6.4.6.5(3): the design takes the greater of \
         Φ × α × LM71, or SW/0 where it governs, and (1 + φ'_dyn + φ''/2) × the real train; \
         α = {}), a design for Φ × α × LM71 {answer}, as the `design_load_cover` rows give \
         it (the largest (1 + φ'_dyn + φ''/2) × static effect of a train over the design \
         load's, at the speeds run).",
        alpha
    ))
}

/// What the verdicts rest on when the deck is softer than EN 1991-2 Figure 6.10's lower bound
/// on the decks its simplified method covers (`None` otherwise).
fn soft_deck_note(a: &BridgeAssessment) -> Option<String> {
    let f1 = a.frequencies.first().copied()?;
    let fig_6_10 = clauses::figure_6_10_lower_frequency(100.0);
    (f1 < fig_6_10).then(|| {
        format!(
            "These are the verdicts of the deck as modelled (E I = {:.3e} N·m², {:.0} kg/m), whose \
             first frequency, {f1:.2} Hz, is {:.0} times below the lower bound EN 1991-2 Figure 6.10 \
             puts on the decks its simplified method covers ({fig_6_10:.2} Hz at L = 100 m, where \
             the figure stops): a deck that soft deflects by decimetres under any train, most where \
             α = v / (2 f1 L) is near 1. The FMU's whole-span envelopes agree with an independent \
             modal superposition (tests/python/test_fmu_continuous_modal.py: deflections within \
             0.01 %, accelerations of the long spans within 0.3 %), so the numbers are the model's; \
             whether they are the bridge's rests on the deck's stiffness, which should be confirmed \
             (as-built section or a measured f1) before the verdict is signed.",
            a.bridge.e * a.bridge.i,
            a.bridge.mass,
            fig_6_10 / f1
        )
    })
}

/// " m/s2", " mm", or nothing for a ratio.
fn unit_suffix(check: Check) -> String {
    match check.unit() {
        "1" => String::new(),
        unit => format!(" {unit}"),
    }
}

/// The crossing of largest utilisation among the assessed trains' rows: (row, train).
fn critical<'a>(a: &'a BridgeAssessment, rows: &'a [Row]) -> Option<(&'a Row, &'a TrainResult)> {
    rows.iter()
        .filter(|r| r.assessed && r.train != LM71 && r.verdict.worst.utilisation().is_finite())
        .max_by(|x, y| {
            x.verdict
                .worst
                .utilisation()
                .total_cmp(&y.verdict.worst.utilisation())
        })
        .and_then(|r| {
            a.trains
                .iter()
                .find(|t| t.train.name == r.train)
                .map(|t| (r, t))
        })
}

/// A value for the master's `--set NAME=VALUE` (quoted where the shell would split it).
fn shell_value(v: &str) -> String {
    if v.is_empty() || v.contains(|c: char| c.is_whitespace() || "\"'$\\".contains(c)) {
        format!("'{}'", v.replace('\'', "'\\''"))
    } else {
        v.to_string()
    }
}

/// The report's section that reproduces the critical crossing: the FMU's start values and
/// one `railbridge simulate` command.
fn reproduction(a: &BridgeAssessment, rows: &[Row]) -> Option<String> {
    let (row, tr) = critical(a, rows)?;
    let speed = row.verdict.worst.speed;
    let every = crate::Available {
        per_span: true,
        train: true,
        load_effects: true,
    };
    // The bridge of the variant whose run it is (§6.4.6.3.2–3 bounds).
    let bridge = a
        .bridge
        .variants()
        .into_iter()
        .find(|b| b.variant == row.variant)
        .unwrap_or_else(|| a.bridge.clone());
    let job = crate::job(&bridge, &tr.train, &a.model, speed, every, false);
    let mut s = format!(
        "\n## Reproducing the critical crossing\n\nThe crossing of largest utilisation, {} {} at \
         {speed} km/h ({}{} of {}; variant {}), is this FMU run (start values, the others at the FMU's \
         defaults):\n\n| FMU variable | start value |\n|---|---|\n",
        tr.train.name,
        row.check.label(),
        format_value(row.check, row.verdict.worst.value),
        unit_suffix(row.check),
        format_value(row.check, row.verdict.worst.limit),
        row.variant.key(),
    );
    for (k, v) in &job.start_values {
        let _ = writeln!(s, "| `{k}` | `{v}` |");
    }
    let sets: Vec<String> = job
        .start_values
        .iter()
        .map(|(k, v)| format!("--set {k}={}", shell_value(v)))
        .collect();
    let _ = write!(
        s,
        "\nFrom the repository (after `scripts/build-fmu`):\n\n```sh\ncargo run --release -- simulate \
         target/fmu/TrainTrackBridge.fmu --stop-time {} --step {} \\\n    {} \\\n    --outputs {} \
         -o critical.csv\n```\n\nIts last row holds the envelopes the checks read (`span_w_max[k]`, \
         `span_a_max[k]`, and for 10-DOF cars `train_car_a_max`, `unloading_max`).\n",
        job.stop_time,
        job.step,
        sets.join(" "),
        job.outputs.join(",")
    );
    Some(s)
}

/// The report's §6.4.4 decision, Figure 6.10's limits per span and the damping of Table 6.6
/// against the file's.
fn clause_section(a: &BridgeAssessment) -> String {
    let b = &a.bridge;
    let n0 = a.frequencies.first().copied().unwrap_or(f64::NAN);
    let mut s =
        String::from("## Is a dynamic analysis required? (EN 1991-2 §6.4.4, Figure 6.9)\n\n");
    let (required, why) = clauses::dynamic_analysis_required(b.line_speed, &b.spans, n0);
    let _ = writeln!(
        s,
        "{}: {why}.\n",
        if required {
            "**Yes**"
        } else {
            "Not by the frequency limits"
        }
    );
    let _ = writeln!(
        s,
        "| span [m] | Figure 6.10 lower n0 [Hz] | upper n0 [Hz] | n0 = {n0:.3} Hz |\n|---|---|---|---|"
    );
    for &l in &b.spans {
        let (lo, hi) = (
            clauses::figure_6_10_lower_frequency(l),
            clauses::figure_6_10_upper_frequency(l),
        );
        let inside = (clauses::FIGURE_6_10_SPANS.0..=clauses::FIGURE_6_10_SPANS.1).contains(&l);
        let _ = writeln!(
            s,
            "| {l} | {lo:.3} | {hi:.3} | {} |",
            if !inside {
                "span outside the figure's 4–100 m (read at its end)"
            } else if n0 < lo {
                "below"
            } else if n0 > hi {
                "above"
            } else {
                "within"
            }
        );
    }
    // Which HSLM applies (EN 1991-2:2003 §6.4.6.1.1(5), Table 6.4).
    s.push('\n');
    let short_simple = !b.continuous && b.spans.iter().any(|&l| l < 7.0);
    let has_b = a.trains.iter().any(|t| t.train.name.starts_with("hslm_b"));
    let has_a = a.trains.iter().any(|t| t.train.name.starts_with("hslm_a"));
    let _ = writeln!(
        s,
        "**HSLM (EN 1991-2:2003 §6.4.6.1.1, Figures 6.12–6.14, Tables 6.3–6.4).** {} {}\n",
        if short_simple {
            "Table 6.4 asks for HSLM-B on the simply supported spans under 7 m (`--trains \
             hslm_b:N:d`, N and d from Figure 6.14 for the span) and HSLM-A1…A10 on the others."
        } else {
            "Table 6.4 asks for HSLM-A1…A10 here (HSLM-B only for simply supported spans under 7 m)."
        },
        match (short_simple, has_a, has_b) {
            (true, _, false) => "**This run has no HSLM-B train.**",
            (false, false, _) | (true, false, true) => "This run has no HSLM-A train.",
            _ => "This run includes them.",
        }
    );
    s.push_str("\n## Damping (EN 1991-2 §6.4.6.3.1 Table 6.6, §6.4.6.4(4) eq. 6.13)\n\n");
    let table = clauses::table_damping(b, false);
    let table_moving = clauses::table_damping(b, true);
    match (b.deck_type, table, table_moving) {
        (Some(deck), Some(table), Some(moving)) => {
            let _ = writeln!(
                s,
                "Table 6.6 for a {} deck, the smallest over the spans: ζ = {:.3} %; with Δζ of \
                 eq. 6.13 (spans under 30 m, moving-load runs only: the HSLM's axle loads, not the \
                 10-DOF cars, whose vehicle–bridge interaction is modelled) {:.3} %.",
                deck.name(),
                table * 100.0,
                moving * 100.0
            );
            match b.damping {
                Some(d) if d < table => {
                    let _ = writeln!(
                        s,
                        "The file's `damping`, {:.3} %, overrides the table and is **below Table \
                         6.6's lower bound**: the runs use it (on the safe side for the \
                         accelerations).",
                        d * 100.0
                    );
                }
                Some(d) if d > moving => {
                    let _ = writeln!(
                        s,
                        "The file's `damping`, {:.3} %, overrides the table and is **above Table \
                         6.6's ζ + Δζ**: the verdicts hold only if that damping is demonstrated.",
                        d * 100.0
                    );
                }
                Some(d) => {
                    let _ = writeln!(
                        s,
                        "The file's `damping`, {:.3} %, overrides the table (it lies within the \
                         table's ζ to ζ + Δζ).",
                        d * 100.0
                    );
                }
                None => {
                    let _ = writeln!(s, "The runs use the table's values.");
                }
            }
        }
        _ => {
            let _ = writeln!(
                s,
                "The file gives no `deck_type`, so Table 6.6 is not consulted: the runs use the \
                 file's `damping`, {:.3} %, as given.",
                clauses::run_damping(b, true) * 100.0
            );
        }
    }
    let _ = writeln!(
        s,
        "\nEvery run has `damping_model = modal`: ξ_b = {:.3} % (moving loads; {:.3} % under \
         10-DOF cars) on every deck mode up to `damping_f_max` = {:.1} Hz, the acceleration \
         cut-off, as EN 1991-2 §6.4.6.3.1 takes one damping ratio for every mode (the seed's \
         Rayleigh fit damps the higher modes more).\n",
        clauses::run_damping(b, true) * 100.0,
        clauses::run_damping(b, false) * 100.0,
        a.model.damping_f_max
    );
    s
}

/// The header of dynamic_factors.csv: per bridge, train, span and load effect, the largest
/// 1 + φ'_dyn + φ''/2 over the speeds of the assessment proper, its parts, Φ and its speed.
pub const DYNAMIC_FACTORS_HEADER: &str =
    "bridge,train,span,effect,phi_dyn,phi_irregularities,factor,Phi,speed_kmh,phi_dyn_from,variant";

/// The rows of dynamic_factors.csv for one bridge (text, without the header).
pub fn dynamic_factor_rows(a: &BridgeAssessment) -> String {
    let (v0, v1) = assessment_range(a);
    let n0 = a.frequencies.first().copied().unwrap_or(f64::NAN);
    let mut text = String::new();
    for tr in &a.trains {
        for k in 0..a.bridge.spans.len() {
            let phi_irr = clauses::phi_irregularities(a.l_phi[k], n0, a.bridge.line_speed / 3.6);
            for effect in crate::checks::Effect::ALL {
                if effect == crate::checks::Effect::HoggingMoment
                    && a.design_effects[k].of(effect).0 <= 0.0
                {
                    continue;
                }
                // Each effect's own largest factor, and the speed it was reached at.
                let worst = tr
                    .responses
                    .iter()
                    .filter(|r| r.speed >= v0 - 1e-9 && r.speed <= v1 + 1e-9)
                    .map(|r| (r, dynamic_factor(a, tr, r, k, n0, effect)))
                    .filter(|(_, f)| f.is_finite())
                    .max_by(|x, y| x.1.total_cmp(&y.1));
                let Some((r, factor)) = worst else { continue };
                let (phi_dyn, from) = crate::phi_dyn(tr, r, k, effect);
                let _ = writeln!(
                    text,
                    "{},{},{},{},{phi_dyn},{phi_irr},{factor},{},{},{},{}",
                    a.bridge.name,
                    tr.train.name,
                    k + 1,
                    effect.name(),
                    a.phi[k],
                    r.speed,
                    from.name(),
                    a.bridge.variant.key()
                );
            }
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checks::Effect;

    fn p(speed: f64, value: f64) -> Point {
        Point {
            speed,
            value,
            limit: 3.5,
            span: 1,
        }
    }

    /// A `design_load_cover` row: `value` against EN 1991-2 §6.4.6.5(3)'s limit, 1 (the train's
    /// dynamic effect at most the design load's).
    fn cover(train: &str, effect: Effect, value: f64, assessed: bool) -> Row {
        let worst = Point {
            speed: 190.0,
            value,
            limit: 1.0,
            span: 2,
        };
        Row {
            bridge: "b".into(),
            train: train.into(),
            check: Check::DesignLoadCover(effect),
            verdict: Verdict {
                worst,
                pass: value <= 1.0,
            },
            assessed,
            variant: Variant::Nominal,
        }
    }

    #[test]
    fn the_lm71_sentence_answers_effect_by_effect() {
        use Effect::*;
        let mut rows = vec![
            cover("t1", SaggingMoment, 0.9, true),
            cover("t2", SaggingMoment, 1.2, true),
            cover("t1", HoggingMoment, 0.83, true),
            cover("t2", HoggingMoment, 0.5, true),
            cover("t1", Shear, 0.52, true),
            cover("t2", Shear, 0.4, true),
            cover("t1", Deflection, 1.05, true),
            cover("t2", Deflection, 1.1, true),
            // Not assessed: counts neither way, however large.
            cover("t3", Shear, 9.0, false),
        ];
        let s = lm71_sentence_of("b", 1.0, &rows).expect("rows");
        assert!(
            s.contains(
                "covers every train in hogging moment (worst 83.0 %) and shear (worst 52.0 %), \
                 not in sagging moment (120.0 %: t2 at 190 km/h, span 2; 1 of 2 trains above) \
                 or deflection (110.0 %: t2 at 190 km/h, span 2; 2 of 2 trains above)"
            ),
            "{s}"
        );
        assert!(s.contains("α = 1)"), "{s}");
        rows.retain(|r| r.verdict.pass);
        let s = lm71_sentence_of("b", 1.0, &rows).expect("rows");
        assert!(
            s.contains("covers every train in sagging moment (worst 90.0 %), hogging moment"),
            "{s}"
        );
        assert!(!s.contains("not in"), "{s}");
        assert_eq!(lm71_sentence_of("other bridge", 1.0, &rows), None);
    }

    #[test]
    fn the_envelope_is_drawn_only_where_every_train_ran() {
        // Train 0 refined at 101 km/h, train 1 at 152 km/h; a third train without the check
        // (e.g. no car body) does not count.
        let per_train = vec![
            vec![p(100.0, 2.0), p(101.0, 2.8), p(150.0, 1.0)],
            vec![p(100.0, 2.05), p(150.0, 2.2), p(152.0, 2.3)],
            vec![],
        ];
        let e = envelope_of(&per_train);
        assert_eq!(e.speeds, vec![100.0, 101.0, 150.0, 152.0]);
        assert_eq!(e.critical, vec![Some(1), None, Some(1), None]);
        assert!(e.limits[1].is_nan() && e.limits[3].is_nan());
        // Each train's own value stays in the CSV at every speed it ran.
        assert_eq!(e.values[0][1], 2.8);
        assert!(e.values[1][1].is_nan());
    }
}
