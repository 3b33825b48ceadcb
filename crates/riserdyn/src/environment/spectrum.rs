//! Wave spectra and their discretisation into the components of an irregular sea.
//!
//! Spectral densities are one-sided, in m²/Hz of frequency f (Hz), so that the zeroth
//! moment m0 = ∫ S(f) df is the elevation's variance and H_s = 4 √m0.
//!
//! * Pierson-Moskowitz (DNV-RP-C205, 2010, eq. 3.5.5.1, written in f):
//!   S_PM(f) = (5/16) H_s² f_p⁴ f⁻⁵ exp(−(5/4) (f/f_p)⁻⁴), f_p = 1/T_p.
//! * JONSWAP (DNV-RP-C205 eq. 3.5.5.2): S_J(f) = A_γ S_PM(f) γ^exp(−(f − f_p)²/(2 σ² f_p²)),
//!   A_γ = 1 − 0.287 ln γ, σ = 0.07 for f ≤ f_p and 0.09 above; the default γ from
//!   T_p / √H_s as DNV-RP-C205 eq. 3.5.5.5 ([`default_gamma`]).
//! * A user table of (f, S) points, linear between them and zero outside.
//!
//! A spectrum becomes N components (amplitude a_i, frequency f_i, phase φ_i) over a
//! frequency range [f_lo, f_hi]:
//!
//! * equal energy: N bands of equal m0 (edges by inverting the cumulative energy), each
//!   component at its band's energy-weighted mean frequency with a_i = √(2 m0_band);
//! * random: N bands of equal width, each component at a frequency drawn uniformly in its
//!   band, with a_i = √(2 m0_band).
//!
//! Either way the frequencies are incommensurate, so the record does not repeat. The
//! phases are drawn uniformly in [0, 2π) from ChaCha8 seeded with the case's seed
//! (`rand_chacha`, a documented stream: the same seed gives the same sea on every
//! machine); with random frequencies the N frequency draws come first.

use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

use crate::model::{Discretisation, IrregularSea, WaveComponent, WaveSpectrum};

/// Points of the cumulative-energy integral per band: its Simpson rule is then exact
/// to far below the 1e-6 relative of the bands' energies.
const POINTS_PER_BAND: usize = 64;

/// DNV-RP-C205 (2010) eq. 3.5.5.5: γ = 5 for T_p/√H_s ≤ 3.6, exp(5.75 − 1.15 T_p/√H_s)
/// up to 5, and 1 (Pierson-Moskowitz) above.
pub fn default_gamma(significant_height: f64, peak_period: f64) -> f64 {
    let r = peak_period / significant_height.sqrt();
    if r <= 3.6 {
        5.0
    } else if r < 5.0 {
        (5.75 - 1.15 * r).exp()
    } else {
        1.0
    }
}

/// Pierson-Moskowitz density S_PM(f), m²/Hz (DNV-RP-C205 eq. 3.5.5.1 in f).
pub fn pierson_moskowitz(f: f64, significant_height: f64, peak_period: f64) -> f64 {
    if f <= 0.0 {
        return 0.0;
    }
    let fp = 1.0 / peak_period;
    let r4 = (fp / f).powi(4);
    5.0 / 16.0 * significant_height.powi(2) * r4 / f * (-1.25 * r4).exp()
}

/// JONSWAP density S_J(f), m²/Hz (DNV-RP-C205 eq. 3.5.5.2 in f).
pub fn jonswap(f: f64, significant_height: f64, peak_period: f64, gamma: f64) -> f64 {
    let fp = 1.0 / peak_period;
    let sigma = if f <= fp { 0.07 } else { 0.09 };
    let peak = (-(f - fp).powi(2) / (2.0 * sigma * sigma * fp * fp)).exp();
    (1.0 - 0.287 * gamma.ln())
        * pierson_moskowitz(f, significant_height, peak_period)
        * gamma.powf(peak)
}

/// Density of a spectrum table: linear between its (f, S) points, zero outside.
fn table_density(points: &[(f64, f64)], f: f64) -> f64 {
    match points.iter().position(|&(fi, _)| fi >= f) {
        Some(0) if points[0].0 == f => points[0].1,
        Some(0) | None => 0.0,
        Some(i) => {
            let ((f0, s0), (f1, s1)) = (points[i - 1], points[i]);
            s0 + (s1 - s0) * (f - f0) / (f1 - f0)
        }
    }
}

/// ∫_a^b of a table's piecewise-linear density, exactly (m²).
fn table_energy(points: &[(f64, f64)], a: f64, b: f64) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let ((f0, _), (f1, _)) = (w[0], w[1]);
            let (lo, hi) = (f0.max(a), f1.min(b));
            if hi > lo {
                0.5 * (hi - lo) * (table_density(points, lo) + table_density(points, hi))
            } else {
                0.0
            }
        })
        .sum()
}

impl WaveSpectrum {
    /// The energy between frequencies `a` and `b` (Hz), ∫ S df (m²): exact for a
    /// table, Simpson's rule on [`POINTS_PER_BAND`] intervals for a formula.
    fn band_energy(&self, a: f64, b: f64) -> f64 {
        match self {
            WaveSpectrum::Table(points) => table_energy(points, a, b),
            _ => {
                let (_, e) =
                    cumulative_energy(|f| self.density(f).unwrap_or(0.0), a, b, POINTS_PER_BAND);
                e[e.len() - 1]
            }
        }
    }

    /// One-sided spectral density at frequency `f` (Hz), m²/Hz; None for explicit
    /// components.
    pub fn density(&self, f: f64) -> Option<f64> {
        match self {
            WaveSpectrum::Jonswap {
                significant_height,
                peak_period,
                gamma,
            } => Some(jonswap(f, *significant_height, *peak_period, *gamma)),
            WaveSpectrum::PiersonMoskowitz {
                significant_height,
                peak_period,
            } => Some(pierson_moskowitz(f, *significant_height, *peak_period)),
            WaveSpectrum::Table(points) => Some(table_density(points, f)),
            WaveSpectrum::Components(_) => None,
        }
    }
}

/// The cumulative energy E(f) = ∫_{f_lo}^{f} S df (m²) on a fine grid over the range,
/// by Simpson's rule on each pair of grid intervals: (frequencies, E).
fn cumulative_energy(
    density: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    intervals: usize,
) -> (Vec<f64>, Vec<f64>) {
    let intervals = intervals.max(2).next_multiple_of(2);
    let df = (hi - lo) / intervals as f64;
    let f: Vec<f64> = (0..=intervals).map(|i| lo + df * i as f64).collect();
    let s: Vec<f64> = f.iter().map(|&x| density(x)).collect();
    let mut e = vec![0.0; intervals + 1];
    for i in (0..intervals).step_by(2) {
        // Simpson over [f_i, f_{i+2}], and its first half by the quadratic's integral.
        let (a, b, c) = (s[i], s[i + 1], s[i + 2]);
        e[i + 1] = e[i] + df * (5.0 * a + 8.0 * b - c) / 12.0;
        e[i + 2] = e[i] + df * (a + 4.0 * b + c) / 3.0;
    }
    (f, e)
}

/// The frequency at which the cumulative energy (f, e) of `density` reaches `target`:
/// linear between grid points, then Newton's method on E(x) = E(f_j) + ∫ S from the
/// grid point f_j below (Simpson's rule over [f_j, x], a sliver of the grid interval).
fn frequency_at(density: &impl Fn(f64) -> f64, f: &[f64], e: &[f64], target: f64) -> f64 {
    let i = e.partition_point(|&x| x < target).clamp(1, e.len() - 1);
    let (e0, e1) = (e[i - 1], e[i]);
    if e1 <= e0 {
        return f[i];
    }
    let (lo, hi) = (f[i - 1], f[i]);
    let mut x = lo + (hi - lo) * (target - e0) / (e1 - e0);
    for _ in 0..3 {
        let s = density(x);
        if s <= 0.0 {
            break;
        }
        let energy = e0 + (x - lo) * (density(lo) + 4.0 * density(0.5 * (lo + x)) + s) / 6.0;
        x = (x - (energy - target) / s).clamp(lo, hi);
    }
    x
}

/// A uniform number in [0, 1) from 53 random bits.
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

impl IrregularSea {
    /// The components of this sea, by increasing frequency: the explicit list, or the
    /// spectrum's discretisation with the sea's seed (module doc).
    pub fn components(&self) -> Vec<WaveComponent> {
        if let WaveSpectrum::Components(list) = &self.spectrum {
            let mut list = list.clone();
            list.sort_by(|a, b| b.period.total_cmp(&a.period));
            return list;
        }
        let density = |f: f64| self.spectrum.density(f).unwrap_or(0.0);
        let n = self.components.max(1);
        let (lo, hi) = self.frequency_range;
        let (f, e) = cumulative_energy(density, lo, hi, n * POINTS_PER_BAND);
        let total = *e.last().expect("a grid");
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let bands: Vec<(f64, f64)> = match self.discretisation {
            Discretisation::EqualEnergy => {
                let edges: Vec<f64> = (0..=n)
                    .map(|i| match i {
                        0 => lo,
                        i if i == n => hi,
                        i => frequency_at(&density, &f, &e, total * i as f64 / n as f64),
                    })
                    .collect();
                // Each band's energy-weighted mean frequency.
                edges
                    .windows(2)
                    .map(|w| {
                        let (fm, em) =
                            cumulative_energy(|x| x * density(x), w[0], w[1], POINTS_PER_BAND);
                        let (m1, m0) = (em[em.len() - 1], self.spectrum.band_energy(w[0], w[1]));
                        let centre = if m0 > 0.0 {
                            m1 / m0
                        } else {
                            0.5 * (fm[0] + fm[fm.len() - 1])
                        };
                        (centre, m0)
                    })
                    .collect()
            }
            Discretisation::Random => {
                let width = (hi - lo) / n as f64;
                (0..n)
                    .map(|i| {
                        let a = lo + width * i as f64;
                        let centre = a + width * uniform(&mut rng);
                        (centre, self.spectrum.band_energy(a, a + width))
                    })
                    .collect()
            }
        };
        bands
            .into_iter()
            .map(|(frequency, energy)| WaveComponent {
                amplitude: (2.0 * energy.max(0.0)).sqrt(),
                period: 1.0 / frequency,
                phase: std::f64::consts::TAU * uniform(&mut rng),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sea(
        spectrum: WaveSpectrum,
        discretisation: Discretisation,
        n: usize,
        seed: u64,
    ) -> IrregularSea {
        IrregularSea {
            spectrum,
            components: n,
            frequency_range: (0.05, 0.3),
            discretisation,
            seed,
        }
    }

    fn m0(density: impl Fn(f64) -> f64) -> f64 {
        let (_, e) = cumulative_energy(density, 1e-3, 5.0, 200_000);
        e[e.len() - 1]
    }

    #[test]
    fn spectra_integrate_to_the_significant_height() {
        // Over all frequencies m0 = H_s²/16 for PM exactly, and for JONSWAP within the
        // accuracy of DNV's normalisation A_γ = 1 − 0.287 ln γ: 4 √m0 within 1 % of H_s
        // for γ in [1, 7] (0.9 % at γ = 7).
        let pm = m0(|f| pierson_moskowitz(f, 6.0, 10.0));
        assert!((pm / 2.25 - 1.0).abs() < 1e-6, "{pm}");
        for gamma in [1.0, 2.0, 3.3, 5.0, 7.0] {
            let hs = 4.0 * m0(|f| jonswap(f, 6.0, 10.0, gamma)).sqrt();
            assert!((hs / 6.0 - 1.0).abs() < 0.01, "gamma {gamma}: {hs}");
        }
        // The peak is at f_p, and γ times the PM's there.
        let fp = 0.1;
        let (below, at, above) = (
            jonswap(fp * 0.99, 6.0, 10.0, 3.3),
            jonswap(fp, 6.0, 10.0, 3.3),
            jonswap(fp * 1.01, 6.0, 10.0, 3.3),
        );
        assert!(at > below && at > above);
        let ratio = at / pierson_moskowitz(fp, 6.0, 10.0);
        assert!(
            (ratio - 3.3 * (1.0 - 0.287 * 3.3_f64.ln())).abs() < 1e-12,
            "{ratio}"
        );
    }

    #[test]
    fn the_default_gamma_follows_dnv() {
        assert_eq!(default_gamma(6.0, 8.0), 5.0); // 8/√6 = 3.27
        assert_eq!(default_gamma(1.0, 6.0), 1.0); // 6
        let r = 10.0 / 6.0_f64.sqrt();
        assert!((default_gamma(6.0, 10.0) - (5.75 - 1.15 * r).exp()).abs() < 1e-12);
    }

    #[test]
    fn equal_energy_components_carry_equal_shares_of_the_range_s_energy() {
        let s = sea(
            WaveSpectrum::Jonswap {
                significant_height: 6.0,
                peak_period: 10.0,
                gamma: 3.3,
            },
            Discretisation::EqualEnergy,
            100,
            7,
        );
        let c = s.components();
        assert_eq!(c.len(), 100);
        let range = {
            let (_, e) = cumulative_energy(|f| jonswap(f, 6.0, 10.0, 3.3), 0.05, 0.3, 100_000);
            e[e.len() - 1]
        };
        let sum: f64 = c.iter().map(|k| 0.5 * k.amplitude * k.amplitude).sum();
        assert!((sum / range - 1.0).abs() < 1e-9, "{sum} vs {range}");
        for k in &c {
            // The band edges come from one quadrature, the band energies from another:
            // they agree to about 1e-8.
            assert!(
                (k.amplitude / c[0].amplitude - 1.0).abs() < 1e-6,
                "{} {}",
                k.amplitude,
                c[0].amplitude
            );
            assert!((0.05..0.3).contains(&(1.0 / k.period)));
            assert!((0.0..std::f64::consts::TAU).contains(&k.phase));
        }
        assert!(c.windows(2).all(|w| w[0].period > w[1].period));
    }

    #[test]
    fn random_frequencies_fall_in_their_bands_and_the_seed_fixes_the_sea() {
        let spec = WaveSpectrum::PiersonMoskowitz {
            significant_height: 4.0,
            peak_period: 9.0,
        };
        let a = sea(spec.clone(), Discretisation::Random, 50, 42).components();
        let b = sea(spec.clone(), Discretisation::Random, 50, 42).components();
        let c = sea(spec, Discretisation::Random, 50, 43).components();
        assert_eq!(a, b);
        assert_ne!(a, c);
        let width = 0.25 / 50.0;
        for (i, k) in a.iter().enumerate() {
            let lo = 0.05 + width * i as f64;
            let f = 1.0 / k.period;
            assert!(f >= lo * (1.0 - 1e-15) && f < lo + width, "{i}: {f}");
        }
    }

    #[test]
    fn a_table_is_linear_between_its_points() {
        let t = vec![(0.05, 0.0), (0.1, 4.0), (0.2, 0.0)];
        assert!((table_density(&t, 0.075) - 2.0).abs() < 1e-15);
        assert_eq!(table_density(&t, 0.1), 4.0);
        assert_eq!(table_density(&t, 0.25), 0.0);
        assert_eq!(table_density(&t, 0.01), 0.0);
        // m0 of the triangle: 0.5 · 0.15 · 4 = 0.3 m².
        let s = sea(WaveSpectrum::Table(t), Discretisation::EqualEnergy, 40, 1);
        let sum: f64 = s
            .components()
            .iter()
            .map(|k| 0.5 * k.amplitude * k.amplitude)
            .sum();
        assert!((sum - 0.3).abs() < 1e-9, "{sum}");
    }
}
