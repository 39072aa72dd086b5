//! Static load effects of the deck girder (deflections, moments, shears) under axle loads and
//! the load models, for the dynamic increment φ'_dyn and the design load (EN 1991-2
//! §6.4.6.5(3)) and the LM71 deflection of A2.4.4.3.2: Euler–Bernoulli beam elements (cubic
//! Hermite, exact at the nodes for point loads), a banded Cholesky factor computed once, one
//! solve per train position. Independent of the FMU's own deck model; meshed as the FMU's
//! deck where φ'_dyn needs the effects at the FMU's own sections.

/// An axle of a train: distance behind the first axle [m] and static load [N], downward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axle {
    pub offset: f64,
    pub load: f64,
}

/// The girder: node positions, their span, and the factor of the reduced stiffness matrix.
pub struct Girder {
    /// x of every node [m] (a pier of a chain of simply supported spans has two nodes).
    x: Vec<f64>,
    /// Span of every node (a shared pier node belongs to the span on its left).
    span_of: Vec<usize>,
    /// Elements: (first node, second node, length).
    elements: Vec<(usize, usize, f64)>,
    /// Lower band of the Cholesky factor: `factor[i][k]` = L[i][i − k].
    factor: Vec<[f64; BAND + 1]>,
    /// Nodes on a support (w = 0).
    supports: Vec<usize>,
    /// Per span, the element whose middle is the span's where that is no node (an odd number
    /// of elements): its deflection there, interpolated, counts too, as in the FMU's envelope.
    midspans: Vec<Option<usize>>,
    spans: Vec<f64>,
    ei: f64,
}

/// Half bandwidth with two DOFs (w, θ) per node, numbered node by node.
const BAND: usize = 3;

impl Girder {
    /// A girder of `spans` [m] with bending stiffness `ei` [N·m²], on point supports at the
    /// span ends, continuous over the piers or not, meshed with elements of at most
    /// `max_element` m.
    pub fn new(spans: &[f64], ei: f64, continuous: bool, max_element: f64) -> Girder {
        // An even number of elements, so that the midspan is a node.
        let counts: Vec<usize> = spans
            .iter()
            .map(|&l| ((l / max_element / 2.0).ceil().max(1.0) as usize) * 2)
            .collect();
        Girder::with_elements(spans, ei, continuous, &counts)
    }

    /// The same girder meshed as the FMU meshes its deck (`fmu/src/model/deck.rs`): each span
    /// in round(L / `l_be`) ≥ 1 equal elements. Its node effects are the FMU's sections', so
    /// the FMU's element-end envelopes at a crawl equal them (docs/model.md, load effects).
    pub fn meshed_as_fmu(spans: &[f64], ei: f64, continuous: bool, l_be: f64) -> Girder {
        let counts: Vec<usize> = spans
            .iter()
            .map(|&l| ((l / l_be).round() as usize).max(1))
            .collect();
        Girder::with_elements(spans, ei, continuous, &counts)
    }

    /// A girder with `counts[k]` equal elements on span k.
    fn with_elements(spans: &[f64], ei: f64, continuous: bool, counts: &[usize]) -> Girder {
        let mut x: Vec<f64> = Vec::new();
        let mut span_of = Vec::new();
        let mut elements = Vec::new();
        let mut supports = Vec::new();
        let mut midspans = Vec::new();
        let mut x0 = 0.0;
        for (k, (&l, &n)) in spans.iter().zip(counts).enumerate() {
            midspans.push((n % 2 == 1).then_some(elements.len() + n / 2));
            let first = if continuous && k > 0 {
                x.len() - 1
            } else {
                x.push(x0);
                span_of.push(k);
                supports.push(x.len() - 1);
                x.len() - 1
            };
            let mut previous = first;
            for j in 1..=n {
                x.push(x0 + l * j as f64 / n as f64);
                span_of.push(k);
                let node = x.len() - 1;
                elements.push((previous, node, l / n as f64));
                previous = node;
            }
            supports.push(previous);
            x0 += l;
        }
        let dofs = 2 * x.len();
        // Band storage of K: band[i][k] = K[i][i − k].
        let mut band = vec![[0.0; BAND + 1]; dofs];
        for &(a, b, h) in &elements {
            let k = element_stiffness(ei, h);
            let map = [2 * a, 2 * a + 1, 2 * b, 2 * b + 1];
            for r in 0..4 {
                for c in 0..4 {
                    let (i, j) = (map[r], map[c]);
                    if j <= i {
                        band[i][i - j] += k[r][c];
                    }
                }
            }
        }
        // Supports: w = 0, by replacing the row and column with the identity.
        for &node in &supports {
            let i = 2 * node;
            for k in 0..=BAND {
                band[i][k] = 0.0;
                if i + k < dofs {
                    band[i + k][k] = 0.0;
                }
            }
            band[i][0] = 1.0;
        }
        Girder {
            x,
            span_of,
            elements,
            factor: cholesky_band(band),
            supports,
            midspans,
            spans: spans.to_vec(),
            ei,
        }
    }

    /// Node deflections [m] under point loads (x [m], force [N]) on the girder; loads off the
    /// girder are ignored.
    pub fn deflection(&self, loads: &[(f64, f64)]) -> Vec<f64> {
        let u = self.solve(loads);
        (0..self.x.len()).map(|i| u[2 * i]).collect()
    }

    /// The element holding x and the local coordinate ξ ∈ [0, 1].
    fn locate(&self, x: f64) -> Option<(usize, f64)> {
        let total: f64 = self.spans.iter().sum();
        if !(0.0..=total).contains(&x) {
            return None;
        }
        // Elements are in order of x; the first whose end is at or beyond x.
        let e = self
            .elements
            .partition_point(|&(_, b, _)| self.x[b] < x)
            .min(self.elements.len() - 1);
        let (a, _, h) = self.elements[e];
        Some((e, ((x - self.x[a]) / h).clamp(0.0, 1.0)))
    }

    /// Largest static |deflection| of each span [m] (downward, or upward where a continuous
    /// girder lifts a span more than its own loads bend it down: the FMU's envelopes are of
    /// |w| too) while the train of `axles` crosses the girder, its first axle moved in steps of
    /// `step` m from the left end until the last axle has left.
    pub fn span_envelope(&self, axles: &[Axle], step: f64) -> Vec<f64> {
        let mut max = vec![0.0_f64; self.spans.len()];
        let total: f64 = self.spans.iter().sum();
        let mut loads = Vec::with_capacity(axles.len());
        for front in self.grid_fronts(axles, step) {
            loads.clear();
            loads.extend(
                axles
                    .iter()
                    .map(|a| (front - a.offset, a.load))
                    .filter(|(x, _)| (0.0..=total).contains(x)),
            );
            if loads.is_empty() {
                continue;
            }
            let w = self.deflection(&loads);
            for (i, &wi) in w.iter().enumerate() {
                let k = self.span_of[i];
                max[k] = max[k].max(wi.abs());
            }
        }
        max
    }

    /// Largest downward deflection of each span [m] under Load Model 71 (EN 1991-2 §6.3.2: four
    /// 250 kN axles 1.6 m apart and 80 kN/m beyond them, the distributed load only where it
    /// increases the deflection), scaled by `factor` (Φ, α).
    pub fn lm71_span_maxima(&self, factor: f64) -> Vec<f64> {
        const AXLE: f64 = 250e3;
        const SPACING: f64 = 1.6;
        const Q: f64 = 80e3;
        let total: f64 = self.spans.iter().sum();
        let mut max = vec![0.0_f64; self.spans.len()];
        // The axles: every placement on a 0.1 m grid of the group's centre, the same for
        // every node's line, so each axle's element and place in it are found once.
        let n = (total / 0.1).ceil() as usize;
        let placements: Vec<[Option<(usize, f64)>; 4]> = (0..=n)
            .map(|c| {
                let centre = c as f64 * 0.1;
                std::array::from_fn(|j| self.locate(centre + (j as f64 - 1.5) * SPACING))
            })
            .collect();
        for (i, &xi) in self.x.iter().enumerate() {
            let k = self.span_of[i];
            // The influence line of w(xi) is the deflection line under a unit load at xi
            // (Maxwell's reciprocity).
            let line = self.deflection(&[(xi, 1.0)]);
            let mut best = 0.0_f64;
            let mut best_centre = xi;
            for (c, axles) in placements.iter().enumerate() {
                let centre = c as f64 * 0.1;
                let w: f64 = axles
                    .iter()
                    .map(|&at| self.interpolate_at(&line, at))
                    .sum::<f64>()
                    * AXLE;
                if w > best {
                    best = w;
                    best_centre = centre;
                }
            }
            // The distributed load on the positive part of the line, outside the axles' 6.4 m.
            let udl = self.udl_outside(&line, 1.0, best_centre, 3.2);
            max[k] = max[k].max(factor * (best + Q * udl));
        }
        max
    }

    /// A node field at x, linear between nodes (0 off the girder).
    fn interpolate(&self, field: &[f64], x: f64) -> f64 {
        self.interpolate_at(field, self.locate(x))
    }

    /// [`Girder::interpolate`] at a place already located (element, ξ).
    fn interpolate_at(&self, field: &[f64], at: Option<(usize, f64)>) -> f64 {
        match at {
            Some((e, xi)) => {
                let (a, b, _) = self.elements[e];
                field[a] * (1.0 - xi) + field[b] * xi
            }
            None => 0.0,
        }
    }
}

/// Stiffness of a Hermite beam element of length h, DOFs (w1, θ1, w2, θ2).
fn element_stiffness(ei: f64, h: f64) -> [[f64; 4]; 4] {
    let c = ei / h.powi(3);
    let (h1, h2) = (h, h * h);
    [
        [12.0 * c, 6.0 * h1 * c, -12.0 * c, 6.0 * h1 * c],
        [6.0 * h1 * c, 4.0 * h2 * c, -6.0 * h1 * c, 2.0 * h2 * c],
        [-12.0 * c, -6.0 * h1 * c, 12.0 * c, -6.0 * h1 * c],
        [6.0 * h1 * c, 2.0 * h2 * c, -6.0 * h1 * c, 4.0 * h2 * c],
    ]
}

/// Consistent nodal loads of a unit point load at ξ of an element of length h.
fn hermite(xi: f64, h: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        h * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        h * (x3 - x2),
    ]
}

/// The static load effects of a span (EN 1991-2 §6.4.6.5(3) compares them with the design
/// load's): the largest |deflection| [m], the largest sagging (positive) and hogging (negative,
/// 0 where there is none) bending moment [N·m], and the largest |shear force| [N].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpanEffects {
    pub deflection: f64,
    pub sagging: f64,
    pub hogging: f64,
    pub shear: f64,
}

impl Girder {
    /// The node moments (sagging positive) [N·m] and the largest |shear| at every node [N]
    /// for node displacements `u` (w, θ per node, as solved) under `loads`: each element's end
    /// forces K_e u_e minus its consistent (= fixed-end) loads, exact for point loads.
    fn moments_and_shears(&self, u: &[f64], loads: &[(f64, f64)]) -> (Vec<f64>, Vec<f64>) {
        let n = self.x.len();
        let mut moment = vec![0.0; n];
        let mut shear = vec![0.0_f64; n];
        let mut fixed = vec![[0.0; 4]; self.elements.len()];
        for &(x, p) in loads {
            if let Some((e, xi)) = self.locate(x) {
                let h = self.elements[e].2;
                let nn = hermite(xi, h);
                for r in 0..4 {
                    fixed[e][r] += p * nn[r];
                }
            }
        }
        for (e, &(a, b, h)) in self.elements.iter().enumerate() {
            let k = element_stiffness(self.ei, h);
            let ue = [u[2 * a], u[2 * a + 1], u[2 * b], u[2 * b + 1]];
            let mut f = [0.0; 4];
            for r in 0..4 {
                f[r] = (0..4).map(|c| k[r][c] * ue[c]).sum::<f64>() - fixed[e][r];
            }
            // End moments on the element (θ = dw/dx with w downward): a sagging moment is
            // f[1] > 0 at the left end and f[3] < 0 at the right (fixed by the closed forms of
            // the tests).
            moment[a] = f[1];
            moment[b] = -f[3];
            shear[a] = shear[a].max(f[0].abs());
            shear[b] = shear[b].max(f[2].abs());
        }
        (moment, shear)
    }

    /// ∫ sign × line over the girder outside [centre − half, centre + half], counting each
    /// piece of an element only where it is positive (where a distributed load worsens the
    /// effect): the line linear along each element, the window's ends cutting elements
    /// exactly.
    fn udl_outside(&self, line: &[f64], sign: f64, centre: f64, half: f64) -> f64 {
        let (w0, w1) = (centre - half, centre + half);
        let mut total = 0.0;
        for &(a, b, h) in &self.elements {
            let (xa, xb) = (self.x[a], self.x[b]);
            let f = |x: f64| sign * (line[a] + (line[b] - line[a]) * (x - xa) / h);
            for (p0, p1) in [(xa, xb.min(w0)), (xa.max(w1), xb)] {
                if p1 > p0 {
                    let piece = 0.5 * (f(p0) + f(p1)) * (p1 - p0);
                    if piece > 0.0 {
                        total += piece;
                    }
                }
            }
        }
        total
    }

    fn longest_element(&self) -> f64 {
        self.elements.iter().map(|e| e.2).fold(0.0, f64::max)
    }

    /// Node displacements (w, θ per node) under point loads (x [m], force [N]).
    /// Node displacements (w, θ per node) under point loads; a load on a support goes into
    /// the support, not the girder.
    fn solve(&self, loads: &[(f64, f64)]) -> Vec<f64> {
        let mut f = vec![0.0; self.factor.len()];
        for &(x, p) in loads {
            if let Some((e, xi)) = self.locate(x) {
                let (a, b, h) = self.elements[e];
                let n = hermite(xi, h);
                f[2 * a] += p * n[0];
                f[2 * a + 1] += p * n[1];
                f[2 * b] += p * n[2];
                f[2 * b + 1] += p * n[3];
            }
        }
        for &node in &self.supports {
            f[2 * node] = 0.0;
        }
        solve_band(&self.factor, &mut f);
        f
    }

    /// Every load effect of each span while the train of `axles` crosses the girder (as
    /// [`Girder::span_envelope`]).
    pub fn span_effects(&self, axles: &[Axle], step: f64) -> Vec<SpanEffects> {
        self.effects_at(axles, self.grid_fronts(axles, step))
    }

    /// The first axle's places [m] from the left end in steps of `step` until the last axle
    /// has left the girder.
    fn grid_fronts(&self, axles: &[Axle], step: f64) -> impl Iterator<Item = f64> + use<> {
        let length = axles.iter().map(|a| a.offset).fold(0.0, f64::max);
        let total: f64 = self.spans.iter().sum();
        let positions = ((total + length) / step).ceil() as usize;
        (0..=positions).map(move |n| n as f64 * step)
    }

    /// [`Girder::span_effects`] at the girder's nodes only (and the middle of a span with an
    /// odd number of elements, for the deflection), with the train's first axle at every
    /// `step` m and also wherever an axle stands on a node: a moment's influence line at a node
    /// kinks there and a shear's jumps, so the nodes' largest effects come with an axle on one
    /// (a grid alone misses them by up to step/2 of the influence line's slope). Meant for a
    /// girder meshed as the FMU's deck ([`Girder::meshed_as_fmu`]), whose envelopes read the
    /// element ends only.
    pub fn section_effects(&self, axles: &[Axle], step: f64) -> Vec<SpanEffects> {
        let mut fronts: Vec<f64> = self.grid_fronts(axles, step).collect();
        let mids = self.midspans.iter().flatten().map(|&e| {
            let (a, b, _) = self.elements[e];
            0.5 * (self.x[a] + self.x[b])
        });
        for x in self.x.iter().copied().chain(mids) {
            fronts.extend(axles.iter().map(|a| x + a.offset));
        }
        fronts.sort_by(f64::total_cmp);
        fronts.dedup();
        self.effects_at(axles, fronts.into_iter())
    }

    /// The span effects folded over the train's first axle at each of `fronts` [m].
    fn effects_at(&self, axles: &[Axle], fronts: impl Iterator<Item = f64>) -> Vec<SpanEffects> {
        let mut out = vec![SpanEffects::default(); self.spans.len()];
        let total: f64 = self.spans.iter().sum();
        let mut loads = Vec::with_capacity(axles.len());
        for front in fronts {
            loads.clear();
            loads.extend(
                axles
                    .iter()
                    .map(|a| (front - a.offset, a.load))
                    .filter(|(x, _)| (0.0..=total).contains(x)),
            );
            if loads.is_empty() {
                continue;
            }
            self.fold_effects(&loads, &mut out);
        }
        out
    }

    fn fold_effects(&self, loads: &[(f64, f64)], out: &mut [SpanEffects]) {
        let u = self.solve(loads);
        let (m, v) = self.moments_and_shears(&u, loads);
        for (k, e) in self.midspans.iter().enumerate() {
            if let &Some(e) = e {
                let (a, b, h) = self.elements[e];
                let n = hermite(0.5, h);
                let w =
                    n[0] * u[2 * a] + n[1] * u[2 * a + 1] + n[2] * u[2 * b] + n[3] * u[2 * b + 1];
                out[k].deflection = out[k].deflection.max(w.abs());
            }
        }
        for i in 0..self.x.len() {
            let k = self.span_of[i];
            let o = &mut out[k];
            o.deflection = o.deflection.max(u[2 * i].abs());
            o.sagging = o.sagging.max(m[i]);
            o.hogging = o.hogging.min(m[i]);
            o.shear = o.shear.max(v[i]);
        }
        // A pier node belongs to the span on its left; its hogging moment and shear are the
        // right span's too.
        for (i, &xi) in self.x.iter().enumerate() {
            let k = self.span_of[i];
            if k + 1 < self.spans.len() && self.supports.contains(&i) {
                let right_start: f64 = self.spans[..=k].iter().sum();
                if (xi - right_start).abs() < 1e-9 {
                    let o = &mut out[k + 1];
                    o.hogging = o.hogging.min(m[i]);
                    o.shear = o.shear.max(v[i]);
                }
            }
        }
    }

    /// The load effects of each span under a static load model (EN 1991-2 §6.3.2 LM71 or
    /// §6.3.3 SW/0), each effect its own worst placement: the model's concentrated axles
    /// placed by their group's centre on a `grid` m grid, and its distributed load on every
    /// element where it makes the effect worse (LM71: 80 kN/m beyond the axles, any length;
    /// SW/0: its two 15 m patches, which are fixed, placed by the same grid). Brute force over
    /// influence lines from one solve per node.
    pub fn load_model_effects(&self, model: LoadModel, grid: f64) -> Vec<SpanEffects> {
        let n = self.x.len();
        let total: f64 = self.spans.iter().sum();
        // Influence of a unit load at node j on (w, M, |V|) at every node.
        let mut w_il = vec![vec![0.0; n]; n];
        let mut m_il = vec![vec![0.0; n]; n];
        let mut v_il = vec![vec![0.0; n]; n];
        for j in 0..n {
            let loads = [(self.x[j], 1.0)];
            let u = self.solve(&loads);
            let (m, v) = self.moments_and_shears(&u, &loads);
            for i in 0..n {
                w_il[i][j] = u[2 * i];
                m_il[i][j] = m[i];
                v_il[i][j] = v[i];
            }
        }
        let mut out = vec![SpanEffects::default(); self.spans.len()];
        let steps = (total / grid).ceil() as usize;
        let worst = |line: &[f64], sign: f64| -> f64 {
            let at = |x: f64| self.interpolate(line, x);
            match model {
                LoadModel::Lm71 => {
                    // The axles' best centre lies within the group's half length (and an
                    // element) of the line's largest ordinate: search there only.
                    let peak = (0..n)
                        .max_by(|&i, &j| (sign * line[i]).total_cmp(&(sign * line[j])))
                        .map_or(0.0, |i| self.x[i]);
                    let reach = 4.0 * LM71_SPACING + self.longest_element();
                    let mut best = 0.0_f64;
                    let mut centre_best = 0.0;
                    let first = ((peak - reach).max(0.0) / grid).floor() as usize;
                    let last = (((peak + reach).min(total) / grid).ceil() as usize).min(steps);
                    for c in first..=last {
                        let centre = c as f64 * grid;
                        let e: f64 = (0..4)
                            .map(|j| sign * at(centre + (j as f64 - 1.5) * LM71_SPACING))
                            .sum::<f64>()
                            * LM71_AXLE;
                        if e > best {
                            best = e;
                            centre_best = centre;
                        }
                    }
                    let udl = self.udl_outside(line, sign, centre_best, 3.2);
                    best + LM71_Q * udl
                }
                LoadModel::Sw0 => {
                    // The running integral of the line over the elements, so that each
                    // placement of the two patches costs four interpolations.
                    let mut cumulative = vec![0.0; n];
                    for &(a, b, h) in &self.elements {
                        // Nodes are in order of x; a chain's second pier node carries on
                        // from the first.
                        if a > 0 && self.x[a] == self.x[a - 1] {
                            cumulative[a] = cumulative[a - 1];
                        }
                        cumulative[b] = cumulative[a] + sign * 0.5 * (line[a] + line[b]) * h;
                    }
                    let integral = |x0: f64, x1: f64| {
                        let c = |x: f64| {
                            let x = x.clamp(0.0, total);
                            self.interpolate(&cumulative, x)
                        };
                        c(x1) - c(x0)
                    };
                    let mut best = 0.0_f64;
                    // The patches vary slowly with their place: a coarser grid.
                    let sw0_grid = grid.max(SW0_GRID);
                    let placements = ((total + 2.0 * SW0_A + SW0_C) / sw0_grid).ceil() as usize;
                    for c in 0..=placements {
                        let start = c as f64 * sw0_grid - 2.0 * SW0_A - SW0_C;
                        // Both patches as Figure 6.2 draws them (a patch off the deck counts
                        // only where it lies on it).
                        let first = integral(start, start + SW0_A);
                        let second = integral(start + SW0_A + SW0_C, start + 2.0 * SW0_A + SW0_C);
                        best = best.max((first + second) * SW0_Q);
                    }
                    best
                }
            }
        };
        for i in 0..n {
            let k = self.span_of[i];
            let o = &mut out[k];
            o.deflection = o.deflection.max(worst(&w_il[i], 1.0));
            o.sagging = o.sagging.max(worst(&m_il[i], 1.0));
            o.hogging = o.hogging.min(-worst(&m_il[i], -1.0));
            // |V| influence lines are folded to magnitudes; a bound on the shear.
            o.shear = o.shear.max(worst(&v_il[i], 1.0));
            if k + 1 < self.spans.len() && self.supports.contains(&i) {
                let right_start: f64 = self.spans[..=k].iter().sum();
                if (self.x[i] - right_start).abs() < 1e-9 {
                    let h = -worst(&m_il[i], -1.0);
                    out[k + 1].hogging = out[k + 1].hogging.min(h);
                }
            }
        }
        out
    }
}

/// The static load models of EN 1991-2 the design load is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadModel {
    /// §6.3.2 Figure 6.1: four 250 kN axles 1.6 m apart, 80 kN/m beyond them.
    Lm71,
    /// §6.3.3 Table 6.1: 133 kN/m on two 15 m lengths 5.3 m apart (continuous decks).
    Sw0,
}

const LM71_AXLE: f64 = 250e3;
const LM71_SPACING: f64 = 1.6;
const LM71_Q: f64 = 80e3;
const SW0_Q: f64 = 133e3;
const SW0_A: f64 = 15.0;
const SW0_C: f64 = 5.3;
/// Placement grid of SW/0's patches [m].
const SW0_GRID: f64 = 0.25;

/// Cholesky factor of a symmetric positive definite band matrix, in place.
fn cholesky_band(mut a: Vec<[f64; BAND + 1]>) -> Vec<[f64; BAND + 1]> {
    let n = a.len();
    for i in 0..n {
        for k in (1..=BAND.min(i)).rev() {
            let j = i - k;
            // L[i][j] = (A[i][j] − Σ_{m<j} L[i][m] L[j][m]) / L[j][j]
            let mut s = a[i][k];
            for m in (k + 1)..=BAND.min(i) {
                // column i − m, which row j holds at offset j − (i − m) = m − k
                s -= a[i][m] * a[j][m - k];
            }
            a[i][k] = s / a[j][0];
        }
        let s: f64 = a[i][0] - (1..=BAND.min(i)).map(|k| a[i][k] * a[i][k]).sum::<f64>();
        a[i][0] = s.max(f64::MIN_POSITIVE).sqrt();
    }
    a
}

/// Solves L Lᵀ x = b in place.
fn solve_band(l: &[[f64; BAND + 1]], b: &mut [f64]) {
    let n = b.len();
    for i in 0..n {
        let mut s = b[i];
        for k in 1..=BAND.min(i) {
            s -= l[i][k] * b[i - k];
        }
        b[i] = s / l[i][0];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in 1..=BAND.min(n - 1 - i) {
            s -= l[i + k][k] * b[i + k];
        }
        b[i] = s / l[i][0];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moments_and_shears_against_the_closed_forms() {
        // Simply supported 20 m span, P at a = 7.3 m (off the nodes): M(a) = P a (L − a) / L,
        // shears P (L − a)/L and P a/L; a two-span girder with P at the middle of span 1:
        // pier moment −3 P L / 32, midspan 13 P L / 64.
        let (l, p, a) = (20.0, 1.0e5, 7.3);
        let g = Girder::new(&[l], 3.0e9, true, 1.0);
        let fx = g.span_effects(
            &[Axle {
                offset: 0.0,
                load: p,
            }],
            100.0,
        );
        assert_eq!(fx.len(), 1);
        let loads = [(a, p)];
        let u = g.solve(&loads);
        let (m, v) = g.moments_and_shears(&u, &loads);
        let m_max = m.iter().copied().fold(f64::MIN, f64::max);
        let exact = p * a * (l - a) / l;
        // The load lies inside an element: the node moments bracket it within P h / 4.
        assert!(
            m_max <= exact * (1.0 + 1e-9) && m_max > exact - p * 1.0 / 4.0,
            "{m_max} {exact}"
        );
        let v_max = v.iter().copied().fold(0.0, f64::max);
        assert!((v_max / (p * (l - a) / l) - 1.0).abs() < 1e-9, "{v_max}");
        let g = Girder::new(&[10.0, 10.0], 1.0e9, true, 0.5);
        let loads = [(5.0, 1.0)];
        let u = g.solve(&loads);
        let (m, _) = g.moments_and_shears(&u, &loads);
        let pier = g.x.iter().position(|&x| (x - 10.0).abs() < 1e-9).unwrap();
        let mid = g.x.iter().position(|&x| (x - 5.0).abs() < 1e-9).unwrap();
        assert!(
            (m[pier] / (-3.0 * 10.0 / 32.0) - 1.0).abs() < 1e-9,
            "{}",
            m[pier]
        );
        assert!(
            (m[mid] / (13.0 * 10.0 / 64.0) - 1.0).abs() < 1e-9,
            "{}",
            m[mid]
        );
    }

    #[test]
    fn lm71_on_a_long_simple_span_against_hand_sums() {
        // 30 m span: the UDL covers the span outside the axles' 6.4 m. Midspan moment with the
        // axles symmetric about midspan, influence ordinate L/4 − |d|/2 at d from midspan
        // (axles at ±0.8, ±2.4 m): Σ P (L/4 − |d|/2) + q × (the triangle's area minus its
        // middle 6.4 m).
        let l = 30.0;
        let g = Girder::new(&[l], 1.0e10, true, 0.5);
        let fx = g.load_model_effects(LoadModel::Lm71, 0.1);
        let axles: f64 = [0.8_f64, 2.4]
            .iter()
            .map(|d| 2.0 * 250e3 * (l / 4.0 - d / 2.0))
            .sum();
        // Triangle area L²/8 minus the trapezoid under the middle 6.4 m (mean ordinate
        // L/4 − 0.8).
        let middle = 6.4 * (l / 4.0 - 0.8);
        let udl = 80e3 * (l * l / 8.0 - middle);
        let exact = axles + udl;
        assert!(
            (fx[0].sagging / exact - 1.0).abs() < 0.005,
            "{} vs {exact}",
            fx[0].sagging
        );
        // No hogging on a simple span (round-off only).
        assert!(
            fx[0].hogging.abs() < 1e-9 * fx[0].sagging,
            "{}",
            fx[0].hogging
        );
        // Shear at the support: axles from x = 0 (ordinates 1 − x/L), the UDL from 0.8 m past
        // the last, x = 5.6 m, to the far support: q (L − 5.6)² / (2 L).
        let axles: f64 = [0.0, 1.6, 3.2, 4.8]
            .iter()
            .map(|x| 250e3 * (1.0 - x / l))
            .sum();
        let udl = 80e3 * (l - 5.6).powi(2) / (2.0 * l);
        let exact = axles + udl;
        assert!(
            (fx[0].shear / exact - 1.0).abs() < 0.01,
            "{} vs {exact}",
            fx[0].shear
        );
    }

    #[test]
    fn sw0_on_two_spans_against_a_hand_sum() {
        // Two 20 m spans: SW/0 (133 kN/m on 15 m, 5.3 m gap, 15 m) hogs the pier most with a
        // patch on each span. Pier-moment influence ordinate of a unit load at distance ξ
        // from the far end of either span (EI constant, equal spans L):
        // −ξ (L² − ξ²) / (4 L²); its integral over ξ ∈ [a, b] is −[ξ²L²/2 − ξ⁴/4]_a^b / (4 L²).
        let l = 20.0;
        let g = Girder::new(&[l, l], 1.0e10, true, 0.25);
        let fx = g.load_model_effects(LoadModel::Sw0, 0.05);
        let integral = |a: f64, b: f64| {
            let f = |x: f64| x * x * l * l / 2.0 - x.powi(4) / 4.0;
            (f(b) - f(a)) / (4.0 * l * l)
        };
        // The gap straddles the pier at its best: patches ξ ∈ [L − 15 − g1, L − g1] and
        // [L − 15 − g2, L − g2] with g1 + g2 = 5.3; by symmetry g1 = g2 = 2.65.
        let g1 = 2.65;
        let exact = -2.0 * 133e3 * integral(l - 15.0 - g1, l - g1);
        assert!(
            (fx[0].hogging / exact - 1.0).abs() < 0.005,
            "{} vs {exact}",
            fx[0].hogging
        );
        assert_eq!(fx[0].hogging, fx[1].hogging);
    }

    #[test]
    fn the_effects_deflection_is_the_envelope_to_the_bit() {
        // The assessment takes a train's static deflection from `span_effects` (the same
        // solves); `span_envelope` must give the same numbers on a continuous deck and on a
        // chain of simple spans.
        let axles: Vec<Axle> = (0..12)
            .map(|i| Axle {
                offset: 2.5 * i as f64 + if i % 2 == 1 { 0.3 } else { 0.0 },
                load: 1.7e5,
            })
            .collect();
        for continuous in [true, false] {
            let g = Girder::new(&[23.0, 31.5, 23.0], 4.0e10, continuous, 1.0);
            let w = g.span_envelope(&axles, 0.25);
            let fx = g.span_effects(&axles, 0.25);
            for (wk, fk) in w.iter().zip(&fx) {
                assert_eq!(wk.to_bits(), fk.deflection.to_bits());
            }
        }
    }

    #[test]
    fn section_effects_put_an_axle_on_every_node() {
        // A force over a 20 m span in three elements (the FMU's sections at L/3 and 2L/3): the
        // largest node moment is P (L/3)(2L/3)/L = 2PL/9, with the force on the node; a 0.25 m
        // grid puts it at 6.5 or 6.75 m, never on 20/3. The end shear next to a support is P.
        let (l, p) = (20.0, 1.0e5);
        let g = Girder::meshed_as_fmu(&[l], 1.0e9, false, l / 3.0);
        assert_eq!(g.x.len(), 4);
        let force = [Axle {
            offset: 0.0,
            load: p,
        }];
        let at_nodes = g.section_effects(&force, 0.25)[0];
        assert!((at_nodes.sagging / (2.0 * p * l / 9.0) - 1.0).abs() < 1e-9);
        assert!((at_nodes.shear / p - 1.0).abs() < 1e-9);
        let on_grid = g.span_effects(&force, 0.25)[0];
        assert!(on_grid.sagging < 0.995 * at_nodes.sagging);
        // round(L / l_be) elements, as the FMU's deck has.
        let g = Girder::meshed_as_fmu(&[20.0, 31.0], 1.0e9, true, 5.16);
        assert_eq!(g.elements.len(), 4 + 6);
    }

    #[test]
    fn simply_supported_span_under_a_midspan_load() {
        // Closed form P L³ / (48 E I) at midspan.
        let (l, ei, p) = (25.0, 2.0e10, 1.0e5);
        let g = Girder::new(&[l], ei, true, 1.0);
        let w = g.deflection(&[(12.5, p)]);
        let mid = w.iter().copied().fold(0.0, f64::max);
        let exact = p * l.powi(3) / (48.0 * ei);
        assert!((mid / exact - 1.0).abs() < 1e-9, "{mid} vs {exact}");
    }

    #[test]
    fn off_node_load_is_exact_at_the_nodes() {
        // Load at a = 7.3 m on a 20 m span, deflection at x = 10 m (x ≥ a):
        // P a (L − x)(2 L x − x² − a²) / (6 E I L).
        let (l, ei, p, a, x) = (20.0, 1.0e9, 1.0, 7.3, 10.0);
        let g = Girder::new(&[l], ei, true, 1.0);
        let w = g.deflection(&[(a, p)]);
        let exact = p * a * (l - x) * (2.0 * l * x - x * x - a * a) / (6.0 * ei * l);
        let node = g.x.iter().position(|&xi| (xi - x).abs() < 1e-9).unwrap();
        assert!(
            (w[node] / exact - 1.0).abs() < 1e-9,
            "{} vs {exact}",
            w[node]
        );
    }

    #[test]
    fn two_span_continuous_midspan_of_the_loaded_span() {
        // Two equal spans, unit load at the middle of span 1: the pier moment is
        // −3 P L / 32, so w(L/2) = P L³/(48 EI) − (3 P L/32)·L²/(16 EI) = 23 P L³/(1536 EI).
        let (l, ei) = (10.0, 1.0);
        let g = Girder::new(&[l, l], ei, true, 0.5);
        let w = g.deflection(&[(5.0, 1.0)]);
        let node = g.x.iter().position(|&xi| (xi - 5.0).abs() < 1e-9).unwrap();
        let exact = 23.0 * l.powi(3) / (1536.0 * ei);
        assert!(
            (w[node] / exact - 1.0).abs() < 1e-9,
            "{} vs {exact}",
            w[node]
        );
        // A chain of simply supported spans does not carry the load into span 2.
        let chain = Girder::new(&[l, l], ei, false, 0.5);
        let env = chain.span_envelope(
            &[Axle {
                offset: 0.0,
                load: 1.0,
            }],
            0.25,
        );
        assert!((env[0] / (l.powi(3) / 48.0) - 1.0).abs() < 1e-9);
        assert!((env[1] / env[0] - 1.0).abs() < 1e-9);
    }
}
