//! The one error type of the crate, and how each kind of error answers over HTTP.

use std::fmt;

/// Everything a request can run into.
#[derive(Debug)]
pub enum Error {
    /// The request is wrong: a status (4xx) and a message that says what would be right.
    Request { status: u16, message: String },
    /// A criterion, a SQL query or a map failed; criteria errors carry their column.
    Sql(raymap_sql::Error),
    /// Reading the map failed.
    Format(raymap_format::Error),
    /// Writing an export failed.
    View(raymap_view::Error),
    /// The socket, or a temporary file.
    Io(std::io::Error),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn bad(message: impl Into<String>) -> Error {
        Error::Request {
            status: 400,
            message: message.into(),
        }
    }

    pub fn status(status: u16, message: impl Into<String>) -> Error {
        Error::Request {
            status,
            message: message.into(),
        }
    }

    /// The HTTP status: 4xx where the request is at fault.
    pub fn http_status(&self) -> u16 {
        match self {
            Error::Request { status, .. } => *status,
            // A criterion, a query or a name the map does not have: the asker's to fix.
            Error::Sql(raymap_sql::Error::Criterion { .. } | raymap_sql::Error::Query { .. }) => {
                400
            }
            Error::Sql(raymap_sql::Error::Format(e)) | Error::Format(e) => format_status(e),
            Error::Sql(_) | Error::View(_) | Error::Io(_) => 500,
        }
    }

    /// The JSON body of the error answer: `error` (the message), and for criteria the
    /// `column` and the `input` it refers to.
    pub fn body(&self) -> serde_json::Value {
        match self {
            Error::Sql(raymap_sql::Error::Criterion {
                input,
                column,
                message,
            }) => serde_json::json!({
                "error": self.to_string(),
                "message": message,
                "column": column,
                "input": input,
            }),
            _ => serde_json::json!({ "error": self.to_string() }),
        }
    }
}

/// Asking for what the map does not have (an unknown detector) is the asker's mistake;
/// damage is the server's.
fn format_status(e: &raymap_format::Error) -> u16 {
    match e {
        raymap_format::Error::InvalidInput { .. } => 400,
        _ => 500,
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Request { message, .. } => write!(f, "{message}"),
            Error::Sql(e) => write!(f, "{e}"),
            Error::Format(e) => write!(f, "{e}"),
            Error::View(e) => write!(f, "{e}"),
            Error::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<raymap_sql::Error> for Error {
    fn from(e: raymap_sql::Error) -> Self {
        Error::Sql(e)
    }
}

impl From<raymap_format::Error> for Error {
    fn from(e: raymap_format::Error) -> Self {
        Error::Format(e)
    }
}

impl From<raymap_view::Error> for Error {
    fn from(e: raymap_view::Error) -> Self {
        Error::View(e)
    }
}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e)
    }
}
