//! [`Recording`]: one row per tick, every recorded signal a column; CSV out.
//!
//! CSV format (shared with the Python master): a header line of column names,
//! `time,tick,controller.tau[0],...,plant.q[0],...`, then one line per tick with
//! every float written with Rust's shortest round-trip formatting (`{}`), so a
//! CSV read back gives the identical f64.
//!
//! One file each: the sinks' trait with the columns a sink reads
//! ([`RowSink::wants`], [`ColumnKind`]) and [`Tee`] (here), the in-memory
//! [`Recording`] and its CSV reader (`recording.rs`), the streaming [`CsvSink`]
//! and its writer thread (`csv_sink.rs`), the CSV text of a row (`csv_text.rs`),
//! `grasp-runner run`'s file with its `.partial` name and signal handling
//! ([`RunCsv`], `run_csv.rs`), and the checks of output paths before a run
//! (`output_paths.rs`).

mod csv_sink;
mod csv_text;
mod output_paths;
mod recording;
mod run_csv;

use crate::error::Result;

pub use csv_sink::{CSV_BLOCK_ROWS, CSV_BLOCKS_IN_FLIGHT, CsvSink};
pub use output_paths::{check_output_dir, create_output_file};
pub use recording::{MAX_PREALLOCATED_ROWS, Recording};
pub use run_csv::RunCsv;

/// What a recorded column holds, as far as a sink that reads only some columns
/// cares ([`RowSink::wants`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// A real number (Float64, Float32): it may be NaN or infinite.
    Real,
    /// An integer, a Boolean (0 or 1) or an enumeration: finite by construction.
    Integer,
}

/// Where the master puts its rows, one per tick: in memory ([`Recording`]),
/// streamed to a CSV file ([`CsvSink`]), folded into a summary, or several of
/// these at once ([`Tee`]). A streaming sink keeps memory constant whatever the
/// run length.
pub trait RowSink {
    /// The column names, once, before the first row.
    fn begin(&mut self, columns: &[String]) -> Result<()>;
    /// One row, `row.len()` = the number of columns.
    fn push(&mut self, row: &[f64]) -> Result<()>;
    /// Whether the sink reads the column `name` (of `kind`) at all. The loop may
    /// leave out of the rows the columns no sink wants (and the FMUs' reads of
    /// them), at the granularity of a variable: a sink still gets, and must
    /// accept, columns it does not want. Default: every column (a file, a
    /// recording).
    fn wants(&self, _name: &str, _kind: ColumnKind) -> bool {
        true
    }
    /// After the last row (also after a failed run: what came out is kept).
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Two sinks fed the same rows.
pub struct Tee<'a>(pub &'a mut dyn RowSink, pub &'a mut dyn RowSink);

impl RowSink for Tee<'_> {
    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.0.begin(columns)?;
        self.1.begin(columns)
    }
    fn push(&mut self, row: &[f64]) -> Result<()> {
        self.0.push(row)?;
        self.1.push(row)
    }
    fn wants(&self, name: &str, kind: ColumnKind) -> bool {
        self.0.wants(name, kind) || self.1.wants(name, kind)
    }
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}
