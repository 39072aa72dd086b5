//! Newmark-β time integration: the integration constants of one step and the update of
//! velocity and acceleration once the new displacement is known.

/// Constants of a Newmark step of length `h` (Bathe's a0..a7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Newmark {
    pub h: f64,
    /// 1/(β h²): multiplies M in the effective stiffness.
    pub a0: f64,
    /// γ/(β h): multiplies C in the effective stiffness.
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    pub a6: f64,
    pub a7: f64,
}

impl Newmark {
    pub fn new(beta: f64, gamma: f64, h: f64) -> Newmark {
        Newmark {
            h,
            a0: 1.0 / (beta * h * h),
            a1: gamma / (beta * h),
            a2: 1.0 / (beta * h),
            a3: 1.0 / (2.0 * beta) - 1.0,
            a4: gamma / beta - 1.0,
            a5: h / 2.0 * (gamma / beta - 2.0),
            a6: h * (1.0 - gamma),
            a7: gamma * h,
        }
    }

    /// The vectors that M and C multiply on the right-hand side:
    /// M (a0 x + a2 v + a3 a) and C (a1 x + a4 v + a5 a).
    pub fn predictors(&self, x: &[f64], v: &[f64], a: &[f64], ym: &mut [f64], yc: &mut [f64]) {
        for i in 0..x.len() {
            (ym[i], yc[i]) = self.predictor(x[i], v[i], a[i]);
        }
    }

    /// `predictors` of one DOF: (a0 x + a2 v + a3 a, a1 x + a4 v + a5 a).
    pub fn predictor(&self, x: f64, v: f64, a: f64) -> (f64, f64) {
        (
            self.a0 * x + self.a2 * v + self.a3 * a,
            self.a1 * x + self.a4 * v + self.a5 * a,
        )
    }

    /// Given the new displacement `x_new`, updates `x`, `v`, `a` in place.
    pub fn correct(&self, x_new: &[f64], x: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        for i in 0..x.len() {
            let a_new = self.a0 * (x_new[i] - x[i]) - self.a2 * v[i] - self.a3 * a[i];
            v[i] += self.a6 * a[i] + self.a7 * a_new;
            a[i] = a_new;
            x[i] = x_new[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator m ẍ + k x = 0 with the average-acceleration rule: the amplitude is
    /// conserved and the period elongation follows the closed form
    /// ω̄ h = 2 atan(ω h / 2) (Hughes, §9.1).
    #[test]
    fn average_acceleration_conserves_energy_with_known_period_error() {
        let (m, k, h) = (2.0, 50.0_f64, 0.05);
        let w = (k / m).sqrt();
        let nm = Newmark::new(0.25, 0.5, h);
        let (mut x, mut v, mut a) = ([1.0], [0.0], [-k / m]);
        let steps = 400;
        for _ in 0..steps {
            let (mut ym, mut yc) = ([0.0], [0.0]);
            nm.predictors(&x, &v, &a, &mut ym, &mut yc);
            let x_new = [m * ym[0] / (k + nm.a0 * m)];
            nm.correct(&x_new, &mut x, &mut v, &mut a);
        }
        let energy = 0.5 * k * x[0] * x[0] + 0.5 * m * v[0] * v[0];
        assert!((energy / (0.5 * k) - 1.0).abs() < 1e-12);
        let wbar = 2.0 * (w * h / 2.0).atan() / h;
        let t = steps as f64 * h;
        assert!(
            (x[0] - (wbar * t).cos()).abs() < 1e-9,
            "{} vs {}",
            x[0],
            (wbar * t).cos()
        );
    }
}
