//! Ray maps on object storage (`s3://bucket/prefix`), against an S3-compatible server that
//! the test starts on 127.0.0.1: moto's (PyPI, installed by `.ci/deps`). The objects are
//! checked with an independent client (boto3), the commands against the same map traced
//! locally; a shard whose upload is killed midway is refused by merge, and traced again.

mod common;

use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{example, manifest, map_files as files, text};

/// A moto S3 server on 127.0.0.1, stopped when dropped.
struct Moto {
    child: Child,
    port: u16,
}

impl Moto {
    fn start() -> Moto {
        let ok = Command::new("python3")
            .args(["-c", "import moto.server, boto3"])
            .status()
            .is_ok_and(|s| s.success());
        assert!(
            ok,
            "python3 cannot import moto.server and boto3: run the README's test command (`.ci/deps` installs moto[server])"
        );
        // A free port: bound, read and let go (moto takes no port 0).
        let port = TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .expect("a free port")
            .port();
        let child = Command::new("python3")
            .args([
                "-m",
                "moto.server",
                "-H",
                "127.0.0.1",
                "-p",
                &port.to_string(),
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start moto");
        let mut m = Moto { child, port };
        let start = Instant::now();
        while TcpStream::connect(("127.0.0.1", port)).is_err() {
            if let Ok(Some(s)) = m.child.try_wait() {
                panic!("the moto server exited at once ({s})");
            }
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "the moto server did not listen on 127.0.0.1:{port} within 60 s"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        m.create_bucket("maps");
        m
    }

    fn endpoint(&self) -> String {
        format!("http://127.0.0.1:{}", self.port)
    }

    /// What a raymap process needs to reach the server.
    fn env(&self) -> Vec<(String, String)> {
        [
            ("AWS_ENDPOINT_URL", self.endpoint().as_str()),
            ("AWS_ALLOW_HTTP", "true"),
            ("AWS_ACCESS_KEY_ID", "testing"),
            ("AWS_SECRET_ACCESS_KEY", "testing"),
            ("AWS_REGION", "us-east-1"),
        ]
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .to_vec()
    }

    /// moto takes unsigned requests: a bucket is one PUT.
    fn create_bucket(&self, name: &str) {
        let mut s = TcpStream::connect(("127.0.0.1", self.port)).expect("connect");
        write!(
            s,
            "PUT /{name} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
            self.port
        )
        .expect("send");
        let mut reply = String::new();
        let _ = s.read_to_string(&mut reply);
        assert!(reply.starts_with("HTTP/1.1 200"), "create bucket: {reply}");
    }

    /// A slow way to the same server: a proxy on 127.0.0.1 that passes each connection's
    /// request bytes at `bytes_per_s` (a thin uplink), so that an upload takes long enough
    /// to be killed midway whatever this machine's speed.
    fn throttled(&self, bytes_per_s: u64) -> Vec<(String, String)> {
        let listener = TcpListener::bind("127.0.0.1:0").expect("bind the proxy");
        let proxy = listener.local_addr().expect("address").port();
        let server = self.port;
        std::thread::Builder::new()
            .name("s3-proxy".into())
            .spawn(move || {
                for client in listener.incoming().map_while(Result::ok) {
                    let Ok(upstream) = TcpStream::connect(("127.0.0.1", server)) else {
                        continue;
                    };
                    let pipe = |mut from: TcpStream, mut to: TcpStream, rate: Option<u64>| {
                        move || {
                            let mut buf = [0u8; 16 * 1024];
                            while let Ok(n) = from.read(&mut buf) {
                                if n == 0 || to.write_all(&buf[..n]).is_err() {
                                    break;
                                }
                                if let Some(r) = rate {
                                    std::thread::sleep(Duration::from_secs_f64(
                                        n as f64 / r as f64,
                                    ));
                                }
                            }
                            let _ = to.shutdown(std::net::Shutdown::Write);
                        }
                    };
                    let (c2, u2) = (
                        client.try_clone().expect("clone"),
                        upstream.try_clone().expect("clone"),
                    );
                    for (name, f) in [
                        (
                            "s3-up",
                            Box::new(pipe(client, upstream, Some(bytes_per_s)))
                                as Box<dyn FnOnce() + Send>,
                        ),
                        ("s3-down", Box::new(pipe(u2, c2, None))),
                    ] {
                        std::thread::Builder::new()
                            .name(name.into())
                            .spawn(f)
                            .expect("proxy thread");
                    }
                }
            })
            .expect("proxy");
        let mut env = self.env();
        for (k, v) in &mut env {
            if k == "AWS_ENDPOINT_URL" {
                *v = format!("http://127.0.0.1:{proxy}");
            }
        }
        env
    }

    fn raymap(&self, args: &[&str]) -> Output {
        self.command(args).output().expect("run raymap")
    }

    fn command(&self, args: &[&str]) -> Command {
        let mut c = Command::new(env!("CARGO_BIN_EXE_raymap"));
        c.args(args).envs(self.env());
        c
    }

    /// Every object under `s3://maps/prefix/`, downloaded by boto3 into `dir`.
    fn download(&self, prefix: &str, dir: &Path) {
        let script = r#"
import sys, os, boto3
endpoint, prefix, out = sys.argv[1:4]
s3 = boto3.client("s3", endpoint_url=endpoint, aws_access_key_id="testing",
                  aws_secret_access_key="testing", region_name="us-east-1")
n = 0
for page in s3.get_paginator("list_objects_v2").paginate(Bucket="maps", Prefix=prefix + "/"):
    for o in page.get("Contents", []):
        rel = o["Key"][len(prefix) + 1:]
        path = os.path.join(out, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        s3.download_file("maps", o["Key"], path)
        n += 1
print(n)
"#;
        let o = Command::new("python3")
            .args(["-c", script, &self.endpoint(), prefix, p(dir)])
            .output()
            .expect("python3");
        assert!(o.status.success(), "download: {}", text(&o));
    }
}

impl Drop for Moto {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn p(path: &Path) -> &str {
    path.to_str().expect("utf8")
}

fn ok_out(o: &Output) -> Vec<u8> {
    assert!(o.status.success(), "{}", text(o));
    o.stdout.clone()
}

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "{}", text(o));
    text(o)
}

fn assert_same_map(got: &Path, want: &Path, what: &str) {
    let (g, w) = (files(got), files(want));
    assert_eq!(
        g.iter().map(|f| &f.0).collect::<Vec<_>>(),
        w.iter().map(|f| &f.0).collect::<Vec<_>>(),
        "{what}: the same files"
    );
    for (a, b) in g.iter().zip(&w) {
        assert!(a.1 == b.1, "{what}: {} differs", a.0);
    }
    assert_eq!(manifest(got), manifest(want), "{what}: the manifest");
}

fn trace_args<'a>(scene: &'a Path, out: &'a str, rays: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["trace", p(scene), "-o", out, "--rays", rays];
    a.extend_from_slice(extra);
    a
}

#[test]
fn a_map_traced_into_s3_reads_as_the_local_one() {
    let s3 = Moto::start();
    let dir = tempfile::tempdir().expect("tmp");
    let lens = example("lens.toml");
    let local = dir.path().join("local");
    ok(&s3.raymap(&trace_args(&lens, p(&local), "100000", &[])));
    let url = "s3://maps/lens/run1";
    let t = ok(&s3.raymap(&trace_args(&lens, url, "100000", &[])));
    assert!(t.contains("uploaded") && t.contains(url), "{t}");

    // The objects, as another S3 client sees them, are the local map's files.
    let down = dir.path().join("down");
    s3.download("lens/run1", &down);
    assert_same_map(&down, &local, "uploaded");

    // Every reading command answers as on the map's files here.
    let criterion = "refraction(lens1) >= 2 and not tir(lens2)";
    let commands: Vec<Vec<&str>> = vec![
        vec!["info"],
        vec!["info", "--json"],
        vec!["verify"],
        vec!["select", criterion, "--count"],
        vec!["select", "detected(sensor)", "--limit", "20"],
        // Decided on the path tables alone, which a store's scan reads side by side.
        vec!["select", "refraction(lens1) >= 2", "--limit", "1000"],
        vec!["sql", "SELECT count(*) AS n, sum(flux) AS f FROM hits"],
        vec![
            "sql",
            "SELECT r.ray_id, count(*) AS vertices FROM segments s JOIN rays r ON s.ray_id = r.ray_id GROUP BY r.ray_id ORDER BY vertices DESC, r.ray_id LIMIT 5",
        ],
        vec!["paths", "--top", "5"],
        vec!["paths", "--where", "detected(sensor)", "--json"],
        vec!["detector", "sensor"],
        vec!["report", "17"],
    ];
    for c in &commands {
        let run = |map: &str| {
            let mut args = vec![c[0], map];
            args.extend_from_slice(&c[1..]);
            // What the command answers (stdout); its timing line on stderr differs.
            let o = s3.raymap(&args);
            ok(&o);
            String::from_utf8_lossy(&o.stdout).replace(map, "MAP")
        };
        // Against the downloaded copy: the same bytes, the manifest's wall time included.
        let (a, b) = (run(url), run(p(&down)));
        assert_eq!(a, b, "raymap {} differs between s3 and local", c.join(" "));
    }
    // Exports (pictures and glTF read the geometry and the rays) are the same bytes; a
    // picture's title names its map.
    for name in ["rays.glb", "rays.svg"] {
        let (a, b) = (dir.path().join(format!("s3-{name}")), dir.path().join(name));
        for (map, out) in [(url, &a), (p(&down), &b)] {
            ok(&s3.raymap(&["export", map, "--where", criterion, "-o", p(out)]));
        }
        let (a, b) = (std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
        let a = String::from_utf8_lossy(&a).replace(url, "MAP");
        let b = String::from_utf8_lossy(&b).replace(p(&down), "MAP");
        assert!(a == b, "export {name} differs");
    }
    // The server reads it too: the count of a criterion equals the CLI's.
    let server = common::server::Server::start_env(Path::new(url), &[], &s3.env());
    let r = server.post(
        "/api/count",
        &serde_json::json!({ "criterion": "detected(sensor)" }),
    );
    assert_eq!(r.status, 200, "{}", r.text());
    let mut merged = serde_json::json!({});
    for line in r.lines() {
        for (k, v) in line.as_object().expect("an object") {
            merged[k] = v.clone();
        }
    }
    let o = s3.raymap(&["select", p(&local), "detected(sensor)", "--count"]);
    let want = String::from_utf8_lossy(&ok_out(&o)).trim().to_string();
    assert_eq!(merged["rays"].to_string(), want, "served count: {merged}");
    drop(server);

    // A finished map is not written over; a missing one is named.
    let o = s3.raymap(&trace_args(&lens, url, "1000", &[]));
    assert!(
        !o.status.success() && text(&o).contains("already holds a ray map"),
        "{}",
        text(&o)
    );
    let o = s3.raymap(&["info", "s3://maps/nothing/here"]);
    assert!(
        !o.status.success() && text(&o).contains("s3://maps/nothing/here is not a ray map"),
        "{}",
        text(&o)
    );
}

#[test]
fn shards_traced_into_s3_merge_into_the_single_machine_map() {
    let s3 = Moto::start();
    let dir = tempfile::tempdir().expect("tmp");
    let prism = example("prism.toml");
    let single = dir.path().join("single");
    ok(&s3.raymap(&trace_args(&prism, p(&single), "250000", &[])));
    let shards: Vec<String> = (0..3).map(|k| format!("s3://maps/run/shard{k}")).collect();
    for (k, url) in shards.iter().enumerate() {
        let shard = format!("{k}/3");
        ok(&s3.raymap(&trace_args(
            &prism,
            url,
            "250000",
            &["--shard", &shard, "--threads", "1"],
        )));
    }
    // Merged in the store (parts copied there, not through this machine) and to a local
    // directory: both are the single-machine map.
    let mut args = vec!["merge"];
    args.extend(shards.iter().map(String::as_str));
    let remote: Vec<&str> = args
        .iter()
        .copied()
        .chain(["-o", "s3://maps/run/merged"])
        .collect();
    ok(&s3.raymap(&remote));
    let down = dir.path().join("merged-down");
    s3.download("run/merged", &down);
    assert_same_map(&down, &single, "merged in the store");
    let local = dir.path().join("merged-local");
    let here: Vec<&str> = args.iter().copied().chain(["-o", p(&local)]).collect();
    ok(&s3.raymap(&here));
    assert_same_map(&local, &single, "merged here");
    // A merge over a finished map is refused.
    let o = s3.raymap(&remote);
    assert!(
        !o.status.success() && text(&o).contains("already exists"),
        "{}",
        text(&o)
    );
}

#[test]
fn a_shard_upload_killed_midway_is_refused_then_traced_again() {
    let s3 = Moto::start();
    let dir = tempfile::tempdir().expect("tmp");
    let lens = example("lens.toml");
    // 2,000,000 rays, all saved: 62 parts, 31 a shard, 85 MB for shard 1 to upload.
    let rays = "2000000";
    let single = dir.path().join("single");
    ok(&s3.raymap(&trace_args(&lens, p(&single), rays, &["--save", rays])));
    let s0 = dir.path().join("s0");
    ok(&s3.raymap(&trace_args(
        &lens,
        p(&s0),
        rays,
        &["--save", rays, "--shard", "0/2"],
    )));
    let url = "s3://maps/killed/shard1";
    let args = trace_args(&lens, url, rays, &["--save", rays, "--shard", "1/2"]);
    // Through a 2 MB/s uplink a connection (the upload runs 8 at once): some 5 s for the
    // 85 MB, of which the first part takes a fraction.
    let mut child = Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args(&args)
        .envs(s3.throttled(2 << 20))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start");
    // Killed once the upload has committed a part (a `rays` object) and before it ends.
    let start = Instant::now();
    let parts = loop {
        assert!(
            child.try_wait().expect("wait").is_none(),
            "the shard's upload finished before it could be killed: this machine is too fast for the test's 31 parts"
        );
        let o = s3.raymap(&["info", url, "--json"]);
        if o.status.success() {
            let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
            let parts = j["parts"].as_u64().unwrap_or(0);
            if parts >= 1 {
                break parts;
            }
        }
        assert!(
            start.elapsed() < Duration::from_secs(300),
            "no upload within 300 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    child.kill().expect("kill");
    let _ = child.wait();
    // Readable, and said to be interrupted; merge refuses it.
    let t = ok(&s3.raymap(&["info", url]));
    assert!(t.contains("interrupted") || t.contains("incomplete"), "{t}");
    let o = s3.raymap(&["info", url, "--json"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let now = j["parts"].as_u64().expect("parts");
    assert!(
        (parts..31).contains(&now),
        "{now} parts of 31 after the kill: {j}"
    );
    ok(&s3.raymap(&["verify", url]));
    // The objects of parts whose `rays` object never came (other engines' globs would read
    // them) are removed in the store by --repair; the committed parts stay.
    ok(&s3.raymap(&["verify", "--repair", url]));
    let o = s3.raymap(&["info", url, "--json"]);
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(j["uncommitted_files"], serde_json::json!([]), "{j}");
    assert_eq!(j["parts"].as_u64(), Some(now), "{j}");
    let merged = dir.path().join("m1");
    let o = s3.raymap(&["merge", p(&s0), url, "-o", p(&merged)]);
    assert!(
        !o.status.success() && text(&o).contains("was interrupted"),
        "{}",
        text(&o)
    );
    assert!(!merged.exists());
    // The same command again replaces the interrupted upload; the merge is then whole.
    let t = ok(&s3.raymap(&args));
    assert!(t.contains("interrupted run; it is replaced"), "{t}");
    let merged = dir.path().join("m2");
    ok(&s3.raymap(&["merge", p(&s0), url, "-o", p(&merged)]));
    assert_same_map(&merged, &single, "after the retry");
    let _: PathBuf = merged;
}
