//! How answers are sent: JSON, bulk bytes, downloads, streamed lines, errors; and the
//! query string of a request, decoded.

use std::convert::Infallible;

use bytes::Bytes;
use http_body_util::combinators::UnsyncBoxBody;
use http_body_util::{BodyExt, Full, StreamBody};
use hyper::Response;
use hyper::StatusCode;
use hyper::body::Frame;
use hyper::header::{self, HeaderValue};

use crate::error::{Error, Result};

pub type Body = UnsyncBoxBody<Bytes, Infallible>;

/// The query string, decoded.
#[derive(Debug, Default, Clone)]
pub struct Query(Vec<(String, String)>);

impl Query {
    pub fn parse(q: &str) -> Query {
        Query(
            q.split('&')
                .filter(|p| !p.is_empty())
                .map(|p| {
                    let (k, v) = p.split_once('=').unwrap_or((p, ""));
                    (decode(k), decode(v))
                })
                .collect(),
        )
    }

    pub fn get(&self, key: &str) -> Option<&str> {
        self.0
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// A whole number, or a 400 that names the parameter.
    pub fn number(&self, key: &str) -> Result<Option<usize>> {
        self.get(key)
            .map(|v| {
                v.parse()
                    .map_err(|_| Error::bad(format!("`{key}={v}`: expected a whole number")))
            })
            .transpose()
    }
}

/// Percent-decoding (`+` is a space, as forms send it).
fn decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3])
                    .ok()
                    .and_then(|h| u8::from_str_radix(h, 16).ok());
                match hex {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn full(b: impl Into<Bytes>) -> Body {
    Full::new(b.into()).boxed_unsync()
}

fn with_headers(mut r: Response<Body>, content_type: &str) -> Response<Body> {
    let h = r.headers_mut();
    if let Ok(v) = HeaderValue::from_str(content_type) {
        h.insert(header::CONTENT_TYPE, v);
    }
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    h.insert(
        "x-content-type-options",
        HeaderValue::from_static("nosniff"),
    );
    r
}

fn status(code: u16) -> StatusCode {
    StatusCode::from_u16(code).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR)
}

pub fn asset(text: &'static str, content_type: &str) -> Response<Body> {
    let mut r = with_headers(Response::new(full(text)), content_type);
    // The page may run only its own script: no other site's, no inline code.
    r.headers_mut().insert(
        "content-security-policy",
        HeaderValue::from_static(
            "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; frame-ancestors 'none'",
        ),
    );
    r
}

pub fn json_bytes(code: u16, b: Bytes) -> Response<Body> {
    let mut r = with_headers(Response::new(full(b)), "application/json");
    *r.status_mut() = status(code);
    r
}

pub fn json(v: &serde_json::Value) -> Response<Body> {
    json_bytes(200, Bytes::from(v.to_string()))
}

pub fn binary(b: Vec<u8>, content_type: &str, filename: Option<&str>) -> Response<Body> {
    let mut r = with_headers(Response::new(full(b)), content_type);
    if let Some(name) = filename
        && let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"{name}\""))
    {
        r.headers_mut().insert(header::CONTENT_DISPOSITION, v);
    }
    r
}

pub fn error_response(e: &Error) -> Response<Body> {
    json_bytes(e.http_status(), Bytes::from(e.body().to_string()))
}

/// A streamed answer: newline-delimited JSON, one line per message sent on the channel.
/// When the client goes away the receiver is dropped and the sender sees it.
pub fn ndjson(rx: tokio::sync::mpsc::Receiver<serde_json::Value>) -> Response<Body> {
    let stream = futures::stream::unfold(rx, |mut rx| async move {
        let v = rx.recv().await?;
        let mut line = v.to_string();
        line.push('\n');
        Some((Ok::<_, Infallible>(Frame::data(Bytes::from(line))), rx))
    });
    with_headers(
        Response::new(StreamBody::new(stream).boxed_unsync()),
        "application/x-ndjson",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_decoding() {
        assert_eq!(decode("a%20b+c"), "a b c");
        assert_eq!(decode("%28x%29"), "(x)");
        assert_eq!(decode("100%"), "100%");
        assert_eq!(decode("%zz"), "%zz");
        assert_eq!(decode("%e2%88%9e"), "\u{221e}");
    }
}
