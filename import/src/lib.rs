//! Scenes from lens design files: a Zemax sequential lens file (`.zmx`, ASCII or UTF-16)
//! becomes a raymap scene (TOML) of solid lens elements, with the file's glasses,
//! wavelengths, fields, coatings, mirrors and image surface (`docs/import.md` maps every
//! keyword).
//!
//! - [`zmx`]: the lens file read into a [`zmx::Lens`], every line accounted for: used,
//!   known to be irrelevant to the geometry, or reported as a [`Note`] with its line;
//! - [`scene`]: the lens written as a scene, checked by loading it with the engine.

pub mod chief;
pub mod coating_file;
pub mod error;
pub mod pupil;
pub mod scene;
pub mod zmx;

pub use error::{Error, Result};
pub use scene::{Imported, Options, import};

/// Something of the lens file that the scene does not carry, by line (1-based).
#[derive(Debug, Clone, PartialEq)]
pub struct Note {
    pub line: usize,
    pub message: String,
    /// A keyword the importer does not know (an error with `--strict`), as opposed to a
    /// known thing it does not build.
    pub unknown: bool,
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}
