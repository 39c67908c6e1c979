//! The Python package (issue 34, docs/python.md): built by pip through maturin on the
//! workspace's compiled dependencies (a build that compiles Arrow, Parquet or DataFusion
//! again fails here), installed into a temporary directory, and tested by pytest
//! (`python/tests/`) against this CLI's answers on a traced lens example. pip, maturin,
//! pytest, numpy, pyarrow, polars and duckdb come from `.ci/deps`; where one is missing the
//! test fails and names it.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Run `cmd` to its end (at most `limit`), its output captured; fails the test on a timeout.
fn run_bounded(cmd: &mut Command, limit: Duration, what: &str) -> (bool, String) {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{what}: could not start: {e}"));
    let out = child.stdout.take().expect("stdout");
    let err = child.stderr.take().expect("stderr");
    let read = |mut r: Box<dyn std::io::Read + Send>| {
        std::thread::Builder::new()
            .name("python-test-output".into())
            .spawn(move || {
                let mut s = String::new();
                let _ = r.read_to_string(&mut s);
                s
            })
            .expect("a thread to read the output")
    };
    let (o, e) = (read(Box::new(out)), read(Box::new(err)));
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "{what}: still running after {} s; stopped. Output so far:\n{}",
                limit.as_secs(),
                o.join().unwrap_or_default()
            );
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let text = format!(
        "{}{}",
        o.join().unwrap_or_default(),
        e.join().unwrap_or_default()
    );
    (status.success(), text)
}

fn require_python_modules(modules: &[&str]) {
    let probe = format!("import {}", modules.join(", "));
    let o = Command::new("python3")
        .args(["-c", &probe])
        .output()
        .expect("python3 is needed for the Python package's tests (README: the test command)");
    assert!(
        o.status.success(),
        "the Python package's tests need {}: run `.ci/deps` (the README's test command does): {}",
        modules.join(", "),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn the_python_package_builds_on_the_workspace_and_passes_its_tests() {
    require_python_modules(&["maturin", "pytest", "numpy", "pyarrow", "polars", "duckdb"]);
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("repository")
        .to_path_buf();
    let dir = tempfile::tempdir().expect("tempdir");
    let site = dir.path().join("site");
    // `pip install ./python`, as the README says, into a directory of its own; without build
    // isolation so that the installed maturin (from .ci/deps) builds it, offline.
    let start = Instant::now();
    let (ok, log) = run_bounded(
        Command::new("python3")
            .args([
                "-m",
                "pip",
                "install",
                "--no-build-isolation",
                "--no-deps",
                "--no-cache-dir",
                "--disable-pip-version-check",
                "-v",
                "--target",
            ])
            .arg(&site)
            .arg(repo.join("python")),
        Duration::from_secs(1200),
        "pip install ./python",
    );
    assert!(ok, "pip install ./python failed:\n{log}");
    let built_s = start.elapsed().as_secs_f64();
    // The package's build reuses the workspace's: the heavy dependencies compiled again
    // would mean another set of features (or flags), and half an hour on 2 cores.
    let again: Vec<&str> = log
        .lines()
        .filter(|l| {
            let l = l.trim_start();
            ["arrow", "parquet", "datafusion", "object_store", "tokio "]
                .iter()
                .any(|c| l.starts_with(&format!("Compiling {c}")))
        })
        .collect();
    assert!(
        again.is_empty(),
        "building the Python package compiled the workspace's dependencies again:\n{}",
        again.join("\n")
    );
    eprintln!("pip install ./python: {built_s:.1} s");
    // The map the tests read: the lens example, traced by the CLI.
    let map = common::traced_lens(dir.path(), "100000");
    let (ok, log) = run_bounded(
        Command::new("python3")
            .args(["-m", "pytest", "-q", "-p", "no:cacheprovider", "-rfE"])
            .arg(repo.join("python/tests"))
            .env("PYTHONPATH", &site)
            .env("RAYMAP_BIN", env!("CARGO_BIN_EXE_raymap"))
            .env("RAYMAP_REPO", &repo)
            .env("RAYMAP_MAP", &map)
            .current_dir(dir.path()),
        Duration::from_secs(900),
        "pytest python/tests",
    );
    eprintln!("{log}");
    assert!(ok, "pytest python/tests failed:\n{log}");
}
