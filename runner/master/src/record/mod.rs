//! [`Recording`]: one row per tick, every recorded signal a column; CSV out.
//!
//! CSV format (shared with the Python master): a header line of column names,
//! `time,tick,controller.tau[0],...,plant.q[0],...`, then one line per tick with
//! every float written with Rust's shortest round-trip formatting (`{}`), so a
//! CSV read back gives the identical f64.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Result, RunnerError};

/// Where the master puts its rows, one per tick: in memory ([`Recording`]),
/// streamed to a CSV file ([`CsvSink`]), folded into a summary, or several of
/// these at once ([`Tee`]). A streaming sink keeps memory constant whatever the
/// run length.
pub trait RowSink {
    /// The column names, once, before the first row.
    fn begin(&mut self, columns: &[String]) -> Result<()>;
    /// One row, `row.len()` = the number of columns.
    fn push(&mut self, row: &[f64]) -> Result<()>;
    /// After the last row (also after a failed run: what came out is kept).
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Rows preallocated by an in-memory recording at most (it grows past this as
/// rows come; a long run should stream instead).
pub const MAX_PREALLOCATED_ROWS: usize = 100_000;

impl RowSink for Recording {
    fn begin(&mut self, columns: &[String]) -> Result<()> {
        if self.columns.is_empty() {
            self.columns = columns.to_vec();
        } else if self.columns != columns {
            return Err(RunnerError::Config(
                "recording: columns differ from the run's".into(),
            ));
        }
        Ok(())
    }
    fn push(&mut self, row: &[f64]) -> Result<()> {
        self.push_row(row)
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
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}

/// Streams rows to a CSV file (the format of [`Recording::write_csv`]) as they
/// come: memory does not grow with the run. [`CsvSink::create`] opens (and so
/// checks) the path before the run starts.
///
/// The text is formatted and written on a thread of its own, in blocks of
/// [`CSV_BLOCK_ROWS`] rows handed over through a channel of [`CSV_BLOCKS_IN_FLIGHT`]:
/// on a machine with a free core the CSV costs the run almost nothing (a 15 s paper
/// run writes 8.8 MB, about 30 ms of formatting and writing). The bytes are the same
/// as written in the loop. A write error ends the thread; the next block handed over
/// or [`RowSink::finish`] returns it, naming the file.
pub struct CsvSink {
    path: PathBuf,
    n_columns: usize,
    /// Rows not yet handed to the writer thread (row-major).
    block: Vec<f64>,
    /// Rows in `block` (a row of no columns is an empty line).
    block_rows: usize,
    tx: Option<std::sync::mpsc::SyncSender<CsvBlock>>,
    writer: Option<std::thread::JoinHandle<std::io::Result<()>>>,
    /// Why the writer thread stopped, once it has (returned by every later call).
    failed: Option<String>,
}

/// Rows per block handed to the writer thread.
pub const CSV_BLOCK_ROWS: usize = 64;
/// Blocks queued for the writer thread at most (memory bound: about
/// `CSV_BLOCK_ROWS × CSV_BLOCKS_IN_FLIGHT × columns × 8` bytes).
pub const CSV_BLOCKS_IN_FLIGHT: usize = 8;

enum CsvBlock {
    Header(String),
    Rows {
        values: Vec<f64>,
        rows: usize,
        n_columns: usize,
    },
}

impl CsvSink {
    /// Creates the parent directory and the file (an error names the path).
    pub fn create(path: &Path) -> Result<Self> {
        let f = create_output_file(path)?;
        let (tx, rx) = std::sync::mpsc::sync_channel::<CsvBlock>(CSV_BLOCKS_IN_FLIGHT);
        let writer = std::thread::Builder::new()
            .name("csv-writer".into())
            .spawn(move || -> std::io::Result<()> {
                let mut w = std::io::BufWriter::with_capacity(1 << 16, f);
                let mut line = Vec::new();
                for block in rx {
                    match block {
                        CsvBlock::Header(h) => {
                            w.write_all(h.as_bytes())?;
                            w.write_all(b"\n")?;
                        }
                        CsvBlock::Rows {
                            values,
                            rows,
                            n_columns,
                        } => {
                            for r in 0..rows {
                                line.clear();
                                push_row(&mut line, &values[r * n_columns..(r + 1) * n_columns]);
                                w.write_all(&line)?;
                            }
                        }
                    }
                }
                w.flush()
            })
            .map_err(|e| RunnerError::Config(format!("writing {}: {e}", path.display())))?;
        Ok(Self {
            path: path.to_path_buf(),
            n_columns: 0,
            block: Vec::new(),
            block_rows: 0,
            tx: Some(tx),
            writer: Some(writer),
            failed: None,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Hands the rows gathered so far to the writer thread; if it has stopped, its
    /// error.
    fn send_block(&mut self) -> Result<()> {
        if self.block_rows == 0 {
            return Ok(());
        }
        let values = std::mem::replace(
            &mut self.block,
            Vec::with_capacity(CSV_BLOCK_ROWS * self.n_columns),
        );
        let rows = std::mem::take(&mut self.block_rows);
        let n_columns = self.n_columns;
        self.send(CsvBlock::Rows {
            values,
            rows,
            n_columns,
        })
    }

    /// Hands a block to the writer thread; if it has stopped, its error.
    fn send(&mut self, block: CsvBlock) -> Result<()> {
        let Some(tx) = &self.tx else {
            return Err(self.closed());
        };
        if tx.send(block).is_ok() {
            return Ok(());
        }
        // the thread ended early: a write failed
        self.join()?;
        Err(self.failure("the CSV writer stopped"))
    }

    /// The error of a call after the writer thread has ended: why it failed, or that
    /// the file was closed by `finish`.
    fn closed(&self) -> RunnerError {
        self.failure(
            self.failed
                .as_deref()
                .unwrap_or("the CSV file is already closed"),
        )
    }

    fn failure(&self, why: &str) -> RunnerError {
        RunnerError::Config(format!("writing {}: {why}", self.path.display()))
    }

    /// Ends the writer thread (after the blocks handed over) and returns how it
    /// ended; again the same answer if it has ended before.
    fn join(&mut self) -> Result<()> {
        self.tx = None;
        if let Some(h) = self.writer.take() {
            let r = h
                .join()
                .unwrap_or_else(|_| Err(std::io::Error::other("the CSV writer thread panicked")));
            if let Err(e) = r {
                self.failed = Some(e.to_string());
            }
        }
        match &self.failed {
            Some(m) => Err(self.failure(m)),
            None => Ok(()),
        }
    }
}

impl Drop for CsvSink {
    /// What was pushed is written even without [`RowSink::finish`].
    fn drop(&mut self) {
        if self.writer.is_some() {
            let _ = self.send_block();
            let _ = self.join();
        }
    }
}

impl RowSink for CsvSink {
    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.n_columns = columns.len();
        self.block = Vec::with_capacity(CSV_BLOCK_ROWS * self.n_columns);
        self.send(CsvBlock::Header(columns.join(",")))
    }
    fn push(&mut self, row: &[f64]) -> Result<()> {
        if row.len() != self.n_columns {
            return Err(RunnerError::Protocol {
                fmu: "recorder".into(),
                what: format!(
                    "row has {} values for {} columns",
                    row.len(),
                    self.n_columns
                ),
            });
        }
        if self.tx.is_none() {
            return Err(self.closed());
        }
        self.block.extend_from_slice(row);
        self.block_rows += 1;
        if self.block_rows >= CSV_BLOCK_ROWS {
            self.send_block()?;
        }
        Ok(())
    }
    fn finish(&mut self) -> Result<()> {
        self.send_block()?;
        self.join()
    }
}

/// Checks that `path` can be written as an output file, before anything runs:
/// creates its parent directory and the file itself (empty); refuses a path that
/// is a directory. The error names the path.
pub fn create_output_file(path: &Path) -> Result<std::fs::File> {
    let bad = |what: String| RunnerError::Config(format!("output {}: {what}", path.display()));
    if path.as_os_str().is_empty() {
        return Err(bad("empty path".into()));
    }
    if path.is_dir() {
        return Err(bad("is a directory, not a file".into()));
    }
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)
            .map_err(|e| bad(format!("cannot create its directory: {e}")))?;
    }
    std::fs::File::create(path).map_err(|e| bad(format!("cannot create: {e}")))
}

/// Checks that `dir` can hold output files before anything runs: creates it and
/// writes and removes a probe file. The error names the directory.
pub fn check_output_dir(dir: &Path) -> Result<()> {
    let bad =
        |what: String| RunnerError::Config(format!("output directory {}: {what}", dir.display()));
    if dir.exists() && !dir.is_dir() {
        return Err(bad("exists and is not a directory".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| bad(format!("cannot create: {e}")))?;
    let probe = dir.join(format!(".grasp-runner-probe-{}", std::process::id()));
    std::fs::File::create(&probe).map_err(|e| bad(format!("not writable: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// The recording file of `grasp-runner run`, which says whether it is complete.
///
/// A regular file is written as `<path>.partial` and renamed to `<path>` only when
/// the run has ended normally and every row is on disk ([`RunCsv::commit`]); a run
/// that fails or is interrupted leaves `<path>.partial` (and an older `<path>`
/// untouched). A path that is not a regular file (`/dev/stdout`, `/dev/null`) is
/// written in place.
///
/// While it exists, SIGINT and SIGTERM do not kill the process: the row of the
/// current tick is finished and written, the next push returns an error
/// ([`RunnerError::Interrupted`]), the master loop stops the FMUs and flushes the
/// file. A second signal ends the process at once (exit status 130).
pub struct RunCsv {
    sink: CsvSink,
    target: PathBuf,
    in_place: bool,
    signal: std::sync::Arc<std::sync::atomic::AtomicUsize>,
    handlers: Vec<signal_hook::SigId>,
    last_time: f64,
}

impl RunCsv {
    pub fn create(path: &Path) -> Result<Self> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        use std::sync::Arc;
        use std::sync::atomic::{AtomicBool, AtomicUsize};
        let in_place = std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir());
        let sink = if in_place {
            CsvSink::create(path)?
        } else {
            if path.is_dir() {
                return Err(RunnerError::Config(format!(
                    "output {}: is a directory, not a file",
                    path.display()
                )));
            }
            let mut partial = path.as_os_str().to_owned();
            partial.push(".partial");
            CsvSink::create(Path::new(&partial))?
        };
        let signal = Arc::new(AtomicUsize::new(0));
        let twice = Arc::new(AtomicBool::new(false));
        let mut handlers = Vec::new();
        let failed =
            |e: std::io::Error| RunnerError::Config(format!("cannot handle SIGINT/SIGTERM: {e}"));
        for sig in [SIGINT, SIGTERM] {
            // the second signal ends the process (the first only sets the flags)
            handlers.push(
                signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&twice))
                    .map_err(failed)?,
            );
            handlers.push(signal_hook::flag::register(sig, Arc::clone(&twice)).map_err(failed)?);
            handlers.push(
                signal_hook::flag::register_usize(sig, Arc::clone(&signal), sig as usize)
                    .map_err(failed)?,
            );
        }
        Ok(Self {
            sink,
            target: path.to_path_buf(),
            in_place,
            signal,
            handlers,
            last_time: f64::NAN,
        })
    }

    /// Where the rows are being written (`<path>.partial` until [`Self::commit`]).
    pub fn path(&self) -> &Path {
        self.sink.path()
    }

    /// After a run that ended normally (its rows flushed by `finish`): renames the
    /// partial file to the path asked for and returns that path.
    pub fn commit(mut self) -> Result<PathBuf> {
        self.sink.finish()?;
        if !self.in_place {
            std::fs::rename(self.sink.path(), &self.target).map_err(|e| {
                RunnerError::Config(format!(
                    "renaming {} to {}: {e}",
                    self.sink.path().display(),
                    self.target.display()
                ))
            })?;
        }
        Ok(self.target.clone())
    }
}

impl Drop for RunCsv {
    fn drop(&mut self) {
        for h in self.handlers.drain(..) {
            signal_hook::low_level::unregister(h);
        }
        // a run that failed before its first row (an FMU that did not load, a
        // refused parameter) leaves no empty `<out>.partial` behind
        if !self.in_place && self.last_time.is_nan() {
            let _ = std::fs::remove_file(self.sink.path());
        }
    }
}

impl RowSink for RunCsv {
    fn begin(&mut self, columns: &[String]) -> Result<()> {
        self.sink.begin(columns)
    }
    fn push(&mut self, row: &[f64]) -> Result<()> {
        self.sink.push(row)?;
        self.last_time = row.first().copied().unwrap_or(f64::NAN);
        let sig = self.signal.load(std::sync::atomic::Ordering::Relaxed);
        if sig != 0 {
            return Err(RunnerError::Interrupted {
                signal: sig as i32,
                what: format!(
                    "interrupted by {} after the row of t = {} s; the rows up to it are in {} \
                     (incomplete{})",
                    signal_name(sig as i32),
                    self.last_time,
                    self.sink.path().display(),
                    if self.in_place {
                        String::new()
                    } else {
                        format!("; a complete run is renamed to {}", self.target.display())
                    }
                ),
            });
        }
        Ok(())
    }
    fn finish(&mut self) -> Result<()> {
        self.sink.finish()
    }
}

fn signal_name(sig: i32) -> &'static str {
    match sig {
        signal_hook::consts::SIGINT => "SIGINT",
        signal_hook::consts::SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}

/// Appends one CSV line (the values comma-separated, then a newline) to `out`.
fn push_row(out: &mut Vec<u8>, row: &[f64]) {
    for (k, x) in row.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        push_f64(out, *x);
    }
    out.push(b'\n');
}

/// Tick-by-tick record of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    columns: Vec<String>,
    data: Vec<f64>,
}

impl Recording {
    pub fn new(columns: Vec<String>, rows_hint: usize) -> Self {
        let n = columns.len();
        Self {
            columns,
            data: Vec::with_capacity(n * rows_hint.min(MAX_PREALLOCATED_ROWS)),
        }
    }

    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    pub fn n_rows(&self) -> usize {
        self.data.len().checked_div(self.columns.len()).unwrap_or(0)
    }

    /// Append one row; `row.len()` must equal the number of columns.
    pub fn push_row(&mut self, row: &[f64]) -> Result<()> {
        if row.len() != self.columns.len() {
            return Err(RunnerError::Protocol {
                fmu: "recorder".into(),
                what: format!(
                    "row has {} values for {} columns",
                    row.len(),
                    self.columns.len()
                ),
            });
        }
        self.data.extend_from_slice(row);
        Ok(())
    }

    pub fn row(&self, i: usize) -> &[f64] {
        let n = self.columns.len();
        &self.data[i * n..(i + 1) * n]
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// One column by name, copied out.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.column_index(name)?;
        let n = self.columns.len();
        Some(self.data.iter().skip(j).step_by(n).copied().collect())
    }

    /// All columns `prefix[0]`, `prefix[1]`, ... (an array signal), in order.
    pub fn array(&self, prefix: &str) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        for i in 0.. {
            match self.column(&format!("{prefix}[{i}]")) {
                Some(c) => out.push(c),
                None => break,
            }
        }
        out
    }

    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let mut sink = CsvSink::create(path)?;
        sink.begin(&self.columns)?;
        let n = self.columns.len().max(1);
        for row in self.data.chunks(n) {
            sink.push(row)?;
        }
        sink.finish()
    }

    /// Read a CSV written by [`Recording::write_csv`] (or the Python master).
    pub fn read_csv(path: &Path) -> Result<Self> {
        use crate::input::quote_for_message as q;
        let bytes =
            crate::input::read_bytes_checked(path, "recording", crate::input::MAX_RECORDING_BYTES)?;
        let at = |line: usize, why: String| {
            RunnerError::Config(format!("recording {}:{line}: {why}", path.display()))
        };
        // a UTF-8 byte-order mark (spreadsheet exports) is not part of the header
        let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(&bytes);
        let text = std::str::from_utf8(bytes).map_err(|e| {
            let off = e.valid_up_to();
            let line = 1 + bytes[..off].iter().filter(|&&b| b == b'\n').count();
            at(
                line,
                format!("not UTF-8 text (invalid byte at offset {off})"),
            )
        })?;
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| {
            RunnerError::Config(format!("recording {}: empty CSV", path.display()))
        })?;
        let columns: Vec<String> = header.split(',').map(|s| s.trim().to_owned()).collect();
        let mut seen = std::collections::HashSet::with_capacity(columns.len());
        for (j, c) in columns.iter().enumerate() {
            if c.is_empty() {
                return Err(at(1, format!("column {} has no name", j + 1)));
            }
            if !seen.insert(c.as_str()) {
                return Err(at(
                    1,
                    format!("column `{}` appears twice (column {})", q(c, 60), j + 1),
                ));
            }
        }
        let mut rec = Self::new(columns, 0);
        let n = rec.columns.len();
        let mut row = Vec::with_capacity(n);
        for (i, line) in lines.enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            row.clear();
            for cell in line.split(',') {
                let x: f64 = cell.trim().parse().map_err(|_| {
                    at(
                        i + 2,
                        format!("not a number: {} (column {})", q(cell, 40), row.len() + 1),
                    )
                })?;
                row.push(x);
            }
            if row.len() != n {
                return Err(at(
                    i + 2,
                    format!("{} values for the header's {n} columns", row.len()),
                ));
            }
            rec.push_row(&row)?;
        }
        Ok(rec)
    }
}

/// Shortest round-trip text of an f64: plain decimal for moderate magnitudes,
/// exponent form (`1e-300`) otherwise, so tiny values stay short.
///
/// The digits come from `zmij` (already in the tree through serde_json), several times
/// faster than `core::fmt`, whose float formatting was about a seventh of a 15 s run.
/// The text is std's (`{x}` for 1e-5 ≤ |x| < 1e16, `{x:e}` otherwise; zmij's `1.0` and
/// `1e+16` are written `1` and `1e16`) except for the last digit where two shortest
/// texts are equally near x, both reading back as x; `float_text_is_std_text` compares
/// the two on random bit patterns. Whole numbers below 2⁵³ (flags, counts, statuses)
/// take a shorter path of their own, with the same text.
fn push_f64(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        out.extend_from_slice(if x.is_nan() {
            b"NaN"
        } else if x > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
        return;
    }
    // whole numbers below 2^53 (flags, counts, statuses, 0): their decimal digits,
    // as std writes them (`-0` keeps its sign)
    // (the cast truncates toward zero; `f64::trunc` would be a libm call here)
    if x.abs() < 9.007_199_254_740_992e15 && (x as i64) as f64 == x {
        if x.is_sign_negative() {
            out.push(b'-');
        }
        let mut n = (x as i64).unsigned_abs();
        let mut digits = [0u8; 16];
        let mut i = digits.len();
        loop {
            i -= 1;
            digits[i] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        out.extend_from_slice(&digits[i..]);
        return;
    }
    let mut buf = zmij::Buffer::new();
    let b = buf.format_finite(x).as_bytes();
    // '+' only ever follows the 'e' of a positive exponent
    if let Some(p) = b.iter().position(|&c| c == b'+') {
        out.extend_from_slice(&b[..p]);
        out.extend_from_slice(&b[p + 1..]);
    } else {
        out.extend_from_slice(b.strip_suffix(b".0").unwrap_or(b));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text of the former `core::fmt` implementation.
    fn std_text(x: f64) -> String {
        let a = x.abs();
        if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    #[test]
    fn float_text_is_std_text() {
        let mut edges = vec![
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.1,
            1e-5,
            9.99e-6,
            1.0000000000000002e-5,
            1e-7,
            1e15,
            9.999e15,
            9999999999999998.0,
            1e16,
            1.234e20,
            1e22,
            5e-324,
            -2.5e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::EPSILON,
            123456.789,
            42.0,
            -7.0,
            27.0,
            9007199254740991.0,
            -9007199254740991.0,
            9007199254740992.0,
            4503599627370495.5,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        // random bit patterns (all magnitudes) and random values of moderate size
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            edges.push(f64::from_bits(s));
            edges.push((s >> 11) as f64 / (1u64 << 53) as f64 * 10f64.powi((s % 40) as i32 - 20));
            // whole numbers, small and up to 2^53
            edges.push((s % 2001) as f64 - 1000.0);
            edges.push(((s >> 11) as i64 - (1i64 << 52)) as f64);
        }
        let mut out = Vec::new();
        let mut differ = 0;
        let n = edges.len();
        for x in edges {
            out.clear();
            push_f64(&mut out, x);
            let text = String::from_utf8_lossy(&out);
            let std = std_text(x);
            if text == std {
                continue;
            }
            // the one allowed difference: the last digit where two shortest texts are
            // equally near x (both read back as x; std and zmij break the tie apart)
            differ += 1;
            let back: f64 = text.parse().expect("parses");
            assert_eq!(
                back.to_bits(),
                x.to_bits(),
                "{text} does not read back as {std}"
            );
            assert_eq!(text.len(), std.len(), "{text} vs {std}");
            assert_eq!(
                text[..text.len() - 1],
                std[..std.len() - 1],
                "{text} vs {std}"
            );
        }
        // about 0.2 % of random bit patterns are such ties
        assert!(differ * 100 < n, "{differ} of {n} texts differ from std's");
    }

    #[test]
    fn csv_round_trips_exactly() {
        let mut r = Recording::new(vec!["time".into(), "x[0]".into(), "x[1]".into()], 2);
        r.push_row(&[0.0, 0.1 + 0.2, -1e-300]).expect("row");
        r.push_row(&[0.003, f64::MAX, 1.0 / 3.0]).expect("row");
        r.push_row(&[f64::NAN, 1e-7, -0.0]).expect("row");
        let p = std::env::temp_dir().join(format!("grasp-runner-rec-{}.csv", std::process::id()));
        r.write_csv(&p).expect("write");
        let back = Recording::read_csv(&p).expect("read");
        let _ = std::fs::remove_file(&p);
        assert_eq!(back.columns(), r.columns());
        for i in 0..r.n_rows() {
            for (a, b) in back.row(i).iter().zip(r.row(i)) {
                assert!(
                    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                    "{a} vs {b}"
                );
            }
        }
        assert_eq!(back.array("x").len(), 2);
        assert!(r.push_row(&[1.0]).is_err());
    }

    fn temp_csv(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!("record-{name}-{}.csv", std::process::id()))
    }

    /// The writer thread writes what the loop used to: the header, then each row's
    /// text (the blocks' boundaries leave no trace), also when the sink is dropped
    /// without `finish`.
    #[test]
    fn streamed_csv_is_the_rows_text_across_blocks_and_on_drop() {
        let columns = vec!["time".to_string(), "x".to_string(), "flag".to_string()];
        let n = 3 * CSV_BLOCK_ROWS + 7;
        let rows: Vec<[f64; 3]> = (0..n)
            .map(|k| [k as f64 * 0.003, (k as f64).sin() * 1e-7, (k % 2) as f64])
            .collect();
        let mut expected = b"time,x,flag\n".to_vec();
        for r in &rows {
            push_row(&mut expected, r);
        }
        for finish in [true, false] {
            let path = temp_csv(if finish { "finish" } else { "drop" });
            let mut sink = CsvSink::create(&path).expect("create");
            sink.begin(&columns).expect("begin");
            for r in &rows {
                sink.push(r).expect("push");
            }
            if finish {
                sink.finish().expect("finish");
                // a second finish gives the same answer; a push after it is refused
                sink.finish().expect("finish again");
                assert!(sink.push(&rows[0]).is_err());
            }
            drop(sink);
            let text = std::fs::read(&path).expect("read back");
            assert_eq!(text, expected, "finish = {finish}");
            let back = Recording::read_csv(&path).expect("parses");
            assert_eq!(back.n_rows(), n);
            let _ = std::fs::remove_file(&path);
        }
        // rows of no columns are empty lines, as before
        let path = temp_csv("empty");
        let mut sink = CsvSink::create(&path).expect("create");
        sink.begin(&[]).expect("begin");
        for _ in 0..3 {
            sink.push(&[]).expect("push");
        }
        sink.finish().expect("finish");
        assert_eq!(std::fs::read(&path).expect("read back"), b"\n\n\n\n");
        let _ = std::fs::remove_file(&path);
    }

    /// A write that fails (a full device) is an error naming the file, at a later
    /// push or at `finish`, never lost.
    #[test]
    fn csv_write_errors_name_the_file() {
        let path = Path::new("/dev/full");
        if !path.exists() {
            return;
        }
        let mut sink = CsvSink::create(path).expect("create");
        sink.begin(&["a".to_string(), "b".to_string()])
            .expect("begin");
        let mut err = None;
        for k in 0..(100 * CSV_BLOCK_ROWS) {
            if let Err(e) = sink.push(&[k as f64, 0.5]) {
                err = Some(e);
                break;
            }
        }
        let e = match err {
            Some(e) => e,
            None => sink.finish().expect_err("a full device fails"),
        };
        let text = e.to_string();
        assert!(text.contains("writing /dev/full"), "{text}");
        // and every later call says so again
        let again = sink.finish().expect_err("still failed").to_string();
        assert!(again.contains("writing /dev/full"), "{again}");
    }
}
