//! What the binary serves besides answers: the viewer page, its script (built from
//! `serve/web` by `npm run build` and committed, so that `cargo build` needs no Node), and
//! the OpenAPI document of the API.

pub const INDEX_HTML: &str = include_str!("../web/index.html");
pub const VIEWER_JS: &str = include_str!("../web/dist/viewer.js");
pub const OPENAPI_JSON: &str = include_str!("../openapi.json");

/// Every endpoint with its method: to tell a wrong method (405) from a wrong path (404).
/// A path ending in `/` takes a parameter after it.
pub const ROUTES: &[(&str, &str)] = &[
    ("GET", "/api/openapi.json"),
    ("GET", "/api/maps"),
    ("GET", "/api/scene"),
    ("GET", "/api/geometry"),
    ("GET", "/api/export"),
    ("GET", "/api/rays/"),
    ("POST", "/api/check"),
    ("POST", "/api/count"),
    ("POST", "/api/trajectories"),
    ("POST", "/api/detector"),
    ("POST", "/api/paths"),
    ("POST", "/api/sql"),
];
