//! The HTTP side: connections, the guards every request passes (Host, Origin, token, body
//! size), routing, one log line per request, and the bodies answers are sent in.

use std::convert::Infallible;
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Instant;

use bytes::Bytes;
use http_body_util::{BodyExt, Limited};
use hyper::body::Incoming;
use hyper::header;
use hyper::{Method, Request, Response};
use hyper_util::rt::TokioIo;
use tokio::net::TcpListener;

use crate::api;
use crate::error::{Error, Result};
use crate::reply::{Body, Query, asset, error_response, json_bytes};
use crate::state::State;

/// The largest request body accepted (criteria and SQL are short).
const MAX_BODY: usize = 1 << 20;

/// Accept connections until the process ends.
pub async fn serve(listener: TcpListener, state: Arc<State>) -> std::io::Result<()> {
    loop {
        let (stream, peer) = match listener.accept().await {
            Ok(x) => x,
            // Out of file descriptors and the like: wait and go on serving.
            Err(e) => {
                eprintln!("accept: {e}");
                tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                continue;
            }
        };
        let state = Arc::clone(&state);
        tokio::spawn(async move {
            let service = hyper::service::service_fn(move |req| {
                let state = Arc::clone(&state);
                async move { Ok::<_, Infallible>(handle(state, req, peer).await) }
            });
            // A client that goes away mid-answer ends its connection here, nothing else.
            let _ = hyper::server::conn::http1::Builder::new()
                .serve_connection(TokioIo::new(stream), service)
                .await;
        });
    }
}

async fn handle(state: Arc<State>, req: Request<Incoming>, peer: SocketAddr) -> Response<Body> {
    let start = Instant::now();
    let method = req.method().clone();
    // Logged without the query: it may hold the token.
    let path = req.uri().path().to_string();
    let response = match guard(&state, &req) {
        Ok(()) => match route(&state, req).await {
            Ok(r) => r,
            Err(e) => error_response(&e),
        },
        Err(e) => error_response(&e),
    };
    eprintln!(
        "{peer} {method} {path} {} {:.1} ms",
        response.status().as_u16(),
        start.elapsed().as_secs_f64() * 1e3
    );
    response
}

/// Host (against DNS rebinding), Origin (no other site may call), and the token for the API.
fn guard(state: &State, req: &Request<Incoming>) -> Result<()> {
    let host = req
        .headers()
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .unwrap_or("");
    if !state.host_ok(host) {
        return Err(Error::status(
            403,
            format!(
                "Host `{host}` is not this server's ({}): requests through another name are refused",
                state.hosts.join(", ")
            ),
        ));
    }
    if let Some(origin) = req.headers().get(header::ORIGIN) {
        let origin = origin.to_str().unwrap_or("");
        let same = origin
            .strip_prefix("http://")
            .is_some_and(|h| h.eq_ignore_ascii_case(host) && state.host_ok(h));
        if !same {
            return Err(Error::status(
                403,
                format!("cross-origin requests are refused (Origin `{origin}`)"),
            ));
        }
    }
    if req.uri().path().starts_with("/api/") && !state.token_ok(req) {
        return Err(Error::status(
            401,
            "missing or wrong token: send `Authorization: Bearer TOKEN` (or `?token=TOKEN`) with the token `raymap serve` printed",
        ));
    }
    Ok(())
}

async fn route(state: &Arc<State>, req: Request<Incoming>) -> Result<Response<Body>> {
    let method = req.method().clone();
    let path = req.uri().path().to_string();
    let query = Query::parse(req.uri().query().unwrap_or(""));
    let is = |m: &Method, p: &str| method == *m && path == p;
    if is(&Method::GET, "/") || is(&Method::GET, "/index.html") {
        return Ok(asset(crate::assets::INDEX_HTML, "text/html; charset=utf-8"));
    }
    if is(&Method::GET, "/viewer.js") {
        return Ok(asset(
            crate::assets::VIEWER_JS,
            "text/javascript; charset=utf-8",
        ));
    }
    if !path.starts_with("/api/") {
        return Err(Error::status(404, format!("no page `{path}`")));
    }
    let body = if method == Method::POST {
        read_body(req).await?
    } else {
        Bytes::new()
    };
    let s = Arc::clone(state);
    match (method.as_str(), path.as_str()) {
        ("GET", "/api/openapi.json") => Ok(json_bytes(
            200,
            Bytes::from_static(crate::assets::OPENAPI_JSON.as_bytes()),
        )),
        ("GET", "/api/maps") => api::maps(s).await,
        ("GET", "/api/scene") => api::scene(s, query).await,
        ("GET", "/api/geometry") => api::geometry(s, query).await,
        ("GET", "/api/export") => api::export(s, query).await,
        ("GET", p) if p.starts_with("/api/rays/") => {
            let id = &p["/api/rays/".len()..];
            let id: u64 = id
                .parse()
                .map_err(|_| Error::bad(format!("`{id}` is not a ray id (a whole number)")))?;
            api::ray(s, query, id).await
        }
        ("POST", "/api/check") => api::check(s, parse(&body)?).await,
        ("POST", "/api/count") => api::count(s, parse(&body)?).await,
        ("POST", "/api/trajectories") => api::trajectories(s, parse(&body)?).await,
        ("POST", "/api/detector") => api::detector(s, parse(&body)?).await,
        ("POST", "/api/paths") => api::paths(s, parse(&body)?).await,
        ("POST", "/api/sql") => api::sql(s, parse(&body)?).await,
        (m, p) => {
            let known = crate::assets::ROUTES
                .iter()
                .find(|(_, rp)| *rp == p || (rp.ends_with('/') && p.starts_with(rp)));
            match known {
                // 405 names the method that would do, as RFC 9110 asks, in `Allow` too.
                Some((km, _)) => {
                    let e = Error::status(405, format!("{p} takes {km}, not {m}"));
                    let mut r = error_response(&e);
                    r.headers_mut()
                        .insert(header::ALLOW, header::HeaderValue::from_static(km));
                    Ok(r)
                }
                None => Err(Error::status(
                    404,
                    format!("no endpoint `{p}` (see /api/openapi.json)"),
                )),
            }
        }
    }
}

async fn read_body(req: Request<Incoming>) -> Result<Bytes> {
    match Limited::new(req.into_body(), MAX_BODY).collect().await {
        Ok(b) => Ok(b.to_bytes()),
        Err(e) if e.is::<http_body_util::LengthLimitError>() => Err(Error::status(
            413,
            format!("request body over {MAX_BODY} bytes"),
        )),
        Err(e) => Err(Error::bad(format!("reading the request body: {e}"))),
    }
}

/// A JSON request body into its type; unknown fields are refused by name.
fn parse<T: serde::de::DeserializeOwned>(body: &[u8]) -> Result<T> {
    let v: serde_json::Value =
        serde_json::from_slice(body).map_err(|e| Error::bad(format!("request body: {e}")))?;
    // Serde would also fill a struct from an array of its fields in order; the API takes
    // objects only.
    if !v.is_object() {
        return Err(Error::bad("request body: expected a JSON object"));
    }
    serde_json::from_value(v).map_err(|e| Error::bad(format!("request body: {e}")))
}
