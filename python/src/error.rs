//! raymap's errors as Python exceptions, with the CLI's text (the error and its causes,
//! outermost first, without a cause an outer message already shows).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    raymap,
    RaymapError,
    PyException,
    "Any error raymap reports."
);
create_exception!(
    raymap,
    CriterionError,
    RaymapError,
    "A criterion that does not parse or names what the map does not hold; `column` is where (1-based), when known."
);
create_exception!(
    raymap,
    MapError,
    RaymapError,
    "A ray map that is missing, damaged or not a ray map."
);
create_exception!(
    raymap,
    SceneError,
    RaymapError,
    "A scene or lens file that raymap cannot read."
);
create_exception!(
    raymap,
    QueryError,
    RaymapError,
    "A SQL query that does not plan or run."
);

/// The message as the CLI prints it after `error: `.
pub fn chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut out = String::new();
    let mut cause = Some(e);
    while let Some(c) = cause {
        let text = c.to_string();
        if !out.contains(text.as_str()) {
            if !out.is_empty() {
                out += ": ";
            }
            out += &text;
        }
        cause = c.source();
    }
    out
}

fn format_class(e: &raymap_format::Error) -> fn(String) -> PyErr {
    match e {
        raymap_format::Error::InvalidInput { .. } | raymap_format::Error::AlreadyExists { .. } => {
            RaymapError::new_err::<String>
        }
        _ => MapError::new_err::<String>,
    }
}

pub fn sql(e: raymap_sql::Error) -> PyErr {
    let text = chain(&e);
    match &e {
        raymap_sql::Error::Criterion { column, .. } => {
            let err = CriterionError::new_err(text);
            Python::attach(|py| {
                let _ = err.value(py).setattr("column", *column);
            });
            err
        }
        raymap_sql::Error::Format(f) => format_class(f)(text),
        raymap_sql::Error::Query { .. } => QueryError::new_err(text),
        _ => RaymapError::new_err(text),
    }
}

pub fn format(e: raymap_format::Error) -> PyErr {
    format_class(&e)(chain(&e))
}

pub fn engine(e: raymap_engine::Error) -> PyErr {
    let text = chain(&e);
    match &e {
        raymap_engine::Error::Format(f) => format_class(f)(text),
        raymap_engine::Error::Scene { .. } => SceneError::new_err(text),
        _ => RaymapError::new_err(text),
    }
}

pub fn import(e: raymap_import::Error) -> PyErr {
    SceneError::new_err(chain(&e))
}

pub fn view(e: raymap_view::Error) -> PyErr {
    RaymapError::new_err(chain(&e))
}

pub fn message(text: impl Into<String>) -> PyErr {
    RaymapError::new_err(text.into())
}
