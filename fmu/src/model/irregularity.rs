//! Vertical track irregularities (German PSD, seed eqs 1–4) sampled by harmonic superposition.
//! TEMPORARY STUB: returns a smooth track; the sampler lands with its tests.

use super::parameters::Roughness;

/// Irregularity value and its derivatives along the track at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Profile {
    /// h [m], positive downward (a dip in the rail).
    pub h: f64,
    /// ∂h/∂x [-].
    pub dh_dx: f64,
    /// ∂²h/∂x² [1/m].
    pub d2h_dx2: f64,
}

/// One sample of the irregularities of a track, fixed by its seed.
#[derive(Clone, Debug)]
pub struct Irregularity {}

impl Irregularity {
    /// Samples the irregularities of `roughness` over the wavelength band
    /// [`lambda_min`, `lambda_max`] [m] for positions in [`x_start`, `x_end`] [m].
    pub fn new(
        _roughness: Roughness,
        _seed: i32,
        _lambda_min: f64,
        _lambda_max: f64,
        _x_start: f64,
        _x_end: f64,
    ) -> Irregularity {
        Irregularity {}
    }

    /// Vertical profile (levelling, S^V of eq. 1) at `x`.
    pub fn vertical(&self, _x: f64) -> Profile {
        Profile::default()
    }

    /// Alignment (S^A of eq. 2) at `x`, used only by the seed's lateral terms.
    pub fn alignment(&self, _x: f64) -> Profile {
        Profile::default()
    }

    /// Gauge (S^G of eq. 4) at `x`, used only by the seed's lateral terms.
    pub fn gauge(&self, _x: f64) -> Profile {
        Profile::default()
    }
}
