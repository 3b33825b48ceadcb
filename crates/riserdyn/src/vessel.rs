//! A vessel's motion and the paths of the pins it carries.
//!
//! The vessel is a rigid body in the x-y plane: its reference point R (the RAOs'
//! origin, moved by the mean offset) surges by s(t) and heaves by h(t), and the vessel
//! pitches by θ(t) about it (counter-clockwise). A pin carried at P (its mean position,
//! offset alike) is then at
//!
//! p(t) = R + (s, h) + Rot(θ) (P − R),
//!
//! with velocity (ṡ, ḣ) + θ̇ ⊥(Rot(θ) r) and acceleration (s̈, ḧ) + θ̈ ⊥(Rot(θ) r) − θ̇²
//! Rot(θ) r, r = P − R and ⊥(x, y) = (−y, x) (rigid-body kinematics).
//!
//! The motions come from
//!
//! * RAOs: for each wave component (amplitude a, ω, k, phase φ; the regular wave is one)
//!   each motion is a |R(T)| cos(ω t − k x_R − φ − ε(T)), the RAO interpolated linearly
//!   in period as a complex number |R| e^{−iε} (which keeps the phase from wrapping
//!   between rows), times the waves' build-up ramp; a component outside the table's
//!   periods is refused when the simulation is set up;
//! * or a history of samples, each motion a natural cubic spline through them (exact at
//!   the samples, continuous acceleration).

use crate::environment::waves::{ramp_factor, wavenumber};
use crate::model::{CarriedPins, Case, MotionSample, Rao, Vessel, VesselMotion, WaveComponent};
use crate::vec2::Vec2;

/// A motion's value, rate and acceleration (m, m/s, m/s²; or rad, rad/s, rad/s²).
pub type Derivatives = [f64; 3];

/// The three motions of the vessel at one instant: surge, heave, pitch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VesselState {
    /// Surge, m.
    pub surge: Derivatives,
    /// Heave, m.
    pub heave: Derivatives,
    /// Pitch, rad.
    pub pitch: Derivatives,
}

/// Why a vessel cannot be set up.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VesselError {
    /// A wave component's period lies outside the RAO table.
    #[error(
        "ends.vessel.raos covers periods {lo} to {hi} s, but the waves have a component of \
         period {period} s: add RAO rows that cover it"
    )]
    OutsideRaos {
        /// The component's period, s.
        period: f64,
        /// The table's shortest period, s.
        lo: f64,
        /// The table's longest period, s.
        hi: f64,
    },
    /// The history does not cover the simulation.
    #[error(
        "ends.vessel.motion_file covers t = {first} to {last} s, but the simulation runs \
         from 0 to {duration} s: the history must cover it"
    )]
    ShortHistory {
        /// First sample's time, s.
        first: f64,
        /// Last sample's time, s.
        last: f64,
        /// The simulation's duration, s.
        duration: f64,
    },
}

/// The three motions from RAOs: Re Σ c_ij e^{iω_i t} for motion j.
#[derive(Clone, Debug, PartialEq)]
struct Harmonics {
    /// (ω_i, [c_i,surge, c_i,heave, c_i,pitch] as (re, im)) per component.
    terms: Vec<(f64, [(f64, f64); 3])>,
}

impl Harmonics {
    /// Each motion's value and derivatives at `t` (one sine and cosine per component).
    fn at(&self, t: f64) -> [Derivatives; 3] {
        let mut d = [[0.0; 3]; 3];
        for &(w, c) in &self.terms {
            let (s, co) = crate::trig::sin_cos(w * t);
            for (dj, (cr, ci)) in d.iter_mut().zip(c) {
                // Re (c e^{iωt}) = cr cos − ci sin, and its derivatives.
                let v = cr * co - ci * s;
                dj[0] += v;
                dj[1] -= w * (cr * s + ci * co);
                dj[2] -= w * w * v;
            }
        }
        d
    }
}

/// A natural cubic spline through (t_i, y_i).
#[derive(Clone, Debug, PartialEq)]
struct Spline {
    t: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots (zero at the ends).
    m: Vec<f64>,
}

impl Spline {
    /// Through `t` (strictly increasing, at least two) and `y`.
    fn new(t: Vec<f64>, y: Vec<f64>) -> Self {
        let n = t.len();
        let mut m = vec![0.0; n];
        if n > 2 {
            // The tridiagonal system of the second derivatives (Thomas algorithm).
            let mut c = vec![0.0; n];
            let mut d = vec![0.0; n];
            for i in 1..n - 1 {
                let (h0, h1) = (t[i] - t[i - 1], t[i + 1] - t[i]);
                let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
                let diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
                c[i] = h1 / diag;
                d[i] = (rhs - h0 * d[i - 1]) / diag;
            }
            for i in (1..n - 1).rev() {
                m[i] = d[i] - c[i] * m[i + 1];
            }
        }
        Self { t, y, m }
    }

    fn at(&self, x: f64) -> Derivatives {
        let n = self.t.len();
        let i = self.t.partition_point(|&ti| ti <= x).clamp(1, n - 1) - 1;
        let h = self.t[i + 1] - self.t[i];
        let (a, b) = ((self.t[i + 1] - x) / h, (x - self.t[i]) / h);
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let (y0, y1) = (self.y[i], self.y[i + 1]);
        [
            a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0,
            (y1 - y0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0,
            a * m0 + b * m1,
        ]
    }
}

/// How the three motions are computed.
#[derive(Clone, Debug, PartialEq)]
enum Motions {
    Raos { dofs: Harmonics, ramp: f64 },
    History([Spline; 3]),
}

/// A vessel ready to move its pins.
#[derive(Clone, Debug, PartialEq)]
pub struct VesselPath {
    /// Reference point at its mean position (with the offset), m.
    reference: Vec2,
    motions: Motions,
}

/// One motion's (amplitude, lag in deg) of an RAO row.
type RaoOf = fn(&Rao) -> (f64, f64);

/// The complex RAO |R| e^{−iε} (amplitude per metre, ε in deg) of one motion at
/// `period`, linear in period between the table's rows; None outside the table.
fn rao_at(table: &[Rao], period: f64, motion: impl Fn(&Rao) -> (f64, f64)) -> Option<(f64, f64)> {
    let complex = |r: &Rao| {
        let (amp, lag) = motion(r);
        let (s, c) = lag.to_radians().sin_cos();
        (amp * c, -amp * s)
    };
    let i = table.partition_point(|r| r.period < period);
    if i == table.len() {
        let last = table.last()?;
        return (last.period == period).then(|| complex(last));
    }
    if table[i].period == period {
        return Some(complex(&table[i]));
    }
    if i == 0 {
        return None;
    }
    let (a, b) = (&table[i - 1], &table[i]);
    let u = (period - a.period) / (b.period - a.period);
    let (ca, cb) = (complex(a), complex(b));
    Some((ca.0 + u * (cb.0 - ca.0), ca.1 + u * (cb.1 - ca.1)))
}

/// The wave components of `case` ([`crate::model::Waves::components`]), with their circular
/// frequency and wave number: (component, ω, k).
fn wave_components(case: &Case) -> Vec<(WaveComponent, f64, f64)> {
    let Some(w) = case.waves.as_ref().filter(|w| !w.is_calm()) else {
        return Vec::new();
    };
    let list = w.components();
    list.into_iter()
        .filter(|c| c.amplitude > 0.0)
        .map(|c| {
            let omega = std::f64::consts::TAU / c.period;
            let (k, _) = wavenumber(omega, w.theory, case.sea.gravity, case.sea.depth);
            (c, omega, k)
        })
        .collect()
}

impl VesselPath {
    /// The vessel of `case` in its waves.
    pub fn new(case: &Case, vessel: &Vessel) -> Result<Self, VesselError> {
        let reference = vessel.reference + Vec2::new(vessel.offset, 0.0);
        let motions = match &vessel.motion {
            VesselMotion::Raos(table) => {
                let waves = wave_components(case);
                let mut dofs = Harmonics { terms: Vec::new() };
                let pick: [RaoOf; 3] = [
                    |r| r.surge,
                    |r| r.heave,
                    |r| (r.pitch.0.to_radians(), r.pitch.1),
                ];
                for (c, omega, k) in &waves {
                    // a e^{−i(k x_R + φ)}: the wave elevation's phasor at the reference.
                    let (s, co) = (-(k * reference.x + c.phase)).sin_cos();
                    let (er, ei) = (c.amplitude * co, c.amplitude * s);
                    let mut term = [(0.0, 0.0); 3];
                    for (slot, motion) in term.iter_mut().zip(pick) {
                        let Some((rr, ri)) = rao_at(table, c.period, motion) else {
                            return Err(VesselError::OutsideRaos {
                                period: c.period,
                                lo: table.first().map_or(f64::NAN, |r| r.period),
                                hi: table.last().map_or(f64::NAN, |r| r.period),
                            });
                        };
                        *slot = (rr * er - ri * ei, rr * ei + ri * er);
                    }
                    dofs.terms.push((*omega, term));
                }
                let ramp = case.waves.as_ref().map_or(0.0, |w| w.ramp);
                Motions::Raos { dofs, ramp }
            }
            VesselMotion::History { samples, .. } => {
                let (first, last) = (
                    samples.first().map_or(f64::NAN, |s| s.time),
                    samples.last().map_or(f64::NAN, |s| s.time),
                );
                let duration = case.simulation.duration;
                if !(first <= 0.0 && last >= duration) {
                    return Err(VesselError::ShortHistory {
                        first,
                        last,
                        duration,
                    });
                }
                let t: Vec<f64> = samples.iter().map(|s| s.time).collect();
                let spline = |f: fn(&MotionSample) -> f64| {
                    Spline::new(t.clone(), samples.iter().map(f).collect())
                };
                Motions::History([
                    spline(|s| s.surge),
                    spline(|s| s.heave),
                    spline(|s| s.pitch.to_radians()),
                ])
            }
        };
        Ok(Self { reference, motions })
    }

    /// The vessel's motions at time `t` (s).
    pub fn state(&self, t: f64) -> VesselState {
        match &self.motions {
            Motions::Raos { dofs, ramp } => {
                let (r, dr, ddr) = ramp_factor(t, *ramp);
                let ramped = |d: Derivatives| {
                    [
                        r * d[0],
                        dr * d[0] + r * d[1],
                        ddr * d[0] + 2.0 * dr * d[1] + r * d[2],
                    ]
                };
                let [surge, heave, pitch] = dofs.at(t).map(ramped);
                VesselState {
                    surge,
                    heave,
                    pitch,
                }
            }
            Motions::History(splines) => VesselState {
                surge: splines[0].at(t),
                heave: splines[1].at(t),
                pitch: splines[2].at(t),
            },
        }
    }

    /// Position, velocity and acceleration (m, m/s, m/s²) at time `t` (s) of the point
    /// carried at `mean` (m, with the offset) when the vessel is at rest.
    pub fn carry(&self, mean: Vec2, t: f64) -> [Vec2; 3] {
        let v = self.state(t);
        let r = mean - self.reference;
        let (s, c) = v.pitch[0].sin_cos();
        let rot = Vec2::new(r.x * c - r.y * s, r.x * s + r.y * c);
        let perp = Vec2::new(-rot.y, rot.x);
        let [w, dw] = [v.pitch[1], v.pitch[2]];
        [
            self.reference + Vec2::new(v.surge[0], v.heave[0]) + rot,
            Vec2::new(v.surge[1], v.heave[1]) + perp * w,
            Vec2::new(v.surge[2], v.heave[2]) + perp * dw - rot * (w * w),
        ]
    }
}

/// Whether `vessel` carries the lower (`top` false) or upper pin.
pub fn carries(vessel: &Vessel, top: bool) -> bool {
    matches!(
        (vessel.carries, top),
        (CarriedPins::Both, _) | (CarriedPins::Top, true) | (CarriedPins::Bottom, false)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spline_passes_through_its_samples_and_is_smooth() {
        let t: Vec<f64> = (0..12)
            .map(|i| i as f64 * 0.7 + 0.1 * (i as f64).sin())
            .collect();
        let y: Vec<f64> = t.iter().map(|x| (0.9 * x).sin() * 3.0).collect();
        let s = Spline::new(t.clone(), y.clone());
        for (ti, yi) in t.iter().zip(&y) {
            assert!((s.at(*ti)[0] - yi).abs() < 1e-12);
        }
        // Derivatives against central differences, and continuity at a knot.
        let (x, h) = (3.3, 1e-6);
        let fd = (s.at(x + h)[0] - s.at(x - h)[0]) / (2.0 * h);
        assert!((fd - s.at(x)[1]).abs() < 1e-7);
        let fd2 = (s.at(x + h)[1] - s.at(x - h)[1]) / (2.0 * h);
        assert!((fd2 - s.at(x)[2]).abs() < 1e-6);
        let k = t[5];
        for d in 0..3 {
            assert!(
                (s.at(k - 1e-12)[d] - s.at(k + 1e-12)[d]).abs() < 1e-8,
                "derivative {d}"
            );
        }
    }

    #[test]
    fn rao_rows_interpolate_as_complex_numbers() {
        let row = |period, amp, lag| Rao {
            period,
            surge: (amp, lag),
            heave: (0.0, 0.0),
            pitch: (0.0, 0.0),
        };
        let table = [row(5.0, 0.2, 170.0), row(10.0, 0.6, -170.0)];
        // Midway between lags 170 and -170 deg is 180 deg (not 0), amplitude 0.4 cos 10°.
        let (re, im) = rao_at(&table, 7.5, |r| r.surge).unwrap();
        let expect_re = 0.5 * (0.2 + 0.6) * 170.0_f64.to_radians().cos();
        assert!((re - expect_re).abs() < 1e-12, "{re}");
        assert!((im - 0.5 * (-0.2 + 0.6) * 170.0_f64.to_radians().sin()).abs() < 1e-12);
        assert_eq!(rao_at(&table, 4.9, |r| r.surge), None);
        assert_eq!(rao_at(&table, 10.1, |r| r.surge), None);
        let (re, im) = rao_at(&table, 10.0, |r| r.surge).unwrap();
        assert!((re.hypot(im) - 0.6).abs() < 1e-12);
    }
}
