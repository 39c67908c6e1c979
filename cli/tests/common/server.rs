//! `raymap serve` as the tests use it: started on 127.0.0.1 with an ephemeral port, stopped
//! when dropped, and a plain HTTP/1.1 client over a socket (no client library: the tests see
//! the bytes the server sends).
#![allow(dead_code)]

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

pub struct Server {
    child: Child,
    /// What the server wrote to stderr so far (its request log).
    log: std::sync::Arc<std::sync::Mutex<String>>,
    pub addr: SocketAddr,
    pub token: String,
    pub url: String,
}

impl Server {
    /// Serve `path` (a map or a directory of maps); waits until it listens (30 s at most).
    pub fn start(path: &Path) -> Server {
        Server::start_with(path, &[])
    }

    /// [`Server::start`] with more arguments to `raymap serve`.
    pub fn start_with(path: &Path, extra: &[&str]) -> Server {
        Server::start_env(path, extra, &[])
    }

    /// [`Server::start_with`] with more environment variables.
    pub fn start_env(path: &Path, extra: &[&str], env: &[(String, String)]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_raymap"))
            .args(["serve", path.to_str().expect("utf8"), "--port", "0"])
            .args(extra)
            .envs(env.iter().map(|(k, v)| (k, v)))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("start raymap serve");
        let stdout = child.stdout.take().expect("stdout");
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::Builder::new()
            .name("serve-stdout".into())
            .spawn(move || {
                let mut lines = BufReader::new(stdout).lines();
                let first = lines.next().and_then(Result::ok);
                let _ = tx.send(first);
                for _ in lines {}
            })
            .expect("thread");
        // The request log goes to stderr; drain it so the server never blocks on it.
        let stderr = child.stderr.take().expect("stderr");
        let log = std::sync::Arc::new(std::sync::Mutex::new(String::new()));
        let sink = std::sync::Arc::clone(&log);
        std::thread::Builder::new()
            .name("serve-log".into())
            .spawn(move || {
                for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                    let mut l = sink.lock().unwrap_or_else(|e| e.into_inner());
                    l.push_str(&line);
                    l.push('\n');
                }
            })
            .expect("thread");
        let line = match rx.recv_timeout(Duration::from_secs(30)) {
            Ok(Some(l)) => l,
            other => {
                let _ = child.kill();
                panic!("raymap serve printed no URL within 30 s: {other:?}");
            }
        };
        // "serving MAP at http://127.0.0.1:PORT/?token=T"
        let url = line.split_whitespace().last().expect("a URL").to_string();
        let rest = url.strip_prefix("http://").expect("http URL");
        let (host, query) = rest.split_once('/').expect("a path");
        let token = query.strip_prefix("?token=").expect("a token").to_string();
        Server {
            child,
            log,
            addr: host.parse().expect("an address"),
            token,
            url,
        }
    }

    /// The server's log so far.
    pub fn log(&self) -> String {
        self.log.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// A request with the token and the right Host.
    pub fn call(&self, method: &str, path: &str, body: Option<&str>) -> Reply {
        let auth = format!("Bearer {}", self.token);
        self.raw(method, path, &[("Authorization", auth.as_str())], body)
    }

    pub fn get(&self, path: &str) -> Reply {
        self.call("GET", path, None)
    }

    pub fn post(&self, path: &str, body: &serde_json::Value) -> Reply {
        self.call("POST", path, Some(&body.to_string()))
    }

    /// A request with exactly these headers (Host is added unless given).
    pub fn raw(
        &self,
        method: &str,
        path: &str,
        headers: &[(&str, &str)],
        body: Option<&str>,
    ) -> Reply {
        let mut s = TcpStream::connect(self.addr).expect("connect");
        s.set_read_timeout(Some(Duration::from_secs(120)))
            .expect("timeout");
        let mut req = format!("{method} {path} HTTP/1.1\r\nConnection: close\r\n");
        if !headers.iter().any(|(k, _)| k.eq_ignore_ascii_case("host")) {
            req += &format!("Host: {}\r\n", self.addr);
        }
        for (k, v) in headers {
            req += &format!("{k}: {v}\r\n");
        }
        let body = body.unwrap_or("");
        if method == "POST" {
            req += &format!(
                "Content-Type: application/json\r\nContent-Length: {}\r\n",
                body.len()
            );
        }
        req += "\r\n";
        s.write_all(req.as_bytes()).expect("send");
        s.write_all(body.as_bytes()).expect("send body");
        let mut raw = Vec::new();
        s.read_to_end(&mut raw).expect("read the answer");
        Reply::parse(&raw)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[derive(Debug)]
pub struct Reply {
    pub status: u16,
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl Reply {
    fn parse(raw: &[u8]) -> Reply {
        let end = raw
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .expect("a header block");
        let head = String::from_utf8_lossy(&raw[..end]).to_string();
        let mut lines = head.lines();
        let status: u16 = lines
            .next()
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|c| c.parse().ok())
            .expect("a status line");
        let headers: Vec<(String, String)> = lines
            .filter_map(|l| l.split_once(':'))
            .map(|(k, v)| (k.trim().to_ascii_lowercase(), v.trim().to_string()))
            .collect();
        let mut body = raw[end + 4..].to_vec();
        if headers
            .iter()
            .any(|(k, v)| k == "transfer-encoding" && v.contains("chunked"))
        {
            body = dechunk(&body);
        }
        Reply {
            status,
            headers,
            body,
        }
    }

    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).to_string()
    }

    pub fn json(&self) -> serde_json::Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", self.text()))
    }

    /// The lines of a streamed (NDJSON) answer.
    pub fn lines(&self) -> Vec<serde_json::Value> {
        self.text()
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| serde_json::from_str(l).expect("a JSON line"))
            .collect()
    }

    /// The bulk answer's header and its arrays' bytes by name.
    pub fn wire(
        &self,
    ) -> (
        serde_json::Value,
        std::collections::BTreeMap<String, Vec<u8>>,
    ) {
        let b = &self.body;
        assert_eq!(&b[..4], b"RMB1", "bulk answer: {}", self.text());
        let h = u32::from_le_bytes(b[4..8].try_into().expect("4")) as usize;
        let meta: serde_json::Value = serde_json::from_slice(&b[8..8 + h]).expect("header");
        let data = &b[8 + h..];
        let mut arrays = std::collections::BTreeMap::new();
        for a in meta["arrays"].as_array().expect("arrays") {
            let size = match a["type"].as_str().expect("type") {
                "u8" => 1,
                "f32" | "u32" => 4,
                "u64" => 8,
                t => panic!("type {t}"),
            };
            let off = a["offset"].as_u64().expect("offset") as usize;
            let len = a["length"].as_u64().expect("length") as usize * size;
            assert_eq!(off % 8, 0, "aligned");
            arrays.insert(
                a["name"].as_str().expect("name").to_string(),
                data[off..off + len].to_vec(),
            );
        }
        (meta, arrays)
    }
}

fn dechunk(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    while let Some(i) = b.windows(2).position(|w| w == b"\r\n") {
        let size_text = String::from_utf8_lossy(&b[..i]).to_string();
        let size = usize::from_str_radix(size_text.split(';').next().unwrap_or("0").trim(), 16)
            .expect("chunk size");
        if size == 0 {
            break;
        }
        out.extend_from_slice(&b[i + 2..i + 2 + size]);
        b = &b[i + 2 + size + 2..];
    }
    out
}

pub fn f32s(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().expect("4")))
        .collect()
}

pub fn u32s(b: &[u8]) -> Vec<u32> {
    b.chunks_exact(4)
        .map(|c| u32::from_le_bytes(c.try_into().expect("4")))
        .collect()
}

pub fn u64s(b: &[u8]) -> Vec<u64> {
    b.chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().expect("8")))
        .collect()
}
