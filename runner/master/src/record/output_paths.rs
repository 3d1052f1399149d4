//! Output paths checked before anything runs: a file that can be created
//! ([`create_output_file`]), a directory that can hold files
//! ([`check_output_dir`]).

use std::path::Path;

use crate::error::{Result, RunnerError};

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
