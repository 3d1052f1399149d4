//! [`RunCsv`]: `grasp-runner run`'s recording, written as `<path>.partial` until
//! the run has ended normally, with SIGINT/SIGTERM turned into the end of the run.

use std::path::{Path, PathBuf};

use super::{CsvSink, RowSink};
use crate::error::{Result, RunnerError};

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
    #[cfg(not(windows))]
    handlers: Vec<signal_hook::SigId>,
    /// Windows: Ctrl-C through the console control handler ([`crate::ctrl_c`]).
    #[cfg(windows)]
    #[allow(dead_code)] // held for its Drop
    handlers: crate::ctrl_c::Registration,
    last_time: f64,
}

impl RunCsv {
    pub fn create(path: &Path) -> Result<Self> {
        use std::sync::Arc;
        use std::sync::atomic::AtomicUsize;
        let (sink, in_place) = open_sink(path)?;
        let signal = Arc::new(AtomicUsize::new(0));
        let handlers = handle_signals(&signal)?;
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
        #[cfg(not(windows))]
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

/// The sink of `path`: the file itself when it is not a regular file (`true`:
/// written in place), else `<path>.partial`; a directory is refused.
fn open_sink(path: &Path) -> Result<(CsvSink, bool)> {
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
    Ok((sink, in_place))
}

/// SIGINT and SIGTERM handled: the first sets `signal` to its number, the second
/// ends the process (exit status 130). Returns the handlers to unregister.
#[cfg(not(windows))]
fn handle_signals(
    signal: &std::sync::Arc<std::sync::atomic::AtomicUsize>,
) -> Result<Vec<signal_hook::SigId>> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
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
            signal_hook::flag::register_usize(sig, Arc::clone(signal), sig as usize)
                .map_err(failed)?,
        );
    }
    Ok(handlers)
}

/// Windows: Ctrl-C (and Ctrl-Break) as SIGINT, through the console control handler
/// (signal-hook's SIGINT does not work under wine, see [`crate::ctrl_c`]): the first
/// sets `signal`, the second ends the process (exit status 130).
#[cfg(windows)]
fn handle_signals(
    signal: &std::sync::Arc<std::sync::atomic::AtomicUsize>,
) -> Result<crate::ctrl_c::Registration> {
    let signal = std::sync::Arc::clone(signal);
    crate::ctrl_c::on_ctrl_c(move || {
        signal.store(
            crate::ctrl_c::SIGINT as usize,
            std::sync::atomic::Ordering::SeqCst,
        );
    })
    .map_err(|e| RunnerError::Config(format!("cannot handle Ctrl-C: {e}")))
}
