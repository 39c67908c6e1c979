//! What every request shares: the served maps, the token, the names this server answers to,
//! and the slots that bound how much work runs at once.

use std::sync::Arc;
use std::time::Duration;

use hyper::Request;
use hyper::body::Incoming;
use tokio::sync::Semaphore;

use crate::error::{Error, Result};
use crate::maps::Maps;

#[derive(Debug)]
pub struct State {
    pub maps: Maps,
    pub token: String,
    /// `Host` values accepted: the address and port served, and `localhost` on loopback.
    pub hosts: Vec<String>,
    /// Served on every address (`--bind 0.0.0.0`): any IP address with the port is accepted
    /// as `Host` too. A DNS-rebinding page comes under a name, never an IP literal.
    pub any_ip_port: Option<u16>,
    /// Queries and decodes running at once; the others wait for a slot. Each answer is
    /// capped, so memory is bounded by the slots times the largest answer.
    pub slots: Arc<Semaphore>,
    /// The ray report's polarization states, where the server was given the scenes.
    pub ray_states: Option<crate::RayStates>,
}

/// How long a request waits for a slot before it is answered 503.
const SLOT_WAIT: Duration = Duration::from_secs(120);

impl State {
    /// Whether the request carries the token: `Authorization: Bearer T`, `X-Raymap-Token: T`
    /// or `?token=T` (downloads started by a link cannot send headers).
    pub fn token_ok(&self, req: &Request<Incoming>) -> bool {
        let h = req.headers();
        let bearer = h
            .get(hyper::header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        let header = h.get("x-raymap-token").and_then(|v| v.to_str().ok());
        let query = req
            .uri()
            .query()
            .and_then(|q| q.split('&').find_map(|p| p.strip_prefix("token=")));
        [bearer, header, query]
            .into_iter()
            .flatten()
            .any(|t| same(t.trim().as_bytes(), self.token.as_bytes()))
    }

    /// Whether `host` (a `Host` header) names this server.
    pub fn host_ok(&self, host: &str) -> bool {
        self.hosts.iter().any(|h| h.eq_ignore_ascii_case(host))
            || self.any_ip_port.is_some_and(|port| {
                host.parse::<std::net::SocketAddr>()
                    .is_ok_and(|a| a.port() == port)
            })
    }

    /// Run `work` on a blocking thread once a slot is free; it gets the state.
    pub async fn work<T: Send + 'static>(
        self: &Arc<Self>,
        work: impl FnOnce(&State) -> Result<T> + Send + 'static,
    ) -> Result<T> {
        let permit = tokio::time::timeout(SLOT_WAIT, Arc::clone(&self.slots).acquire_owned())
            .await
            .map_err(|_| Error::status(503, "the server is busy: try again"))?
            .map_err(|_| Error::status(503, "the server is shutting down"))?;
        let state = Arc::clone(self);
        tokio::task::spawn_blocking(move || {
            let out = work(&state);
            drop(permit);
            out
        })
        .await
        .map_err(|e| {
            Error::Io(std::io::Error::other(format!(
                "a request's work failed: {e}"
            )))
        })?
    }
}

/// Constant-time comparison, so that the token cannot be guessed byte by byte from timings.
fn same(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// A fresh token: 128 random bits as hex.
pub fn new_token() -> std::io::Result<String> {
    let mut b = [0u8; 16];
    getrandom::fill(&mut b).map_err(|e| std::io::Error::other(e.to_string()))?;
    Ok(b.iter().map(|x| format!("{x:02x}")).collect())
}
