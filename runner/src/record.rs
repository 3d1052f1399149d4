//! [`Recording`]: one row per tick, every recorded signal a column; CSV out.
//!
//! CSV format (shared with the Python master): a header line of column names,
//! `time,tick,controller.tau[0],...,plant.q[0],...`, then one line per tick with
//! every float written with Rust's shortest round-trip formatting (`{}`), so a
//! CSV read back gives the identical f64.

use std::io::Write;
use std::path::Path;

use crate::error::{Result, RunnerError};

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
            data: Vec::with_capacity(n * rows_hint),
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
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let f = std::fs::File::create(path)?;
        let mut w = std::io::BufWriter::new(f);
        writeln!(w, "{}", self.columns.join(","))?;
        let n = self.columns.len().max(1);
        for row in self.data.chunks(n) {
            let mut first = true;
            for x in row {
                if !first {
                    w.write_all(b",")?;
                }
                first = false;
                write_f64(&mut w, *x)?;
            }
            w.write_all(b"\n")?;
        }
        w.flush()?;
        Ok(())
    }

    /// Read a CSV written by [`Recording::write_csv`] (or the Python master).
    pub fn read_csv(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)?;
        let mut lines = text.lines();
        let header = lines
            .next()
            .ok_or_else(|| RunnerError::Config(format!("{}: empty CSV", path.display())))?;
        let columns: Vec<String> = header.split(',').map(|s| s.trim().to_owned()).collect();
        let mut rec = Self::new(columns, 0);
        let mut row = Vec::with_capacity(rec.columns.len());
        for (i, line) in lines.enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            row.clear();
            for cell in line.split(',') {
                let x: f64 = cell.trim().parse().map_err(|_| {
                    RunnerError::Config(format!(
                        "{}:{}: not a number: {cell}",
                        path.display(),
                        i + 2
                    ))
                })?;
                row.push(x);
            }
            rec.push_row(&row)?;
        }
        Ok(rec)
    }
}

/// Shortest round-trip text of an f64: plain decimal for moderate magnitudes,
/// exponent form (`1e-300`) otherwise, so tiny values stay short.
fn write_f64(w: &mut impl Write, x: f64) -> std::io::Result<()> {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
        write!(w, "{x}")
    } else {
        write!(w, "{x:e}")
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
