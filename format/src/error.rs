//! The one error type of the format crate.
//!
//! Three families, kept apart so that a caller can tell the user what to do:
//! *your input is wrong* ([`Error::InvalidInput`], [`Error::AlreadyExists`]),
//! *this file is damaged or not ours* ([`Error::Corrupt`], [`Error::NotARayMap`],
//! [`Error::NewerVersion`], [`Error::MissingFile`]), and *the system said no* ([`Error::Io`]).
//! Every variant names the path it is about.

use std::path::{Path, PathBuf};

/// Result alias of the format crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong while writing or reading a ray map.
#[derive(Debug)]
#[non_exhaustive]
pub enum Error {
    /// An operating-system call on `path` failed (disk full, permission, ...).
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// `path` is not a ray map: its manifest is missing or is not a raymap manifest.
    NotARayMap { path: PathBuf, detail: String },
    /// The map was written by a newer major version of the format than this reader knows.
    NewerVersion {
        path: PathBuf,
        found: u32,
        supported: u32,
    },
    /// A part of the map is complete by its commit marker but a table file of it is missing.
    MissingFile { path: PathBuf, table: &'static str },
    /// A file of the map is truncated, corrupted or does not have the expected layout.
    Corrupt { path: PathBuf, detail: String },
    /// The caller asked for something the format cannot hold or does not have.
    InvalidInput { detail: String },
    /// Creating a map where one already exists.
    AlreadyExists { path: PathBuf },
}

impl Error {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Error::Io {
            path: path.to_path_buf(),
            source,
        }
    }

    pub(crate) fn corrupt(path: &Path, detail: impl Into<String>) -> Self {
        Error::Corrupt {
            path: path.to_path_buf(),
            detail: detail.into(),
        }
    }

    pub(crate) fn invalid(detail: impl Into<String>) -> Self {
        Error::InvalidInput {
            detail: detail.into(),
        }
    }

    /// The file this error is about, when it is about one.
    pub fn path(&self) -> Option<&Path> {
        match self {
            Error::Io { path, .. }
            | Error::NotARayMap { path, .. }
            | Error::NewerVersion { path, .. }
            | Error::MissingFile { path, .. }
            | Error::Corrupt { path, .. }
            | Error::AlreadyExists { path } => Some(path),
            Error::InvalidInput { .. } => None,
        }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Error::NotARayMap { path, detail } => {
                write!(f, "{} is not a ray map: {detail}", path.display())
            }
            Error::NewerVersion {
                path,
                found,
                supported,
            } => write!(
                f,
                "{}: written by ray map format version {found}.x, this raymap reads up to {supported}.x; upgrade raymap",
                path.display()
            ),
            Error::MissingFile { path, table } => write!(
                f,
                "{}: missing; the part is committed but its `{table}` table file is gone",
                path.display()
            ),
            Error::Corrupt { path, detail } => write!(f, "{}: damaged: {detail}", path.display()),
            Error::InvalidInput { detail } => write!(f, "{detail}"),
            Error::AlreadyExists { path } => write!(
                f,
                "{} already exists; choose another output or append to it",
                path.display()
            ),
        }
    }
}

impl std::error::Error for Error {
    // No `source`: every message already ends with its cause (`PATH: os error`), and
    // chained printing (`{:#}`) would repeat it.
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        None
    }
}
