//! The moving wheel–track coupling solved without refactorizing: each time step solves
//!
//!   (S₀ + Σ_h L_h R_hᵀ) x = r
//!
//! where S₀ = blockdiag(A_tt, A_vv) is constant (track and deck; vehicles with their
//! suspensions to the wheels) and factored once, and each axle h adds a rank-2 term: the left
//! vectors are [N_h; 0] (the track's shape functions at the moving contact point, eqs 25, 36,
//! 52–54) and [0; b_h] (the suspension point on the vehicle); the right vectors carry the same
//! DOFs with other coefficients (the wheel's convective kinematics make them differ from the
//! left ones). The Sherman–Morrison–Woodbury identity turns this into one sparse solve with
//! A_tt, a small dense system of size 2·axles, and the entries of A_tt⁻¹ between the track
//! DOFs under the wheels. For one vehicle those entries come from each DOF's path in the
//! factor's elimination tree (a few hundred positions), cached: a wheel needs two new paths
//! each time it enters a new element. For a train they come from columns of A_tt⁻¹, one
//! computed per DOF when the train first reaches it (see `Entries`), and the dense system is
//! eliminated vehicle by vehicle. The solve is split in halves: between them the solution is
//! read under the wheels and the correction is subtracted from the right-hand side, both on
//! the DOFs' reach in the factor, so nothing but the solve itself runs over the whole track.
//!
//! On the deck integrated in its own modes (`ModalContactSolver`) the track's part of S₀⁻¹ is
//! the deck's flexibility over a step, dense and known beforehand; the capacitance system and
//! the vehicles' part are the same.

use super::deck::ShapeVec;
use super::dense::{InverseWork, invert_dense, invert_dense_with, row_sums, solve_dense_into};
use super::hertz::{HertzLaw, NotConverged, solve_compressions};
use super::sparse::{Cholesky, Csr, Path, Reach};
use std::collections::HashMap;

/// One axle's coupling at the current step: L = [[N; 0], [0; b]],
/// R = [[r1; r1_b·b], [r2; r2_b·b]].
#[derive(Clone, Debug, Default)]
pub struct Coupling<'a> {
    /// Track shape vector at the contact (empty off the modelled track, e.g. rigid ground).
    pub n: ShapeVec,
    /// Suspension point on the vehicle (vehicle DOF indices, coefficient), the axle's own:
    /// borrowed, so that building a step's couplings allocates nothing per axle.
    pub b: &'a [(usize, f64)],
    /// Track parts of the two right vectors (on the DOFs of `n`).
    pub r1: ShapeVec,
    pub r2: ShapeVec,
    /// Multipliers of b in the vehicle parts of the two right vectors.
    pub r1_b: f64,
    pub r2_b: f64,
}

impl<'a> Coupling<'a> {
    /// The symmetric case L D Lᵀ with D = [[d11, d12], [d12, 0]].
    pub fn symmetric(n: ShapeVec, b: &'a [(usize, f64)], d11: f64, d12: f64) -> Coupling<'a> {
        Coupling {
            r1: n.combine(d11, &n, 0.0),
            r2: n.combine(d12, &n, 0.0),
            r1_b: d12,
            r2_b: 0.0,
            n,
            b,
        }
    }

    fn is_zero(&self) -> bool {
        self.r1_b == 0.0
            && self.r2_b == 0.0
            && self.r1.val.iter().chain(&self.r2.val).all(|v| *v == 0.0)
    }
}

/// One Hertz contact at the current step (`contact_model` hertz): its compression is
/// δ = y_w − N·X − r, with y_w the vehicle DOF `wheel`.
#[derive(Clone, Debug)]
pub struct Gap {
    pub n: ShapeVec,
    pub wheel: usize,
    /// Irregularity under the wheel [m].
    pub r: f64,
}

/// Paths kept for the axles behind (a path is a few kB; a train of 100 cars needs ~2000).
const PATHS_KEPT: usize = 4096;

/// Values of the columns of A_tt⁻¹ kept for a train (8 bytes each: 32 MB). Ten seed cars
/// need ~800 columns of ~1600 values.
const COLUMN_VALUES_KEPT: usize = 1 << 22;

/// How the entries of A_tt⁻¹ between the DOFs under the wheels are found.
enum Entries {
    /// One vehicle: (A_tt⁻¹)_de = s_dᵀ s_e, a dot product of the cached forward paths of d
    /// and e over their shared tail (two new paths, and ~4 × axles dot products, each time a
    /// wheel enters an element). Paths by DOF, with the change of DOFs at which each was
    /// last used: the axles behind use the front axle's.
    Paths(HashMap<usize, (Path, u64)>),
    /// Several vehicles: (A_tt⁻¹)_de for d ≤ e is read from the column of d, (A_tt⁻¹ e_d)
    /// at the DOFs d .. d + window, computed once (half a solve) when d first comes under a
    /// wheel and kept while the train runs over it: every axle behind finds all its entries
    /// there. The window is twice the widest span of DOFs under the wheels seen so far.
    Columns {
        columns: HashMap<usize, (Vec<f64>, u64)>,
        window: usize,
    },
}

/// The inverse of one vehicle's block of A_vv (dense, row-major), at its vehicle DOFs.
struct InverseBlock {
    offset: usize,
    size: usize,
    inv: Vec<f64>,
}

/// A_vv⁻¹, block by block (one block per vehicle with DOFs): the vehicle half of S₀⁻¹, the
/// same whatever carries the wheels (the track's factor, or the deck in its modes).
struct VehicleInverse {
    blocks: Vec<InverseBlock>,
    /// The block of each vehicle DOF.
    block_of: Vec<usize>,
}

impl VehicleInverse {
    /// Each vehicle's block as (first vehicle DOF, size, dense `size × size` row-major), in
    /// order and contiguous from vehicle DOF 0.
    fn new(a_vv: &[(usize, usize, Vec<f64>)]) -> Result<VehicleInverse, String> {
        let mut blocks = Vec::with_capacity(a_vv.len());
        let mut block_of = Vec::new();
        for (i, (offset, size, a)) in a_vv.iter().enumerate() {
            if *offset != block_of.len() || a.len() != size * size {
                return Err(format!("vehicle block {i} is misplaced or misshapen"));
            }
            let inv =
                invert_dense(a, *size).ok_or_else(|| format!("vehicle block {i} is singular"))?;
            block_of.extend(std::iter::repeat_n(i, *size));
            blocks.push(InverseBlock {
                offset: *offset,
                size: *size,
                inv,
            });
        }
        Ok(VehicleInverse { blocks, block_of })
    }

    /// The vehicle block of a coupling's suspension point: Some(None) without one, None if
    /// it spans two vehicles.
    fn block(&self, c: &Coupling) -> Option<Option<usize>> {
        let mut blocks = c.b.iter().map(|&(d, _)| self.block_of[d]);
        match blocks.next() {
            None => Some(None),
            Some(k) => blocks.all(|j| j == k).then_some(Some(k)),
        }
    }

    /// The vehicle block of each coupling's suspension point into `out` (a coupling without
    /// one gets a group of its own); false if one point spans two vehicles.
    fn vehicle_of(&self, couplings: &[&Coupling], out: &mut Vec<usize>) -> bool {
        let alone = self.blocks.len();
        out.clear();
        for (i, c) in couplings.iter().enumerate() {
            match self.block(c) {
                Some(k) => out.push(k.unwrap_or(alone + i)),
                None => return false,
            }
        }
        true
    }

    /// The vehicle block of each coupling's suspension point into `out`, None if it has none
    /// or spans two.
    fn vehicle_of_each(&self, couplings: &[&Coupling], out: &mut Vec<Option<usize>>) {
        out.clear();
        out.extend(couplings.iter().map(|c| self.block(c).flatten()));
    }

    /// v ← A_vv⁻¹ v; `tmp` is scratch.
    fn apply(&self, v: &mut [f64], tmp: &mut Vec<f64>) {
        for blk in &self.blocks {
            let b = blk.size;
            let part = &mut v[blk.offset..blk.offset + b];
            tmp.clear();
            tmp.extend((0..b).map(|r| (0..b).map(|c| blk.inv[r * b + c] * part[c]).sum::<f64>()));
            part.copy_from_slice(tmp);
        }
    }

    /// v ← v − A_vv⁻¹ w (w is overwritten): the vehicles' part of x = y − S₀⁻¹ W z.
    fn subtract(&self, w: &mut [f64], v: &mut [f64], tmp: &mut Vec<f64>) {
        self.apply(w, tmp);
        for (x, w) in v.iter_mut().zip(w.iter()) {
            *x -= w;
        }
    }

    /// b_iᵀ A_vv⁻¹ b_j.
    fn b_inv_b(&self, bi: &[(usize, f64)], bj: &[(usize, f64)]) -> f64 {
        let mut s = 0.0;
        for &(di, vi) in bi {
            for &(dj, vj) in bj {
                let (ki, kj) = (self.block_of[di], self.block_of[dj]);
                if ki == kj {
                    let blk = &self.blocks[ki];
                    let b = blk.size;
                    s += vi * vj * blk.inv[(di - blk.offset) * b + dj - blk.offset];
                }
            }
        }
        s
    }
}

pub struct ContactSolver {
    a_tt: Cholesky,
    n_t: usize,
    vehicles: VehicleInverse,
    /// The DOFs under the wheels at the last step and their reach (they change only when a
    /// wheel enters a new element).
    reach: Reach,
    entries: Entries,
    /// Counts the changes of the DOFs under the wheels (the age of cached paths and columns).
    tick: u64,
    /// The entries of A_tt⁻¹ between the DOFs under the wheels: `gram[a * len + b]` for
    /// `reach.dofs()[a]` and `reach.dofs()[b]`.
    gram: Vec<f64>,
    capacitance: CapacitanceWork,
    /// Forward paths (one vehicle) or columns (several) computed so far (for the benchmark's
    /// accounting).
    pub path_solves: u64,
}

impl ContactSolver {
    /// `a_tt`: the track/deck block; `a_vv`: each vehicle's block as (first vehicle DOF, size,
    /// dense `size × size` row-major), in order and contiguous from vehicle DOF 0.
    pub fn new(a_tt: &Csr, a_vv: &[(usize, usize, Vec<f64>)]) -> Result<ContactSolver, String> {
        let a_tt_factor = Cholesky::new(a_tt)?;
        let vehicles = VehicleInverse::new(a_vv)?;
        let n_t = a_tt.n;
        // One vehicle keeps the dot products of paths, the cheaper way for four axles (and
        // the one whose sums the single car's results have always had); a train needs the
        // entries of many more pairs, which columns give at a fraction of the cost.
        let entries = if vehicles.blocks.len() > 1 {
            Entries::Columns {
                columns: HashMap::new(),
                window: 0,
            }
        } else {
            Entries::Paths(HashMap::new())
        };
        Ok(ContactSolver {
            a_tt: a_tt_factor,
            n_t,
            vehicles,
            reach: Reach::default(),
            entries,
            tick: 0,
            gram: Vec::new(),
            capacitance: CapacitanceWork::default(),
            path_solves: 0,
        })
    }

    pub fn factor_len(&self) -> usize {
        self.a_tt.factor_len()
    }

    /// Plain sparse solve with A_tt (the benchmark's floor).
    pub fn solve_track(&mut self, b: &mut [f64]) {
        self.a_tt.solve_in_place(b);
    }

    /// Makes `dofs` (sorted, no repeats) the DOFs under the wheels: their reach, and the
    /// entries of A_tt⁻¹ between them. Every entry is a function of its two DOFs alone,
    /// whatever was cached before, so restored runs repeat bit for bit.
    fn move_to(&mut self, dofs: &[usize]) {
        if self.reach.dofs() == dofs {
            return;
        }
        let old = std::mem::take(&mut self.reach);
        let old_gram = std::mem::take(&mut self.gram);
        self.tick += 1;
        let len = dofs.len();
        let mut gram = vec![0.0; len * len];
        match &mut self.entries {
            Entries::Paths(paths) => {
                if paths.len() > PATHS_KEPT {
                    drop_older_half(paths);
                }
                for &d in dofs {
                    match paths.get_mut(&d) {
                        Some(p) => p.1 = self.tick,
                        None => {
                            let path = self.a_tt.forward_path(d);
                            paths.insert(d, (path, self.tick));
                            self.path_solves += 1;
                        }
                    }
                }
                let (old_dofs, old_len) = (old.dofs(), old.dofs().len());
                // Where each DOF stood before: one search per DOF, not per pair.
                let was: Vec<Option<usize>> = dofs
                    .iter()
                    .map(|d| old_dofs.binary_search(d).ok())
                    .collect();
                for a in 0..len {
                    for b in a..len {
                        let reused = match (was[a], was[b]) {
                            (Some(oa), Some(ob)) => Some(old_gram[oa * old_len + ob]),
                            _ => None,
                        };
                        let entry = reused.unwrap_or_else(|| {
                            self.a_tt
                                .inverse_entry(&paths[&dofs[a]].0, &paths[&dofs[b]].0)
                        });
                        gram[a * len + b] = entry;
                        gram[b * len + a] = entry;
                    }
                }
            }
            Entries::Columns { columns, window } => {
                let (Some(&first), Some(&last)) = (dofs.first(), dofs.last()) else {
                    self.gram = gram;
                    self.reach = self.a_tt.reach(dofs);
                    return;
                };
                *window = (*window).max(2 * (last - first + 1));
                if columns.values().map(|c| c.0.len()).sum::<usize>() > COLUMN_VALUES_KEPT {
                    drop_older_half(columns);
                }
                for (a, &d) in dofs.iter().enumerate() {
                    // The column must reach the last DOF; one too short (cut by a narrower
                    // window) is computed again, to the same values.
                    let column = match columns.get_mut(&d) {
                        Some(c) if d + c.0.len() > last => {
                            c.1 = self.tick;
                            &c.0
                        }
                        _ => {
                            let mut c = vec![0.0; (*window).min(self.n_t - d)];
                            self.a_tt.inverse_column(d, d, &mut c);
                            self.path_solves += 1;
                            &columns.entry(d).insert_entry((c, self.tick)).into_mut().0
                        }
                    };
                    for b in a..len {
                        let entry = column[dofs[b] - d];
                        gram[a * len + b] = entry;
                        gram[b * len + a] = entry;
                    }
                }
            }
        }
        self.gram = gram;
        self.reach = self.a_tt.reach(dofs);
    }

    /// Solves (S₀ + Σ W D Wᵀ) x = r in place; `r` holds track DOFs first, then vehicle DOFs.
    pub fn solve(&mut self, couplings: &[Coupling], r: &mut [f64]) -> Result<(), String> {
        let (rt, rv) = r.split_at_mut(self.n_t);
        self.vehicles.apply(rv, &mut self.capacitance.tmp);
        let active: Vec<&Coupling> = couplings.iter().filter(|c| !c.is_zero()).collect();
        if active.is_empty() {
            self.a_tt.solve_in_place(rt);
            return Ok(());
        }
        let mut under_wheels: Vec<usize> = active
            .iter()
            .flat_map(|c| c.n.entries().chain(c.r1.entries()).chain(c.r2.entries()))
            .map(|(d, _)| d)
            .collect();
        under_wheels.sort_unstable();
        under_wheels.dedup();
        self.move_to(&under_wheels);
        // Every DOF of these couplings is in `dofs`: it was built from them above.
        let dofs = self.reach.dofs();
        let work = &mut self.capacitance;
        positions(&active, dofs, &mut work.at);
        // y = A_tt⁻¹ r_t, read only under the wheels for now.
        self.a_tt.start_solve(rt);
        work.y_at.clear();
        work.y_at.resize(dofs.len(), 0.0);
        self.a_tt.solution_at(&self.reach, &mut work.y_at);
        // With several vehicles the vehicle unknowns are eliminated vehicle by vehicle first
        // (an h × h dense system instead of 2h × 2h); one vehicle keeps the plain
        // elimination, and its results their bits.
        let by_vehicle = matches!(self.entries, Entries::Columns { .. });
        capacitance_solve(
            &active,
            &work.at,
            &self.gram,
            &work.y_at,
            rv,
            &self.vehicles,
            by_vehicle,
            &mut work.system,
        )?;
        // x = y − S₀⁻¹ W z: on the track, A_tt⁻¹ (r_t − Σ N_k z_k), the sum being nonzero only
        // under the wheels, so it is subtracted on the reach before the back pass.
        let (len, nv) = (dofs.len(), rv.len());
        loads(
            &active,
            &work.at,
            &work.system.z,
            len,
            nv,
            &mut work.q,
            &mut work.wv,
        );
        self.a_tt.subtract_forward(&self.reach, &work.q);
        self.a_tt.finish_solve(rt);
        self.vehicles.subtract(&mut work.wv, rv, &mut work.tmp);
        Ok(())
    }

    /// Solves S₀ x = r − Σ_h F_h(δ_h) g_h with the Hertz forces F_h at the new compressions
    /// δ_h = g_hᵀ x − r_h, g_h = [−N_h; e_wh]. With y = S₀⁻¹ r (one solve, split as in
    /// [`Self::solve`]) the compressions satisfy δ + C F(δ) = Gᵀ y − r, C = Gᵀ S₀⁻¹ G: a
    /// system of one equation per axle, whose C comes from the cached entries of A_tt⁻¹ under
    /// the wheels and the vehicle blocks' inverse. `delta` holds the start of Newton's
    /// iteration and returns the compressions; `r` returns x.
    pub fn solve_hertz(
        &mut self,
        gaps: &[Gap],
        law: &HertzLaw,
        delta: &mut [f64],
        r: &mut [f64],
    ) -> Result<(), NotConverged> {
        let (rt, rv) = r.split_at_mut(self.n_t);
        self.vehicles.apply(rv, &mut self.capacitance.tmp);
        let h = gaps.len();
        let mut under_wheels: Vec<usize> = gaps
            .iter()
            .flat_map(|g| g.n.entries())
            .map(|(d, _)| d)
            .collect();
        under_wheels.sort_unstable();
        under_wheels.dedup();
        let on_track = !under_wheels.is_empty();
        let mut y_at = Vec::new();
        if on_track {
            self.move_to(&under_wheels);
            y_at = vec![0.0; self.reach.dofs().len()];
            self.a_tt.start_solve(rt);
            self.a_tt.solution_at(&self.reach, &mut y_at);
        } else {
            self.a_tt.solve_in_place(rt);
        }
        let dofs = self.reach.dofs();
        let len = dofs.len();
        // Every DOF of the gaps is in `dofs` when on track: it was built from them above.
        let index = |d: usize| dofs.binary_search(&d).unwrap_or_else(|_| unreachable!());
        let gram = &self.gram;
        let entry = |u: &ShapeVec, v: &ShapeVec| -> f64 {
            u.entries()
                .map(|(du, cu)| {
                    let row = &gram[index(du) * len..];
                    cu * v.entries().map(|(dv, cv)| cv * row[index(dv)]).sum::<f64>()
                })
                .sum()
        };
        let mut free = vec![0.0; h];
        let mut compliance = vec![0.0; h * h];
        for (i, gi) in gaps.iter().enumerate() {
            let ny: f64 = gi.n.entries().map(|(d, c)| c * y_at[index(d)]).sum();
            free[i] = rv[gi.wheel] - ny - gi.r;
            for (k, gk) in gaps.iter().enumerate() {
                compliance[i * h + k] = entry(&gi.n, &gk.n)
                    + self
                        .vehicles
                        .b_inv_b(&[(gi.wheel, 1.0)], &[(gk.wheel, 1.0)]);
            }
        }
        solve_compressions(law, &compliance, &free, delta)?;
        // x = y − S₀⁻¹ G F: the track part pushed down by F N, the wheels up by F.
        let mut q = vec![0.0; len];
        let mut wv = vec![0.0; rv.len()];
        for (g, &d) in gaps.iter().zip(delta.iter()) {
            let f = law.force(d);
            for (dof, v) in g.n.entries() {
                q[index(dof)] -= f * v;
            }
            wv[g.wheel] += f;
        }
        if on_track {
            self.a_tt.subtract_forward(&self.reach, &q);
            self.a_tt.finish_solve(rt);
        }
        self.vehicles
            .subtract(&mut wv, rv, &mut self.capacitance.tmp);
        Ok(())
    }
}

/// The same coupling on the deck in its own modes (`ModalDeck`, vehicles on the rigid
/// contact). The track's part of S₀⁻¹ is then the deck's flexibility over one step,
/// F = K⁻¹ + Φ (D⁻¹ − Ω⁻²) Φᵀ with D = Ω² + a0 I + a1 diag(2ξ_i ω_i) (what the modal step
/// makes of a load: its kept modes' Newmark response and the static part of the rest), dense
/// and fixed for the step length; and the deck's free response x₀ (the modes' known part)
/// takes the place of the solve of the known right-hand side. The solve returns the load on
/// the deck at the step's end, from which the modal step finds the deck's motion.
pub struct ModalContactSolver {
    vehicles: VehicleInverse,
    n_t: usize,
    /// F, `n_t × n_t`, row-major.
    flexibility: Vec<f64>,
    /// Tells this solver's F from every other's, for the entries a `CapacitanceWork` keeps.
    id: u64,
}

/// The next `ModalContactSolver::id`.
static NEXT_SOLVER_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

impl ModalContactSolver {
    /// `flexibility`: F of the step length; `a_vv` as for [`ContactSolver::new`].
    pub fn new(
        flexibility: Vec<f64>,
        n_t: usize,
        a_vv: &[(usize, usize, Vec<f64>)],
    ) -> Result<ModalContactSolver, String> {
        if flexibility.len() != n_t * n_t {
            return Err(format!(
                "a deck flexibility of {} values for {n_t} DOFs",
                flexibility.len()
            ));
        }
        Ok(ModalContactSolver {
            vehicles: VehicleInverse::new(a_vv)?,
            n_t,
            flexibility,
            id: NEXT_SOLVER_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
        })
    }

    /// `r`: the step's known loads, the deck's first (nonzero only under the axles of
    /// `couplings`, one per axle), then the vehicles'. `free(dofs, x₀)`: the deck's free
    /// response x₀ at those DOFs (sorted), into its second argument. Returns in `r` the load on
    /// the deck at the step's end (the known loads less the couplings' forces) and the
    /// vehicles' new displacements.
    pub fn solve(
        &self,
        couplings: &[Coupling],
        free: impl FnOnce(&[usize], &mut Vec<f64>),
        r: &mut [f64],
        work: &mut CapacitanceWork,
    ) -> Result<(), String> {
        let (rt, rv) = r.split_at_mut(self.n_t);
        self.vehicles.apply(rv, &mut work.tmp);
        let active: Vec<&Coupling> = couplings.iter().filter(|c| !c.is_zero()).collect();
        if active.is_empty() {
            return Ok(());
        }
        let CapacitanceWork {
            gram,
            gram_of,
            dofs,
            at,
            y_at,
            rt_at,
            f_rt,
            q,
            wv,
            tmp,
            system,
        } = work;
        dofs.clear();
        dofs.extend(couplings.iter().flat_map(|c| c.n.entries().map(|(d, _)| d)));
        dofs.sort_unstable();
        dofs.dedup();
        let len = dofs.len();
        let n = self.n_t;
        // F between those DOFs; they stay the same from one step to the next until a wheel
        // enters another element (about half the steps of a 16-car train), and so does it.
        if gram_of.0 != self.id || gram_of.1 != *dofs {
            // Every entry is written: no need to zero it.
            gram.resize(len * len, 0.0);
            for (a, &d) in dofs.iter().enumerate() {
                let row = &self.flexibility[d * n..(d + 1) * n];
                for (g, &e) in gram[a * len..(a + 1) * len].iter_mut().zip(dofs.iter()) {
                    *g = row[e];
                }
            }
            gram_of.0 = self.id;
            gram_of.1.clone_from(dofs);
        }
        // y = x₀ + F r_t under the wheels (r_t is zero elsewhere).
        free(dofs, y_at);
        if y_at.len() != len {
            return Err(format!("{} free responses for {len} DOFs", y_at.len()));
        }
        rt_at.clear();
        rt_at.extend(dofs.iter().map(|&e| rt[e]));
        f_rt.clear();
        f_rt.resize(len, 0.0);
        row_sums(|a| &gram[a * len..(a + 1) * len], rt_at, f_rt);
        for (y, s) in y_at.iter_mut().zip(f_rt.iter()) {
            *y += s;
        }
        positions(&active, dofs, at);
        let by_vehicle = self.vehicles.blocks.len() > 1;
        capacitance_solve(
            &active,
            at,
            gram,
            y_at,
            rv,
            &self.vehicles,
            by_vehicle,
            system,
        )?;
        loads(&active, at, &system.z, len, rv.len(), q, wv);
        for (&d, q) in dofs.iter().zip(q.iter()) {
            rt[d] -= q;
        }
        self.vehicles.subtract(wv, rv, tmp);
        Ok(())
    }
}

/// Where each DOF of each coupling's shape vector stands in `dofs` (sorted; it holds them all).
/// r1 and r2 are on n's DOFs, so one table of positions per coupling serves all three.
fn positions(active: &[&Coupling], dofs: &[usize], out: &mut Vec<[usize; 4]>) {
    let index = |d: usize| dofs.binary_search(&d).unwrap_or_else(|_| unreachable!());
    out.clear();
    out.extend(active.iter().map(|c| {
        let mut i = [0; 4];
        for (k, (d, _)) in c.n.entries().enumerate() {
            i[k] = index(d);
        }
        i
    }));
}

/// Scratch of a contact solve, kept between steps: a step then allocates (and zeroes) none
/// of its vectors, a long train's h × h and 2h × 2h arrays among them. Every value a solve
/// reads is written by it first, so what a vector held before does not change a bit.
#[derive(Debug, Default)]
pub struct CapacitanceWork {
    /// The modal solver's entries of F between the DOFs under the wheels, and whose F and
    /// which DOFs they are (solver id 0: none yet).
    gram: Vec<f64>,
    gram_of: (u64, Vec<usize>),
    /// The modal solver's DOFs under the wheels.
    dofs: Vec<usize>,
    /// Each coupling's positions among the DOFs under the wheels.
    at: Vec<[usize; 4]>,
    /// y under the wheels; the modal solver's known track loads there, and F times them.
    y_at: Vec<f64>,
    rt_at: Vec<f64>,
    f_rt: Vec<f64>,
    /// The couplings' loads W z, under the wheels and on the vehicle DOFs.
    q: Vec<f64>,
    wv: Vec<f64>,
    /// Scratch of `VehicleInverse::apply`.
    tmp: Vec<f64>,
    system: SystemWork,
}

/// Scratch of `capacitance_solve`; its solution z is left in `z`.
#[derive(Debug, Default)]
struct SystemWork {
    sn: Vec<f64>,
    sn_rows: Vec<f64>,
    lhs: Vec<f64>,
    t1: Vec<f64>,
    t2: Vec<f64>,
    rhs: Vec<f64>,
    z: Vec<f64>,
    vehicle: Vec<usize>,
    vehicle_each: Vec<Option<usize>>,
    by_vehicle: ByVehicleWork,
}

/// Scratch of `solve_by_vehicle`.
#[derive(Debug, Default)]
struct ByVehicleWork {
    r_t: Vec<f64>,
    w: Vec<f64>,
    axles: Vec<usize>,
    block: Vec<f64>,
    v1: Vec<f64>,
    inverse: InverseWork,
    z_t: Vec<f64>,
}

/// z = (I + Rᵀ S₀⁻¹ L)⁻¹ Rᵀ y, the capacitance system of the couplings `active` (2 unknowns
/// per axle: 2i on the track side, 2i + 1 on the vehicle side). `gram` holds the entries of
/// the track's S₀⁻¹ between the DOFs under the wheels (`y_at.len()` squared, row-major,
/// symmetric to the bit), `at` each coupling's positions among them, `y_at` and `yv` the track
/// part of y there and its vehicle part. `by_vehicle`: eliminate the vehicle unknowns vehicle
/// by vehicle. z is left in `work.z`. Where the CPU has AVX2 the same operations run in
/// 256-bit registers: no multiply-add is fused and no sum reordered, so the result has the
/// same bits either way.
#[allow(clippy::too_many_arguments)]
fn capacitance_solve(
    active: &[&Coupling],
    at: &[[usize; 4]],
    gram: &[f64],
    y_at: &[f64],
    yv: &[f64],
    vehicles: &VehicleInverse,
    by_vehicle: bool,
    work: &mut SystemWork,
) -> Result<(), String> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, all that `capacitance_solve_avx2` is compiled for.
        return unsafe {
            capacitance_solve_avx2(active, at, gram, y_at, yv, vehicles, by_vehicle, work)
        };
    }
    capacitance_solve_body(active, at, gram, y_at, yv, vehicles, by_vehicle, work)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
fn capacitance_solve_avx2(
    active: &[&Coupling],
    at: &[[usize; 4]],
    gram: &[f64],
    y_at: &[f64],
    yv: &[f64],
    vehicles: &VehicleInverse,
    by_vehicle: bool,
    work: &mut SystemWork,
) -> Result<(), String> {
    capacitance_solve_body(active, at, gram, y_at, yv, vehicles, by_vehicle, work)
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn capacitance_solve_body(
    active: &[&Coupling],
    at: &[[usize; 4]],
    gram: &[f64],
    y_at: &[f64],
    yv: &[f64],
    vehicles: &VehicleInverse,
    by_vehicle: bool,
    work: &mut SystemWork,
) -> Result<(), String> {
    let len = y_at.len();
    let dot_at =
        |v: &ShapeVec, i: &[usize; 4]| -> f64 { (0..v.len).map(|k| v.val[k] * y_at[i[k]]).sum() };
    let h = active.len();
    let dim = 2 * h;
    // (S₀⁻¹ N_k) at every DOF under the wheels, column k of `sn` (each the same sum, in the
    // same order, that a pair's entry would take), then uᵀ S₀⁻¹ N_k for a shape vector u.
    // `gram` is symmetric to the bit, so column iv[b] is row iv[b]: each sum is built along
    // contiguous rows, term by term in the order of a plain `sum` (which starts at −0.0).
    let sn = &mut work.sn;
    sn.clear();
    sn.resize(len * h, -0.0);
    for ((col, ck), iv) in sn.chunks_exact_mut(len.max(1)).zip(active).zip(at) {
        let v = &ck.n;
        for b in 0..v.len {
            let row = &gram[iv[b] * len..(iv[b] + 1) * len];
            for (s, g) in col.iter_mut().zip(row) {
                *s += v.val[b] * g;
            }
        }
    }
    // The same by rows: row a holds (S₀⁻¹ N_k)_a for every k, so that one coupling's entries
    // with every k are a few contiguous multiply-adds. Transposed in blocks of 4 × 4, each
    // read and written four values at a time, then what is left of the edges value by value.
    let sn_rows = &mut work.sn_rows;
    sn_rows.resize(len * h, 0.0);
    let (h4, len4) = (h - h % 4, len - len % 4);
    for k0 in (0..h4).step_by(4) {
        for a0 in (0..len4).step_by(4) {
            let c: [[f64; 4]; 4] = std::array::from_fn(|t| {
                let i = (k0 + t) * len + a0;
                [sn[i], sn[i + 1], sn[i + 2], sn[i + 3]]
            });
            for (t, row) in sn_rows[a0 * h..(a0 + 4) * h]
                .chunks_exact_mut(h)
                .enumerate()
            {
                row[k0..k0 + 4].copy_from_slice(&[c[0][t], c[1][t], c[2][t], c[3][t]]);
            }
        }
    }
    for k in 0..h {
        let from = if k < h4 { len4 } else { 0 };
        for a in from..len {
            sn_rows[a * h + k] = sn[k * len + a];
        }
    }
    let sn_rows = &work.sn_rows;
    // uᵀ S₀⁻¹ N_k for every k into `out`, each summed over u's DOFs in order from −0.0 (as a
    // plain `sum` would).
    let entries = |u: &ShapeVec, iu: &[usize; 4], out: &mut [f64]| {
        out.fill(-0.0);
        for a in 0..u.len {
            let row = &sn_rows[iu[a] * h..(iu[a] + 1) * h];
            for (o, s) in out.iter_mut().zip(row) {
                *o += u.val[a] * s;
            }
        }
    };
    // Rᵀ y (every entry written)
    let rhs = &mut work.rhs;
    rhs.resize(dim, 0.0);
    for (i, c) in active.iter().enumerate() {
        let by: f64 = c.b.iter().map(|&(d, v)| v * yv[d]).sum();
        rhs[2 * i] = dot_at(&c.r1, &at[i]) + c.r1_b * by;
        rhs[2 * i + 1] = dot_at(&c.r2, &at[i]) + c.r2_b * by;
    }
    // Capacitance I + Rᵀ S₀⁻¹ L; S₀ is block diagonal, so a column [N_k; 0] meets only the
    // track parts of R and [0; b_k] only the vehicle parts.
    if by_vehicle && vehicles.vehicle_of(active, &mut work.vehicle) {
        // In its halves: T₁ + I and T₂ whole, the vehicle columns only where
        // `solve_by_vehicle` reads them, on the pairs of one vehicle.
        let (s, t2) = (&mut work.t1, &mut work.t2);
        s.resize(h * h, 0.0);
        t2.resize(h * h, 0.0);
        for (i, ci) in active.iter().enumerate() {
            entries(&ci.r1, &at[i], &mut s[i * h..(i + 1) * h]);
            entries(&ci.r2, &at[i], &mut t2[i * h..(i + 1) * h]);
            s[i * h + i] += 1.0;
        }
        let vehicle_part = |i: usize, k: usize| {
            let (ci, ck) = (active[i], active[k]);
            let bb = vehicles.b_inv_b(ci.b, ck.b);
            let v2 = ci.r2_b * bb;
            [ci.r1_b * bb, if i == k { v2 + 1.0 } else { v2 }]
        };
        return solve_by_vehicle(
            s,
            t2,
            vehicle_part,
            rhs,
            &work.vehicle,
            &mut work.by_vehicle,
            &mut work.z,
        )
        .ok_or_else(|| "singular contact system".to_string());
    }
    // Whole; every entry is written below.
    let lhs = &mut work.lhs;
    lhs.resize(dim * dim, 0.0);
    // Suspension points on two different vehicles meet nowhere in A_vv⁻¹ (b_inv_b is 0 for
    // them), which a train's many pairs need not look up.
    let vehicle = &mut work.vehicle_each;
    vehicles.vehicle_of_each(active, vehicle);
    let (t1, t2) = (&mut work.t1, &mut work.t2);
    t1.resize(h, 0.0);
    t2.resize(h, 0.0);
    for (i, ci) in active.iter().enumerate() {
        entries(&ci.r1, &at[i], &mut t1[..h]);
        entries(&ci.r2, &at[i], &mut t2[..h]);
        let (row1, row2) = lhs[2 * i * dim..(2 * i + 2) * dim].split_at_mut(dim);
        for (k, ck) in active.iter().enumerate() {
            let bb = match (vehicle[i], vehicle[k]) {
                (Some(a), Some(b)) if a != b => 0.0,
                _ => vehicles.b_inv_b(ci.b, ck.b),
            };
            row1[2 * k] = t1[k];
            row2[2 * k] = t2[k];
            row1[2 * k + 1] = ci.r1_b * bb;
            row2[2 * k + 1] = ci.r2_b * bb;
        }
    }
    for i in 0..dim {
        lhs[i * dim + i] += 1.0;
    }
    solve_dense_into(lhs, rhs, dim, &mut work.z)
        .ok_or_else(|| "singular contact system".to_string())
}

/// W z of the capacitance solution `z` into `q` and `wv`: Σ N_k z_2k on the DOFs under the
/// wheels (at their positions `at`, `len` of them) and Σ b_k z_2k+1 on the `nv` vehicle DOFs.
fn loads(
    active: &[&Coupling],
    at: &[[usize; 4]],
    z: &[f64],
    len: usize,
    nv: usize,
    q: &mut Vec<f64>,
    wv: &mut Vec<f64>,
) {
    q.clear();
    q.resize(len, 0.0);
    wv.clear();
    wv.resize(nv, 0.0);
    for (i, c) in active.iter().enumerate() {
        for (k, (_, v)) in c.n.entries().enumerate() {
            q[at[i][k]] += z[2 * i] * v;
        }
        for &(d, v) in c.b {
            wv[d] += z[2 * i + 1] * v;
        }
    }
}

/// Keeps the more recently used half of a cache whose values carry the tick of their last use.
fn drop_older_half<T>(cache: &mut HashMap<usize, (T, u64)>) {
    let mut ticks: Vec<u64> = cache.values().map(|p| p.1).collect();
    ticks.sort_unstable();
    let cut = ticks[ticks.len() / 2];
    cache.retain(|_, p| p.1 > cut);
}

/// Solves the capacitance system of `ContactSolver::solve` (size 2h: per axle i a track
/// unknown 2i and a vehicle unknown 2i + 1) by eliminating the vehicle unknowns first.
/// The matrix is [[I + T₁, V₁], [T₂, I + V₂]] in those two halves, and V₁, V₂ (the vehicle
/// columns) join only axles of one vehicle (`vehicle[i]`, equal for axles of one vehicle):
/// with W = (I + V₂)⁻¹ [T₂, r_v], one small inverse per vehicle, the track unknowns solve
/// (I + T₁ − V₁ W_T) z_t = r_t − V₁ W_r, and z_v = W_r − W_T z_t. `s` holds I + T₁ (h × h,
/// row-major; overwritten), `t2` T₂, `vehicle_part(i, k)` the entries (V₁, I + V₂)_ik of two
/// axles of one vehicle, `rhs` the right-hand side in the system's order. The solution goes
/// into `z`; None if singular.
#[inline(always)]
fn solve_by_vehicle(
    s: &mut [f64],
    t2: &[f64],
    vehicle_part: impl Fn(usize, usize) -> [f64; 2],
    rhs: &[f64],
    vehicle: &[usize],
    work: &mut ByVehicleWork,
    z: &mut Vec<f64>,
) -> Option<()> {
    let h = vehicle.len();
    let dim = 2 * h;
    let ByVehicleWork {
        r_t,
        w,
        axles,
        block,
        v1,
        inverse,
        z_t,
    } = work;
    r_t.clear();
    r_t.extend((0..h).map(|i| rhs[2 * i]));
    // Row k of W: [(I + V₂)⁻¹ T₂ | (I + V₂)⁻¹ r_v] for axle k (h + 1 values).
    w.clear();
    w.resize(h * (h + 1), 0.0);
    axles.clear();
    axles.extend(0..h);
    axles.sort_by_key(|&i| vehicle[i]);
    for group in axles.chunk_by(|&i, &k| vehicle[i] == vehicle[k]) {
        let m = group.len();
        // Every entry of both is written below.
        block.resize(m * m, 0.0);
        v1.resize(m * m, 0.0);
        for (p, &i) in group.iter().enumerate() {
            for (q, &k) in group.iter().enumerate() {
                [v1[p * m + q], block[p * m + q]] = vehicle_part(i, k);
            }
        }
        let inv = invert_dense_with(block, m, inverse)?;
        for (p, &k) in group.iter().enumerate() {
            let row = &mut w[k * (h + 1)..(k + 1) * (h + 1)];
            for (q, &l) in group.iter().enumerate() {
                let f = inv[p * m + q];
                if f != 0.0 {
                    let t2 = &t2[l * h..(l + 1) * h];
                    for (x, t) in row[..h].iter_mut().zip(t2) {
                        *x += f * t;
                    }
                    row[h] += f * rhs[2 * l + 1];
                }
            }
        }
        for (p, &i) in group.iter().enumerate() {
            for (q, &k) in group.iter().enumerate() {
                let v1 = v1[p * m + q];
                if v1 != 0.0 {
                    let row = &w[k * (h + 1)..(k + 1) * (h + 1)];
                    for (x, wk) in s[i * h..(i + 1) * h].iter_mut().zip(row) {
                        *x -= v1 * wk;
                    }
                    r_t[i] -= v1 * row[h];
                }
            }
        }
    }
    solve_dense_into(s, r_t, h, z_t)?;
    z.clear();
    z.resize(dim, 0.0);
    for k in 0..h {
        let row = &w[k * (h + 1)..(k + 1) * (h + 1)];
        z[2 * k] = z_t[k];
        z[2 * k + 1] = row[h]
            - row[..h]
                .iter()
                .zip(z_t.iter())
                .map(|(a, b)| a * b)
                .sum::<f64>();
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dense::solve_dense;
    use crate::model::sparse::Assembly;

    /// The low-rank solve equals a direct solve of the full matrix (assembled here densely),
    /// with the vehicle DOFs as one vehicle (paths) or two (columns); so does the modal
    /// solver's, given the track's inverse as the flexibility.
    #[test]
    fn woodbury_solve_equals_direct_solve() {
        let one = [(0, 2, vec![3.0, 0.5, 0.5, 2.0])];
        let two = [(0, 1, vec![3.0]), (1, 1, vec![2.0])];
        let (across, within) = (vec![(0, 1.0), (1, 0.5)], vec![(0, 1.5)]);
        // Two vehicles with a suspension point on both (plain elimination) or on one each
        // (elimination by vehicle).
        for (blocks, b) in [
            (&one[..], &across),
            (&two[..], &across),
            (&two[..], &within),
        ] {
            woodbury_against_direct(blocks, b);
        }
    }

    #[test]
    fn elimination_by_vehicle_equals_plain_elimination() {
        // Three axles, the first two on one vehicle; vehicle columns only within it.
        let vehicle = [4, 4, 7];
        let h = vehicle.len();
        let dim = 2 * h;
        let mut lhs = vec![0.0; dim * dim];
        for r in 0..dim {
            for c in 0..dim {
                let (i, k) = (r / 2, c / 2);
                if c % 2 == 0 || vehicle[i] == vehicle[k] {
                    lhs[r * dim + c] = ((r * 7 + c * 3) as f64).sin() * 0.3;
                }
            }
            lhs[r * dim + r] += 1.0;
        }
        let rhs: Vec<f64> = (0..dim).map(|i| (i as f64).cos()).collect();
        // The halves `solve_by_vehicle` takes, cut from the whole matrix.
        let even_cols = |r: usize| (0..h).map(move |k| r * dim + 2 * k);
        let s: Vec<f64> = (0..h)
            .flat_map(|i| even_cols(2 * i))
            .map(|e| lhs[e])
            .collect();
        let t2: Vec<f64> = (0..h)
            .flat_map(|i| even_cols(2 * i + 1))
            .map(|e| lhs[e])
            .collect();
        let vehicle_part = |i: usize, k: usize| {
            [
                lhs[2 * i * dim + 2 * k + 1],
                lhs[(2 * i + 1) * dim + 2 * k + 1],
            ]
        };
        // With fresh scratch, and (below) with scratch a larger solve left behind.
        let solve = |work: &mut ByVehicleWork, z: &mut Vec<f64>| {
            let mut s = s.clone();
            solve_by_vehicle(&mut s, &t2, vehicle_part, &rhs, &vehicle, work, z).unwrap();
        };
        let mut z = Vec::new();
        solve(&mut ByVehicleWork::default(), &mut z);
        let expected = solve_dense(&mut lhs.clone(), &mut rhs.clone(), dim).unwrap();
        for i in 0..dim {
            assert!((z[i] - expected[i]).abs() < 1e-13, "{i}");
        }
        let mut again = vec![f64::NAN; 3 * dim];
        solve(&mut dirty().system.by_vehicle, &mut again);
        assert_eq!(bits(&again), bits(&z));
    }

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    /// Scratch as a larger solve could leave it, full of NaN where it holds values: a solve
    /// that read a value before writing it would return NaN, or bits other than with fresh
    /// scratch.
    fn dirty() -> CapacitanceWork {
        let nan = || vec![f64::NAN; 500];
        // An inverse of a larger block leaves its scratch full.
        let mut inverse = InverseWork::default();
        let big: Vec<f64> = (0..49)
            .map(|k| if k % 8 == 0 { 9.0 } else { 0.1 * k as f64 })
            .collect();
        invert_dense_with(&big, 7, &mut inverse).unwrap();
        CapacitanceWork {
            gram: nan(),
            gram_of: (0, vec![3; 7]),
            dofs: vec![1000; 9],
            at: vec![[77; 4]; 9],
            y_at: nan(),
            rt_at: nan(),
            f_rt: nan(),
            q: nan(),
            wv: nan(),
            tmp: nan(),
            system: SystemWork {
                sn: nan(),
                sn_rows: nan(),
                lhs: nan(),
                t1: nan(),
                t2: nan(),
                rhs: nan(),
                z: nan(),
                vehicle: vec![9; 9],
                vehicle_each: vec![Some(9); 9],
                by_vehicle: ByVehicleWork {
                    r_t: nan(),
                    w: nan(),
                    axles: vec![99; 9],
                    block: nan(),
                    v1: nan(),
                    inverse,
                    z_t: nan(),
                },
            },
        }
    }

    fn woodbury_against_direct(blocks: &[(usize, usize, Vec<f64>)], b1: &[(usize, f64)]) {
        let n_t = 12;
        let mut a = Assembly::new(n_t);
        for i in 0..n_t {
            a.add(i, i, 4.0 + i as f64 * 0.1);
            if i + 1 < n_t {
                a.add(i, i + 1, -1.0);
                a.add(i + 1, i, -1.0);
            }
        }
        let mut a_vv = [0.0; 4];
        for (o, size, a) in blocks {
            for i in 0..*size {
                for j in 0..*size {
                    a_vv[(o + i) * 2 + o + j] = a[i * size + j];
                }
            }
        }
        // Non-symmetric couplings: right vectors differ from the left ones.
        let n1 = ShapeVec::new(
            &[Some(2), Some(3), Some(4), Some(5)],
            [0.3, 0.1, 0.7, -0.05],
        );
        let n2 = ShapeVec::new(&[Some(7), None, Some(9), Some(10)], [0.6, 0.0, 0.4, 0.02]);
        let twist = |s: &ShapeVec, f: f64| {
            let mut t = *s;
            for (k, v) in t.val.iter_mut().enumerate() {
                *v = f * (*v + 0.1 * k as f64);
            }
            t
        };
        let couplings = vec![
            Coupling {
                r1: twist(&n1, 5.0),
                r2: twist(&n1, -2.0),
                r1_b: -2.0,
                r2_b: 0.0,
                n: n1,
                b: b1,
            },
            Coupling::symmetric(n2, &[(1, 1.0)], 1.5, -1.0),
        ];
        let n = n_t + 2;
        let mut full = vec![0.0; n * n];
        let csr = a.to_csr();
        for i in 0..n_t {
            for (j, v) in csr.row(i) {
                full[i * n + j] = v;
            }
        }
        for i in 0..2 {
            for j in 0..2 {
                full[(n_t + i) * n + n_t + j] = a_vv[i * 2 + j];
            }
        }
        for c in &couplings {
            let dense = |t: &ShapeVec, bm: f64| {
                let mut u = vec![0.0; n];
                t.axpy(1.0, &mut u);
                for &(d, v) in c.b {
                    u[n_t + d] += bm * v;
                }
                u
            };
            let left = [dense(&c.n, 0.0), dense(&ShapeVec::default(), 1.0)];
            let right = [dense(&c.r1, c.r1_b), dense(&c.r2, c.r2_b)];
            for i in 0..n {
                for j in 0..n {
                    for p in 0..2 {
                        full[i * n + j] += left[p][i] * right[p][j];
                    }
                }
            }
        }
        // The known loads on the track only under the couplings (as a step's are), so that
        // the modal solver below, which reads them there, solves the same system.
        let under: Vec<usize> = (couplings.iter())
            .flat_map(|c| c.n.entries().map(|(d, _)| d))
            .collect();
        let r: Vec<f64> = (0..n)
            .map(|i| {
                let on = i >= n_t || under.contains(&i);
                if on { (i as f64 * 0.7).cos() } else { 0.0 }
            })
            .collect();
        let expected = solve_dense(&mut full.clone(), &mut r.clone(), n).unwrap();
        // The modal solver with the track's flexibility F = A_tt⁻¹ and no free response
        // returns the track's load f, whose displacement F f is the direct solution's.
        let mut dense_a = vec![0.0; n_t * n_t];
        for i in 0..n_t {
            for (j, v) in csr.row(i) {
                dense_a[i * n_t + j] = v;
            }
        }
        let flexibility = invert_dense(&dense_a, n_t).unwrap();
        let modal = ModalContactSolver::new(flexibility.clone(), n_t, blocks).unwrap();
        let no_free = |dofs: &[usize], x0: &mut Vec<f64>| {
            x0.clear();
            x0.resize(dofs.len(), 0.0);
        };
        let mut f = r.clone();
        let fresh = &mut CapacitanceWork::default();
        modal.solve(&couplings, no_free, &mut f, fresh).unwrap();
        // Kept scratch, dirty or from this very solve, changes no bit.
        for mut work in [dirty(), std::mem::take(fresh)] {
            let mut again = r.clone();
            modal
                .solve(&couplings, no_free, &mut again, &mut work)
                .unwrap();
            assert_eq!(bits(&again), bits(&f));
        }
        for i in 0..n {
            let got = if i < n_t {
                (0..n_t).map(|j| flexibility[i * n_t + j] * f[j]).sum()
            } else {
                f[i]
            };
            assert!(
                (got - expected[i]).abs() < 1e-12,
                "modal {i}: {got} vs {}",
                expected[i]
            );
        }
        let mut solver = ContactSolver::new(&csr, blocks).unwrap();
        assert_eq!(
            matches!(solver.entries, Entries::Columns { .. }),
            blocks.len() > 1
        );
        let mut x = r.clone();
        solver.solve(&couplings, &mut x).unwrap();
        let mut dirty_solver = ContactSolver::new(&csr, blocks).unwrap();
        dirty_solver.capacitance = dirty();
        let mut again = r.clone();
        dirty_solver.solve(&couplings, &mut again).unwrap();
        assert_eq!(bits(&again), bits(&x));
        for i in 0..n {
            assert!(
                (x[i] - expected[i]).abs() < 1e-12,
                "{i}: {} vs {}",
                x[i],
                expected[i]
            );
        }
    }
}
