//! The one error type of the crate.

use std::fmt;

/// Everything that can go wrong between a ray map on disk and a selected set of rays.
#[derive(Debug)]
pub enum Error {
    /// Opening or reading the map failed (names the file and the damage).
    Format(raymap_format::Error),
    /// A criterion does not parse or names something the scene does not have.
    Criterion {
        /// The criterion as given (text, or JSON).
        input: String,
        /// 1-based column of the problem in `input`, when it has one (text form).
        column: Option<usize>,
        /// What is wrong, with the close names where a name is unknown.
        message: String,
    },
    /// DataFusion refused a query or failed running it. `context` lists the tables and
    /// columns of the map so that a mistyped name can be corrected.
    Query {
        source: datafusion::error::DataFusionError,
        context: String,
    },
    /// Writing a result failed.
    Io {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
}

/// The crate's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Format(e) => write!(f, "{e}"),
            Error::Criterion {
                input,
                column: Some(column),
                message,
            } => {
                // The criterion, then a caret under the column, as compilers do.
                let caret = " ".repeat(column.saturating_sub(1));
                write!(
                    f,
                    "criterion, column {column}: {message}\n  {input}\n  {caret}^"
                )
            }
            Error::Criterion {
                column: None,
                message,
                ..
            } => write!(f, "criterion: {message}"),
            Error::Query { source, context } => {
                write!(f, "{source}")?;
                if !context.is_empty() {
                    write!(f, "\n{context}")?;
                }
                Ok(())
            }
            Error::Io { path, source } => write!(f, "{}: {source}", path.display()),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Format(e) => Some(e),
            Error::Query { source, .. } => Some(source),
            Error::Io { source, .. } => Some(source),
            Error::Criterion { .. } => None,
        }
    }
}

impl From<raymap_format::Error> for Error {
    fn from(e: raymap_format::Error) -> Self {
        Error::Format(e)
    }
}

impl From<datafusion::error::DataFusionError> for Error {
    fn from(source: datafusion::error::DataFusionError) -> Self {
        Error::Query {
            source,
            context: String::new(),
        }
    }
}
