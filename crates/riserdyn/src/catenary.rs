//! The elastic catenary through two pins: the riser's initial shape.
//!
//! A line of unstretched length `L` and effective (submerged) weight `w` per unit
//! unstretched length (N/m, acting in −y) hangs in the vertical x–y plane between a
//! lower pin (`s = 0`) and an upper pin (`s = L`); `s` is the unstretched arc length
//! from the lower pin (m). With no bending stiffness and no loads other than the
//! weight, the horizontal component `H` of the effective tension is constant and the
//! vertical component grows linearly with `s` (Irvine, *Cable Structures*, 1981,
//! ch. 1-2, the elastic catenary in Lagrangian coordinates):
//!
//! ```text
//!   V(s)   = V0 + w s                      vertical tension, N (V0 at the lower pin)
//!   T(s)   = sqrt(H^2 + V(s)^2)            effective tension, N
//!   dx/ds  = (1 + eps) H / T               eps = strain(s, y, T), the axial strain
//!   dy/ds  = (1 + eps) V / T
//! ```
//!
//! For the textbook law `eps = T / EA` these integrate in closed form (Irvine's
//! elastic catenary, coordinates relative to the lower pin):
//!
//! ```text
//!   x(s) = H s / EA + (H/w) [asinh(V(s)/H) - asinh(V0/H)]
//!   y(s) = w s^2 / (2 EA) + V0 s / EA + (H/w) [sqrt(1 + (V(s)/H)^2) - sqrt(1 + (V0/H)^2)]
//! ```
//!
//! In the simulator the strain also depends on the pressures, which vary with the
//! elevation y (docs/model.md, "Axial: wall and effective tension"), so the strain is a closure `eps(s, y, T)` and the
//! equations are integrated numerically: fixed-step RK4 in `s` on [`STEPS`] sub-steps
//! (a multiple of the usual element counts, so equally spaced nodes fall on grid
//! points), shooting on `(H, V0)` with a damped Newton iteration (finite-difference
//! Jacobian, step halving keeping `H > 0`) until the end of the line hits the upper
//! pin to [`TOLERANCE`]. The start is the inextensible catenary through the pins.
//! Between grid points the shape is the cubic Hermite interpolant built from the
//! stored `dx/ds, dy/ds`; tensions and tangents are exact (from `H` and `V(s)`).
//!
//! **Laid part.** With a flat seabed at `y_b`, if the free-hanging line would dip
//! below it, the shape is instead: from the lower pin (which must then lie on the
//! seabed) the line runs straight and horizontal along the seabed for an unstretched
//! length `L_b`, then a catenary leaves tangentially (`V = 0` at the touchdown) and
//! rises to the upper pin; the unknowns are `(H, L_b)`. The start shape has **no
//! seabed friction**: the laid part carries the constant tension `H` down to the
//! lower pin (bottom tension = `H`, no vertical pin force), is stretched by
//! `eps(s, y_b, H)`, and its weight is carried by the seabed reaction exactly (no
//! penetration). A dynamic run with friction starts from this shape at rest, where
//! friction is zero anyway. The laid part is run at the lower pin's elevation, which
//! equals `y_b` to within [`SEABED_TOLERANCE`]. The grid then has sub-steps on both
//! sides of the touchdown, which is a grid point.
//!
//! A top pin to the left of the bottom one is handled by mirroring: the solution is
//! computed with the horizontal span taken positive and `x` mirrored back.

use crate::vec2::Vec2;

/// Number of RK4 sub-steps along the line (3840 = 2^8 · 3 · 5: divisible by 10, 20,
/// 40, 80, 96, 120, 160, 240, 320, ... so that equally spaced nodes are grid points).
pub const STEPS: usize = 3840;

/// Shooting tolerance: distance (m) between the integrated end and the upper pin.
pub const TOLERANCE: f64 = 1e-9;

/// How far (m) the lower pin may be from the seabed and still count as lying on it,
/// and how far a pin may be below the seabed.
pub const SEABED_TOLERANCE: f64 = 1e-6;

/// Maximum number of Newton iterations of the shooting.
const MAX_ITERATIONS: usize = 100;

/// The data of an elastic-catenary problem (SI units).
pub struct CatenaryProblem<'a> {
    /// Unstretched length, m.
    pub length: f64,
    /// Lower pin (s = 0), m.
    pub bottom: Vec2,
    /// Upper pin (s = length), m.
    pub top: Vec2,
    /// Effective (submerged) weight per unit unstretched length, N/m, > 0 (acts in -y).
    pub weight: f64,
    /// Elevation y_b of a flat seabed, m (None: free hanging). The shape may not go below it.
    pub seabed: Option<f64>,
    /// Axial strain eps(s, y, T_eff) of the line at unstretched arc length s (m from the
    /// lower pin), elevation y (m), effective tension T_eff (N). For the textbook elastic
    /// catenary this is T_eff / EA; in the simulator it also depends on pressures that
    /// vary with y (docs/model.md, "Axial: wall and effective tension"), hence the closure. Must be finite and > -1.
    pub strain: &'a dyn Fn(f64, f64, f64) -> f64,
}

/// Why a catenary could not be found.
#[derive(Debug, thiserror::Error)]
pub enum CatenaryError {
    /// A parameter is out of range (non-positive length or weight, non-finite input,
    /// a pin below the seabed).
    #[error("invalid catenary problem: {0}")]
    InvalidInput(&'static str),
    /// The pins are (almost) one above the other: a slack line would hang vertically,
    /// folded, which is no catenary.
    #[error("the pins' horizontal span, {span} m, is negligible against the line's length, {length} m: a slack line would hang vertically, not as a catenary; offset the pins horizontally")]
    VerticalSpan {
        /// Horizontal distance between the pins, m.
        span: f64,
        /// Unstretched length, m.
        length: f64,
    },
    /// No catenary of the supported kind exists (degenerate geometry, a line too long
    /// to be laid, a strain law that breaks down).
    #[error("no catenary solution: {0}")]
    NoSolution(&'static str),
    /// The free-hanging shape goes below the seabed, but the lower pin is not on the
    /// seabed, so the shape with a laid part from the lower pin does not apply.
    #[error("the line needs a laid part but the lower pin (y = {bottom_y} m) is not on the seabed (y = {seabed} m)")]
    BottomNotOnSeabed {
        /// Elevation of the lower pin, m.
        bottom_y: f64,
        /// Elevation of the seabed, m.
        seabed: f64,
    },
    /// The shooting did not reach the upper pin to [`TOLERANCE`].
    #[error("catenary shooting did not converge: miss distance {residual} m after {iterations} iterations")]
    NoConvergence {
        /// Distance between the integrated end and the upper pin at the last iterate, m.
        residual: f64,
        /// Newton iterations done.
        iterations: usize,
    },
}

/// A solved elastic catenary (see the module documentation for the equations).
#[derive(Clone, Debug)]
pub struct Catenary {
    length: f64,
    weight: f64,
    /// Sign of the horizontal direction from the lower to the upper pin.
    dir: f64,
    /// Horizontal tension H, N.
    h: f64,
    /// Vertical tension at the start of the suspended part (V0, or 0 at a touchdown), N.
    v_start: f64,
    /// Laid unstretched length L_b, m.
    laid: f64,
    /// Grid of unstretched arc lengths, m.
    s: Vec<f64>,
    /// Positions at the grid points, m.
    p: Vec<Vec2>,
    /// Derivatives d(x, y)/ds at the grid points (dimensionless).
    d: Vec<Vec2>,
}

/// Unknowns of one trial shape, in the mirrored frame (span to the right).
#[derive(Clone, Copy)]
struct Trial {
    /// Horizontal tension, N.
    h: f64,
    /// Vertical tension at the start of the suspended part, N.
    v_start: f64,
    /// Laid unstretched length, m.
    laid: f64,
}

/// Stored grid of one integration.
#[derive(Default)]
struct Grid {
    s: Vec<f64>,
    p: Vec<Vec2>,
    d: Vec<Vec2>,
}

impl Catenary {
    /// Solves the problem: the free-hanging elastic catenary, or, when that would go
    /// below the seabed, the catenary with a laid part from the lower pin.
    pub fn solve(p: &CatenaryProblem) -> Result<Catenary, CatenaryError> {
        let finite = p.bottom.is_finite() && p.top.is_finite();
        if !(p.length.is_finite() && p.length > 0.0) {
            return Err(CatenaryError::InvalidInput("length must be finite and > 0"));
        }
        if !(p.weight.is_finite() && p.weight > 0.0) {
            return Err(CatenaryError::InvalidInput("weight must be finite and > 0"));
        }
        if !finite || p.seabed.is_some_and(|y| !y.is_finite()) {
            return Err(CatenaryError::InvalidInput(
                "pins and seabed must be finite",
            ));
        }
        if let Some(yb) = p.seabed {
            if p.bottom.y < yb - SEABED_TOLERANCE || p.top.y < yb - SEABED_TOLERANCE {
                return Err(CatenaryError::InvalidInput("a pin is below the seabed"));
            }
        }
        let distance = (p.top - p.bottom).norm();
        let span = p.top.x - p.bottom.x;
        if span.abs() <= 1e-12 * p.length {
            if p.length <= distance && p.top.y > p.bottom.y {
                return Catenary::vertical(p);
            }
            return Err(CatenaryError::VerticalSpan {
                span,
                length: p.length,
            });
        }
        let dir = span.signum();
        let target = Vec2::new(span.abs(), p.top.y - p.bottom.y);

        // Free hanging: unknowns (H, V0). A line barely longer than the pin distance, or
        // shorter (a taut line, stretched), starts from the straight chord at the
        // tension its stretch needs; a slack one from the inextensible catenary.
        let (h0, v0) = if p.length <= distance * (1.0 + TAUT_SLACK) {
            taut_guess(p, target, distance)?
        } else {
            inextensible_free(p.length, p.weight, target)
        };
        let free = |z: [f64; 2]| Trial {
            h: z[0],
            v_start: z[1],
            laid: 0.0,
        };
        let z = coarse_then_fine([h0, v0], |z, steps| {
            newton(
                z,
                |z| [1e-6 * z[0], 1e-6 * (z[0] + z[1].abs())],
                |z| z[0] > 0.0,
                |z| shoot(p, dir, free(z), 0, steps, None).map(|e| e - target),
            )
        })?;
        let mut cat = Catenary::build(p, dir, free(z), 0)?;
        let Some(yb) = p.seabed else { return Ok(cat) };
        let lowest = cat.p.iter().map(|q| q.y).fold(f64::INFINITY, f64::min);
        if lowest >= yb - TOLERANCE {
            return Ok(cat);
        }
        if (p.bottom.y - yb).abs() > SEABED_TOLERANCE {
            return Err(CatenaryError::BottomNotOnSeabed {
                bottom_y: p.bottom.y,
                seabed: yb,
            });
        }

        // Laid part from the lower pin: unknowns (H, L_b), V = 0 at the touchdown.
        let (h0, lb0) = inextensible_laid(p.length, p.weight, target)?;
        let laid_steps =
            |steps: usize| ((steps as f64 * lb0 / p.length).round() as usize).clamp(1, steps - 1);
        let n_laid = laid_steps(STEPS);
        let laid = |z: [f64; 2]| Trial {
            h: z[0],
            v_start: 0.0,
            laid: z[1],
        };
        let z = coarse_then_fine([h0, lb0], |z, steps| {
            newton(
                z,
                |z| [1e-6 * z[0], 1e-6 * p.length],
                |z| z[0] > 0.0 && z[1] >= 0.0 && z[1] < p.length,
                |z| shoot(p, dir, laid(z), laid_steps(steps), steps, None).map(|e| e - target),
            )
        })?;
        cat = Catenary::build(p, dir, laid(z), n_laid)?;
        Ok(cat)
    }

    /// A taut vertical line (a tendon): H = 0 and the bottom's vertical tension V0 > 0
    /// such that the line, stretched by its strain under V0 + w s, reaches the upper
    /// pin (bisection: the reach grows with V0). No solution when even V0 → 0 (the
    /// bottom slack) stretches it past the pin: the weight would buckle the lower part.
    fn vertical(p: &CatenaryProblem) -> Result<Catenary, CatenaryError> {
        let rise = p.top.y - p.bottom.y;
        let trial = |v0: f64| Trial {
            h: 0.0,
            v_start: v0,
            laid: 0.0,
        };
        let reach = |v0: f64| shoot(p, 1.0, trial(v0), 0, STEPS, None).map(|q| q.y - rise);
        let tiny = 1e-9 * p.weight * p.length;
        match reach(tiny) {
            Some(r) if r < 0.0 => {}
            _ => {
                return Err(CatenaryError::NoSolution(
                    "a vertical line this long hangs slack from its upper pin: its weight \
                     alone stretches it past the lower one",
                ))
            }
        }
        let mut hi = p.weight * p.length;
        while reach(hi).is_some_and(|r| r < 0.0) {
            hi *= 2.0;
            if !hi.is_finite() || hi > 1e30 {
                return Err(CatenaryError::NoSolution(
                    "no tension stretches the line to the distance between the pins",
                ));
            }
        }
        let v0 = bisect(|v| reach(v).unwrap_or(f64::INFINITY), tiny, hi);
        Catenary::build(p, 1.0, trial(v0), 0)
    }

    /// Integrates the converged trial once more, storing the grid; pins exact.
    fn build(
        p: &CatenaryProblem,
        dir: f64,
        t: Trial,
        n_laid: usize,
    ) -> Result<Catenary, CatenaryError> {
        let mut g = Grid::default();
        shoot(p, dir, t, n_laid, STEPS, Some(&mut g))
            .ok_or(CatenaryError::NoSolution("strain not finite or <= -1"))?;
        g.p[0] = p.bottom;
        *g.p.last_mut().expect("grid is not empty") = p.top;
        Ok(Catenary {
            length: p.length,
            weight: p.weight,
            dir,
            h: t.h,
            v_start: t.v_start,
            laid: t.laid,
            s: g.s,
            p: g.p,
            d: g.d,
        })
    }

    /// Unstretched length L, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Horizontal component H of the effective tension, N (constant along the line).
    pub fn horizontal_tension(&self) -> f64 {
        self.h
    }

    /// Effective tension at the lower pin, N: sqrt(H^2 + V0^2), or H with a laid part.
    pub fn bottom_tension(&self) -> f64 {
        self.tension(0.0)
    }

    /// Effective tension at the upper pin, N: sqrt(H^2 + V(L)^2).
    pub fn top_tension(&self) -> f64 {
        self.tension(self.length)
    }

    /// Unstretched length lying on the seabed from the lower pin, m (0 if none).
    pub fn laid_length(&self) -> f64 {
        self.laid
    }

    /// Touchdown point (m) when a part is laid, else None.
    pub fn touchdown(&self) -> Option<Vec2> {
        (self.laid > 0.0).then(|| self.position(self.laid))
    }

    /// Vertical component V(s) of the effective tension, N (upward pull of the part
    /// above s): 0 on the laid part, V(L_b) + w (s - L_b) on the suspended part.
    /// `s` (m) is clamped to [0, L].
    pub fn vertical_tension(&self, s: f64) -> f64 {
        let s = s.clamp(0.0, self.length);
        if s < self.laid {
            0.0
        } else {
            self.v_start + self.weight * (s - self.laid)
        }
    }

    /// Effective tension T(s) = sqrt(H^2 + V(s)^2), N; `s` (m) clamped to [0, L].
    pub fn tension(&self, s: f64) -> f64 {
        self.h.hypot(self.vertical_tension(s))
    }

    /// Unit tangent at s (pointing towards the upper pin): (±H, V(s)) / T(s).
    pub fn tangent(&self, s: f64) -> Vec2 {
        Vec2::new(self.dir * self.h, self.vertical_tension(s)) * (1.0 / self.tension(s))
    }

    /// Point (m) at unstretched arc length s (m, clamped to [0, L]): cubic Hermite
    /// interpolation of the RK4 grid with its stored dx/ds, dy/ds.
    pub fn position(&self, s: f64) -> Vec2 {
        let s = s.clamp(0.0, self.length);
        let i = self
            .s
            .partition_point(|&si| si <= s)
            .clamp(1, self.s.len() - 1)
            - 1;
        let h = self.s[i + 1] - self.s[i];
        if h <= 0.0 {
            return self.p[i];
        }
        let t = (s - self.s[i]) / h;
        let (t2, t3) = (t * t, t * t * t);
        self.p[i] * (2.0 * t3 - 3.0 * t2 + 1.0)
            + self.d[i] * (h * (t3 - 2.0 * t2 + t))
            + self.p[i + 1] * (3.0 * t2 - 2.0 * t3)
            + self.d[i + 1] * (h * (t3 - t2))
    }

    /// The points (m) at the unstretched arc lengths `arc_lengths` (m, increasing from
    /// 0 to L: the nodes of any mesh, [`crate::model::Riser::node_arc_lengths`]); the
    /// first is the lower pin and the last the upper pin exactly. Nodes off the RK4
    /// grid are interpolated ([`position`](Self::position)). Panics with fewer than two
    /// arc lengths.
    pub fn nodes(&self, arc_lengths: &[f64]) -> Vec<Vec2> {
        assert!(
            arc_lengths.len() >= 2,
            "a discretised line needs at least one element"
        );
        let mut n: Vec<Vec2> = arc_lengths.iter().map(|&s| self.position(s)).collect();
        n[0] = self.p[0];
        *n.last_mut().expect("two nodes at least") = *self.p.last().expect("grid is not empty");
        n
    }
}

/// The shooting's Newton iteration `solve(start, steps)` first on a grid
/// [`COARSENING`] times coarser than [`STEPS`] (a shot costs that much less), then on
/// the full grid from its solution. RK4's error on the coarse grid is far below the
/// shooting's tolerance on smooth lines (on the paper's riser, empty or full, the two
/// solutions agree to the last digit of H and V0), so the full grid mostly confirms
/// the coarse solution with one shot instead of iterating five times or more; it
/// iterates on where the error is larger. Where the coarse iteration fails, the full
/// one starts from `start` itself.
fn coarse_then_fine(
    start: [f64; 2],
    solve: impl Fn([f64; 2], usize) -> Result<[f64; 2], CatenaryError>,
) -> Result<[f64; 2], CatenaryError> {
    let coarse = solve(start, STEPS / COARSENING).unwrap_or(start);
    solve(coarse, STEPS)
}

/// How much coarser the grid of the shooting's first iterations is ([`coarse_then_fine`]).
const COARSENING: usize = 8;

/// Integrates the line with RK4 in the mirrored frame (origin at the lower pin, span
/// to the right) on `steps` steps: `n_laid` on the laid part [0, L_b], the rest on the
/// suspended part. Returns the end point relative to the lower pin, or None if
/// the strain is not finite or <= -1. With `grid`, stores absolute points and slopes.
fn shoot(
    p: &CatenaryProblem,
    dir: f64,
    t: Trial,
    n_laid: usize,
    steps: usize,
    mut grid: Option<&mut Grid>,
) -> Option<Vec2> {
    // Slope d(x, y)/ds at s, local elevation y, vertical tension v.
    let slope = |s: f64, y: f64, v: f64| -> Option<Vec2> {
        // sqrt rather than hypot: tensions never approach overflow, and hypot's
        // scaling made it most of the start-up's cost (15,000 calls a shot).
        let tension = (t.h * t.h + v * v).sqrt();
        let eps = (p.strain)(s, p.bottom.y + y, tension);
        (eps.is_finite() && eps > -1.0).then(|| Vec2::new(t.h, v) * ((1.0 + eps) / tension))
    };
    // V(s): 0 on the laid part (where v_start = 0), v_start + w (s - L_b) beyond.
    let v = |s: f64| t.v_start + p.weight * (s - t.laid).max(0.0);
    let segments = [(0.0, t.laid, n_laid), (t.laid, p.length, steps - n_laid)];
    let mut q = Vec2::ZERO;
    let mut store = |s: f64, q: Vec2, k: Vec2| {
        if let Some(g) = grid.as_deref_mut() {
            g.s.push(s);
            g.p.push(p.bottom + Vec2::new(dir * q.x, q.y));
            g.d.push(Vec2::new(dir * k.x, k.y));
        }
    };
    for (s0, s1, n) in segments {
        let h = (s1 - s0) / n.max(1) as f64;
        for i in 0..n {
            let s = s0 + i as f64 * h;
            let k1 = slope(s, q.y, v(s))?;
            store(s, q, k1);
            let k2 = slope(s + 0.5 * h, q.y + 0.5 * h * k1.y, v(s + 0.5 * h))?;
            let k3 = slope(s + 0.5 * h, q.y + 0.5 * h * k2.y, v(s + 0.5 * h))?;
            let k4 = slope(s + h, q.y + h * k3.y, v(s + h))?;
            q += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
        }
    }
    store(p.length, q, slope(p.length, q.y, v(p.length))?);
    Some(q)
}

/// Damped Newton iteration on two unknowns with a forward-difference Jacobian
/// (perturbations `delta(z)`), halving the step until the trial is `feasible`,
/// the residual finite and its norm smaller; stops when the norm is <= [`TOLERANCE`].
fn newton(
    mut z: [f64; 2],
    delta: impl Fn([f64; 2]) -> [f64; 2],
    feasible: impl Fn([f64; 2]) -> bool,
    residual: impl Fn([f64; 2]) -> Option<Vec2>,
) -> Result<[f64; 2], CatenaryError> {
    let no_solution = CatenaryError::NoSolution("strain not finite or <= -1 at the first guess");
    let mut r = residual(z).ok_or(no_solution)?;
    for iteration in 0..MAX_ITERATIONS {
        if r.norm() <= TOLERANCE {
            return Ok(z);
        }
        let fail = CatenaryError::NoConvergence {
            residual: r.norm(),
            iterations: iteration,
        };
        let d = delta(z);
        let mut col = [Vec2::ZERO; 2];
        for i in 0..2 {
            let mut zp = z;
            zp[i] += d[i];
            col[i] = (residual(zp).ok_or(CatenaryError::NoSolution("strain breaks down"))? - r)
                * (1.0 / d[i]);
        }
        let det = col[0].cross(col[1]);
        if !det.is_finite() || det == 0.0 {
            return Err(fail);
        }
        // Cramer's rule for J dz = -r.
        let step = [(-r).cross(col[1]) / det, col[0].cross(-r) / det];
        let mut lambda = 1.0;
        let accepted = loop {
            if lambda < 1e-10 {
                break None;
            }
            let zt = [z[0] + lambda * step[0], z[1] + lambda * step[1]];
            if feasible(zt) {
                if let Some(rt) = residual(zt).filter(|rt| rt.norm() < r.norm()) {
                    break Some((zt, rt));
                }
            }
            lambda *= 0.5;
        };
        let Some((zt, rt)) = accepted else {
            return Err(fail);
        };
        (z, r) = (zt, rt);
    }
    if r.norm() <= TOLERANCE {
        return Ok(z);
    }
    Err(CatenaryError::NoConvergence {
        residual: r.norm(),
        iterations: MAX_ITERATIONS,
    })
}

/// First guess (H, V0) for the free-hanging line: the inextensible catenary of length
/// `l` through (0, 0) and `target` (span > 0), from sqrt(l^2 - v^2) = 2a sinh(h/(2a)),
/// a = H/w, and V0 = w a sinh(atanh(v/l) - h/(2a)).
fn inextensible_free(l: f64, w: f64, target: Vec2) -> (f64, f64) {
    let (h, v) = (target.x, target.y);
    let ratio = (l * l - v * v).sqrt() / h; // sinh(u)/u with u = h/(2a); > 1
    let g = |u: f64| (u.sinh() / u).ln() - ratio.ln();
    let mut hi = 1.0;
    while g(hi) < 0.0 && hi < 700.0 {
        hi *= 2.0;
    }
    let u = bisect(g, 1e-12, hi);
    let a = h / (2.0 * u);
    (w * a, w * a * ((v / l).atanh() - u).sinh())
}

/// Slack below which a line starts from the straight chord ([`taut_guess`]) rather than
/// the inextensible catenary, whose tension grows without bound as the slack vanishes.
const TAUT_SLACK: f64 = 1e-4;

/// First guess (H, V0) for a taut line: straight along the chord `target` (horizontal
/// span, rise; m) of length `distance` (m), at the effective tension T whose strain
/// stretches the unstretched length to the chord, ε(T) = distance / length − 1 (at the
/// midpoint's elevation; at least the slack tension of [`TAUT_SLACK`]), with the
/// weight shared by the pins: V0 = T sin θ − w L / 2.
fn taut_guess(
    p: &CatenaryProblem,
    target: Vec2,
    distance: f64,
) -> Result<(f64, f64), CatenaryError> {
    let mid_s = 0.5 * p.length;
    let mid_y = 0.5 * (p.bottom.y + p.top.y);
    let wanted = (distance / p.length - 1.0).max(0.0);
    let excess = |t: f64| (p.strain)(mid_s, mid_y, t) - wanted;
    // Bracket: from a tension of the weight's order up, doubling.
    let floor = p.weight * p.length;
    let mut hi = floor;
    while excess(hi) < 0.0 {
        hi *= 2.0;
        if !hi.is_finite() || hi > 1e30 {
            return Err(CatenaryError::NoSolution(
                "no tension stretches the line to the distance between the pins",
            ));
        }
    }
    let t = if excess(0.0) >= 0.0 {
        floor
    } else {
        bisect(excess, 0.0, hi).max(floor)
    };
    let (cos, sin) = (target.x / distance, target.y / distance);
    Ok((t * cos, t * sin - 0.5 * p.weight * p.length))
}

/// First guess (H, L_b) for the line with a laid part: the inextensible catenary with
/// its vertex at the touchdown. A suspended length l_s rising v has a = (l_s^2 - v^2)/(2v)
/// and span a asinh(l_s/a); L_b solves L_b + a asinh(l_s / a) = h with l_s = l - L_b.
fn inextensible_laid(l: f64, w: f64, target: Vec2) -> Result<(f64, f64), CatenaryError> {
    let (h, v) = (target.x, target.y);
    if v <= 0.0 {
        return Err(CatenaryError::NoSolution(
            "a laid line needs the upper pin above the lower",
        ));
    }
    if l - v - h >= 0.0 {
        return Err(CatenaryError::NoSolution(
            "line too long to be laid towards the upper pin",
        ));
    }
    let a_of = |lb: f64| {
        let ls = l - lb;
        (ls * ls - v * v) / (2.0 * v)
    };
    let f = |lb: f64| {
        let a = a_of(lb);
        lb + a * ((l - lb) / a).asinh() - h
    };
    let lb = if f(0.0) <= 0.0 {
        1e-3 * l
    } else {
        bisect(f, 0.0, (l - v) * (1.0 - 1e-12))
    };
    Ok((w * a_of(lb), lb))
}

/// Root of `f` in [lo, hi] by bisection, assuming f(lo) and f(hi) of opposite sign.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let flo_neg = f(lo) < 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) < 0.0) == flo_neg {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const EA: f64 = 5e8;
    const BOTTOM: Vec2 = Vec2::new(0.0, -555.0);
    const TOP: Vec2 = Vec2::new(1200.0, -5.0);

    /// Arc lengths of `n` equal elements along the catenary `c`, m.
    fn equal(c: &Catenary, n: usize) -> Vec<f64> {
        (0..=n).map(|i| i as f64 * c.length() / n as f64).collect()
    }

    fn elastic(s: f64, y: f64, t: f64) -> f64 {
        let _ = (s, y);
        t / EA
    }

    fn paper(weight: f64, seabed: Option<f64>) -> Catenary {
        let p = CatenaryProblem {
            length: 1400.0,
            bottom: BOTTOM,
            top: TOP,
            weight,
            seabed,
            strain: &elastic,
        };
        Catenary::solve(&p).expect("paper catenary")
    }

    /// the reference table of docs/model.md, "Initial shape": (w, seabed, H, top, bottom [kN], laid [m]).
    #[test]
    fn paper_reference_rows() {
        let rows = [
            (381.4, None, 347.1, 567.1, 357.5, 0.0),
            (883.1, None, 795.7, 1305.5, 820.8, 0.0),
            (381.4, Some(-555.0), 287.7, 497.3, 287.7, 336.5),
            (883.1, Some(-555.0), 655.6, 1140.5, 655.6, 343.3),
        ];
        for (w, seabed, h, top, bottom, laid) in rows {
            let c = paper(w, seabed);
            assert_relative_eq!(c.horizontal_tension() / 1e3, h, max_relative = 1e-3);
            assert_relative_eq!(c.top_tension() / 1e3, top, max_relative = 1e-3);
            assert_relative_eq!(c.bottom_tension() / 1e3, bottom, max_relative = 1e-3);
            assert!(
                (c.laid_length() - laid).abs() < 0.5,
                "laid {}",
                c.laid_length()
            );
            assert_eq!(c.touchdown().is_some(), seabed.is_some());
            if let Some(td) = c.touchdown() {
                assert!((td.y + 555.0).abs() < 1e-6);
                assert!(c.nodes(&equal(&c, 80)).iter().all(|q| q.y >= -555.0 - 1e-6));
            }
        }
        // Free hanging: lowest point about 27 m below the lower pin near s = 228 m.
        let c = paper(381.4, None);
        let s_low = -c.vertical_tension(0.0) / 381.4;
        assert!((s_low - 228.0).abs() < 5.0, "s_low {s_low}");
        let low = c.position(s_low);
        assert!((low.y - (-555.0 - 27.0)).abs() < 1.0, "lowest {}", low.y);
        assert!(c
            .nodes(&equal(&c, 1400))
            .iter()
            .all(|q| q.y >= low.y - 1e-9));
    }

    /// Irvine's closed-form elastic catenary, and the stretched length.
    #[test]
    fn matches_closed_form_elastic_catenary() {
        let w = 883.1;
        let c = paper(w, None);
        let (h, v0) = (c.horizontal_tension(), c.vertical_tension(0.0));
        let closed = |s: f64| {
            let v = v0 + w * s;
            let x = h * s / EA + h / w * ((v / h).asinh() - (v0 / h).asinh());
            let y = w * s * s / (2.0 * EA)
                + v0 * s / EA
                + h / w * ((1.0 + (v / h).powi(2)).sqrt() - (1.0 + (v0 / h).powi(2)).sqrt());
            BOTTOM + Vec2::new(x, y)
        };
        assert!((closed(1400.0) - TOP).norm() < 1e-6);
        for s in [0.0, 17.5, 100.0, 228.3, 700.0, 1111.1, 1399.0, 1400.0] {
            let d = (c.position(s) - closed(s)).norm();
            assert!(d < 1e-6, "s = {s}: off by {d} m");
        }
        // Stretched length L + (1/EA) ∫ T ds, with ∫ sqrt(H²+V²) ds = [V T + H² asinh(V/H)] / (2w).
        let prim = |v: f64| (v * h.hypot(v) + h * h * (v / h).asinh()) / (2.0 * w);
        let stretched = 1400.0 + (prim(v0 + w * 1400.0) - prim(v0)) / EA;
        // (4 nodes per grid step: chords fall short of the arcs by ~4e-7 m in total.)
        let n = c.nodes(&equal(&c, 4 * STEPS));
        let chords: f64 = n.windows(2).map(|e| (e[1] - e[0]).norm()).sum();
        assert!((chords - stretched).abs() < 1e-6, "{chords} vs {stretched}");
        // Equal tension angle at the top: tangent slope V(L)/H.
        let t = c.tangent(1400.0);
        assert_relative_eq!(t.y / t.x, (v0 + w * 1400.0) / h, max_relative = 1e-12);
    }

    /// Nearly inextensible line between pins at the same height against the classical
    /// catenary: L/2 = a sinh(b/a), sag = a (cosh(b/a) - 1), H = w a.
    #[test]
    fn inextensible_symmetric_catenary() {
        let (b, l, w) = (50.0, 120.0, 10.0);
        let stiff = |_: f64, _: f64, t: f64| t / 1e15;
        let p = CatenaryProblem {
            length: l,
            bottom: Vec2::new(-b, 3.0),
            top: Vec2::new(b, 3.0),
            weight: w,
            seabed: Some(-100.0),
            strain: &stiff,
        };
        let c = Catenary::solve(&p).unwrap();
        let (mut lo, mut hi) = (1.0, 1e4);
        for _ in 0..200 {
            let a = 0.5 * (lo + hi);
            if a * (b / a).sinh() > 0.5 * l {
                lo = a;
            } else {
                hi = a;
            }
        }
        let a = 0.5 * (lo + hi);
        let sag = a * ((b / a).cosh() - 1.0);
        assert_relative_eq!(c.horizontal_tension(), w * a, max_relative = 1e-8);
        assert_relative_eq!(c.vertical_tension(0.0), -0.5 * w * l, max_relative = 1e-8);
        let mid = c.position(0.5 * l);
        assert!(
            (mid - Vec2::new(0.0, 3.0 - sag)).norm() < 1e-6,
            "{mid:?}, sag {sag}"
        );
        assert_eq!(c.laid_length(), 0.0);
        let x = 0.5 * b;
        let y = 3.0 - sag + a * ((x / a).cosh() - 1.0);
        let s = 0.5 * l + a * (x / a).sinh();
        assert!((c.position(s) - Vec2::new(x, y)).norm() < 1e-6);
    }

    /// A top pin to the left of the bottom one gives the mirrored shape.
    #[test]
    fn mirrored_pins() {
        let strain = |_: f64, _: f64, t: f64| t / EA;
        for seabed in [None, Some(-555.0)] {
            let right = paper(381.4, seabed);
            let p = CatenaryProblem {
                length: 1400.0,
                bottom: Vec2::new(100.0, -555.0),
                top: Vec2::new(-1100.0, -5.0),
                weight: 381.4,
                seabed,
                strain: &strain,
            };
            let left = Catenary::solve(&p).unwrap();
            assert_relative_eq!(left.top_tension(), right.top_tension(), max_relative = 1e-9);
            assert!((left.laid_length() - right.laid_length()).abs() < 1e-6);
            for (a, b) in left
                .nodes(&equal(&left, 80))
                .iter()
                .zip(right.nodes(&equal(&right, 80)))
            {
                assert!((*a - Vec2::new(100.0 - b.x, b.y)).norm() < 1e-6);
            }
        }
    }

    /// Strain depending on the elevation (wall tension with the external pressure, the
    /// paper's nu = 0 for an empty pipe): the ODE and the top pin are still satisfied.
    #[test]
    fn elevation_dependent_strain() {
        let strain = |_: f64, y: f64, t: f64| (t - 686e3 * (-y / 555.0)) / EA;
        for (w, seabed) in [(381.4, None), (883.1, Some(-555.0))] {
            let p = CatenaryProblem {
                length: 1400.0,
                bottom: BOTTOM,
                top: TOP,
                weight: w,
                seabed,
                strain: &strain,
            };
            let c = Catenary::solve(&p).unwrap();
            // Central differences of the nodes against (1 + eps) t at mid-element.
            let n = 3840;
            let ds = 1400.0 / n as f64;
            let nodes = c.nodes(&equal(&c, n));
            let lb = c.laid_length();
            for (i, e) in nodes.windows(2).enumerate() {
                let s = (i as f64 + 0.5) * ds;
                if (s - lb).abs() < ds {
                    continue; // the curvature jumps at the touchdown
                }
                let mid = c.position(s);
                let eps = strain(s, mid.y, c.tension(s));
                let fd = (e[1] - e[0]) * (1.0 / ds);
                let ode = c.tangent(s) * (1.0 + eps);
                assert!((fd - ode).norm() < 1e-7, "element {i}: {fd:?} vs {ode:?}");
            }
            // Independent midpoint-rule integration from the lower pin reaches the top.
            let h = c.horizontal_tension();
            let m = 200_000;
            let ds = 1400.0 / m as f64;
            let mut q = BOTTOM;
            for i in 0..m {
                let s = (i as f64 + 0.5) * ds;
                let v = c.vertical_tension(s);
                let t = h.hypot(v);
                let y = q.y + 0.5 * ds * (1.0 + strain(s, q.y, t)) * v / t;
                q += Vec2::new(h, v) * (ds * (1.0 + strain(s, y, t)) / t);
            }
            assert!((q - TOP).norm() < 1e-5, "end {q:?}");
            if seabed.is_some() {
                assert!(lb > 300.0 && c.vertical_tension(lb) == 0.0);
            }
        }
    }

    #[test]
    fn taut_line_is_stretched_to_the_pins_at_the_tension_of_its_strain() {
        // 1000 m between pins at one depth, 999 m unstretched, nearly weightless: a
        // straight line at strain 1/999, T = EA / 999.
        let strain = |_: f64, _: f64, t: f64| t / EA;
        let (bottom, top) = (Vec2::new(0.0, -300.0), Vec2::new(1000.0, -300.0));
        let c = Catenary::solve(&CatenaryProblem {
            length: 999.0,
            bottom,
            top,
            weight: 0.1,
            seabed: None,
            strain: &strain,
        })
        .unwrap();
        // To 1e-5: the shape is integrated to about 1e-6 m, which the line's axial
        // stiffness EA / L = 5e5 N/m turns into 0.5 N.
        let expected = EA * (1000.0 / 999.0 - 1.0);
        assert!(
            (c.horizontal_tension() / expected - 1.0).abs() < 1e-5,
            "{}",
            c.horizontal_tension()
        );
        let nodes = c.nodes(&[0.0, 249.75, 499.5, 749.25, 999.0]);
        assert!(
            (nodes[2].x - 500.0).abs() < 1e-6 && (nodes[2].y + 300.0).abs() < 0.03,
            "{:?}",
            nodes[2]
        );
        // Sag of a taut string, w L^2 / (8 H): 0.025 m.
        let sag = -300.0 - nodes[2].y;
        assert!(
            (sag / (0.1 * 999.0 * 999.0 / (8.0 * expected)) - 1.0).abs() < 0.01,
            "{sag}"
        );
    }

    #[test]
    fn taut_vertical_line_carries_its_weight_with_the_stretch_of_its_tension() {
        // A tendon 499 m long between pins 500 m apart, one above the other. With
        // ε = T / EA and T = T0 + w s: 500 = L + (T0 L + w L² / 2) / EA.
        let strain = |_: f64, _: f64, t: f64| t / EA;
        let (w, l) = (200.0, 499.0);
        let c = Catenary::solve(&CatenaryProblem {
            length: l,
            bottom: Vec2::new(10.0, -550.0),
            top: Vec2::new(10.0, -50.0),
            weight: w,
            seabed: None,
            strain: &strain,
        })
        .unwrap();
        let t0 = (EA * (500.0 - l) - 0.5 * w * l * l) / l;
        assert!(
            (c.bottom_tension() / t0 - 1.0).abs() < 1e-5,
            "{} vs {t0}",
            c.bottom_tension()
        );
        assert!((c.top_tension() - c.bottom_tension() - w * l).abs() < 1e-6 * t0);
        assert_eq!(c.horizontal_tension(), 0.0);
        let mid = c.nodes(&[0.0, 0.5 * l, l])[1];
        assert!((mid.x - 10.0).abs() < 1e-12, "{mid:?}");
        // Too heavy to be held taut: the same pins with a line 499.99 m long.
        let r = Catenary::solve(&CatenaryProblem {
            length: 499.99,
            bottom: Vec2::new(10.0, -550.0),
            top: Vec2::new(10.0, -50.0),
            weight: w,
            seabed: None,
            strain: &strain,
        });
        assert!(matches!(r, Err(CatenaryError::NoSolution(_))), "{r:?}");
    }

    #[test]
    fn errors() {
        let strain = |_: f64, _: f64, t: f64| t / EA;
        let problem = |length: f64, bottom: Vec2, top: Vec2, seabed| CatenaryProblem {
            length,
            bottom,
            top,
            weight: 381.4,
            seabed,
            strain: &strain,
        };
        let distance = (TOP - BOTTOM).norm();
        // Shorter than the pin distance: taut, stretched to it (see taut_line_*).
        for length in [1000.0, distance] {
            let r = Catenary::solve(&problem(length, BOTTOM, TOP, None));
            assert!(r.is_ok(), "{r:?}");
        }
        // The free shape dips 27 m below the lower pin: a seabed 10 m below it is hit.
        let r = Catenary::solve(&problem(1400.0, BOTTOM, TOP, Some(-565.0)));
        assert!(
            matches!(r, Err(CatenaryError::BottomNotOnSeabed { .. })),
            "{r:?}"
        );
        // But a seabed 40 m below is not.
        let c = Catenary::solve(&problem(1400.0, BOTTOM, TOP, Some(-595.0))).unwrap();
        assert_eq!(c.laid_length(), 0.0);
        let vertical = Vec2::new(0.0, -5.0);
        let r = Catenary::solve(&problem(1400.0, BOTTOM, vertical, None));
        assert!(
            matches!(r, Err(CatenaryError::VerticalSpan { .. })),
            "{r:?}"
        );
        let r = Catenary::solve(&problem(1400.0, BOTTOM, TOP, Some(-500.0)));
        assert!(matches!(r, Err(CatenaryError::InvalidInput(_))), "{r:?}");
        // Too long to be laid towards the upper pin (L > span + rise).
        let r = Catenary::solve(&problem(1800.0, BOTTOM, TOP, Some(-555.0)));
        assert!(matches!(r, Err(CatenaryError::NoSolution(_))), "{r:?}");
    }
}
