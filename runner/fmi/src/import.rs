//! An imported FMU as the runner uses it ([`Import`]): the directory its files are
//! in and its parsed model description.
//!
//! The `fmi` crate's [`Fmi3Import`] owns a temporary directory that it removes when
//! dropped, so every import through it makes a directory and removes it again. On
//! this project's ext4 machine (mounted with online discard) the removal alone took
//! 0.3 ms quiet and 3–4 ms when the machine was busy, per FMU and run. An import from
//! [`crate::fmu_cache`] of an FMU without a `resources/` directory needs no directory
//! of its own: it reads the cache entry's files where they are ([`Import::kept`]),
//! and nothing is made or removed.

use std::path::{Path, PathBuf};

use fmi::fmi3::binding::Fmi3Binding;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::Fmi3ModelDescription;
use fmi::schema::traits::FmiModelDescription;
use fmi::traits::FmiImport;

/// An FMU's extracted files and its parsed model description.
#[derive(Debug)]
pub struct Import {
    inner: Inner,
}

#[derive(Debug)]
enum Inner {
    /// The `fmi` crate's import (its temporary directory removed when dropped).
    Fmi(Box<Fmi3Import>),
    /// A directory of the runner's and the description parsed from it.
    Dir {
        dir: Dir,
        model_description: Box<Fmi3ModelDescription>,
        /// The text it was parsed from.
        xml: String,
    },
}

#[derive(Debug)]
enum Dir {
    /// Made for this import; removed when dropped.
    Temp(tempfile::TempDir),
    /// Kept by someone else (the FMU cache's entry); left as it is.
    Kept(PathBuf),
}

impl From<Fmi3Import> for Import {
    fn from(i: Fmi3Import) -> Self {
        Self {
            inner: Inner::Fmi(Box::new(i)),
        }
    }
}

impl Import {
    /// The import of the FMU extracted in `dir` (removed when the import is dropped),
    /// its description parsed from `xml`.
    pub fn temp(dir: tempfile::TempDir, xml: String) -> Result<Self, fmi::Error> {
        Self::dir(Dir::Temp(dir), xml)
    }

    /// The import of the FMU extracted in `dir`, which the caller keeps (nothing is
    /// removed when the import is dropped), its description parsed from `xml`.
    pub fn kept(dir: PathBuf, xml: String) -> Result<Self, fmi::Error> {
        Self::dir(Dir::Kept(dir), xml)
    }

    fn dir(dir: Dir, xml: String) -> Result<Self, fmi::Error> {
        let model_description = Box::new(Fmi3ModelDescription::deserialize(&xml)?);
        Ok(Self {
            inner: Inner::Dir {
                dir,
                model_description,
                xml,
            },
        })
    }

    /// The text of `modelDescription.xml` (read again from the directory only for
    /// the `fmi` crate's import, which keeps none).
    pub fn model_description_xml(&self) -> std::io::Result<std::borrow::Cow<'_, str>> {
        match &self.inner {
            Inner::Dir { xml, .. } => Ok(std::borrow::Cow::Borrowed(xml)),
            Inner::Fmi(i) => std::fs::read_to_string(i.archive_path().join("modelDescription.xml"))
                .map(std::borrow::Cow::Owned),
        }
    }

    /// The directory of the extracted FMU (`modelDescription.xml`, `binaries/`, ...).
    pub fn archive_path(&self) -> &Path {
        match &self.inner {
            Inner::Fmi(i) => i.archive_path(),
            Inner::Dir {
                dir: Dir::Temp(d), ..
            } => d.path(),
            Inner::Dir {
                dir: Dir::Kept(p), ..
            } => p,
        }
    }

    /// The parsed model description.
    pub fn model_description(&self) -> &Fmi3ModelDescription {
        match &self.inner {
            Inner::Fmi(i) => i.model_description(),
            Inner::Dir {
                model_description, ..
            } => model_description,
        }
    }

    /// Loads this platform's shared library of `model_identifier`
    /// (`binaries/<platform>/<model_identifier>.<so|dll|dylib>`).
    pub fn binding(&self, model_identifier: &str) -> Result<Fmi3Binding, fmi::Error> {
        use std::env::consts::{ARCH, DLL_SUFFIX, OS};
        let folder = fmi::fmi3::platform_folder(OS, ARCH)?;
        let lib = self
            .archive_path()
            .join("binaries")
            .join(folder)
            .join(format!("{model_identifier}{DLL_SUFFIX}"));
        log::debug!("Loading shared library {lib:?}");
        // SAFETY: loading the FMU's library runs its initialisers, as any importer
        // does; the symbols are looked up by their FMI 3.0 names and types.
        unsafe { Fmi3Binding::new(lib).map_err(fmi::Error::from) }
    }

    /// `resourcePath` of the instantiation: the absolute path of the FMU's
    /// `resources` directory (the same string the `fmi` crate passes). An error for
    /// a path that is not UTF-8 (the `fmi` crate panics there).
    pub fn resource_path(&self) -> Result<String, fmi::Error> {
        let p = std::path::absolute(self.archive_path().join("resources"))?;
        p.to_str().map(str::to_owned).ok_or_else(|| {
            fmi::Error::Io(std::io::Error::other(format!(
                "the FMU's resource path {} is not UTF-8",
                p.display()
            )))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;

    #[test]
    fn a_kept_directory_is_left_and_a_temporary_one_removed()
    -> Result<(), Box<dyn std::error::Error>> {
        let kept = tempfile::tempdir()?;
        let i = Import::kept(kept.path().to_path_buf(), XML.into())?;
        assert_eq!(i.archive_path(), kept.path());
        assert_eq!(i.model_description().instantiation_token, "{t}");
        assert_eq!(
            i.resource_path()?,
            std::path::absolute(kept.path().join("resources"))?
                .to_string_lossy()
                .into_owned()
        );
        drop(i);
        assert!(kept.path().is_dir(), "a kept directory is left as it is");

        let temp = tempfile::tempdir()?;
        let path = temp.path().to_path_buf();
        let i = Import::temp(temp, XML.into())?;
        assert_eq!(i.archive_path(), path);
        drop(i);
        assert!(!path.exists(), "a temporary import directory is removed");
        Ok(())
    }

    #[test]
    fn a_description_that_does_not_parse_is_an_error_and_no_library_is_a_load_error()
    -> Result<(), Box<dyn std::error::Error>> {
        let dir = tempfile::tempdir()?;
        assert!(Import::kept(dir.path().to_path_buf(), "<fmiModelDescription".into()).is_err());
        let i = Import::kept(dir.path().to_path_buf(), XML.into())?;
        assert!(
            i.binding("m").is_err(),
            "no binaries/: the library does not load"
        );
        Ok(())
    }
}
