//! Irregular seas: the sum of linear (Airy) components, and a fast evaluation of its
//! kinematics at the riser's nodes whose cost per evaluation does not grow with the
//! number of components.
//!
//! # The field
//!
//! Each component i (amplitude a_i, ω_i, k_i, phase φ_i; [`super::spectrum`]) moves the
//! water as the regular wave of [`super::waves`]; the sea is their sum, and its
//! elevation η = Σ a_i cos(k_i x − ω_i t + φ_i). [`IrregularWave::kinematics`] sums them
//! directly (two exponentials and a sine/cosine per component): exact, and what the
//! Newton tangent and the tests use.
//!
//! # The fast evaluation at nodes
//!
//! Linear waves are a potential flow, so the conjugate velocity w = u_x − i u_y is an
//! analytic function of z = x + i y (Milne-Thomson, *Theoretical Hydrodynamics*, 5th ed.,
//! 1968, §4.2). Per component, with τ_i = e^{i(ω_i t − φ_i)},
//!
//! * deep water: w_i = a_i ω_i e^{−i k_i z} τ_i;
//! * depth d: w_i = a_i ω_i / (1 − e^{−2kd}) (e^{−i k z} τ + e^{−2kd} e^{i k z} τ̄),
//!   which is (a ω / sinh kd) cos(k (z + i d) − ω t + φ).
//!
//! Its local time derivative ∂w/∂t = a_x − i a_y multiplies each term by ±iω. Around a
//! reference point z₀, w(z₀ + δ) = W₀ + W₁ δ + W₂ δ²/2 + O(δ³), where W_n = Σ (∓ik)^n
//! (terms at z₀): three sums per quantity. The evaluation keeps, per node:
//!
//! * a reference point z₀: the centre of the node's cell of a fixed lattice of spacing
//!   [`CELL_PHASE`]/k_max (so |k δ| ≤ 0.14 for every component and the Taylor
//!   remainder is at most 5e-4 of the shortest component's kinematics, less for the
//!   longer ones by (k/k_max)³), and each component's spatial factor there (computed
//!   again only when the node changes cell);
//! * at two consecutive times t_m = m Δt of a fixed grid, Δt = T_min/[`SAMPLES_PER_PERIOD`]
//!   (T_min the shortest component period), the sums W_n, ∂W_n/∂t and ∂²W_n/∂t² for
//!   n = 0, 1, 2 (computed once per node and grid time: a complex product and nine
//!   scaled additions per component);
//! * between grid times, w and ∂w/∂t from cubic Hermite interpolation of those values
//!   and time derivatives (error (ω Δt)⁴/384: 2e-4 of the shortest component, 2e-6 of
//!   one three times as long), then the Taylor series in δ.
//!
//! The time factors τ_i(t_m) are shared by all nodes (one sine/cosine per component per
//! grid time). Components whose depth factor at a node's reference point is below
//! [`NEGLIGIBLE_DECAY`] are left out there: deep nodes feel only the long components.
//! The result depends only on the position and the time (the lattice and the grid are
//! fixed), not on the order of the evaluations. Per node and force evaluation the cost
//! is that of a few dozen multiplications, whatever the number of components; per grid
//! time and node it is proportional to the components that reach the node.

use super::waves::{
    airy_kinematics, depth_factors, inv_depth_factor, kinematics_elevation, ramp_factor, wavenumber,
};
use crate::model::{IrregularSea, Stretching, WaveTheory};
use crate::trig::sin_cos;
use crate::vec2::Vec2;

/// Lattice spacing of the reference points times the largest wave number (-).
pub const CELL_PHASE: f64 = 0.2;

/// Grid times per shortest component period.
pub const SAMPLES_PER_PERIOD: f64 = 12.0;

/// Grid times per shortest component period of the surface elevation: a third as many
/// as the kinematics', whose sums over every component at every node are what the
/// elevation costs. The Hermite error (ω Δt)⁴/384 is 1.6e-2 of the shortest
/// component's amplitude: 2.4 mm in a JONSWAP sea of Hs 6 m on 200 components of
/// equal energy (0.15 m each), 5 mm at most for the sum in the tests, against elements
/// metres long.
pub const SURFACE_SAMPLES_PER_PERIOD: f64 = 4.0;

/// A component whose depth factor (e^{k y} in deep water) at a node's reference point is
/// below this is left out of that node's kinematics: less than a millionth of its
/// surface value.
pub const NEGLIGIBLE_DECAY: f64 = 1e-6;

/// One component, ready for evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Component {
    amplitude: f64,
    omega: f64,
    k: f64,
    phase: f64,
    /// 1 / (1 − e^{−2kd}) (1 in deep water).
    inv_depth: f64,
    /// e^{−2kd} (0 in deep water).
    reflected: f64,
}

/// An irregular sea ready for evaluation.
#[derive(Clone, Debug)]
pub struct IrregularWave {
    /// By increasing frequency.
    components: Vec<Component>,
    depth: Option<f64>,
    ramp: f64,
    /// Lattice spacing of the reference points, m.
    cell: f64,
    /// Grid time step Δt, s.
    interval: f64,
    /// Grid time step of the surface elevation, s.
    surface_interval: f64,
    /// How the kinematics reach the instantaneous surface.
    stretching: Stretching,
    /// Water depth d of the stretching, m.
    sea_depth: f64,
    /// Σ a_i, the largest |η| can be, m.
    amplitude_sum: f64,
    /// Per component, kⁿ ω^q at index 3q + n (n, q = 0, 1, 2): the real weights of the
    /// n-th space and q-th time derivative.
    weights: Vec<[f64; 9]>,
}

/// A complex number (re, im).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct C(f64, f64);

impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn scale(self, s: f64) -> C {
        C(self.0 * s, self.1 * s)
    }
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    /// self · iⁿ.
    fn rotate(self, n: u32) -> C {
        match n % 4 {
            0 => self,
            1 => C(-self.1, self.0),
            2 => C(-self.0, -self.1),
            _ => C(self.1, -self.0),
        }
    }
}

/// The sums at one grid time: `s[q][n]` = ∂^q/∂t^q of W_n.
type Sums = [[C; 3]; 3];

/// What a per-node state of the fast evaluation sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Field {
    /// The conjugate velocity: reference points on the lattice in x and y.
    Velocity,
    /// The surface elevation η = Re Σ a e^{−ikx} τ: reference points on the lattice in
    /// x, at y = 0, on the grid of [`SURFACE_SAMPLES_PER_PERIOD`].
    Elevation,
}

/// One node's reference point, spatial factors and grid-time sums.
#[derive(Clone, Debug, Default)]
struct NodeWave {
    /// Lattice cell of the reference point (None: not set up).
    cell: Option<(i64, i64)>,
    /// Reference point z₀, m.
    origin: Vec2,
    /// Per kept component, a ω inv e^{−ikz₀} and a ω inv e^{−2kd} e^{ikz₀}.
    factors: Vec<(C, C)>,
    /// The lattice column of `phase` (None: not computed).
    column: Option<i64>,
    /// Per component, (sin k x₀, cos k x₀): kept while the node moves up and down its
    /// column, as Wheeler stretching makes it.
    phase: Vec<(f64, f64)>,
    /// Grid index m of `sums[0]` (`sums[1]` is at m + 1); None: not computed.
    grid: Option<i64>,
    sums: [Sums; 2],
}

/// The per-node state of the fast evaluation: one per riser, kept between evaluations
/// (in [`crate::assembly::Workspace`]).
#[derive(Clone, Debug, Default)]
pub struct WaveCache {
    nodes: Vec<NodeWave>,
    /// τ_i at recent grid times (a few: Newton's retries go back a step).
    phasors: Vec<(i64, Vec<C>)>,
    /// The surface elevation's states of the nodes, and its phasors.
    surface: Vec<NodeWave>,
    surface_phasors: Vec<(i64, Vec<C>)>,
    /// Per lattice row, each component's e^{k y₀}, computed at the row's first use.
    rows: std::collections::HashMap<i64, Vec<f64>>,
}

/// How many grid times' phasors are kept.
const KEPT_PHASORS: usize = 4;

impl IrregularWave {
    /// The largest wave number of the components, rad/m.
    pub fn largest_wavenumber(&self) -> f64 {
        self.components.iter().map(|c| c.k).fold(0.0, f64::max)
    }

    /// The sea of `sea` by `theory`, built up over `ramp` s, its kinematics taken up to
    /// the surface by `stretching`, in water of gravity `gravity` (m/s²) and depth
    /// `depth` (m).
    pub fn new(
        sea: &IrregularSea,
        theory: WaveTheory,
        ramp: f64,
        stretching: Stretching,
        gravity: f64,
        depth: f64,
    ) -> Self {
        let sea_depth = depth;
        let components: Vec<Component> = sea
            .components()
            .iter()
            .filter(|c| c.amplitude > 0.0)
            .map(|c| {
                let omega = std::f64::consts::TAU / c.period;
                let (k, d) = wavenumber(omega, theory, gravity, depth);
                Component {
                    amplitude: c.amplitude,
                    omega,
                    k,
                    phase: c.phase,
                    inv_depth: inv_depth_factor(k, d),
                    reflected: d.map_or(0.0, |d| (-2.0 * k * d).exp()),
                }
            })
            .collect();
        let depth = match theory {
            WaveTheory::Deep => None,
            WaveTheory::Finite => Some(depth),
        };
        let weights = components
            .iter()
            .map(|c| {
                std::array::from_fn(|j| c.k.powi((j % 3) as i32) * c.omega.powi((j / 3) as i32))
            })
            .collect();
        let k_max = components.iter().map(|c| c.k).fold(0.0, f64::max);
        let amplitude_sum = components.iter().map(|c| c.amplitude).sum();
        let omega_max = components.iter().map(|c| c.omega).fold(0.0, f64::max);
        Self {
            components,
            depth,
            ramp,
            cell: if k_max > 0.0 {
                CELL_PHASE / k_max
            } else {
                f64::INFINITY
            },
            interval: if omega_max > 0.0 {
                std::f64::consts::TAU / omega_max / SAMPLES_PER_PERIOD
            } else {
                f64::INFINITY
            },
            surface_interval: if omega_max > 0.0 {
                std::f64::consts::TAU / omega_max / SURFACE_SAMPLES_PER_PERIOD
            } else {
                f64::INFINITY
            },
            stretching,
            sea_depth,
            amplitude_sum,
            weights,
        }
    }

    /// Number of components with energy.
    pub fn len(&self) -> usize {
        self.components.len()
    }

    /// Whether the sea has no component with energy.
    pub fn is_empty(&self) -> bool {
        self.components.is_empty()
    }

    /// Grid time step of the fast evaluation, s.
    pub fn interval(&self) -> f64 {
        self.interval
    }

    /// Lattice spacing of the fast evaluation's reference points, m.
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// The significant height of the components, 4 sqrt(Σ a²/2), m (the spectrum's H_s
    /// less the energy outside the frequency range).
    pub fn significant_height(&self) -> f64 {
        4.0 * self
            .components
            .iter()
            .map(|c| 0.5 * c.amplitude * c.amplitude)
            .sum::<f64>()
            .sqrt()
    }

    /// The lowest and highest component frequencies, Hz.
    pub fn frequencies(&self) -> (f64, f64) {
        let f = |c: &Component| c.omega / std::f64::consts::TAU;
        (
            self.components.first().map_or(f64::NAN, f),
            self.components.last().map_or(f64::NAN, f),
        )
    }

    /// Water surface elevation η (m) at horizontal position `x` (m) and time `t` (s).
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        let (ramp, _, _) = ramp_factor(t, self.ramp);
        ramp * self
            .components
            .iter()
            .map(|c| c.amplitude * sin_cos(c.k * x - c.omega * t + c.phase).1)
            .sum::<f64>()
    }

    /// The surface elevation η above or below `p` (m) at time `t` (s), and the water
    /// velocity (m/s) and acceleration (m/s²) at p stretched to the surface (those of
    /// the surface point below p when p is above the water), summed directly.
    pub fn water(&self, p: Vec2, t: f64) -> (f64, Vec2, Vec2) {
        let eta = self.elevation(p.x, t);
        let y = kinematics_elevation(self.stretching, p.y, eta, self.sea_depth);
        let (u, a) = self.kinematics(Vec2::new(p.x, y), t);
        (eta, u, a)
    }

    /// Water particle velocity (m/s) and acceleration (m/s²) at `p` (m) and time `t` (s),
    /// summed directly over the components, linear theory at p as it is.
    pub fn kinematics(&self, p: Vec2, t: f64) -> (Vec2, Vec2) {
        let (mut u, mut a) = (Vec2::ZERO, Vec2::ZERO);
        for c in &self.components {
            let f = depth_factors(c.k, p.y, self.depth, c.inv_depth);
            let (du, da) = airy_kinematics(
                c.amplitude,
                c.omega,
                f,
                sin_cos(c.k * p.x - c.omega * t + c.phase),
            );
            u += du;
            a += da;
        }
        let (r, dr, _) = ramp_factor(t, self.ramp);
        (u * r, a * r + u * dr)
    }

    /// The surface elevation η (m, into `surface[i]`) above or below the nodes at `pos`
    /// (m) whose indices `nodes` gives, and their water velocity (m/s) and acceleration
    /// (m/s²) stretched to the surface (into `out[i]`), at time `t` (s), by the fast
    /// evaluation of the module doc with the per-node state in `cache`.
    ///
    /// Without Wheeler stretching, the elevation matters only near the surface: a node
    /// deeper than the largest possible trough, Σ a_i, with both neighbours as deep, is
    /// under water and its kinematics do not depend on η, and so are its half elements
    /// (the cut of a half element uses the heights of both its nodes). Its elevation is
    /// not evaluated and set to 0.
    pub fn node_kinematics(
        &self,
        t: f64,
        pos: &[Vec2],
        nodes: impl Iterator<Item = usize>,
        cache: &mut WaveCache,
        out: &mut [(Vec2, Vec2)],
        surface: &mut [f64],
    ) {
        if cache.nodes.len() != pos.len() {
            cache.nodes = vec![NodeWave::default(); pos.len()];
            cache.surface = vec![NodeWave::default(); pos.len()];
        }
        let (r, dr, _) = ramp_factor(t, self.ramp);
        let velocity = GridTime::new(t, self.interval);
        let elevation = GridTime::new(t, self.surface_interval);
        let trough = -r * self.amplitude_sum;
        let near_surface = |i: usize| {
            // A NaN elevation (a diverged state) counts as near the surface.
            let above = |k: usize| pos.get(k).is_some_and(|p| p.y >= trough || p.y.is_nan());
            self.stretching == Stretching::Wheeler
                || above(i)
                || above(i + 1)
                || (i > 0 && above(i - 1))
        };
        for i in nodes {
            let p = pos[i];
            let cx = (p.x / self.cell).floor() as i64;
            let eta = if near_surface(i) {
                let node = &mut cache.surface[i];
                if node.cell != Some((cx, 0)) {
                    self.place(node, (cx, 0), None);
                }
                self.prepare(
                    node,
                    &mut cache.surface_phasors,
                    (cx, 0),
                    elevation.grid,
                    Field::Elevation,
                );
                r * node
                    .interpolate(&elevation, 0, C(p.x - node.origin.x, 0.0))
                    .0
            } else {
                0.0
            };
            surface[i] = eta;
            let p = Vec2::new(
                p.x,
                kinematics_elevation(self.stretching, p.y, eta, self.sea_depth),
            );
            let cell = (cx, (p.y / self.cell).floor() as i64);
            let node = &mut cache.nodes[i];
            if node.cell != Some(cell) {
                let row = cache.rows.entry(cell.1).or_insert_with(|| {
                    let y = (cell.1 as f64 + 0.5) * self.cell;
                    self.components.iter().map(|c| (c.k * y).exp()).collect()
                });
                self.place(node, cell, Some(row));
            }
            self.prepare(
                node,
                &mut cache.phasors,
                cell,
                velocity.grid,
                Field::Velocity,
            );
            let d = p - node.origin;
            let delta = C(d.x, d.y);
            let (w, wt) = (
                node.interpolate(&velocity, 0, delta),
                node.interpolate(&velocity, 1, delta),
            );
            let u = Vec2::new(w.0, -w.1);
            let a = Vec2::new(wt.0, -wt.1);
            out[i] = (u * r, a * r + u * dr);
        }
    }

    /// Moves `node`'s reference point to lattice cell `cell`: the velocity's, with `row`
    /// the row's e^{k y₀} per component, or (None) the elevation's, at y = 0. The
    /// spatial factors are those of the module doc, the same whatever the cell before.
    fn place(&self, node: &mut NodeWave, cell: (i64, i64), row: Option<&[f64]>) {
        node.cell = Some(cell);
        node.origin = Vec2::new(
            (cell.0 as f64 + 0.5) * self.cell,
            row.map_or(0.0, |_| (cell.1 as f64 + 0.5) * self.cell),
        );
        let x = node.origin.x;
        if node.column != Some(cell.0) {
            node.column = Some(cell.0);
            node.phase.clear();
            node.phase
                .extend(self.components.iter().map(|c| sin_cos(c.k * x)));
        }
        node.factors.clear();
        node.grid = None;
        let Some(row) = row else {
            node.factors.extend(
                self.components
                    .iter()
                    .zip(&node.phase)
                    .map(|(c, &(s, co))| (C(co, -s).scale(c.amplitude), C::default())),
            );
            return;
        };
        for ((c, &(s, co)), &e_up) in self.components.iter().zip(&node.phase).zip(row) {
            // The horizontal depth factor (e^{ky} + e^{−k(y+2d)}) / (1 − e^{−2kd}) from
            // the one exponential e^{ky}; e^{ky} in deep water, where the reflected
            // term is 0 (and e^{ky} may underflow to 0: no division then).
            let fx = if c.reflected > 0.0 {
                (e_up + c.reflected / e_up) * c.inv_depth
            } else {
                e_up
            };
            if fx < NEGLIGIBLE_DECAY {
                break; // by increasing k the factors only decrease below the surface
            }
            let aw = c.amplitude * c.omega * c.inv_depth;
            let direct = C(co, -s).scale(aw * e_up);
            let reflected = if c.reflected > 0.0 {
                C(co, s).scale(aw * c.reflected / e_up)
            } else {
                C::default()
            };
            node.factors.push((direct, reflected));
        }
    }

    /// Brings `node`, placed at lattice cell `cell` ([`Self::place`]), to grid times
    /// m = `grid`, `grid` + 1 of `field`.
    fn prepare(
        &self,
        node: &mut NodeWave,
        phasors: &mut Vec<(i64, Vec<C>)>,
        cell: (i64, i64),
        grid: i64,
        field: Field,
    ) {
        debug_assert_eq!(node.cell, Some(cell));
        match node.grid {
            Some(g) if g == grid => {}
            Some(g) if g + 1 == grid => {
                node.sums[0] = node.sums[1];
                node.sums[1] = self.sums(node, phasors, grid + 1, field);
                node.grid = Some(grid);
            }
            _ => {
                node.sums[0] = self.sums(node, phasors, grid, field);
                node.sums[1] = self.sums(node, phasors, grid + 1, field);
                node.grid = Some(grid);
            }
        }
    }

    /// The sums of `node` at grid time `grid` of `field`.
    ///
    /// The direct term's n-th space and q-th time derivative multiplies it by
    /// (−ik)ⁿ (iω)^q = kⁿ ω^q i^{3n+q}, the reflected term's by (ik)ⁿ (−iω)^q =
    /// kⁿ ω^q i^{n+3q}: the real weights kⁿ ω^q are summed per component (interleaved
    /// real and imaginary accumulators, which the compiler pairs into vector
    /// operations) and the powers of i applied once to each sum. The elevation has
    /// direct terms only.
    fn sums(
        &self,
        node: &NodeWave,
        phasors: &mut Vec<(i64, Vec<C>)>,
        grid: i64,
        field: Field,
    ) -> Sums {
        let interval = match field {
            Field::Velocity => self.interval,
            Field::Elevation => self.surface_interval,
        };
        let tau = self.phasors(phasors, grid, interval);
        let kept = node.factors.len();
        let weights = &self.weights[..kept];
        let tau = &tau[..kept];
        // Deep water has no reflected terms: its loop keeps its nine accumulator pairs
        // in registers. The elevation needs its value and rate only (q = 0, 1).
        let direct = match field {
            Field::Velocity => weighted_sums::<9>(
                node.factors.iter().map(|f| f.0),
                tau.iter().copied(),
                weights,
            ),
            Field::Elevation => weighted_sums::<6>(
                node.factors.iter().map(|f| f.0),
                tau.iter().copied(),
                weights,
            ),
        };
        let reflected = if self.depth.is_some() && field == Field::Velocity {
            weighted_sums::<9>(
                node.factors.iter().map(|f| f.1),
                tau.iter().map(|t| C(t.0, -t.1)),
                weights,
            )
        } else {
            [0.0; 18]
        };
        let mut s: Sums = [[C::default(); 3]; 3];
        for (q, row) in s.iter_mut().enumerate() {
            for (n, sum) in row.iter_mut().enumerate() {
                let j = 3 * q + n;
                let d = C(direct[2 * j], direct[2 * j + 1]).rotate((3 * n + q) as u32);
                let r = C(reflected[2 * j], reflected[2 * j + 1]).rotate((n + 3 * q) as u32);
                *sum = d.add(r);
            }
        }
        s
    }

    /// τ_i = e^{i(ω_i t_m − φ_i)} at grid time t_m = `grid` · `interval`, from the kept
    /// ones or computed.
    fn phasors<'a>(&self, kept: &'a mut Vec<(i64, Vec<C>)>, grid: i64, interval: f64) -> &'a [C] {
        if let Some(j) = kept.iter().position(|(g, _)| *g == grid) {
            return &kept[j].1;
        }
        let t = grid as f64 * interval;
        let tau = self
            .components
            .iter()
            .map(|c| {
                let (s, co) = sin_cos(c.omega * t - c.phase);
                C(co, s)
            })
            .collect();
        if kept.len() >= KEPT_PHASORS {
            kept.remove(0);
        }
        kept.push((grid, tau));
        &kept.last().expect("just pushed").1
    }
}

/// A time's place on a grid of step h: t in [t_m, t_{m+1}], and the cubic Hermite
/// basis there (h00, h10, h01, h11), the derivative ones scaled by h.
struct GridTime {
    grid: i64,
    basis: [f64; 4],
}

impl GridTime {
    fn new(t: f64, h: f64) -> Self {
        let m = (t / h).floor();
        let s = t / h - m;
        Self {
            grid: m as i64,
            basis: [
                (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
                s * (1.0 - s) * (1.0 - s) * h,
                s * s * (3.0 - 2.0 * s),
                s * s * (s - 1.0) * h,
            ],
        }
    }
}

impl NodeWave {
    /// The q-th time derivative of the summed field at offset `delta` from the
    /// reference point and the time of `at`: Hermite in time of the grid times' values
    /// and rates, then the Taylor series in δ.
    fn interpolate(&self, at: &GridTime, q: usize, delta: C) -> C {
        let (s0, s1) = (&self.sums[0], &self.sums[1]);
        let [h00, h10, h01, h11] = at.basis;
        let mut value = C::default();
        let mut power = C(1.0, 0.0);
        for (n, factorial) in [(0, 1.0), (1, 1.0), (2, 2.0)] {
            let v = s0[q][n]
                .scale(h00)
                .add(s0[q + 1][n].scale(h10))
                .add(s1[q][n].scale(h01))
                .add(s1[q + 1][n].scale(h11));
            value = value.add(v.mul(power).scale(1.0 / factorial));
            power = power.mul(delta);
        }
        value
    }
}

/// Σ_i (f_i τ_i) w_i[j] for j = 0..J (J ≤ 9; the rest 0), as (re, im) pairs.
#[inline]
fn weighted_sums<const J: usize>(
    factors: impl Iterator<Item = C>,
    tau: impl Iterator<Item = C>,
    weights: &[[f64; 9]],
) -> [f64; 18] {
    let mut acc = [0.0_f64; 18];
    for ((f, t), w) in factors.zip(tau).zip(weights) {
        let b = f.mul(t);
        for j in 0..J {
            acc[2 * j] += b.0 * w[j];
            acc[2 * j + 1] += b.1 * w[j];
        }
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::waves::AiryWave;
    use crate::model::{Discretisation, WaveComponent, WaveSpectrum};

    fn jonswap(n: usize) -> IrregularSea {
        IrregularSea {
            spectrum: WaveSpectrum::Jonswap {
                significant_height: 6.0,
                peak_period: 10.0,
                gamma: 2.87,
            },
            components: n,
            frequency_range: (0.05, 0.3),
            discretisation: Discretisation::EqualEnergy,
            seed: 3,
        }
    }

    #[test]
    fn one_component_is_the_regular_wave() {
        let c = WaveComponent {
            amplitude: 3.0,
            period: 10.0,
            phase: 0.3,
        };
        for theory in [WaveTheory::Deep, WaveTheory::Finite] {
            let sea = IrregularSea {
                spectrum: WaveSpectrum::Components(vec![c]),
                components: 1,
                frequency_range: (0.05, 0.3),
                discretisation: Discretisation::EqualEnergy,
                seed: 0,
            };
            let irregular = IrregularWave::new(&sea, theory, 20.0, Stretching::None, 9.81, 80.0);
            let regular = AiryWave::new(&c, theory, 20.0, Stretching::None, 9.81, 80.0);
            for (p, t) in [
                (Vec2::new(12.0, -7.0), 3.3),
                (Vec2::new(400.0, -60.0), 31.0),
            ] {
                let (u, a) = irregular.kinematics(p, t);
                let (ur, ar) = regular.kinematics(p, t);
                assert!(
                    (u - ur).norm() < 1e-12 && (a - ar).norm() < 1e-12,
                    "{theory:?}"
                );
                assert!((irregular.elevation(p.x, t) - regular.elevation(p.x, t)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn the_fast_evaluation_follows_the_direct_sum() {
        // Nodes from the surface to 300 m down, moving (the shallowest in and out of
        // the water), over a few grid intervals, deep and finite depth, Wheeler
        // stretching: within the bounds of the module doc, as a fraction of the
        // kinematics' size at the node.
        for theory in [WaveTheory::Deep, WaveTheory::Finite] {
            let wave =
                IrregularWave::new(&jonswap(200), theory, 0.0, Stretching::Wheeler, 9.81, 150.0);
            let mut cache = WaveCache::default();
            let mut out = vec![(Vec2::ZERO, Vec2::ZERO); 6];
            let mut surface = vec![0.0; 6];
            let (mut worst_u, mut worst_a, mut worst_eta) = (0.0_f64, 0.0_f64, 0.0_f64);
            for step in 0..400 {
                let t = 100.0 + 0.037 * step as f64;
                let pos: Vec<Vec2> = (0..6)
                    .map(|i| {
                        let y = -2.0 - 25.0 * (i * i) as f64;
                        Vec2::new(
                            30.0 * i as f64 + 3.0 * (0.3 * t).sin(),
                            y.max(-149.0) + 2.0 * (0.2 * t).cos(),
                        )
                    })
                    .collect();
                wave.node_kinematics(t, &pos, 0..6, &mut cache, &mut out, &mut surface);
                for (i, p) in pos.iter().enumerate() {
                    worst_eta = worst_eta.max((surface[i] - wave.elevation(p.x, t)).abs());
                    let (_, u, a) = wave.water(*p, t);
                    let scale_u = wave.kinematics(Vec2::new(p.x, -2.0), t).0.norm().max(0.1);
                    let scale_a = wave.kinematics(Vec2::new(p.x, -2.0), t).1.norm().max(0.05);
                    worst_u = worst_u.max((out[i].0 - u).norm() / scale_u);
                    worst_a = worst_a.max((out[i].1 - a).norm() / scale_a);
                }
            }
            // Measured: 2.6e-4 and 1.0e-3 (deep), the Taylor remainder of the shortest
            // components at the surface, where they weigh most.
            assert!(
                worst_u < 5e-4 && worst_a < 2e-3,
                "{theory:?}: {worst_u:e} {worst_a:e}"
            );
            // The elevation on its coarser grid: within the sum over the components of
            // the cubic Hermite remainder h⁴ max|η''''|/384 = a (ω h)⁴/384 and the
            // Taylor remainder a (k δ)³/6 (|δ| ≤ half a cell): a few millimetres.
            let (h, half_cell) = (wave.surface_interval, 0.5 * wave.cell);
            let bound: f64 = wave
                .components
                .iter()
                .map(|c| {
                    c.amplitude * ((c.omega * h).powi(4) / 384.0 + (c.k * half_cell).powi(3) / 6.0)
                })
                .sum();
            // (Measured 5.4 mm against a bound of 2.5 cm, deep water.)
            assert!(
                worst_eta < bound,
                "{theory:?}: elevation {worst_eta:e} m against {bound:e} m"
            );
        }
    }

    #[test]
    fn the_fast_evaluation_does_not_depend_on_the_order_of_evaluation() {
        let wave = IrregularWave::new(
            &jonswap(50),
            WaveTheory::Deep,
            0.0,
            Stretching::Wheeler,
            9.81,
            555.0,
        );
        let p = vec![Vec2::new(10.3, -4.2)];
        let (mut a, mut b) = (WaveCache::default(), WaveCache::default());
        let (mut out, mut eta) = (vec![(Vec2::ZERO, Vec2::ZERO)], vec![0.0]);
        // Cache b has seen other times and another position first.
        let far = [Vec2::new(90.0, -40.0)];
        wave.node_kinematics(3.0, &far, 0..1, &mut b, &mut out, &mut eta);
        wave.node_kinematics(57.0, &p, 0..1, &mut b, &mut out, &mut eta);
        let first = (out[0], eta[0]);
        wave.node_kinematics(57.0, &p, 0..1, &mut a, &mut out, &mut eta);
        assert_eq!(first, (out[0], eta[0]));
    }
}
