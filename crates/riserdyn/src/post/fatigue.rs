//! Fatigue damage along the riser: the axial stress at the two extreme fibres of each
//! element in the plane, rainflow-counted as the run goes ([`crate::post::rainflow`]),
//! and Miner's sum on an S-N curve (DNV-RP-C203, *Fatigue design of offshore steel
//! structures*, 2016 edition, §2.4, Tables 2-1 and 2-2, or the user's).
//!
//! **Stress.** Element j carries the wall tension T_w (N) and, at its midpoint, the
//! mean of its end nodes' bending moments M (N m). With the steel area
//! A = π (D_o² − D_i²)/4 and the second moment of area I = π (D_o⁴ − D_i⁴)/64, the
//! stress at the fibre on the side of the positive moment and at the opposite one is
//!
//! σ± = SCF (T_w / A ± M D_o / (2 I))   (Pa),
//!
//! with the stress concentration factor SCF of the hot spot (a girth weld's, say).
//!
//! **Damage.** A stress range Δσ (MPa) counted n times (1 or ½) adds n / N(Δσ_t), with
//! the thickness correction Δσ_t = Δσ (t / t_ref)^k where the wall is thicker than the
//! reference (DNV-RP-C203 eq. 2.4.3; t_ref = 25 mm for girth welds, k the curve's
//! exponent) and N(Δσ) = 10^(log a_i − m_i log Δσ) on the curve's segment i that holds
//! Δσ (two segments meeting at 10⁷ cycles in air and 10⁶ in seawater with cathodic
//! protection). The damage of the counted window and the design fatigue factor DFF give
//! the fatigue life, window / (DFF · damage).

use crate::output::{RecordError, Recorder, Sample};
use crate::post::rainflow::{Cycle, Rainflow};

/// One straight segment of an S-N curve: N = 10^(log_a − m log Δσ), Δσ in MPa.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// log10 of the intercept a (Δσ in MPa).
    pub log_a: f64,
    /// The inverse slope m.
    pub m: f64,
}

/// An S-N curve: segments in order of increasing cycles, each taking over from the one
/// before at a knee, and the thickness exponent k.
#[derive(Clone, Debug, PartialEq)]
pub struct SnCurve {
    /// Its name (`D-seawater-cp`, `user`).
    pub name: String,
    /// The segments, from the fewest cycles to the most.
    pub segments: Vec<Segment>,
    /// The cycle counts where each segment after the first takes over (one fewer than
    /// the segments, increasing).
    pub knees: Vec<f64>,
    /// Thickness exponent k (DNV-RP-C203 Table 2-1).
    pub thickness_exponent: f64,
}

/// DNV-RP-C203 (2016) Table 2-1, S-N curves in air: name, m1, log a1 (N ≤ 10⁷),
/// log a2 (N > 10⁷, m2 = 5), thickness exponent k.
const DNV_AIR: [(&str, f64, f64, f64, f64); 14] = [
    ("B1", 4.0, 15.117, 17.146, 0.0),
    ("B2", 4.0, 14.885, 16.856, 0.0),
    ("C", 3.0, 12.592, 16.320, 0.05),
    ("C1", 3.0, 12.449, 16.081, 0.10),
    ("C2", 3.0, 12.301, 15.835, 0.15),
    ("D", 3.0, 12.164, 15.606, 0.20),
    ("E", 3.0, 12.010, 15.350, 0.20),
    ("F", 3.0, 11.855, 15.091, 0.25),
    ("F1", 3.0, 11.699, 14.832, 0.25),
    ("F3", 3.0, 11.546, 14.576, 0.25),
    ("G", 3.0, 11.398, 14.330, 0.25),
    ("W1", 3.0, 11.261, 14.101, 0.25),
    ("W2", 3.0, 11.107, 13.845, 0.25),
    ("W3", 3.0, 10.970, 13.617, 0.25),
];

/// DNV-RP-C203 (2016) Table 2-2, in seawater with cathodic protection: log a1 for
/// N ≤ 10⁶ of each curve of [`DNV_AIR`] (the same m1, log a2 and k).
const DNV_SEAWATER_CP: [f64; 14] = [
    14.917, 14.685, 12.192, 12.049, 11.901, 11.764, 11.610, 11.455, 11.299, 11.146, 10.998, 10.861,
    10.707, 10.570,
];

/// Reference thickness of DNV-RP-C203's thickness effect for girth welds, m.
pub const REFERENCE_THICKNESS: f64 = 0.025;

impl SnCurve {
    /// The DNV-RP-C203 curve `name`: `<curve>-air` or `<curve>-seawater-cp`, with
    /// `<curve>` one of B1, B2, C, C1, C2, D, E, F, F1, F3, G, W1, W2, W3.
    pub fn dnv(name: &str) -> Option<Self> {
        let (curve, environment) = name.split_once('-')?;
        let k = DNV_AIR.iter().position(|c| c.0 == curve)?;
        let (_, m1, log_a1_air, log_a2, exponent) = DNV_AIR[k];
        let (log_a1, knee) = match environment {
            "air" => (log_a1_air, 1e7),
            "seawater-cp" => (DNV_SEAWATER_CP[k], 1e6),
            _ => return None,
        };
        Some(Self {
            name: name.to_string(),
            segments: vec![
                Segment {
                    log_a: log_a1,
                    m: m1,
                },
                Segment {
                    log_a: log_a2,
                    m: 5.0,
                },
            ],
            knees: vec![knee],
            thickness_exponent: exponent,
        })
    }

    /// The names [`dnv`](Self::dnv) knows.
    pub fn dnv_names() -> Vec<String> {
        ["air", "seawater-cp"]
            .iter()
            .flat_map(|e| DNV_AIR.iter().map(move |c| format!("{}-{e}", c.0)))
            .collect()
    }

    /// Cycles to failure N at stress range `range` (MPa): on the segment whose cycle
    /// span holds it (infinite for a zero range).
    pub fn cycles_to_failure(&self, range: f64) -> f64 {
        if range <= 0.0 {
            return f64::INFINITY;
        }
        let log_s = range.log10();
        for (i, s) in self.segments.iter().enumerate() {
            let log_n = s.log_a - s.m * log_s;
            match self.knees.get(i) {
                Some(&knee) if log_n > knee.log10() => continue,
                _ => return 10f64.powf(log_n),
            }
        }
        unreachable!("the last segment has no knee")
    }
}

/// What the fatigue of a run is computed with.
#[derive(Clone, Debug, PartialEq)]
pub struct FatigueSettings {
    /// The S-N curve.
    pub curve: SnCurve,
    /// Stress concentration factor of the hot spot (> 0).
    pub scf: f64,
    /// Design fatigue factor (> 0).
    pub dff: f64,
    /// Samples before this time are not counted (start-up), s.
    pub start_time: f64,
    /// Outer and inner diameters of the pipe, m.
    pub outer_diameter: f64,
    /// Inner diameter, m.
    pub inner_diameter: f64,
    /// Steel area, m² (None: from the diameters).
    pub steel_area: Option<f64>,
    /// Elastic section modulus, m³ (None: from the diameters).
    pub section_modulus: Option<f64>,
}

impl FatigueSettings {
    /// Steel area, m²: the one given, or π (D_o² − D_i²)/4.
    pub fn area(&self) -> f64 {
        self.steel_area.unwrap_or_else(|| {
            std::f64::consts::FRAC_PI_4
                * (self.outer_diameter.powi(2) - self.inner_diameter.powi(2))
        })
    }

    /// Elastic section modulus, m³: the one given, or 2 I / D_o with
    /// I = π (D_o⁴ − D_i⁴)/64.
    pub fn section_modulus(&self) -> f64 {
        self.section_modulus.unwrap_or_else(|| {
            let i = std::f64::consts::PI / 64.0
                * (self.outer_diameter.powi(4) - self.inner_diameter.powi(4));
            2.0 * i / self.outer_diameter
        })
    }

    /// The thickness correction (t / t_ref)^k of the stress range, at least 1.
    pub fn thickness_factor(&self) -> f64 {
        let t = 0.5 * (self.outer_diameter - self.inner_diameter);
        (t / REFERENCE_THICKNESS)
            .max(1.0)
            .powf(self.curve.thickness_exponent)
    }

    /// The hot-spot stresses (σ+, σ−) of an element of wall tension `tension` (N) and
    /// midpoint moment `moment` (N m), Pa.
    pub fn stresses(&self, tension: f64, moment: f64) -> (f64, f64) {
        let (axial, bending) = (tension / self.area(), moment / self.section_modulus());
        (self.scf * (axial + bending), self.scf * (axial - bending))
    }

    /// The damage of one counted cycle of a stress range in Pa.
    pub fn cycle_damage(&self, c: Cycle) -> f64 {
        c.count
            / self
                .curve
                .cycles_to_failure(c.range * 1e-6 * self.thickness_factor())
    }
}

/// The fibre on the side of the positive bending moment, and the opposite one.
pub const FIBRES: [&str; 2] = ["plus", "minus"];

/// The damage of each element and fibre accumulated as samples arrive (a [`Recorder`]):
/// two rainflow counters per element and their Miner's sums; memory does not grow with
/// the run's duration beyond the open reversals.
#[derive(Clone, Debug)]
pub struct FatigueRecorder {
    settings: FatigueSettings,
    counters: Vec<[Rainflow; 2]>,
    damage: Vec<[f64; 2]>,
    /// First and last sample times counted, s.
    window: Option<(f64, f64)>,
    cycles: f64,
}

/// The fatigue of a run: damage over the counted window per element and fibre.
#[derive(Clone, Debug, PartialEq)]
pub struct FatigueResult {
    /// The settings it was computed with.
    pub settings: FatigueSettings,
    /// Damage of each element at its two fibres ([`FIBRES`]), over the window.
    pub damage: Vec<[f64; 2]>,
    /// The counted window, s (0 when nothing was counted).
    pub window: f64,
    /// Cycles counted over all elements and fibres (half cycles as ½).
    pub cycles: f64,
}

/// Seconds in a (Julian) year.
pub const SECONDS_PER_YEAR: f64 = 365.25 * 86_400.0;

impl FatigueResult {
    /// The larger damage of each element's fibres.
    pub fn damage_max(&self) -> Vec<f64> {
        self.damage.iter().map(|d| d[0].max(d[1])).collect()
    }

    /// Fatigue life of each element, years: window / (DFF · damage) (infinite without
    /// damage).
    pub fn life_years(&self) -> Vec<f64> {
        self.damage_max()
            .iter()
            .map(|&d| self.window / (self.settings.dff * d) / SECONDS_PER_YEAR)
            .collect()
    }

    /// The element and fibre of the largest damage, and that damage.
    pub fn worst(&self) -> (usize, usize, f64) {
        let mut worst = (0, 0, 0.0);
        for (j, d) in self.damage.iter().enumerate() {
            for (f, &v) in d.iter().enumerate() {
                if v > worst.2 {
                    worst = (j, f, v);
                }
            }
        }
        worst
    }
}

impl FatigueRecorder {
    /// A recorder for a riser of `elements` elements.
    pub fn new(settings: FatigueSettings, elements: usize) -> Self {
        Self {
            settings,
            counters: vec![Default::default(); elements],
            damage: vec![[0.0; 2]; elements],
            window: None,
            cycles: 0.0,
        }
    }

    /// Ends the counting (the residues as half cycles) and returns the damage.
    pub fn finish(self) -> FatigueResult {
        let Self {
            settings,
            counters,
            mut damage,
            window,
            mut cycles,
        } = self;
        for (counter, d) in counters.into_iter().zip(&mut damage) {
            for (f, c) in counter.into_iter().enumerate() {
                c.finish(|cycle| {
                    d[f] += settings.cycle_damage(cycle);
                    cycles += cycle.count;
                });
            }
        }
        FatigueResult {
            window: window.map_or(0.0, |(a, b)| b - a),
            settings,
            damage,
            cycles,
        }
    }

    /// Open reversals held over all counters (its memory, in numbers).
    pub fn open_reversals(&self) -> usize {
        self.counters
            .iter()
            .flatten()
            .map(Rainflow::open_reversals)
            .sum()
    }
}

impl Recorder for FatigueRecorder {
    fn record(&mut self, s: &Sample<'_>) -> Result<(), RecordError> {
        if s.time < self.settings.start_time {
            return Ok(());
        }
        self.window = Some((self.window.map_or(s.time, |w| w.0), s.time));
        let settings = &self.settings;
        let cycles = &mut self.cycles;
        let moments = s.bending_moment.windows(2);
        for (((counter, d), &tension), m) in self
            .counters
            .iter_mut()
            .zip(&mut self.damage)
            .zip(s.tension_wall)
            .zip(moments)
        {
            let (plus, minus) = settings.stresses(tension, 0.5 * (m[0] + m[1]));
            for (f, stress) in [plus, minus].into_iter().enumerate() {
                counter[f].push(stress, |c| {
                    d[f] += settings.cycle_damage(c);
                    *cycles += c.count;
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dnv_curves_meet_at_their_knees_and_fatigue_limits() {
        // Both segments of every curve give the same stress at the knee (the table's
        // values are consistent to their 3 decimals), and the air curves' stress at 10⁷
        // cycles is DNV-RP-C203's fatigue limit (D: 52.63 MPa, F: 41.52 MPa, B1: 106.97).
        for name in SnCurve::dnv_names() {
            let c = SnCurve::dnv(&name).unwrap();
            let knee = c.knees[0].log10();
            let s1 = (c.segments[0].log_a - knee) / c.segments[0].m;
            let s2 = (c.segments[1].log_a - knee) / c.segments[1].m;
            assert!((s1 - s2).abs() < 3e-4, "{name}: {s1} vs {s2}");
        }
        for (name, limit) in [("D-air", 52.63), ("F-air", 41.52), ("B1-air", 106.97)] {
            let c = SnCurve::dnv(name).unwrap();
            let s = 10f64.powf((c.segments[0].log_a - 7.0) / c.segments[0].m);
            assert!((s / limit - 1.0).abs() < 1e-3, "{name}: {s}");
        }
        assert!(SnCurve::dnv("D").is_none() && SnCurve::dnv("Z-air").is_none());
        assert!(SnCurve::dnv("D-freely").is_none());
    }

    #[test]
    fn cycles_to_failure_on_each_side_of_the_knee() {
        let c = SnCurve::dnv("D-seawater-cp").unwrap();
        // Above the knee (83.4 MPa at 10⁶): m = 3, log a = 11.764.
        let n = c.cycles_to_failure(100.0);
        assert!((n / 10f64.powf(11.764 - 3.0 * 2.0) - 1.0).abs() < 1e-12);
        // Below: m = 5, log a = 15.606.
        let n = c.cycles_to_failure(50.0);
        assert!((n / 10f64.powf(15.606 - 5.0 * 50f64.log10()) - 1.0).abs() < 1e-12);
        assert_eq!(c.cycles_to_failure(0.0), f64::INFINITY);
    }

    #[test]
    fn constant_amplitude_sine_damage_is_the_closed_form() {
        // A sine of stress range Δσ, n cycles: rainflow counts n − ½ full cycles and two
        // half cycles of Δσ (the ends), damage n / N(Δσ) on either side of the knee.
        let settings = |curve: &str| FatigueSettings {
            curve: SnCurve::dnv(curve).unwrap(),
            scf: 1.0,
            dff: 1.0,
            start_time: 0.0,
            outer_diameter: 0.4,
            inner_diameter: 0.36,
            steel_area: None,
            section_modulus: None,
        };
        for (curve, amplitude_mpa) in [("D-air", 60.0), ("D-air", 10.0), ("C1-seawater-cp", 45.0)] {
            let s = settings(curve);
            let range = 2.0 * amplitude_mpa * 1e6;
            let cycles = 50;
            let mut counter = Rainflow::new();
            let mut damage = 0.0;
            for k in 0..=(cycles * 40) {
                let stress =
                    0.5 * range * (2.0 * std::f64::consts::PI * k as f64 / 40.0 + 0.3).sin();
                counter.push(stress, |c| damage += s.cycle_damage(c));
            }
            counter.finish(|c| damage += s.cycle_damage(c));
            // The thickness correction: t = 20 mm < 25 mm, none.
            assert_eq!(s.thickness_factor(), 1.0);
            // Sampled peaks fall within (1 − cos(π/40)) of the amplitude.
            let exact = cycles as f64 / s.curve.cycles_to_failure(2.0 * amplitude_mpa);
            let m = if 2.0 * amplitude_mpa > 60.0 { 3.0 } else { 5.0 };
            let sampling = (1.0 - (std::f64::consts::PI / 40.0).cos()) * m;
            assert!(
                (damage / exact - 1.0).abs() < sampling + 0.02,
                "{curve}: {damage} vs {exact}"
            );
        }
    }

    #[test]
    fn user_curve_matches_a_hand_calculation() {
        // log N = 12 − 3 log Δσ above 10⁶ cycles, 16 − 5 log Δσ beyond (they meet at
        // 100 MPa): 1000 cycles of 200 MPa and 10⁵ of 50 MPa.
        let curve = SnCurve {
            name: "user".into(),
            segments: vec![
                Segment {
                    log_a: 12.0,
                    m: 3.0,
                },
                Segment {
                    log_a: 16.0,
                    m: 5.0,
                },
            ],
            knees: vec![1e6],
            thickness_exponent: 0.0,
        };
        let d = 1000.0 / curve.cycles_to_failure(200.0) + 1e5 / curve.cycles_to_failure(50.0);
        let hand = 1000.0 / (1e12 / 8e6) + 1e5 / (1e16 / 312_500_000.0);
        assert!((d / hand - 1.0).abs() < 1e-12, "{d} vs {hand}");
    }

    #[test]
    fn hot_spot_stresses_and_thickness() {
        let s = FatigueSettings {
            curve: SnCurve::dnv("D-air").unwrap(),
            scf: 1.2,
            dff: 10.0,
            start_time: 0.0,
            outer_diameter: 0.396,
            inner_diameter: 0.305,
            steel_area: None,
            section_modulus: None,
        };
        let (do_, di) = (0.396_f64, 0.305_f64);
        let area = std::f64::consts::PI / 4.0 * (do_ * do_ - di * di);
        let i = std::f64::consts::PI / 64.0 * (do_.powi(4) - di.powi(4));
        let (p, m) = s.stresses(1e6, 2e4);
        assert!((p - 1.2 * (1e6 / area + 2e4 * do_ / 2.0 / i)).abs() < 1e-6);
        assert!((m - 1.2 * (1e6 / area - 2e4 * do_ / 2.0 / i)).abs() < 1e-6);
        // t = 45.5 mm: (45.5 / 25)^0.2.
        assert!((s.thickness_factor() - (0.0455f64 / 0.025).powf(0.2)).abs() < 1e-12);
        // An explicit section takes over from the diameters.
        let given = FatigueSettings {
            steel_area: Some(0.05),
            section_modulus: Some(0.004),
            ..s.clone()
        };
        let (p, m) = given.stresses(1e6, 2e4);
        assert!((p - 1.2 * (1e6 / 0.05 + 2e4 / 0.004)).abs() < 1e-6);
        assert!((m - 1.2 * (1e6 / 0.05 - 2e4 / 0.004)).abs() < 1e-6);
    }
}
