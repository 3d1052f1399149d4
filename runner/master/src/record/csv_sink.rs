//! [`CsvSink`]: rows streamed to a CSV file, formatted and written on a thread of
//! its own.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::csv_text::push_row;
use super::{RowSink, create_output_file};
use crate::error::{Result, RunnerError};

/// Streams rows to a CSV file (the format of
/// [`Recording::write_csv`](super::Recording::write_csv)) as they come: memory does
/// not grow with the run. [`CsvSink::create`] opens (and so checks) the path before
/// the run starts.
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::Recording;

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
