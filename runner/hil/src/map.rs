//! The HIL joint-mapping file: the type and its checks live in
//! [`allegro_can::joint_map`] (the FMUs' bus terminals read the same text);
//! this module reads it from a file and checks it against the controller.

use std::path::Path;

pub use allegro_can::joint_map::*;

use grasp_master::{HandDims, Result, RunnerError};

/// Largest joint-map file read [bytes] (the shipped ones are about 3 KB).
pub const MAX_JOINT_MAP_BYTES: u64 = 1 << 20;

/// The runner's view of a [`JointMap`]: read from a file, errors as
/// [`RunnerError::Config`], sizes checked against a controller.
pub trait JointMapFile: Sized {
    /// Read and validate a mapping file (a regular file, at most
    /// [`MAX_JOINT_MAP_BYTES`], UTF-8).
    fn load(path: &Path) -> Result<Self>;
    /// Parse and validate the TOML text.
    fn parse(text: &str) -> Result<Self>;
    /// The controller's sizes must match the file.
    fn check_dims(&self, d: HandDims) -> Result<()>;
}

impl JointMapFile for JointMap {
    fn load(path: &Path) -> Result<Self> {
        let text = grasp_master::input::read_text_checked(path, "joint map", MAX_JOINT_MAP_BYTES)?;
        JointMap::from_toml(&text)
            .map_err(|e| RunnerError::Config(format!("{}: {e}", path.display())))
    }

    fn parse(text: &str) -> Result<Self> {
        JointMap::from_toml(text).map_err(|e| RunnerError::Config(e.to_string()))
    }

    fn check_dims(&self, d: HandDims) -> Result<()> {
        self.check_sizes(d.n_joints, d.n_contacts)
            .map_err(|e| RunnerError::Config(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 24: `--joint-map` / `--scenario` naming a FIFO blocked for ever in
    /// `open` (and swallowed the first SIGTERM); now refused before opening.
    #[test]
    fn fifo_device_and_directory_inputs_are_refused_without_blocking() {
        let dir = tempfile::tempdir().expect("tmp");
        let fifo = dir.path().join("map.fifo");
        let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes()).expect("path");
        // SAFETY: a valid NUL-terminated path.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let (tx, rx) = std::sync::mpsc::channel();
        let f = fifo.clone();
        let d = dir.path().to_path_buf();
        std::thread::spawn(move || {
            let r = vec![
                JointMap::load(&f).map(|_| ()),
                JointMap::load(Path::new("/dev/zero")).map(|_| ()),
                JointMap::load(&d).map(|_| ()),
                crate::scenario::ScenarioCheck::load(
                    &f.display().to_string(),
                    Path::new("none.fmu"),
                )
                .map(|_| ()),
                crate::scenario::ScenarioCheck::load("/dev/zero", Path::new("none.fmu"))
                    .map(|_| ()),
            ];
            let _ = tx.send(r);
        });
        // the timeout only turns a hang into a failure
        let results = rx
            .recv_timeout(std::time::Duration::from_secs(20))
            .expect("reading a FIFO / device / directory hung");
        for r in results {
            let e = r.expect_err("a non-regular file was accepted").to_string();
            assert!(e.contains("not a regular file"), "{e}");
        }
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; (MAX_JOINT_MAP_BYTES + 1) as usize]).expect("write");
        let e = JointMap::load(&big).expect_err("huge file").to_string();
        assert!(e.contains("limit") && e.contains("big.toml"), "{e}");
        let bin = dir.path().join("bin.toml");
        std::fs::write(&bin, [0xff, 0xfe, 0x00]).expect("write");
        let e = JointMap::load(&bin).expect_err("binary").to_string();
        assert!(e.contains("UTF-8") && e.contains("bin.toml"), "{e}");
    }
}
