//! Regular linear (Airy) waves: water particle velocity and acceleration.
//!
//! Deep water (the paper's eq. 13), with a = H/2, ω = 2π/T, θ = k x − ω t + φ:
//!
//! u_x = a ω e^{k y} cos θ,  u_y = a ω e^{k y} sin θ,  k = ω²/g  (L = g T²/(2π)),
//!
//! where a ω = (H/2)(g T/L) = π H / T as eq. 13 writes it. Finite depth d (Dean &
//! Dalrymple, *Water Wave Mechanics for Engineers and Scientists*, 1991, ch. 4):
//!
//! u_x = a ω cosh k(y+d) / sinh kd · cos θ,  u_y = a ω sinh k(y+d) / sinh kd · sin θ,
//! ω² = g k tanh kd.
//!
//! The accelerations are the local time derivatives (linear theory). The hyperbolic
//! ratios are evaluated in exponential form, so any kd is safe.

use crate::model::{Stretching, WaveComponent, WaveTheory};
use crate::vec2::Vec2;

/// A regular wave ready for evaluation.
#[derive(Clone, Debug)]
pub struct AiryWave {
    /// Amplitude a = H/2, m.
    amplitude: f64,
    /// Circular frequency ω, rad/s.
    omega: f64,
    /// Wave number k, rad/m.
    wavenumber: f64,
    /// Phase φ, rad.
    phase: f64,
    /// Water depth for finite-depth kinematics (None: deep water), m.
    depth: Option<f64>,
    /// 1 / (1 − e^{−2 k d}) for finite depth (1 in deep water), fixed per wave so that
    /// the kinematics need no division or third `exp` per point.
    inv_depth_factor: f64,
    /// Build-up time, s.
    ramp: f64,
    /// How the kinematics reach the instantaneous surface.
    stretching: Stretching,
    /// Water depth d of the stretching, m.
    sea_depth: f64,
}

/// Wave number of the finite-depth dispersion relation ω² = g k tanh(k d), solved by
/// Newton's method from the deep-water value (converges monotonically from above
/// since tanh ≤ 1).
pub fn finite_depth_wavenumber(omega: f64, gravity: f64, depth: f64) -> f64 {
    let k_deep = omega * omega / gravity;
    // Start from the larger of the deep- and shallow-water values.
    let mut k = k_deep.max(omega / (gravity * depth).sqrt());
    for _ in 0..100 {
        let th = (k * depth).tanh();
        let f = gravity * k * th - omega * omega;
        let df = gravity * th + gravity * k * depth * (1.0 - th * th);
        let dk = f / df;
        k -= dk;
        if dk.abs() <= 1e-15 * k {
            break;
        }
    }
    k
}

/// The wave number (rad/m) of circular frequency `omega` (rad/s) by `theory`, and the
/// depth (m) its kinematics use (None: deep water).
pub(crate) fn wavenumber(
    omega: f64,
    theory: WaveTheory,
    gravity: f64,
    depth: f64,
) -> (f64, Option<f64>) {
    match theory {
        WaveTheory::Deep => (omega * omega / gravity, None),
        WaveTheory::Finite => (finite_depth_wavenumber(omega, gravity, depth), Some(depth)),
    }
}

/// 1 / (1 − e^{−2 k d}) of wave number `k` (rad/m) in depth `depth` (m; 1 in deep
/// water): the finite-depth kinematics' sinh k d in exponential form.
pub(crate) fn inv_depth_factor(k: f64, depth: Option<f64>) -> f64 {
    depth.map_or(1.0, |d| 1.0 / (1.0 - (-2.0 * k * d).exp()))
}

/// The horizontal and vertical depth-decay factors at elevation `y` (m):
/// cosh k(y+d)/sinh kd and sinh k(y+d)/sinh kd (finite depth `depth`, with
/// `inv_depth = ` [`inv_depth_factor`]), or both e^{k y} (deep water).
#[inline]
pub(crate) fn depth_factors(k: f64, y: f64, depth: Option<f64>, inv_depth: f64) -> (f64, f64) {
    let (up, down) = decay_exponents(k, y, depth);
    let down = depth.map_or(0.0, |_| down.exp());
    factors_of_exponentials(up.exp(), down, depth, inv_depth)
}

/// The exponents of [`depth_factors`]' exponentials at elevation `y` (m): k y and
/// −k (y + 2 d) (0 in deep water, where only the first is used).
#[inline]
fn decay_exponents(k: f64, y: f64, depth: Option<f64>) -> (f64, f64) {
    (k * y, depth.map_or(0.0, |d| -k * (y + 2.0 * d)))
}

/// [`depth_factors`] from its exponentials e^{k y} (`up`) and e^{−k (y + 2 d)}
/// (`down`, unused in deep water).
#[inline]
fn factors_of_exponentials(up: f64, down: f64, depth: Option<f64>, inv_depth: f64) -> (f64, f64) {
    match depth {
        None => (up, up),
        Some(_) => ((up + down) * inv_depth, (up - down) * inv_depth),
    }
}

/// One Airy component's water velocity (m/s) and local acceleration (m/s²) (the module
/// doc's formulas): amplitude `a` (m), circular frequency `omega` (rad/s), the depth
/// factors (f_x, f_y) of [`depth_factors`] and (sin θ, cos θ) of its phase
/// θ = k x − ω t + φ. ∂/∂t of cos θ is ω sin θ, of sin θ is −ω cos θ.
#[inline]
pub(crate) fn airy_kinematics(
    a: f64,
    omega: f64,
    f: (f64, f64),
    phase: (f64, f64),
) -> (Vec2, Vec2) {
    let ((fx, fy), (s, c)) = (f, phase);
    let aw = a * omega;
    (
        Vec2::new(aw * fx * c, aw * fy * s),
        Vec2::new(aw * omega * fx * s, -aw * omega * fy * c),
    )
}

/// The elevation (m) at which the linear kinematics are taken for a point at elevation
/// `y` (m) under the instantaneous surface `eta` (m), by `stretching` in water of depth
/// `depth` (m) (docs/model.md, "Free surface"). A point above the surface is first
/// brought down to it: the nearest water below it. Wheeler (1970, *J. Petroleum
/// Technology* 22, 359-367): y' = d (y − η) / (d + η), which maps [−d, η] onto [−d, 0];
/// vertical: min(y, 0); none: y. A NaN elevation (a diverged state) stays NaN.
#[inline]
pub fn kinematics_elevation(stretching: Stretching, y: f64, eta: f64, depth: f64) -> f64 {
    let y = if y > eta { eta } else { y };
    match stretching {
        Stretching::Wheeler => depth * (y - eta) / (depth + eta),
        Stretching::Vertical => y.min(0.0),
        Stretching::None => y,
    }
}

/// Smooth build-up factor r(t) = (1 − cos(π t / T_r)) / 2 for t < T_r, 1 after, and
/// its time derivative (1/s). Used for waves and for prescribed end motions.
pub fn ramp_factor(t: f64, ramp: f64) -> (f64, f64, f64) {
    if ramp <= 0.0 || t >= ramp {
        (1.0, 0.0, 0.0)
    } else if t <= 0.0 {
        (0.0, 0.0, 0.0)
    } else {
        let w = std::f64::consts::PI / ramp;
        (
            0.5 * (1.0 - (w * t).cos()),
            0.5 * w * (w * t).sin(),
            0.5 * w * w * (w * t).cos(),
        )
    }
}

impl AiryWave {
    /// Builds the wave of `component` (η = a cos(k x − ω t + φ)) by `theory`, built up
    /// over `ramp` s, its kinematics taken up to the surface by `stretching`, in water
    /// of gravity `gravity` (m/s²) and depth `depth` (m, used by [`WaveTheory::Finite`]
    /// and by the stretching).
    pub fn new(
        component: &WaveComponent,
        theory: WaveTheory,
        ramp: f64,
        stretching: Stretching,
        gravity: f64,
        depth: f64,
    ) -> Self {
        let sea_depth = depth;
        let omega = std::f64::consts::TAU / component.period;
        let (wavenumber, depth) = wavenumber(omega, theory, gravity, depth);
        Self {
            amplitude: component.amplitude,
            omega,
            wavenumber,
            phase: component.phase,
            depth,
            inv_depth_factor: inv_depth_factor(wavenumber, depth),
            ramp,
            stretching,
            sea_depth,
        }
    }

    /// Water surface elevation η (m) at horizontal position `x` (m) and time `t` (s).
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        let (ramp, _, _) = ramp_factor(t, self.ramp);
        ramp * self.amplitude * (self.wavenumber * x - self.omega * t + self.phase).cos()
    }

    /// Wave number k, rad/m.
    pub fn wavenumber(&self) -> f64 {
        self.wavenumber
    }

    /// Circular frequency ω, rad/s.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The time-dependent factors at time `t` (s), shared by every point.
    pub fn at_time(&self, t: f64) -> WaveAtTime<'_> {
        let (ramp, ramp_rate, _) = ramp_factor(t, self.ramp);
        let (sin_b, cos_b) = (self.omega * t - self.phase).sin_cos();
        WaveAtTime {
            wave: self,
            ramp,
            ramp_rate,
            sin_b,
            cos_b,
        }
    }

    /// Water particle velocity (m/s) and acceleration (m/s²) at point `p` (m) and time
    /// `t` (s), linear theory at p as it is (no stretching, no surface).
    pub fn kinematics(&self, p: Vec2, t: f64) -> (Vec2, Vec2) {
        self.at_time(t).kinematics(p)
    }

    /// The surface elevation η above or below `p` (m) at time `t` (s), and the water
    /// velocity (m/s) and acceleration (m/s²) at p, stretched to the surface (those of
    /// the surface point below p when p is above the water).
    pub fn water(&self, p: Vec2, t: f64) -> (f64, Vec2, Vec2) {
        self.at_time(t).water(p)
    }
}

/// A wave frozen at one instant: θ = k x − β with β = ω t − φ, so that
/// cos θ = cos kx cos β + sin kx sin β and sin θ = sin kx cos β − cos kx sin β.
#[derive(Clone, Copy, Debug)]
pub struct WaveAtTime<'a> {
    wave: &'a AiryWave,
    ramp: f64,
    ramp_rate: f64,
    sin_b: f64,
    cos_b: f64,
}

impl WaveAtTime<'_> {
    /// (sin θ, cos θ) at horizontal position `x` (m).
    #[inline]
    fn phase(&self, x: f64) -> (f64, f64) {
        // The table-driven sin_cos: libm's took a third of the run time here.
        let (sin_kx, cos_kx) = crate::trig::sin_cos(self.wave.wavenumber * x);
        (
            sin_kx * self.cos_b - cos_kx * self.sin_b,
            cos_kx * self.cos_b + sin_kx * self.sin_b,
        )
    }

    /// Velocity and acceleration at elevation `y` (m) with phase `(s, c)`.
    #[inline]
    fn at_elevation(&self, y: f64, phase: (f64, f64)) -> (Vec2, Vec2) {
        let w = self.wave;
        let f = depth_factors(w.wavenumber, y, w.depth, w.inv_depth_factor);
        self.scaled(airy_kinematics(w.amplitude, w.omega, f, phase))
    }

    /// Velocity and acceleration `(u, a)` of the full wave, built up by the ramp.
    #[inline]
    fn scaled(&self, (u, a): (Vec2, Vec2)) -> (Vec2, Vec2) {
        (u * self.ramp, a * self.ramp + u * self.ramp_rate)
    }

    /// Water particle velocity (m/s) and acceleration (m/s²) at point `p` (m), linear
    /// theory at p as it is.
    pub fn kinematics(&self, p: Vec2) -> (Vec2, Vec2) {
        self.at_elevation(p.y, self.phase(p.x))
    }

    /// The surface elevation η (m) above or below `p` (m), and the velocity (m/s) and
    /// acceleration (m/s²) there by the wave's stretching ([`kinematics_elevation`]).
    #[inline]
    pub fn water(&self, p: Vec2) -> (f64, Vec2, Vec2) {
        self.water_by(p, self.wave.stretching)
    }

    /// As [`water`](Self::water) for every point of `pos` (m): the kinematics into
    /// `out`, the surface elevation into `surface`. The stretching is chosen once for
    /// the loop, whose body is then free of the others' arithmetic (Wheeler's division
    /// had cost every node of an unstretched wave 10 %).
    pub fn fill(&self, pos: &[Vec2], out: &mut [(Vec2, Vec2)], surface: &mut [f64]) {
        match self.wave.stretching {
            Stretching::Wheeler => self.fill_by(pos, out, surface, Stretching::Wheeler),
            Stretching::Vertical => self.fill_by(pos, out, surface, Stretching::Vertical),
            Stretching::None => self.fill_by(pos, out, surface, Stretching::None),
        }
    }

    #[inline(always)]
    fn fill_by(
        &self,
        pos: &[Vec2],
        out: &mut [(Vec2, Vec2)],
        surface: &mut [f64],
        stretching: Stretching,
    ) {
        let w = self.wave;
        // Three passes, with `out` holding the intermediate values: the depth decay's
        // exponentials are then a loop of independent libm calls, which pipeline; in
        // one pass each waited on its node's phase and stretching (the wave case 7 %
        // faster, the results bit for bit the same).
        for ((o, s), p) in out.iter_mut().zip(surface.iter_mut()).zip(pos) {
            let (phase, eta, y) = self.phase_surface_elevation(*p, stretching);
            let (up, down) = decay_exponents(w.wavenumber, y, w.depth);
            *o = (Vec2::new(phase.0, phase.1), Vec2::new(up, down));
            *s = eta;
        }
        match w.depth {
            None => out.iter_mut().for_each(|(_, e)| e.x = e.x.exp()),
            Some(_) => out
                .iter_mut()
                .for_each(|(_, e)| *e = Vec2::new(e.x.exp(), e.y.exp())),
        }
        for o in out.iter_mut() {
            let (phase, e) = *o;
            let f = factors_of_exponentials(e.x, e.y, w.depth, w.inv_depth_factor);
            *o = self.scaled(airy_kinematics(w.amplitude, w.omega, f, (phase.x, phase.y)));
        }
    }

    #[inline(always)]
    fn water_by(&self, p: Vec2, stretching: Stretching) -> (f64, Vec2, Vec2) {
        let (phase, eta, y) = self.phase_surface_elevation(p, stretching);
        let (u, a) = self.at_elevation(y, phase);
        (eta, u, a)
    }

    /// At point `p` (m): the phase (sin θ, cos θ), the surface elevation η (m) above or
    /// below it, and the elevation (m) its kinematics are taken at by `stretching`.
    #[inline(always)]
    fn phase_surface_elevation(&self, p: Vec2, stretching: Stretching) -> ((f64, f64), f64, f64) {
        let w = self.wave;
        let phase = self.phase(p.x);
        let eta = self.ramp * w.amplitude * phase.1;
        (
            phase,
            eta,
            kinematics_elevation(stretching, p.y, eta, w.sea_depth),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave(theory: WaveTheory) -> AiryWave {
        let c = WaveComponent {
            amplitude: 3.0,
            period: 10.0,
            phase: 0.3,
        };
        AiryWave::new(&c, theory, 0.0, Stretching::None, 9.81, 555.0)
    }

    #[test]
    fn deep_water_matches_eq13() {
        let w = wave(WaveTheory::Deep);
        let (h, t_p, g) = (6.0, 10.0, 9.81);
        let l = g * t_p * t_p / (2.0 * std::f64::consts::PI);
        let p = Vec2::new(123.0, -17.0);
        let t = 4.2;
        let arg = 2.0 * std::f64::consts::PI * (p.x / l - t / t_p) + 0.3;
        let amp = h / 2.0 * g * t_p / l * (2.0 * std::f64::consts::PI * p.y / l).exp();
        let (u, _) = w.kinematics(p, t);
        assert!((u.x - amp * arg.cos()).abs() < 1e-12);
        assert!((u.y - amp * arg.sin()).abs() < 1e-12);
    }

    #[test]
    fn acceleration_is_time_derivative_of_velocity() {
        for theory in [WaveTheory::Deep, WaveTheory::Finite] {
            let w = wave(theory);
            let p = Vec2::new(50.0, -30.0);
            let (t, dt) = (3.0, 1e-5);
            let (_, a) = w.kinematics(p, t);
            let (u1, _) = w.kinematics(p, t + dt);
            let (u0, _) = w.kinematics(p, t - dt);
            let fd = (u1 - u0) * (0.5 / dt);
            assert!((fd - a).norm() < 1e-8, "{theory:?}: {fd:?} vs {a:?}");
        }
    }

    #[test]
    fn kinematics_are_divergence_free_and_irrotational() {
        // Linear potential flow: du/dx + dv/dy = 0 and dv/dx − du/dy = 0.
        for theory in [WaveTheory::Deep, WaveTheory::Finite] {
            let w = wave(theory);
            let (p, t, h) = (Vec2::new(10.0, -40.0), 1.3, 1e-4);
            let d = |dx: f64, dy: f64| w.kinematics(p + Vec2::new(dx, dy), t).0;
            let dudx = (d(h, 0.0) - d(-h, 0.0)) * (0.5 / h);
            let dudy = (d(0.0, h) - d(0.0, -h)) * (0.5 / h);
            assert!((dudx.x + dudy.y).abs() < 1e-9, "{theory:?} divergence");
            assert!((dudx.y - dudy.x).abs() < 1e-9, "{theory:?} vorticity");
        }
    }

    #[test]
    fn finite_depth_dispersion_and_limits() {
        let (g, omega) = (9.81, 2.0 * std::f64::consts::PI / 10.0);
        let k = finite_depth_wavenumber(omega, g, 20.0);
        assert!((g * k * (k * 20.0).tanh() - omega * omega).abs() < 1e-12);
        // Deep: tends to ω²/g; shallow: tends to ω/sqrt(g d).
        let kd = finite_depth_wavenumber(omega, g, 5000.0);
        assert!((kd / (omega * omega / g) - 1.0).abs() < 1e-12);
        let ks = finite_depth_wavenumber(omega, g, 0.05);
        // tanh(kd) = kd (1 − (kd)²/3 + …): at kd ≈ 0.045 the relative gap is ≈ 3.4e-4.
        assert!((ks / (omega / (g * 0.05).sqrt()) - 1.0).abs() < 1e-3);
        // Vertical velocity vanishes at the bed in finite depth.
        let c = WaveComponent {
            amplitude: 1.0,
            period: 10.0,
            phase: 0.0,
        };
        let w = AiryWave::new(&c, WaveTheory::Finite, 0.0, Stretching::None, g, 20.0);
        let (u, _) = w.kinematics(Vec2::new(3.0, -20.0), 0.7);
        assert!(u.y.abs() < 1e-12);
    }

    #[test]
    fn stretching_maps_the_water_column_onto_the_linear_one() {
        let d = 555.0;
        for eta in [-2.5, 0.0, 3.0] {
            // Wheeler: the surface to y' = 0, the sea floor to itself, linear between.
            let wheeler = |y| kinematics_elevation(Stretching::Wheeler, y, eta, d);
            assert!(wheeler(eta).abs() < 1e-12 && (wheeler(-d) + d).abs() < 1e-12);
            assert!((wheeler(0.5 * (eta - d)) + 0.5 * d).abs() < 1e-9);
            // Vertical: unchanged below the mean level, y = 0 above it.
            let vertical = |y| kinematics_elevation(Stretching::Vertical, y, eta, d);
            assert_eq!(vertical(-7.0), -7.0);
            assert_eq!(vertical(eta), eta.min(0.0));
            // Above the surface, every method takes the surface point below.
            for m in [Stretching::Wheeler, Stretching::Vertical, Stretching::None] {
                assert_eq!(
                    kinematics_elevation(m, eta + 4.0, eta, d),
                    kinematics_elevation(m, eta, eta, d)
                );
            }
        }
        assert!(kinematics_elevation(Stretching::Wheeler, f64::NAN, 1.0, d).is_nan());
    }

    #[test]
    fn wheeler_kinematics_at_the_crest_are_the_linear_ones_at_the_mean_level() {
        let c = WaveComponent {
            amplitude: 3.0,
            period: 10.0,
            phase: 0.0,
        };
        let wheeler = AiryWave::new(&c, WaveTheory::Deep, 0.0, Stretching::Wheeler, 9.81, 555.0);
        let linear = AiryWave::new(&c, WaveTheory::Deep, 0.0, Stretching::None, 9.81, 555.0);
        // Under the crest (x = 0, t = 0): η = 3 m.
        let (eta, u, _) = wheeler.water(Vec2::new(0.0, 3.0), 0.0);
        assert!((eta - 3.0).abs() < 1e-12);
        let (u0, _) = linear.kinematics(Vec2::new(0.0, 0.0), 0.0);
        assert!((u - u0).norm() < 1e-12, "{u:?} vs {u0:?}");
        // Unstretched, the crest's velocity is the extrapolated e^{k η} times larger.
        let (_, u_none, _) = linear.water(Vec2::new(0.0, 3.0), 0.0);
        let k = wheeler.wavenumber();
        assert!((u_none.x / u0.x - (k * 3.0).exp()).abs() < 1e-12);
        // Continuous through the surface, and constant above it.
        let below = wheeler.water(Vec2::new(0.0, 3.0 - 1e-9), 0.0).1;
        let above = wheeler.water(Vec2::new(0.0, 5.0), 0.0).1;
        assert!((below - u).norm() < 1e-8 && above == u);
    }

    #[test]
    fn fill_gives_each_point_what_water_gives_it() {
        // fill's three passes against the one-point path, to the bit: both theories,
        // every stretching, points deep, near the surface, above it, during the ramp.
        let c = WaveComponent {
            amplitude: 3.0,
            period: 10.0,
            phase: 0.3,
        };
        let pos: Vec<Vec2> = (0..23)
            .map(|i| Vec2::new(37.0 * i as f64 - 200.0, 4.0 - 25.0 * i as f64))
            .collect();
        for theory in [WaveTheory::Deep, WaveTheory::Finite] {
            for stretching in [Stretching::None, Stretching::Vertical, Stretching::Wheeler] {
                let w = AiryWave::new(&c, theory, 20.0, stretching, 9.81, 555.0);
                for t in [3.0, 31.7] {
                    let at = w.at_time(t);
                    let mut out = vec![(Vec2::ZERO, Vec2::ZERO); pos.len()];
                    let mut surface = vec![0.0; pos.len()];
                    at.fill(&pos, &mut out, &mut surface);
                    for ((p, o), eta) in pos.iter().zip(&out).zip(&surface) {
                        let (e, u, a) = at.water(*p);
                        assert_eq!(
                            (e, u, a),
                            (*eta, o.0, o.1),
                            "{theory:?} {stretching:?} {p:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn ramp_is_smooth() {
        assert_eq!(ramp_factor(0.0, 10.0).0, 0.0);
        assert_eq!(ramp_factor(10.0, 10.0).0, 1.0);
        let (r, dr, ddr) = ramp_factor(2.5, 10.0);
        let h = 1e-6;
        assert!(
            ((ramp_factor(2.5 + h, 10.0).0 - ramp_factor(2.5 - h, 10.0).0) / (2.0 * h) - dr).abs()
                < 1e-8
        );
        assert!(
            ((ramp_factor(2.5 + h, 10.0).1 - ramp_factor(2.5 - h, 10.0).1) / (2.0 * h) - ddr).abs()
                < 1e-6
        );
        assert!(r > 0.0 && r < 1.0);
    }
}
