//! The vehicles: their own DOFs, mass, suspension stiffness and damping (eqs 20–21, 32–34,
//! corrected to the symmetric forms derived from the suspension energies), the axles that
//! connect them to the track, and their weight.
//!
//! A car_10dof has six DOFs of its own, [y_c, θ_c, y_b1, θ_b1, y_b2, θ_b2]; its four wheels
//! follow the rail (seed, after Lou et al. 2012), so they are not unknowns: a wheel's
//! displacement is the rail's under it plus the irregularity. The primary suspension of
//! axle h therefore couples the bogie point b_h·X_v to the rail N_h·X_r through
//! ½ k_p (b_h·X_v − N_h·X_r − r_h)² — its bogie-only part k_p b_h b_hᵀ is constant and lives
//! here; the moving part is handled by the contact solver.
//! Longitudinal offsets are positive toward the front of the train (+x); pitch θ is the
//! slope ∂y/∂x, so a point at offset d moves y + d·θ.

use super::parameters::{GRAVITY, Parameters, VehicleModel};

/// One axle (or contact point) of the train.
#[derive(Clone, Debug)]
pub struct Axle {
    /// Distance behind the leading axle of the train [m].
    pub behind: f64,
    /// Which vehicle it belongs to.
    pub vehicle: usize,
    /// Suspension point on the vehicle: (vehicle DOF, coefficient) pairs (b_h).
    pub b: Vec<(usize, f64)>,
    /// Suspension stiffness and damping between that point and the wheel [N/m, N·s/m].
    pub k: f64,
    pub c: f64,
    /// Mass that follows the track under this axle [kg] (a wheelset; 0 for a contact point).
    pub m: f64,
    /// Force applied directly at the contact [N]: the wheelset's weight, or P.
    pub load: f64,
    /// Static axle load of the vehicle [N] (W_axle of eq. 62).
    pub static_load: f64,
}

/// The train: identical vehicles, each a dense block of `block` DOFs.
#[derive(Clone, Debug)]
pub struct Train {
    pub axles: Vec<Axle>,
    /// DOFs per vehicle.
    pub block: usize,
    pub n_vehicles: usize,
    /// One vehicle's mass, damping and stiffness (dense, row-major `block × block`), the primary
    /// suspension's bogie-only part included.
    pub m: Vec<f64>,
    pub c: Vec<f64>,
    pub k: Vec<f64>,
    /// One vehicle's weight on its own DOFs.
    pub weight: Vec<f64>,
    /// Index of the car body's (or sprung mass') vertical DOF within a block.
    pub body: Option<usize>,
}

impl Train {
    /// Builds the train; vehicle DOF indices are local (0 .. block·n_vehicles).
    pub fn new(p: &Parameters) -> Train {
        let n_vehicles = p.n_vehicles.max(1) as usize;
        let spacing = p.vehicle_spacing;
        let g = GRAVITY;
        match p.vehicle_model {
            VehicleModel::MovingForce => Train {
                axles: (0..n_vehicles)
                    .map(|j| Axle {
                        behind: j as f64 * spacing,
                        vehicle: j,
                        b: vec![],
                        k: 0.0,
                        c: 0.0,
                        m: 0.0,
                        load: p.p,
                        static_load: p.p,
                    })
                    .collect(),
                block: 0,
                n_vehicles,
                m: vec![],
                c: vec![],
                k: vec![],
                weight: vec![],
                body: None,
            },
            VehicleModel::SprungMass => Train {
                axles: (0..n_vehicles)
                    .map(|j| Axle {
                        behind: j as f64 * spacing,
                        vehicle: j,
                        b: vec![(j, 1.0)],
                        k: p.sm_k,
                        c: p.sm_c,
                        m: 0.0,
                        load: 0.0,
                        static_load: p.sm_mass * g,
                    })
                    .collect(),
                block: 1,
                n_vehicles,
                m: vec![p.sm_mass],
                c: vec![p.sm_c],
                k: vec![p.sm_k],
                weight: vec![p.sm_mass * g],
                body: Some(0),
            },
            VehicleModel::Car10Dof => car_10dof(p, n_vehicles),
        }
    }

    pub fn n_dofs(&self) -> usize {
        self.block * self.n_vehicles
    }
}

fn car_10dof(p: &Parameters, n_vehicles: usize) -> Train {
    const B: usize = 6;
    let (yc, tc, yb1, tb1, yb2, tb2) = (0, 1, 2, 3, 4, 5);
    let mut m = vec![0.0; B * B];
    let mut k = vec![0.0; B * B];
    let mut c = vec![0.0; B * B];
    for (i, mi) in [p.m_c, p.i_c, p.m_b, p.i_b, p.m_b, p.i_b]
        .into_iter()
        .enumerate()
    {
        m[i * B + i] = mi; // eq. 21 without the wheelsets, which ride on the rail (eq. 25)
    }
    let mut spring = |u: &[(usize, f64)], kk: f64, cc: f64| {
        for &(i, a) in u {
            for &(j, b) in u {
                k[i * B + j] += kk * a * b;
                c[i * B + j] += cc * a * b;
            }
        }
    };
    // Secondary suspension (eq. 33, symmetric): ½ k_s (y_b − y_c − d θ_c)², bogie 1 at d = +l_c.
    spring(&[(yb1, 1.0), (yc, -1.0), (tc, -p.l_c)], p.k_s, p.c_s);
    spring(&[(yb2, 1.0), (yc, -1.0), (tc, p.l_c)], p.k_s, p.c_s);
    // Primary suspension, bogie-only part k_p b bᵀ, axles at ±l_b from their bogie centre.
    let wheel_points = [
        (yb1, tb1, p.l_b),
        (yb1, tb1, -p.l_b),
        (yb2, tb2, p.l_b),
        (yb2, tb2, -p.l_b),
    ];
    for &(y, t, d) in &wheel_points {
        spring(&[(y, 1.0), (t, d)], p.k_p, p.c_p);
    }
    let g = GRAVITY;
    let mut weight = vec![0.0; B];
    weight[yc] = p.m_c * g;
    weight[yb1] = p.m_b * g;
    weight[yb2] = p.m_b * g;
    let static_load = (p.m_c / 4.0 + p.m_b / 2.0 + p.m_w) * g;
    // Axle h of car j, leading axle first: 0, 2 l_b, 2 l_c, 2 l_c + 2 l_b behind (eq. 27).
    let behind = [0.0, 2.0 * p.l_b, 2.0 * p.l_c, 2.0 * (p.l_c + p.l_b)];
    let mut axles = Vec::new();
    for j in 0..n_vehicles {
        for (h, &(y, t, d)) in wheel_points.iter().enumerate() {
            axles.push(Axle {
                behind: j as f64 * p.vehicle_spacing + behind[h],
                vehicle: j,
                b: vec![(j * B + y, 1.0), (j * B + t, d)],
                k: p.k_p,
                c: p.c_p,
                m: p.m_w,
                load: p.m_w * g,
                static_load,
            });
        }
    }
    Train {
        axles,
        block: B,
        n_vehicles,
        m,
        c,
        k,
        weight,
        body: Some(yc),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn car_matrices_are_symmetric_and_weight_matches_axle_loads() {
        let p = Parameters::default();
        let t = Train::new(&p);
        let b = t.block;
        for i in 0..b {
            for j in 0..b {
                assert_eq!(t.k[i * b + j], t.k[j * b + i]);
                assert_eq!(t.c[i * b + j], t.c[j * b + i]);
            }
        }
        // Seed eq. 33's diagonal: 2k_s, 2k_s l_c², 2k_p + k_s, 2k_p l_b², ...
        assert_eq!(t.k[0], 2.0 * p.k_s);
        assert!((t.k[b + 1] - 2.0 * p.k_s * p.l_c * p.l_c).abs() < 1e-6);
        assert_eq!(t.k[2 * b + 2], p.k_s + 2.0 * p.k_p);
        assert!((t.k[3 * b + 3] - 2.0 * p.k_p * p.l_b * p.l_b).abs() < 1e-6);
        let axle_sum: f64 = t.axles.iter().map(|a| a.static_load).sum();
        let weight: f64 = (p.m_c + 2.0 * p.m_b + 4.0 * p.m_w) * GRAVITY;
        assert!((axle_sum - weight).abs() < 1e-6 * weight);
    }
}
