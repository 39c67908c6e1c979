//! Helpers shared by the CLI test binaries: run `raymap`, trace the shipped examples.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub mod server;

pub fn raymap(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args(args)
        .output()
        .expect("run raymap")
}

pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

pub fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(name)
}

/// Trace the shipped example `scene` into `map` with more arguments; fails the test if the
/// trace fails.
pub fn trace(scene: &str, map: &Path, extra: &[&str]) {
    let mut args = vec![
        "trace".to_string(),
        example(scene).to_str().expect("utf8").to_string(),
        "-o".to_string(),
        map.to_str().expect("utf8").to_string(),
    ];
    args.extend(extra.iter().map(|a| a.to_string()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = raymap(&args);
    assert!(o.status.success(), "{}", text(&o));
}

/// Cut a file to half its length (a damaged part).
pub fn truncate_half(path: &Path) {
    let len = std::fs::metadata(path).expect("file").len();
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(path)
        .expect("open");
    f.set_len(len / 2).expect("truncate");
}

pub fn traced_lens(dir: &Path, rays: &str) -> PathBuf {
    let map = dir.join("lens.raymap");
    let o = raymap(&[
        "trace",
        example("lens.toml").to_str().expect("utf8"),
        "-o",
        map.to_str().expect("utf8"),
        "--rays",
        rays,
    ]);
    assert!(o.status.success(), "{}", text(&o));
    map
}

pub fn stdout_line(o: &Output) -> String {
    assert!(o.status.success(), "{}", text(o));
    String::from_utf8_lossy(&o.stdout).trim().to_string()
}
