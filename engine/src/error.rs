//! The engine's one error type.

use std::path::{Path, PathBuf};

/// Result alias of the engine.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What can go wrong loading a scene or tracing it.
#[derive(Debug)]
#[non_exhaustive]
pub enum Error {
    /// The scene file is wrong at `line`:`column` (1-based).
    Scene {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    /// A file the scene needs cannot be read.
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The ray map could not be written.
    Format(raymap_format::Error),
    /// A run setting is out of range (ray count, thread count, ...).
    Settings { message: String },
}

impl Error {
    pub(crate) fn scene(
        path: &Path,
        text: &str,
        span: Option<std::ops::Range<usize>>,
        message: impl Into<String>,
    ) -> Self {
        let (line, column) = span.map_or((0, 0), |s| line_column(text, s.start));
        Error::Scene {
            path: path.to_path_buf(),
            line,
            column,
            message: message.into(),
        }
    }
}

/// 1-based line and column of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before
        .rfind('\n')
        .map_or(before.chars().count(), |i| before[i + 1..].chars().count())
        + 1;
    (line, column)
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Scene {
                path,
                line: 0,
                message,
                ..
            } => write!(f, "{}: {message}", path.display()),
            Error::Scene {
                path,
                line,
                column,
                message,
            } => {
                write!(f, "{}:{line}:{column}: {message}", path.display())
            }
            Error::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Error::Format(e) => write!(f, "{e}"),
            Error::Settings { message } => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for Error {
    // No `source`: Display already shows the cause whole (`PATH: os error`, the format
    // error's message); chained printing (`{:#}`) would repeat it.
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        None
    }
}

impl From<raymap_format::Error> for Error {
    fn from(e: raymap_format::Error) -> Self {
        Error::Format(e)
    }
}

pub(crate) use raymap_format::names::unknown;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_and_suggestions() {
        assert_eq!(line_column("ab\ncde\nf", 4), (2, 2));
        assert_eq!(line_column("x", 0), (1, 1));
        assert_eq!(raymap_format::names::edit_distance("N-BK7", "N-BK8"), 1);
        let m = unknown("medium", "NBK7", &["N-BK7", "air"]);
        assert!(m.contains("did you mean `N-BK7`"), "{m}");
    }
}
