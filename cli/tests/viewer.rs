//! The viewer page in a real headless Chromium (`serve/web/test/viewer.test.mjs`, Node's test
//! runner with playwright-core) and the API fuzzed from its OpenAPI document (schemathesis),
//! both against `raymap serve` on the shipped lens example. The README's test command
//! installs Chromium, the npm packages and schemathesis; where one is missing these tests
//! fail and say so: they never pass by skipping.

mod common;

use common::server::Server;
use common::traced_lens;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn web() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../serve/web")
}

fn need(program: &str, why: &str) {
    let found = Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        found,
        "`{program}` is not installed: {why}. Run the README's test command (`.ci/deps` installs it)."
    );
}

/// Run `cmd` for at most `limit`, killed beyond it with every process it started (node's
/// test runner runs each file in a child process, which starts Chromium: killing node alone
/// left them drawing, and slowed every later test); its output, and whether it succeeded.
fn bounded(mut cmd: Command, limit: Duration) -> (bool, String) {
    use std::os::unix::process::CommandExt;
    let out = tempfile::NamedTempFile::new().expect("tmp");
    let f = out.reopen().expect("reopen");
    let mut child = cmd
        .process_group(0)
        .stdout(f.try_clone().expect("clone"))
        .stderr(f)
        .spawn()
        .expect("spawn");
    let start = Instant::now();
    let ok = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status.success();
        }
        if start.elapsed() > limit {
            // The process group that `process_group(0)` made, led by the child.
            let _ = Command::new("kill")
                .args(["-KILL", "--", &format!("-{}", child.id())])
                .status();
            let _ = child.kill();
            let _ = child.wait();
            break false;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let text = std::fs::read_to_string(out.path()).unwrap_or_default();
    (ok, text)
}

/// Run the browser test files `files` (under serve/web) against `raymap serve` on `map`
/// (started with `--scene scene` where one is given, passed on as RAYMAP_SCENE), for at most
/// `limit`.
fn in_chromium(map: &Path, scene: Option<&Path>, files: &[&str], limit: Duration) {
    // One browser at a time: software WebGL takes every core, and two side by side took
    // the scale test past its bound (its frames 2-4x slower than at stop 47).
    static ONE_BROWSER: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _alone = ONE_BROWSER
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    need("node", "the browser tests run on Node's test runner");
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    assert!(
        Path::new(&chromium).exists(),
        "{chromium} does not exist: the browser tests need Debian's `chromium` package. Run the README's test command (`.ci/deps` installs it)."
    );
    assert!(
        web().join("node_modules/playwright-core").is_dir(),
        "serve/web/node_modules is missing: run `npm ci --prefix serve/web` (the README's test command does)"
    );
    let scene_args: Vec<&str> = scene
        .iter()
        .flat_map(|p| ["--scene", p.to_str().expect("utf8")])
        .collect();
    let s = Server::start_with(map, &scene_args);
    let mut cmd = Command::new("node");
    if let Some(p) = scene {
        cmd.env("RAYMAP_SCENE", p);
    }
    cmd.current_dir(web())
        .args(["--test", "--test-concurrency=1"])
        .args(files)
        .env("RAYMAP_URL", &s.url)
        .env("RAYMAP_MAP", map)
        .env("RAYMAP_BIN", env!("CARGO_BIN_EXE_raymap"))
        .env("CHROMIUM", &chromium);
    let (ok, out) = bounded(cmd, limit);
    println!("{out}");
    assert!(
        ok,
        "the browser tests failed (or ran past {} s):\n{out}",
        limit.as_secs()
    );
    assert!(out.contains("# fail 0"), "{out}");
}

#[test]
fn the_viewer_in_headless_chromium() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    in_chromium(
        &map,
        Some(&common::example("lens.toml")),
        &["test/unit.test.mjs", "test/viewer.test.mjs"],
        Duration::from_secs(300),
    );
}

/// The seed's keypad, traced as the README's example says (200,000 rays).
#[test]
fn the_keypad_in_headless_chromium() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = common::traced_keypad(dir.path(), None);
    in_chromium(
        &map,
        None,
        &["test/keypad.test.mjs"],
        Duration::from_secs(300),
    );
}

/// 20,000 and 200,000 rays on screen, on a lens map of 200,000: drawn, with the answer and
/// frame times printed.
#[test]
fn the_viewer_at_200000_rays() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "200000");
    // Software WebGL draws 200,000 rays in seconds a frame (5-18 s on 2 cores, as the
    // machine's speed drifts): a longer bound.
    in_chromium(
        &map,
        None,
        &["test/scale.test.mjs"],
        Duration::from_secs(900),
    );
}

#[test]
fn the_api_fuzzed_from_its_openapi_document() {
    need(
        "schemathesis",
        "the API is fuzzed by schemathesis (from PyPI)",
    );
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let s = Server::start(&map);
    let schema = format!("http://{}/api/openapi.json?token={}", s.addr, s.token);
    let mut cmd = Command::new("schemathesis");
    cmd.current_dir(dir.path())
        .args(["run", &schema])
        .args(["--url", &format!("http://{}", s.addr)])
        .args(["-H", &format!("Authorization: Bearer {}", s.token)])
        // Bounded per CI run: a fixed seed, a few examples per operation, a time budget.
        .args(["--seed", "17", "--max-examples", "10", "--max-time", "60"])
        .args(["--workers", "2", "--request-timeout", "60"])
        // Strings that the schema allows are not all criteria or SQL: a 400 for them is
        // right, so `positive_data_acceptance` does not apply.
        .args([
            "--checks",
            "all",
            "--exclude-checks",
            "positive_data_acceptance",
        ])
        .env("SCHEMATHESIS_HOOKS", "")
        .env("NO_COLOR", "1");
    let (ok, out) = bounded(cmd, Duration::from_secs(180));
    println!("{out}");
    assert!(
        ok,
        "schemathesis found problems (or ran past its bound):\n{out}"
    );
    // And the server still serves.
    assert_eq!(s.get("/api/maps").status, 200);
}

#[test]
fn the_committed_bundle_is_built_from_the_sources() {
    // `cargo build` serves serve/web/dist/viewer.js as committed; it must be what
    // `npm run build` makes of serve/web/src now.
    assert!(
        web().join("node_modules/.bin/esbuild").exists(),
        "serve/web/node_modules is missing: run `npm ci --prefix serve/web` (the README's test command does)"
    );
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("viewer.js");
    let mut cmd = Command::new(web().join("node_modules/.bin/esbuild"));
    cmd.current_dir(web())
        .args([
            "src/main.js",
            "--bundle",
            "--minify",
            "--format=iife",
            "--target=es2020",
            "--legal-comments=eof",
        ])
        .arg(format!("--outfile={}", out.display()));
    let (ok, text) = bounded(cmd, Duration::from_secs(60));
    assert!(ok, "esbuild: {text}");
    let package = std::fs::read_to_string(web().join("package.json")).expect("package.json");
    assert!(
        package.contains("esbuild src/main.js --bundle --minify --format=iife --target=es2020 --legal-comments=eof --outfile=dist/viewer.js"),
        "the build script in package.json changed: change this test with it"
    );
    assert!(
        std::fs::read(&out).expect("built")
            == std::fs::read(web().join("dist/viewer.js")).expect("committed"),
        "serve/web/dist/viewer.js is stale: run `npm run build --prefix serve/web` and commit it"
    );
}
