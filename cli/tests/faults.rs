//! Faults while tracing, with the real binary: a full disk (a file-size limit makes every
//! write past it fail as a full disk would), an unwritable output, and readers of a map that
//! is being traced.

mod common;

use common::{example, raymap, text, traced_lens};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// Every committed file of a map and its bytes (hidden temporary files excluded).
fn committed_files(map: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for dir in ["segments", "colours", "hits", "rays", "detector_results"] {
        for e in std::fs::read_dir(map.join(dir)).expect("table dir") {
            let e = e.expect("entry");
            let name = e.file_name().to_string_lossy().to_string();
            if !name.starts_with('.') {
                out.insert(
                    format!("{dir}/{name}"),
                    std::fs::read(e.path()).expect("read"),
                );
            }
        }
    }
    out
}

fn verified_rays(map: &str) -> u64 {
    let o = raymap(&["verify", map]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    let after = &t[t.find("parts, ").expect("verify line") + 7..];
    after[..after.find(" rays").expect("rays")]
        .parse()
        .expect("count")
}

#[test]
fn a_full_disk_fails_the_run_and_keeps_what_was_there() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let before = committed_files(&map);
    assert!(before.len() >= 5);
    // Writes past 100 KiB fail with EFBIG ("File too large"), SIGXFSZ ignored: the appended
    // run's first part file hits the limit as it would hit a full disk.
    let script = format!(
        "trap '' XFSZ; ulimit -f 200; exec '{}' trace '{}' -o '{m}' --append --rays 200000",
        env!("CARGO_BIN_EXE_raymap"),
        example("lens.toml").display()
    );
    let o = Command::new("sh")
        .args(["-c", &script])
        .output()
        .expect("sh");
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(t.contains("File too large") && t.contains(m), "{t}");
    assert_eq!(t.matches("File too large").count(), 1, "said once: {t}");
    // What was there is untouched and reads back whole; the run is marked interrupted.
    assert_eq!(committed_files(&map), before);
    assert_eq!(verified_rays(m), 20000);
    let info = text(&raymap(&["info", m]));
    assert!(info.contains("(interrupted)"), "{info}");
    // A later append continues (and clears the failed run's leftovers).
    let o = raymap(&[
        "trace",
        example("lens.toml").to_str().expect("utf8"),
        "-o",
        m,
        "--append",
        "--rays",
        "1000",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(verified_rays(m), 21000);
}

#[test]
fn an_unwritable_output_is_a_clear_error_and_creates_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("not-a-dir");
    std::fs::write(&file, b"x").expect("write");
    let out = file.join("lens.raymap");
    let o = raymap(&[
        "trace",
        example("lens.toml").to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--rays",
        "1000",
    ]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(
        t.contains("not-a-dir") && t.contains("Not a directory"),
        "{t}"
    );
    assert_eq!(std::fs::read(&file).expect("read"), b"x");
}

#[test]
fn readers_of_a_map_being_traced_see_whole_parts() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("lens.raymap");
    let m = map.to_str().expect("utf8");
    let mut child = Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args([
            "trace",
            example("lens.toml").to_str().expect("utf8"),
            "-o",
            m,
            "--rays",
            "400000",
            "--threads",
            "1",
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("trace");
    let mut seen = Vec::new();
    while child.try_wait().expect("wait").is_none() {
        if map.join("raymap.json").exists() {
            // Every read while the writer works: whole parts only, each reads back exactly.
            seen.push(verified_rays(m));
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(child.wait().expect("trace").success());
    let last = verified_rays(m);
    assert_eq!(last, 400000);
    assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
    // A part is 4 chunks of 8,192 rays: a reader sees whole parts or nothing of them.
    assert!(
        seen.iter().all(|&n| n % 32768 == 0 || n == last),
        "{seen:?}"
    );
    assert!(
        seen.iter().any(|&n| n > 0 && n < last),
        "no read happened mid-run: {seen:?}"
    );
}
