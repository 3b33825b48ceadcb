//! `fields.nc`: the riser's state along its length at every output time, NetCDF.
//!
//! # Layout
//!
//! A NetCDF-3 file, 64-bit offset flavour (CDF-2, which xarray's `scipy` and
//! `netcdf4` engines, MATLAB's `ncread` and the netCDF-C tools all read), written
//! with the pure-Rust crate `netcdf3`:
//!
//! - dimensions `time` (unlimited, the record dimension), `node` (N + 1), `element` (N);
//! - `time(time)` s; `arc_length_node(node)` m, the unstretched arc length from the
//!   lower pin; `arc_length_element(element)` m, the element midpoints;
//! - `x`, `y`, `bending_moment` over `(time, node)`; `tension_effective`,
//!   `tension_wall`, and when the riser carries contents ([`ResultsLayout::contents`])
//!   `internal_pressure`, `contents_density`, `contents_velocity`, over
//!   `(time, element)`, each with `units`, `long_name` and a CF `coordinates`
//!   attribute naming its arc-length variable;
//! - global attributes `title`, `case_name`, `source`, `Conventions` (CF-1.8), `comment`
//!   and `planned_records` (the number of outputs the run was set up for).
//!
//! All variables are `f64` (`NC_DOUBLE`).
//!
//! # Streaming
//!
//! Every [`write`](FieldsNetcdf::write) appends one record (one output time) and
//! nothing of it stays in memory; a run that stops early and still calls
//! [`finish`](FieldsNetcdf::finish) leaves a valid file holding exactly the records
//! that were computed (no fill values). Until `finish` the file has its temporary
//! name (see [`AtomicFile`]), and its header's record count is brought up to date
//! every two seconds of writing, so a killed run's partial file opens with what it
//! holds but the last seconds.
//!
//! How, given `netcdf3` 0.6: its `FileWriter` writes the header (dimensions,
//! attributes, variable table with their offsets) and the fixed-size variables,
//! with the record dimension declared with 0 records. Records are then appended by
//! this module, not by `FileWriter::write_record_f64`: that call is O(records
//! written so far) (it merges a `BTreeSet` of written record indices per call), which
//! made a 3-hour run of 108,000 records take 570 s instead of about a second. The
//! record layout is the simple part of the format (record `i` is the concatenation,
//! in definition order, of every record variable's slice at time `i`, big-endian,
//! starting where the fixed-size data ends, `record_size` bytes each); it starts
//! exactly where `netcdf3`'s writer left the stream after the last fixed-size
//! variable, checked against `netcdf3`'s own `record_size()`. `netcdf3` cannot
//! rewrite a file, so this module sets the header's `numrecs` (4 bytes at offset
//! 4, per the NetCDF classic format specification) to the number of records written,
//! every two seconds and on `finish`.
//!
//! Memory: the 64 KiB write buffer and one record, whatever the run's length.

use std::cell::RefCell;
use std::io::{self, Seek, SeekFrom, Write};
use std::path::Path;
use std::rc::Rc;
use std::time::{Duration, Instant};

use netcdf3::{DataSet, FileWriter, Version, WriteError};
use riserdyn::output::Sample;

use super::atomic::{with_path, AtomicFile};
use super::ResultsLayout;

/// File name of the fields in a results directory.
pub const FILE_NAME: &str = "fields.nc";

/// Byte offset of `numrecs` in a NetCDF classic / 64-bit offset file.
const NUMRECS_OFFSET: u64 = 4;

/// The largest `numrecs` of CDF-2 (a non-negative 32-bit integer).
pub const MAX_RECORDS: usize = i32::MAX as usize;

/// Wall time between updates of the header's record count while records are written,
/// so that a run killed outright (`kill -9`, a power cut) leaves a partial file that
/// opens with all but the last seconds' records.
const COUNT_INTERVAL: Duration = Duration::from_secs(2);

/// Which fixed dimension a record variable runs along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Along {
    /// `node`, N + 1 values.
    Node,
    /// `element`, N values.
    Element,
}

/// The record variables besides `time`, in file (and writing) order:
/// name, dimension, units, long name. The last [`CONTENTS_FIELDS`] are the contents'.
pub const FIELDS: [(&str, Along, &str, &str); 8] = [
    ("x", Along::Node, "m", "horizontal position of the node"),
    (
        "y",
        Along::Node,
        "m",
        "vertical position of the node (positive up)",
    ),
    (
        "tension_effective",
        Along::Element,
        "N",
        "effective tension of the element",
    ),
    (
        "tension_wall",
        Along::Element,
        "N",
        "wall tension of the element",
    ),
    (
        "bending_moment",
        Along::Node,
        "N m",
        "bending moment at the node",
    ),
    (
        "internal_pressure",
        Along::Element,
        "Pa",
        "internal pressure of the contents of the element",
    ),
    (
        "contents_density",
        Along::Element,
        "kg/m3",
        "density of the contents of the element",
    ),
    (
        "contents_velocity",
        Along::Element,
        "m/s",
        "velocity of the contents along the element",
    ),
];

/// How many of [`FIELDS`], at its end, describe the contents: identically zero for an
/// empty riser, and then left out.
const CONTENTS_FIELDS: usize = 3;

/// The record variables of a file of `layout`.
pub fn fields(
    layout: &ResultsLayout,
) -> &'static [(&'static str, Along, &'static str, &'static str)] {
    let skipped = if layout.contents { 0 } else { CONTENTS_FIELDS };
    &FIELDS[..FIELDS.len() - skipped]
}

/// Calls `f` with each value of the record variable `name` (one of [`FIELDS`]) of
/// sample `s`, along its dimension.
pub fn field_values(name: &str, s: &Sample<'_>, mut f: impl FnMut(f64)) {
    let mut each = |v: &[f64]| v.iter().for_each(|x| f(*x));
    match name {
        "x" => s.positions.iter().for_each(|p| f(p.x)),
        "y" => s.positions.iter().for_each(|p| f(p.y)),
        "tension_effective" => each(s.tension_effective),
        "tension_wall" => each(s.tension_wall),
        "bending_moment" => each(s.bending_moment),
        "internal_pressure" => each(s.internal_pressure),
        "contents_density" => each(s.contents_density),
        "contents_velocity" => each(s.contents_velocity),
        _ => unreachable!("every field is listed"),
    }
}

/// State shared by the `netcdf3` writer and [`FieldsNetcdf::create`].
struct Shared {
    file: AtomicFile,
    /// The last I/O error, kept whole (`netcdf3` keeps only its kind).
    error: Option<io::Error>,
}

/// The stream handed to `netcdf3` (which wants a `Box<dyn SeekWrite>` and never
/// gives it back): one clone goes into its `FileWriter`, the other gets the file
/// back once the writer is dropped.
#[derive(Clone)]
struct SharedFile(Rc<RefCell<Shared>>);

impl SharedFile {
    fn keep<T>(&self, r: io::Result<T>) -> io::Result<T> {
        r.map_err(|e| {
            let copy = io::Error::new(e.kind(), e.to_string());
            self.0.borrow_mut().error = Some(e);
            copy
        })
    }

    /// A `netcdf3` error as an I/O error naming the file; the I/O error itself if
    /// there was one.
    fn error(&self, path: &Path, e: WriteError) -> io::Error {
        let kept = self.0.borrow_mut().error.take();
        match (e, kept) {
            (WriteError::IOErrorKind(_), Some(io)) => with_path(path, io),
            (WriteError::IOErrorKind(kind), None) => {
                io::Error::new(kind, format!("{}: NetCDF write failed", path.display()))
            }
            (e, _) => io::Error::other(format!("{}: NetCDF write failed: {e:?}", path.display())),
        }
    }
}

impl Write for SharedFile {
    /// Writes the whole buffer (`netcdf3` writes its header with `write` and does not
    /// retry short writes).
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let r = self.0.borrow_mut().file.write_all(buf);
        self.keep(r).map(|()| buf.len())
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        let r = self.0.borrow_mut().file.write_all(buf);
        self.keep(r)
    }

    fn flush(&mut self) -> io::Result<()> {
        let r = self.0.borrow_mut().file.flush();
        self.keep(r)
    }
}

impl Seek for SharedFile {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        let r = self.0.borrow_mut().file.seek(pos);
        self.keep(r)
    }
}

/// Builds the definition (dimensions, variables, attributes) of `fields.nc`, with
/// `records` records (0 for writing; tests build a reference file with more).
pub(super) fn define(
    layout: &ResultsLayout,
    nodes: usize,
    records: usize,
) -> Result<DataSet, netcdf3::InvalidDataSet> {
    fn var(
        ds: &mut DataSet,
        name: &str,
        dims: &[&str],
        units: &str,
        long_name: &str,
    ) -> Result<(), netcdf3::InvalidDataSet> {
        ds.add_var_f64(name, dims)?;
        ds.add_var_attr_string(name, "units", units)?;
        ds.add_var_attr_string(name, "long_name", long_name)
    }

    let mut ds = DataSet::new();
    ds.set_unlimited_dim("time", records)?;
    ds.add_fixed_dim("node", nodes)?;
    ds.add_fixed_dim("element", nodes - 1)?;

    ds.add_global_attr_string("title", format!("riserdyn results: {}", layout.case_name))?;
    ds.add_global_attr_string("case_name", &layout.case_name)?;
    ds.add_global_attr_string("source", format!("riserdyn {}", env!("CARGO_PKG_VERSION")))?;
    ds.add_global_attr_string("Conventions", "CF-1.8")?;
    ds.add_global_attr_string(
        "comment",
        "2-D lumped-mass riser; node 0 is the lower pin, node N the upper one; \
         element quantities are at the element midpoints; SI units",
    )?;
    ds.add_global_attr_i32(
        "planned_records",
        vec![i32::try_from(layout.planned_records).unwrap_or(i32::MAX)],
    )?;

    // `time` first: its records lead each record of the file.
    var(&mut ds, "time", &["time"], "s", "simulated time")?;
    var(
        &mut ds,
        "arc_length_node",
        &["node"],
        "m",
        "unstretched arc length of the node from the lower pin",
    )?;
    var(
        &mut ds,
        "arc_length_element",
        &["element"],
        "m",
        "unstretched arc length of the element midpoint from the lower pin",
    )?;
    if layout.fatigue {
        for &(name, units, long_name) in &FATIGUE_FIELDS {
            var(&mut ds, name, &["element"], units, long_name)?;
            ds.add_var_attr_string(name, "coordinates", "arc_length_element")?;
        }
    }
    for &(name, along, units, long_name) in fields(layout) {
        let (dim, coord) = match along {
            Along::Node => ("node", "arc_length_node"),
            Along::Element => ("element", "arc_length_element"),
        };
        var(&mut ds, name, &["time", dim], units, long_name)?;
        ds.add_var_attr_string(name, "coordinates", coord)?;
    }
    Ok(ds)
}

/// The fixed variables of a run that counts fatigue (`[fatigue]`), per element: the
/// damage over the counted window at the two fibres and the life it implies, written
/// when the run ends (NaN until then; [`FieldsNetcdf::set_fatigue`]).
pub const FATIGUE_FIELDS: [(&str, &str, &str); 3] = [
    (
        "fatigue_damage_plus",
        "1",
        "fatigue damage over the counted window at the fibre on the side of the positive moment",
    ),
    (
        "fatigue_damage_minus",
        "1",
        "fatigue damage over the counted window at the opposite fibre",
    ),
    (
        "fatigue_life",
        "year",
        "fatigue life: the counted window over DFF times the larger damage",
    ),
];

/// Streams `fields.nc`, one record per output time, atomically (see the module doc).
#[derive(Debug)]
pub struct FieldsNetcdf {
    file: AtomicFile,
    nodes: usize,
    /// The record variables written.
    fields: &'static [(&'static str, Along, &'static str, &'static str)],
    /// Bytes per record.
    record_size: usize,
    records: usize,
    failed: bool,
    /// One record, big-endian, reused.
    buf: Vec<u8>,
    /// Byte offset of the first of [`FATIGUE_FIELDS`] (with fatigue), and their values
    /// once given.
    fatigue_offset: Option<u64>,
    fatigue: Option<Vec<f64>>,
    /// When the header's record count was last brought up to date.
    counted_at: Instant,
    /// Wall time between those updates ([`COUNT_INTERVAL`]; tests shorten it).
    pub(super) count_interval: Duration,
}

impl FieldsNetcdf {
    /// Starts `file` (under its temporary name until [`finish`](Self::finish)): header
    /// and arc lengths, by `netcdf3`. Needs at least two node arc lengths.
    pub fn create(file: AtomicFile, layout: &ResultsLayout) -> io::Result<Self> {
        let path = file.temp_path().to_path_buf();
        let nodes = layout.arc_length_node.len();
        if nodes < 2 {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{}: a riser needs at least 2 nodes, the layout has {nodes}",
                    path.display()
                ),
            ));
        }
        let ds = define(layout, nodes, 0).map_err(|e| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{}: invalid NetCDF definition: {e:?}", path.display()),
            )
        })?;

        let temp_path = path;
        let out = SharedFile(Rc::new(RefCell::new(Shared { file, error: None })));

        let s = &layout.arc_length_node;
        let mid = layout.arc_length_element();
        let header_end = {
            let mut w =
                FileWriter::open_seek_write(&temp_path.to_string_lossy(), Box::new(out.clone()))
                    .map_err(|e| out.error(&temp_path, e))?;
            w.set_def(&ds, Version::Offset64Bit, 0)
                .map_err(|e| out.error(&temp_path, e))?;
            let header_end = out
                .0
                .borrow_mut()
                .file
                .stream_position()
                .map_err(|e| with_path(&temp_path, e))?;
            // In definition order, so the stream ends where the records begin.
            w.write_var_f64("arc_length_node", s)
                .map_err(|e| out.error(&temp_path, e))?;
            w.write_var_f64("arc_length_element", &mid)
                .map_err(|e| out.error(&temp_path, e))?;
            if layout.fatigue {
                for &(name, _, _) in &FATIGUE_FIELDS {
                    w.write_var_f64(name, &vec![f64::NAN; mid.len()])
                        .map_err(|e| out.error(&temp_path, e))?;
                }
            }
            // Dropped, never closed: `close` only fills unwritten records, of which
            // there are none (0 declared).
            header_end
        };
        let mut file = Rc::try_unwrap(out.0)
            .map_err(|_| io::Error::other("netcdf3 writer still holds the file"))?
            .into_inner()
            .file;

        // Records start where netcdf3 stopped writing; check that this is the end
        // of the header and fixed-size data as netcdf3 lays them out, and that a
        // record is what netcdf3 says it is.
        let records_begin = file
            .stream_position()
            .map_err(|e| with_path(&temp_path, e))?;
        let fixed: usize = ds
            .get_vars()
            .iter()
            .filter(|v| !v.is_record_var())
            .map(|v| v.chunk_size())
            .sum();
        let elements = nodes - 1;
        let values: usize = fields(layout)
            .iter()
            .map(|&(_, along, _, _)| match along {
                Along::Node => nodes,
                Along::Element => elements,
            })
            .sum();
        let record_size = 8 * (1 + values);
        if records_begin != header_end + fixed as u64 || ds.record_size() != Some(record_size) {
            return Err(io::Error::other(format!(
                "{}: unexpected netcdf3 layout (records at {records_begin}, header {header_end} \
                 + fixed {fixed}; record size {:?}, expected {record_size})",
                temp_path.display(),
                ds.record_size()
            )));
        }
        file.flush().map_err(|e| with_path(&temp_path, e))?;
        // The fatigue variables follow the two arc lengths in the fixed-size data.
        let fatigue_offset = layout
            .fatigue
            .then(|| header_end + 8 * (nodes + nodes - 1) as u64);

        Ok(Self {
            file,
            nodes,
            fields: fields(layout),
            record_size,
            records: 0,
            failed: false,
            buf: Vec::with_capacity(record_size),
            fatigue_offset,
            fatigue: None,
            counted_at: Instant::now(),
            count_interval: COUNT_INTERVAL,
        })
    }

    /// Appends one record. After an I/O error the writer refuses further writes and
    /// [`finish`](Self::finish), leaving only the partial file.
    pub fn write(&mut self, s: &Sample<'_>) -> io::Result<()> {
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed",
                self.file.temp_path().display()
            )));
        }
        check_sample(self.file.temp_path(), s, self.nodes)?;
        if self.records >= MAX_RECORDS {
            return Err(io::Error::other(format!(
                "{}: more than {MAX_RECORDS} records",
                self.file.temp_path().display()
            )));
        }
        let b = &mut self.buf;
        b.clear();
        let mut put = |v: &[f64]| v.iter().for_each(|x| b.extend_from_slice(&x.to_be_bytes()));
        put(&[s.time]);
        for &(name, _, _, _) in self.fields {
            field_values(name, s, |x| put(&[x]));
        }
        debug_assert_eq!(self.buf.len(), self.record_size);
        if let Err(e) = self.file.write_all(&self.buf) {
            self.failed = true;
            return Err(with_path(self.file.temp_path(), e));
        }
        self.records += 1;
        if self.counted_at.elapsed() >= self.count_interval {
            if let Err(e) = self.set_record_count() {
                self.failed = true;
                return Err(with_path(self.file.temp_path(), e));
            }
            self.counted_at = Instant::now();
        }
        Ok(())
    }

    /// Writes the number of records written into the header, after the records
    /// themselves: the seek to the header flushes the buffered records to the
    /// operating system first, so the count never exceeds what the file holds.
    fn set_record_count(&mut self) -> io::Result<()> {
        let numrecs = u32::try_from(self.records).expect("records <= MAX_RECORDS");
        let end = self.file.stream_position()?;
        self.file.seek(SeekFrom::Start(NUMRECS_OFFSET))?;
        self.file.write_all(&numrecs.to_be_bytes())?;
        self.file.seek(SeekFrom::Start(end))?;
        Ok(())
    }

    /// Number of records written.
    pub fn records(&self) -> usize {
        self.records
    }

    /// Gives the values of [`FATIGUE_FIELDS`] (each one per element, in that order),
    /// written by [`finish`](Self::finish); ignored by a file laid out without fatigue.
    pub fn set_fatigue(&mut self, plus: &[f64], minus: &[f64], life: &[f64]) {
        let elements = self.nodes - 1;
        if [plus, minus, life].iter().all(|v| v.len() == elements) {
            self.fatigue = Some([plus, minus, life].concat());
        }
    }

    /// Writes the fatigue variables at their place in the fixed-size data.
    fn write_fatigue(&mut self) -> io::Result<()> {
        let (Some(offset), Some(values)) = (self.fatigue_offset, &self.fatigue) else {
            return Ok(());
        };
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_be_bytes()).collect();
        let end = self.file.stream_position()?;
        self.file.seek(SeekFrom::Start(offset))?;
        self.file.write_all(&bytes)?;
        self.file.seek(SeekFrom::Start(end))?;
        Ok(())
    }

    /// Sets the record count in the header, flushes, fsyncs and renames the file to
    /// its final name.
    pub fn finish(mut self) -> io::Result<()> {
        let temp_path = self.file.temp_path().to_path_buf();
        if self.failed {
            return Err(io::Error::other(format!(
                "{}: an earlier write failed, file left incomplete",
                temp_path.display()
            )));
        }
        self.write_fatigue().map_err(|e| with_path(&temp_path, e))?;
        self.set_record_count()
            .map_err(|e| with_path(&temp_path, e))?;
        self.file.commit()
    }
}

/// Checks the array lengths of a sample against N + 1 nodes.
pub(crate) fn check_sample(path: &Path, s: &Sample<'_>, nodes: usize) -> io::Result<()> {
    let elements = nodes - 1;
    let lens = [
        ("positions", s.positions.len(), nodes),
        ("bending_moment", s.bending_moment.len(), nodes),
        ("tension_effective", s.tension_effective.len(), elements),
        ("tension_wall", s.tension_wall.len(), elements),
        ("internal_pressure", s.internal_pressure.len(), elements),
        ("contents_density", s.contents_density.len(), elements),
        ("contents_velocity", s.contents_velocity.len(), elements),
    ];
    for (name, got, want) in lens {
        if got != want {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{}: sample at t = {} has {got} values of {name}, expected {want}",
                    path.display(),
                    s.time
                ),
            ));
        }
    }
    Ok(())
}
