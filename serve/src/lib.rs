//! `raymap serve`: a ray map behind a local HTTP API, and the viewer page that uses it.
//!
//! - [`error`]: the crate's error and its HTTP status;
//! - [`wire`]: bulk answers as little-endian arrays behind a JSON header;
//! - [`maps`]: the served maps, opened again when their committed parts change;
//! - [`state`]: what requests share (maps, token, accepted hosts, work slots);
//! - [`reply`]: how answers are sent (JSON, bulk, downloads, streamed lines, errors);
//! - [`api`]: the endpoints, on the library calls the CLI makes;
//! - [`http`]: connections, guards (Host, Origin, token, body size), routing, logging;
//! - [`assets`]: the page, its script and the OpenAPI document, built into the binary.
//!
//! Each module uses only those above it in this list. `docs/api.md` documents the API.

pub mod api;
pub mod assets;
pub mod error;
pub mod http;
pub mod maps;
pub mod reply;
pub mod state;
pub mod wire;

pub use error::{Error, Result};

use std::net::{IpAddr, SocketAddr};
use std::path::PathBuf;
use std::sync::Arc;

/// How to serve.
#[derive(Debug, Clone)]
pub struct Options {
    /// A ray map, or a directory of ray maps.
    pub path: PathBuf,
    pub bind: IpAddr,
    /// 0: any free port.
    pub port: u16,
    /// The token to require (default: a fresh random one).
    pub token: Option<String>,
    pub query: raymap_sql::QueryOptions,
    /// Leave damaged parts out instead of failing.
    pub skip_damaged: bool,
    /// Requests doing work at once (the rest wait).
    pub slots: usize,
    /// What a ray's report adds that its map does not store (its polarization states, from
    /// the ray traced again): given by the caller, which knows the tracer.
    pub ray_states: Option<RayStates>,
}

/// A ray's states, computed from its map and stored report: a JSON array, or why not.
pub type RayStatesFn = dyn Fn(
        &raymap_format::RayMap,
        &raymap_format::report::RayReport,
    ) -> std::result::Result<serde_json::Value, String>
    + Send
    + Sync;

/// [`RayStatesFn`] shared by the requests; it says nothing of itself in `Debug`.
#[derive(Clone)]
pub struct RayStates(pub Arc<RayStatesFn>);

impl std::fmt::Debug for RayStates {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RayStates")
    }
}

/// Where the server listens, once it does.
#[derive(Debug, Clone)]
pub struct Listening {
    pub addr: SocketAddr,
    pub token: String,
    /// The viewer's address, with the token.
    pub url: String,
    /// Maps served when it started.
    pub maps: usize,
}

/// Serve until the process ends; `ready` is called once the socket listens.
pub fn run(options: Options, ready: impl FnOnce(&Listening)) -> Result<()> {
    let maps = maps::Maps::new(&options.path, options.query, options.skip_damaged)?;
    let count = maps.names()?.len();
    let token = match options.token {
        Some(t) if t.len() >= 16 && t.bytes().all(|b| b.is_ascii_alphanumeric()) => t,
        Some(_) => {
            return Err(Error::bad(
                "--token: at least 16 letters and digits (the default is a fresh random one)",
            ));
        }
        None => state::new_token()?,
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        let at = SocketAddr::new(options.bind, options.port);
        let listener = tokio::net::TcpListener::bind(at).await.map_err(|e| {
            Error::Io(std::io::Error::new(
                e.kind(),
                format!("listening on {at}: {e} (another --port, or --port 0 for any free one)"),
            ))
        })?;
        let addr = listener.local_addr()?;
        let port = addr.port();
        let hosts = match options.bind {
            IpAddr::V4(ip) if ip.is_loopback() => {
                vec![format!("{ip}:{port}"), format!("localhost:{port}")]
            }
            IpAddr::V6(ip) if ip.is_loopback() => {
                vec![format!("[{ip}]:{port}"), format!("localhost:{port}")]
            }
            IpAddr::V4(ip) => vec![format!("{ip}:{port}")],
            IpAddr::V6(ip) => vec![format!("[{ip}]:{port}")],
        };
        let any_ip_port = options.bind.is_unspecified().then_some(port);
        let mut hosts = hosts;
        if any_ip_port.is_some() {
            hosts.push(format!("localhost:{port}"));
        }
        // On every address, the URL names loopback (which is served too).
        let url = if options.bind.is_unspecified() {
            format!("http://127.0.0.1:{port}/?token={token}")
        } else {
            format!("http://{}/?token={token}", hosts[0])
        };
        let state = Arc::new(state::State {
            maps,
            token: token.clone(),
            hosts,
            any_ip_port,
            slots: Arc::new(tokio::sync::Semaphore::new(options.slots.max(1))),
            ray_states: options.ray_states,
        });
        ready(&Listening {
            addr,
            token,
            url,
            maps: count,
        });
        http::serve(listener, state).await?;
        Ok(())
    })
}
