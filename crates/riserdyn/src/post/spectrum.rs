//! Spectra of uniformly sampled series: the one-sided amplitude spectrum, Welch's power
//! spectral density, and peak picking.

use realfft::RealFftPlanner;

/// A spectrum: frequencies (Hz) and values (unit depends on the estimate).
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Frequencies, Hz, from 0 to the Nyquist frequency.
    pub frequency: Vec<f64>,
    /// Values at each frequency.
    pub value: Vec<f64>,
}

/// Amplitude of the sinusoid at frequency `f` (Hz) in `x` sampled at times `t` (s):
/// 2 |Σ w_k (x_k − x̄) e^{−2πi f t_k}| / Σ w_k with the Hann window w (Harris, *Proc.
/// IEEE* 66, 1978): exact for a sinusoid at `f`, whatever the record's length, and
/// leaking little from lines more than two bins (2 / T) away. Zero for fewer than two
/// samples.
pub fn line_amplitude(t: &[f64], x: &[f64], f: f64) -> f64 {
    let n = x.len().min(t.len());
    if n < 2 {
        return 0.0;
    }
    let mean = x[..n].iter().sum::<f64>() / n as f64;
    let (mut re, mut im, mut sum) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / (n - 1) as f64).cos();
        let (s, c) = (2.0 * std::f64::consts::PI * f * t[k]).sin_cos();
        re += w * (x[k] - mean) * c;
        im -= w * (x[k] - mean) * s;
        sum += w;
    }
    2.0 * re.hypot(im) / sum
}

/// One-sided amplitude spectrum of `x` sampled every `dt` s, mean removed: a sinusoid of
/// amplitude A at a frequency on the grid k / (N dt) gives the value A (same unit as x).
/// Values are 2 |X_k| / N (|X_0| / N and |X_{N/2}| / N at the ends), X the DFT.
pub fn amplitude_spectrum(x: &[f64], dt: f64) -> Spectrum {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut input: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut output = fft.make_output_vec();
    fft.process(&mut input, &mut output)
        .expect("buffer sizes from the plan");
    let value = output
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let one_sided = if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
                1.0
            } else {
                2.0
            };
            one_sided * c.norm() / n as f64
        })
        .collect();
    Spectrum {
        frequency: frequencies(output.len(), n, dt),
        value,
    }
}

fn frequencies(bins: usize, n: usize, dt: f64) -> Vec<f64> {
    (0..bins).map(|k| k as f64 / (n as f64 * dt)).collect()
}

/// Welch's estimate of the one-sided power spectral density of `x` sampled every `dt` s
/// (Welch 1967): segments of `segment` samples overlapping by half, each detrended by its
/// mean and multiplied by a periodic Hann window, periodograms averaged; the density is
/// scaled so that its integral over frequency is the variance (unit²/Hz), as
/// `scipy.signal.welch(x, fs, nperseg=segment)` with its defaults.
pub fn welch_psd(x: &[f64], dt: f64, segment: usize) -> Spectrum {
    assert!(
        segment >= 2 && segment <= x.len(),
        "segment of 2..=len samples"
    );
    let step = segment / 2;
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(segment);
    let mut input = fft.make_input_vec();
    let mut output = fft.make_output_vec();
    let mut psd = vec![0.0; output.len()];
    let mut count = 0;
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for (i, v) in seg.iter().enumerate() {
            input[i] = (v - mean) * window[i];
        }
        fft.process(&mut input, &mut output)
            .expect("buffer sizes from the plan");
        for (p, c) in psd.iter_mut().zip(&output) {
            *p += c.norm_sqr();
        }
        count += 1;
        start += step;
    }
    let scale = dt / (power * count as f64);
    let last = psd.len() - 1;
    for (k, p) in psd.iter_mut().enumerate() {
        let one_sided = if k == 0 || (segment.is_multiple_of(2) && k == last) {
            1.0
        } else {
            2.0
        };
        *p *= one_sided * scale;
    }
    Spectrum {
        frequency: frequencies(psd.len(), segment, dt),
        value: psd,
    }
}

/// A local maximum of a spectrum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Frequency, Hz.
    pub frequency: f64,
    /// Value there.
    pub value: f64,
}

/// The `count` largest local maxima of `s` above `min_frequency` (Hz), largest first, each
/// more than `separation` (Hz) from every larger one kept.
pub fn peaks(s: &Spectrum, count: usize, min_frequency: f64, separation: f64) -> Vec<Peak> {
    let v = &s.value;
    let mut candidates: Vec<Peak> = (1..v.len().saturating_sub(1))
        .filter(|&k| s.frequency[k] >= min_frequency && v[k] > v[k - 1] && v[k] >= v[k + 1])
        .map(|k| Peak {
            frequency: s.frequency[k],
            value: v[k],
        })
        .collect();
    candidates.sort_by(|a, b| b.value.total_cmp(&a.value));
    let mut kept: Vec<Peak> = Vec::new();
    for p in candidates {
        if kept.len() == count {
            break;
        }
        if kept
            .iter()
            .all(|q| (q.frequency - p.frequency).abs() > separation)
        {
            kept.push(p);
        }
    }
    kept
}

/// The value of `s` at the grid frequency nearest `f` (Hz).
pub fn value_near(s: &Spectrum, f: f64) -> f64 {
    let df = s.frequency.get(1).copied().unwrap_or(1.0);
    let k = ((f / df).round() as usize).min(s.value.len() - 1);
    s.value[k]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_amplitude_of_a_sinusoid_off_the_grid_beside_another() {
        // 2.3 sin(2π 0.7731 t + 0.4) and 5 sin(2π 0.1 t), 300 s at 0.1 s.
        let t: Vec<f64> = (0..3000).map(|k| k as f64 * 0.1).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|t| {
                let w = 2.0 * std::f64::consts::PI;
                2.3 * (w * 0.7731 * t + 0.4).sin() + 5.0 * (w * 0.1 * t).sin() + 7.0
            })
            .collect();
        let a = line_amplitude(&t, &x, 0.7731);
        assert!((a / 2.3 - 1.0).abs() < 2e-3, "{a}");
        let b = line_amplitude(&t, &x, 0.1);
        assert!((b / 5.0 - 1.0).abs() < 2e-3, "{b}");
        // Far from both lines: next to nothing.
        assert!(line_amplitude(&t, &x, 0.45) < 1e-3 * 2.3);
    }

    fn sines(n: usize, dt: f64) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                10.0 + 3.0 * (2.0 * std::f64::consts::PI * 0.1 * t).sin()
                    + 0.5 * (2.0 * std::f64::consts::PI * 1.25 * t + 0.3).cos()
            })
            .collect()
    }

    #[test]
    fn amplitude_spectrum_recovers_frequencies_and_amplitudes() {
        // 400 s at 0.1 s: 0.1 Hz and 1.25 Hz are on the grid (df = 0.0025 Hz).
        let s = amplitude_spectrum(&sines(4000, 0.1), 0.1);
        let p = peaks(&s, 2, 0.01, 0.01);
        assert!(
            (p[0].frequency - 0.1).abs() < 1e-12 && (p[0].value - 3.0).abs() < 1e-9,
            "{p:?}"
        );
        assert!(
            (p[1].frequency - 1.25).abs() < 1e-12 && (p[1].value - 0.5).abs() < 1e-9,
            "{p:?}"
        );
        assert!(s.value[0].abs() < 1e-9, "mean removed");
        assert!((value_near(&s, 0.1) - 3.0).abs() < 1e-9);
        assert!((s.frequency.last().unwrap() - 5.0).abs() < 1e-12, "Nyquist");
    }

    #[test]
    fn welch_density_integrates_to_the_variance() {
        // Variance of the two sines: 3²/2 + 0.5²/2 = 4.625.
        let x = sines(4000, 0.1);
        let s = welch_psd(&x, 0.1, 1000);
        let df = s.frequency[1];
        let variance: f64 = s.value.iter().sum::<f64>() * df;
        assert!((variance - 4.625).abs() < 0.01 * 4.625, "{variance}");
        let p = peaks(&s, 2, 0.01, 0.05);
        assert!(
            (p[0].frequency - 0.1).abs() < 1e-9 && (p[1].frequency - 1.25).abs() < 1e-9,
            "{p:?}"
        );
    }
}
