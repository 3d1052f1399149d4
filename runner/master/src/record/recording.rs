//! [`Recording`]: a run's rows in memory, its columns by name, written to and
//! read back from CSV.

use std::path::Path;

use super::{CsvSink, RowSink};
use crate::error::{Result, RunnerError};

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

#[cfg(test)]
mod tests {
    use super::*;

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
}
