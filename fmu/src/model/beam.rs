//! Euler–Bernoulli beam elements: Hermite shape functions (the N_{r,i}, N_{b,i} of eqs 8, 11),
//! consistent mass (eqs 23, 30) and bending stiffness (eqs 36, 46) of one element.
//!
//! Local DOFs of an element of length `l`: [y_i, θ_i, y_{i+1}, θ_{i+1}], y positive downward,
//! θ = ∂y/∂x.

/// The four Hermite shape functions at ξ = s/l ∈ [0, 1] (seed eq. 8).
pub fn shape(xi: f64, l: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        (xi - 2.0 * x2 + x3) * l,
        3.0 * x2 - 2.0 * x3,
        (-x2 + x3) * l,
    ]
}

/// ∂N/∂x of the shape functions at ξ (slope of the beam per unit nodal value).
pub fn shape_dx(xi: f64, l: f64) -> [f64; 4] {
    let x2 = xi * xi;
    [
        (-6.0 * xi + 6.0 * x2) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        -2.0 * xi + 3.0 * x2,
    ]
}

/// ∂²N/∂x² of the shape functions at ξ (curvature per unit nodal value).
pub fn shape_dxx(xi: f64, l: f64) -> [f64; 4] {
    [
        (-6.0 + 12.0 * xi) / (l * l),
        (-4.0 + 6.0 * xi) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (-2.0 + 6.0 * xi) / l,
    ]
}

/// Consistent mass matrix ∫ m̄ NᵀN ds of one element (eqs 23, 30).
pub fn mass(m_per_length: f64, l: f64) -> [[f64; 4]; 4] {
    let c = m_per_length * l / 420.0;
    let l2 = l * l;
    [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [22.0 * l * c, 4.0 * l2 * c, 13.0 * l * c, -3.0 * l2 * c],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [-13.0 * l * c, -3.0 * l2 * c, -22.0 * l * c, 4.0 * l2 * c],
    ]
}

/// Bending stiffness matrix ∫ EI N''ᵀN'' ds of one element (eqs 36, 46).
pub fn stiffness(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei / (l * l * l);
    let l2 = l * l;
    [
        [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
        [6.0 * l * c, 4.0 * l2 * c, -6.0 * l * c, 2.0 * l2 * c],
        [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
        [6.0 * l * c, 2.0 * l2 * c, -6.0 * l * c, 4.0 * l2 * c],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_functions_interpolate_nodal_values_and_rigid_motion() {
        let l = 2.0;
        assert_eq!(shape(0.0, l), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(shape(1.0, l), [0.0, 0.0, 1.0, 0.0]);
        // A rigid rotation y = x (θ = 1 at both nodes) is reproduced exactly.
        for xi in [0.1, 0.37, 0.8] {
            let n = shape(xi, l);
            let y = n[0] * 0.0 + n[1] + n[2] * l + n[3];
            assert!((y - xi * l).abs() < 1e-14);
            let d = shape_dx(xi, l);
            assert!((d[1] + d[2] * l + d[3] - 1.0).abs() < 1e-14);
        }
    }

    /// Both matrices are symmetric to the bit (each pair of entries is the same expression):
    /// the load effects read a row as the column it equals.
    #[test]
    fn mass_and_stiffness_are_symmetric_to_the_bit() {
        for (l, q) in [(1.5, 3.0), (5.3, 2.0e4), (0.6, 7.1e10)] {
            for a in [mass(q, l), stiffness(q, l)] {
                for (r, row) in a.iter().enumerate() {
                    for (c, v) in row.iter().enumerate() {
                        assert_eq!(v.to_bits(), a[c][r].to_bits(), "l {l}: ({r}, {c})");
                    }
                }
            }
        }
    }

    #[test]
    fn mass_sums_to_element_mass_and_stiffness_has_rigid_null_space() {
        let (m, l) = (3.0, 1.5);
        let me = mass(m, l);
        // Translation u = [1, 0, 1, 0] carries the whole element mass m·l.
        let u = [1.0, 0.0, 1.0, 0.0];
        let total: f64 = (0..4)
            .map(|i| (0..4).map(|j| u[i] * me[i][j] * u[j]).sum::<f64>())
            .sum();
        assert!((total - m * l).abs() < 1e-12);
        let ke = stiffness(7.0, l);
        for u in [[1.0, 0.0, 1.0, 0.0], [0.0, 1.0, l, 1.0]] {
            for row in ke {
                let f: f64 = (0..4).map(|j| row[j] * u[j]).sum();
                assert!(f.abs() < 1e-9);
            }
        }
    }
}
