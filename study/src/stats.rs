//! Statistics over irregularity samples: mean, sample standard deviation and worst case of
//! each envelope, per bridge, roughness, speed and lateral-terms setting.

use crate::execute::{Envelope, Outcome};
use crate::plan::{Purpose, Roughness};

/// Mean, sample standard deviation (n − 1; 0 for one sample) and maximum of some values.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Summary {
    pub n: usize,
    pub mean: f64,
    pub std: f64,
    pub max: f64,
}

impl Summary {
    pub fn of(values: &[f64]) -> Summary {
        let n = values.len();
        if n == 0 {
            return Summary {
                n,
                mean: f64::NAN,
                std: f64::NAN,
                max: f64::NAN,
            };
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let std = if n > 1 {
            let ss: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Summary { n, mean, std, max }
    }

    /// "mean ± std" in `scale` units with `decimals`, or just the value for one sample.
    pub fn show(&self, scale: f64, decimals: usize) -> String {
        if self.n == 0 {
            return "—".into();
        }
        if self.n == 1 {
            return format!("{:.*}", decimals, self.mean * scale);
        }
        format!(
            "{:.*} ± {:.*}",
            decimals,
            self.mean * scale,
            decimals,
            self.std * scale
        )
    }
}

/// The four envelopes summarised over the samples of one case.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Case {
    pub deck_w: Summary,
    pub rail_w: Summary,
    pub deck_a: Summary,
    pub car_a: Summary,
}

/// One number drawn from a case (e.g. its mean deck deflection in mm).
pub type Pick = fn(&Case) -> f64;

/// Which runs make one case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseKey<'a> {
    pub bridge: &'a str,
    pub roughness: Roughness,
    pub speed: f64,
    pub lateral_terms: bool,
}

/// The case of `key` over the envelope runs (sweep and lateral) in `outcomes`.
pub fn case(outcomes: &[Outcome], key: CaseKey<'_>) -> Case {
    let samples: Vec<Envelope> = outcomes
        .iter()
        .filter(|o| matches!(o.run.purpose, Purpose::Sweep | Purpose::LateralOn))
        .filter(|o| {
            o.run.bridge.key == key.bridge
                && o.run.roughness == key.roughness
                && o.run.speed == key.speed
                && o.run.lateral_terms == key.lateral_terms
        })
        .map(|o| o.envelope)
        .collect();
    let of = |f: fn(&Envelope) -> f64| Summary::of(&samples.iter().map(f).collect::<Vec<_>>());
    Case {
        deck_w: of(|e| e.deck_w_max),
        rail_w: of(|e| e.rail_w_max),
        deck_a: of(|e| e.deck_a_max),
        car_a: of(|e| e.car_a_max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_uses_the_sample_standard_deviation() {
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares 32, sample variance 32/7.
        let s = Summary::of(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert_eq!(s.n, 8);
        assert_eq!(s.mean, 5.0);
        assert!((s.std - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!(s.max, 9.0);
        assert_eq!(Summary::of(&[3.0]).std, 0.0);
        assert!(Summary::of(&[]).mean.is_nan());
    }

    #[test]
    fn show_scales_and_rounds() {
        let s = Summary::of(&[0.1, 0.3]);
        assert_eq!(s.show(1e3, 0), "200 ± 141");
        assert_eq!(Summary::of(&[0.1234]).show(1e3, 1), "123.4");
    }
}
