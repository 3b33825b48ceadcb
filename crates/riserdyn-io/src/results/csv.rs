//! `timeseries.csv`: the end tensions and pin reactions, one row per output time.
//!
//! A header row, then one row per sample in time order (the first is t = 0), with
//! the columns of [`COLUMNS`], SI units (s, N, m). Numbers are written in Rust's
//! shortest round-trip form (see [`format_f64`]), so every value reads back
//! bit-for-bit with any correctly rounding decimal parser (Python's `float`,
//! `numpy.loadtxt`, Rust's `str::parse`).

use std::fmt::Write as _;
use std::io::{self, Write};

use riserdyn::output::Sample;

use super::atomic::{with_path, AtomicFile};

/// File name of the time series in a results directory.
pub const FILE_NAME: &str = "timeseries.csv";

/// The header row, in column order: time (s), forces (N), then the wave elevation
/// (m) at `waves.elevation_x`.
pub const COLUMNS: [&str; 10] = [
    "time",
    "top_tension_effective",
    "bottom_tension_effective",
    "top_tension_wall",
    "bottom_tension_wall",
    "top_reaction_x",
    "top_reaction_y",
    "bottom_reaction_x",
    "bottom_reaction_y",
    "wave_elevation",
];

/// The unit of each column of [`COLUMNS`], SI (summary.json lists both as
/// `timeseries_columns`).
pub const UNITS: [&str; 10] = ["s", "N", "N", "N", "N", "N", "N", "N", "N", "m"];

/// A table of one row per element: the header `columns` (the first `element`), then
/// for element j its index and the j-th value of each of `values` (one per column after
/// the first, each as long as the elements), numbers as [`format_f64`] writes them.
pub fn element_table(columns: &[&str], values: &[Vec<f64>]) -> String {
    debug_assert_eq!(columns.len(), values.len() + 1);
    let mut text = columns.join(",") + "\n";
    let rows = values.first().map_or(0, Vec::len);
    for j in 0..rows {
        text += &j.to_string();
        for column in values {
            text.push(',');
            format_f64(&mut text, column[j]);
        }
        text.push('\n');
    }
    text
}

/// Appends `x` in the shortest form that parses back to the same `f64`: plain decimal
/// (as `{}` prints it) for 0 and 1e-5 <= |x| < 1e16, exponent form (as `{:e}`, e.g.
/// `1.5e-7`) outside that range, where `{}` would print long runs of zeros. Non-finite
/// values print as `NaN`, `inf`, `-inf`. The digits come from Ryū (the `ryu` crate),
/// whose layout is that of `{}` and `{:e}` but for a trailing `.0` on whole numbers,
/// dropped here; where two shortest forms exist it may pick the other last digit.
pub fn format_f64(out: &mut String, x: f64) {
    if !x.is_finite() {
        // `write!` into a String cannot fail.
        let _ = write!(out, "{x}");
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let s = buffer.format_finite(x);
    out.push_str(s.strip_suffix(".0").unwrap_or(s));
}

/// The values of one row, in the order of [`COLUMNS`] (the sample must have at least
/// one element).
pub fn row(s: &Sample<'_>) -> [f64; 10] {
    [
        s.time,
        s.top_tension_effective(),
        s.bottom_tension_effective(),
        s.top_tension_wall(),
        s.bottom_tension_wall(),
        s.top_reaction.x,
        s.top_reaction.y,
        s.bottom_reaction.x,
        s.bottom_reaction.y,
        s.wave_elevation,
    ]
}

/// Writes `timeseries.csv` row by row, atomically (see [`AtomicFile`]).
#[derive(Debug)]
pub struct TimeSeriesCsv {
    file: AtomicFile,
    line: String,
    rows: usize,
    failed: bool,
}

impl TimeSeriesCsv {
    /// Starts `file` (under its temporary name until [`finish`](Self::finish)) with the
    /// header row.
    pub fn create(mut file: AtomicFile) -> io::Result<Self> {
        let header = COLUMNS.join(",") + "\n";
        file.write_all(header.as_bytes())
            .map_err(|e| with_path(file.temp_path(), e))?;
        Ok(Self {
            file,
            line: String::with_capacity(256),
            rows: 0,
            failed: false,
        })
    }

    /// Appends one row. After an I/O error the writer refuses further writes and
    /// [`finish`](Self::finish), leaving only the partial file.
    pub fn write(&mut self, s: &Sample<'_>) -> io::Result<()> {
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed",
                self.file.temp_path().display()
            )));
        }
        if s.tension_effective.is_empty() || s.tension_wall.is_empty() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{}: sample at t = {} has no elements",
                    self.file.temp_path().display(),
                    s.time
                ),
            ));
        }
        let values = row(s);
        self.line.clear();
        for (i, v) in values.into_iter().enumerate() {
            if i > 0 {
                self.line.push(',');
            }
            format_f64(&mut self.line, v);
        }
        self.line.push('\n');
        if let Err(e) = self.file.write_all(self.line.as_bytes()) {
            self.failed = true;
            return Err(with_path(self.file.temp_path(), e));
        }
        self.rows += 1;
        Ok(())
    }

    /// Number of data rows written.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Flushes, fsyncs and renames the file to its final name.
    pub fn finish(self) -> io::Result<()> {
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed, file left incomplete",
                self.file.temp_path().display()
            )));
        }
        self.file.commit()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_csv_numbers_round_trip() {
        let xs = [
            0.0,
            -0.0,
            1.0,
            0.1,
            -2.5e6,
            1.0 / 3.0,
            1e-5,
            9.999999999999999e-6,
            1e16,
            123456789012345.67,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            f64::EPSILON,
        ];
        for x in xs {
            let mut s = String::new();
            format_f64(&mut s, x);
            let y: f64 = s.parse().unwrap();
            assert_eq!(x.to_bits(), y.to_bits(), "{x:e} -> {s}");
            assert!(s.len() <= 24, "{s}");
        }
        // The layout of core's `{}` / `{:e}` (the rule above), over values spread
        // across the whole range, whole numbers and the switch points included.
        let core = |x: f64| {
            if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&x.abs()) {
                format!("{x}")
            } else {
                format!("{x:e}")
            }
        };
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut samples: Vec<f64> = xs.to_vec();
        samples.extend([
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            1e15,
            9999999999999998.0,
            1e-4,
            12.0,
        ]);
        for _ in 0..200_000 {
            // xorshift64*: bit patterns of every exponent, and small whole numbers.
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let bits = state.wrapping_mul(0x2545_f491_4f6c_dd1d);
            samples.push(f64::from_bits(bits));
            samples.push((bits % 100_000) as f64 - 50_000.0);
            samples.push(f64::from_bits(bits >> 12 | 0x3f00_0000_0000_0000));
        }
        for x in samples {
            let mut s = String::new();
            format_f64(&mut s, x);
            let c = core(x);
            // Same value and layout, as short; the last digit may differ where two
            // shortest forms exist (Ryū and core break that tie differently).
            let y: f64 = s.parse().unwrap();
            assert!(
                x.to_bits() == y.to_bits() || x.is_nan() && y.is_nan(),
                "{x:e} -> {s}"
            );
            assert_eq!(s.contains('e'), c.contains('e'), "{s} against {c}");
            assert_eq!(s.contains('.'), c.contains('.'), "{s} against {c}");
            assert!(s.len() <= c.len(), "{s} against {c}");
        }
        let mut s = String::new();
        format_f64(&mut s, 1e-7);
        assert_eq!(s, "1e-7");
        s.clear();
        format_f64(&mut s, 1500.25);
        assert_eq!(s, "1500.25");
    }
}
