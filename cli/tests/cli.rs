//! The `raymap` binary end to end: what a user types and what they see.

mod common;

use common::{example, raymap, stdout_line, text, traced_lens};
use std::path::{Path, PathBuf};
use std::process::Command;

fn traced_prism(dir: &Path) -> PathBuf {
    let map = dir.join("prism.raymap");
    let o = raymap(&[
        "trace",
        example("prism.toml").to_str().expect("utf8"),
        "-o",
        map.to_str().expect("utf8"),
        "--rays",
        "20000",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("traced 20000 of 20000 rays (spectral)"),
        "{}",
        text(&o)
    );
    map
}

#[test]
fn trace_info_verify() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_prism(dir.path());
    let m = map.to_str().expect("utf8");
    let info = raymap(&["info", m]);
    assert!(info.status.success(), "{}", text(&info));
    let t = text(&info);
    assert!(
        t.contains("20000 rays") && t.contains("B/segment") && t.contains("N-BK7 (n_d 1.516800)"),
        "{t}"
    );
    let json = raymap(&["info", m, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).expect("json");
    assert_eq!(v["rays"], 20000);
    assert_eq!(v["runs"][0]["colour"]["kind"], "spectral");
    assert!(v["bytes_per_segment"].as_f64().expect("number") > 0.0);
    let report = raymap(&["report", m, "3"]);
    let t = text(&report);
    assert!(
        report.status.success()
            && t.contains("ray 3 (run 0), source white_beam")
            && t.contains("refraction+dispersion")
            && t.contains("on prism/entry")
            && t.contains("through N-BK7 (n = 1.5"),
        "{t}"
    );
    let rj: serde_json::Value =
        serde_json::from_slice(&raymap(&["report", m, "3", "--json"]).stdout).expect("json");
    assert_eq!(rj["vertices"][0]["events"][0], "emitted");
    let missing = raymap(&["report", m, "20000"]);
    assert!(
        text(&missing).contains("ray 20000 is not saved in this map (saved ids: 0..=19999)"),
        "{}",
        text(&missing)
    );
    let det = raymap(&["detector", m, "screen"]);
    assert!(
        det.status.success()
            && text(&det).contains("detector screen (120x40 cells")
            && text(&det).contains("uniformity"),
        "{}",
        text(&det)
    );
    let png = dir.path().join("screen.png");
    let o = raymap(&["detector", m, "screen", "-o", png.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", text(&o));
    let bytes = std::fs::read(&png).expect("png written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let o = raymap(&[
        "detector",
        m,
        "screen",
        "-o",
        dir.path().join("x.jpg").to_str().expect("utf8"),
    ]);
    assert!(
        o.status.code() == Some(1)
            && text(&o).contains("x.jpg: the grid is written as .png (image), .csv or .parquet"),
        "{}",
        text(&o)
    );
    let whole = raymap(&[
        "detector",
        m,
        "screen",
        "--region",
        "rect(0, 0, 1, 1)",
        "--region",
        "rect(0, 0, 0.01, 0.01)",
    ]);
    let t = text(&whole);
    assert!(
        t.contains("region rect(0, 0, 1, 1):") && t.contains("100.00% of the detector's flux"),
        "{t}"
    );
    assert!(
        t.contains("region rect(0, 0, 0.01, 0.01): 0.000000e0 W, 0.00%"),
        "{t}"
    );
    let bad = raymap(&["detector", m, "screen", "--region", "rect(0, 0, 1)"]);
    assert!(
        bad.status.code() == Some(1) && text(&bad).contains("3 numbers given, 4 expected"),
        "{}",
        text(&bad)
    );
    let csv = raymap(&["detector", m, "screen", "--format", "csv"]);
    assert_eq!(
        String::from_utf8_lossy(&csv.stdout).lines().count(),
        1 + 120 * 40
    );
    let ok = raymap(&["verify", m]);
    assert!(
        ok.status.success() && text(&ok).contains("ok:"),
        "{}",
        text(&ok)
    );
}

#[test]
fn existing_map_is_never_overwritten() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_prism(dir.path());
    let before = std::fs::read(map.join("raymap.json")).expect("read");
    let o = raymap(&[
        "trace",
        example("prism.toml").to_str().expect("utf8"),
        "-o",
        map.to_str().expect("utf8"),
        "--rays",
        "10",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).contains("already exists; choose another output or append"),
        "{}",
        text(&o)
    );
    assert_eq!(
        std::fs::read(map.join("raymap.json")).expect("read"),
        before
    );
}

#[test]
fn verify_names_a_truncated_part() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_prism(dir.path());
    let victim = map.join("hits/part-0000-000000.parquet");
    let len = std::fs::metadata(&victim).expect("meta").len();
    std::fs::OpenOptions::new()
        .write(true)
        .open(&victim)
        .expect("open")
        .set_len(len - 100)
        .expect("truncate");
    let o = raymap(&["verify", map.to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        text(&o).contains("hits/part-0000-000000.parquet") && text(&o).contains("damaged"),
        "{}",
        text(&o)
    );
    let info = raymap(&["info", map.to_str().expect("utf8")]);
    assert_eq!(info.status.code(), Some(1));
    assert!(
        text(&info).contains("part-0000-000000.parquet"),
        "{}",
        text(&info)
    );
}

#[test]
fn a_missing_scene_file_is_named() {
    // One test per class of mistake is in tests/bad_scenes.rs; here, a missing scene file.
    let dir = tempfile::tempdir().expect("tmp");
    let o = raymap(&[
        "trace",
        dir.path().join("missing.toml").to_str().expect("utf8"),
        "-o",
        "x",
    ]);
    assert!(
        text(&o).contains("missing.toml") && text(&o).contains("No such file"),
        "{}",
        text(&o)
    );
}

/// Other engines read the tables as they are: pyarrow opens every table directory as a
/// dataset and sees the rows `raymap info` reports, the declared sort order and zstd, and
/// reads every file with its own page CRC check on (and refuses a damaged page with it).
#[test]
fn pyarrow_reads_every_table() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_prism(dir.path());
    let json = raymap(&["info", map.to_str().expect("utf8"), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).expect("json");
    let script = r#"
import json, sys
import pyarrow.dataset as ds, pyarrow.parquet as pq
root, expected = sys.argv[1], json.loads(sys.argv[2])
out = {}
for table in ["segments", "colours", "hits", "rays"]:
    d = ds.dataset(f"{root}/{table}", format="parquet")
    t = d.to_table()
    out[table] = t.num_rows
    f = pq.ParquetFile(d.files[0])
    rg = f.metadata.row_group(0)
    assert rg.column(0).compression == "ZSTD", rg.column(0).compression
    assert rg.sorting_columns and rg.sorting_columns[0].column_index == 0, rg.sorting_columns
seg = ds.dataset(f"{root}/segments", format="parquet").to_table(columns=["ray_id", "seg"])
ids = seg.column("ray_id").to_pylist()
assert ids == sorted(ids)
det = pq.read_table(f"{root}/detector_results")
out["detector_results"] = det.num_rows
assert out == expected, (out, expected)
# Every file with pyarrow's own page CRC check on (Arrow C++ verifies data and dictionary
# pages): our checksums are the ones the spec defines.
import glob, os, shutil, tempfile
files = sorted(glob.glob(f"{root}/**/*.parquet", recursive=True))
assert any("/paths/" in f for f in files) and any(f.endswith("geometry.parquet") for f in files), files
for f in files:
    pq.read_table(f, page_checksum_verification=True)
    meta = pq.ParquetFile(f).metadata.metadata
    assert meta[b"raymap.page_crc"] == b"crc32", (f, meta)
# A flipped byte at the end of a column chunk (its last page's stored bytes): pyarrow with
# verification refuses it, so the check above is not vacuous.
seg = sorted(glob.glob(f"{root}/segments/*.parquet"))[0]
col = pq.ParquetFile(seg).metadata.row_group(0).column(1)
bad = os.path.join(tempfile.mkdtemp(), "bad.parquet")
shutil.copy(seg, bad)
with open(bad, "r+b") as fh:
    start = col.dictionary_page_offset or col.data_page_offset
    at = start + col.total_compressed_size - 2
    fh.seek(at); b = fh.read(1); fh.seek(at); fh.write(bytes([b[0] ^ 0x10]))
try:
    pq.read_table(bad, page_checksum_verification=True)
    raise SystemExit("pyarrow read a damaged page without complaint")
except OSError as e:
    assert "CRC" in str(e) or "checksum" in str(e).lower(), e
print("pyarrow ok", out)
"#;
    let expected = serde_json::json!({
        "segments": v["tables"]["segments"]["rows"],
        "colours": v["tables"]["colours"]["rows"],
        "hits": v["tables"]["hits"]["rows"],
        "rays": v["tables"]["rays"]["rows"],
        "detector_results": 120 * 40 * 7,
    });
    let o = Command::new("python3")
        .args([
            "-c",
            script,
            map.to_str().expect("utf8"),
            &expected.to_string(),
        ])
        .output()
        .expect("python3 must be installed (see README)");
    assert!(
        o.status.success(),
        "pyarrow could not read the map (is pyarrow installed? see README): {}",
        text(&o)
    );
    assert!(text(&o).contains("pyarrow ok"), "{}", text(&o));
}

#[test]
fn selection_flags_name_unknown_sources() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("k.raymap");
    let scene = example("keypad/keypad.toml");
    let o = raymap(&[
        "trace",
        scene.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--rays",
        "100",
        "--sources",
        "led_bak",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).contains("unknown source `led_bak`; did you mean `led_back`?"),
        "{}",
        text(&o)
    );
    assert!(!out.exists());
    let o = raymap(&[
        "trace",
        scene.to_str().expect("utf8"),
        "-o",
        out.to_str().expect("utf8"),
        "--rays",
        "500",
        "--sources",
        "led_front",
        "--detectors",
        "over_key1",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value =
        serde_json::from_slice(&raymap(&["info", out.to_str().expect("utf8"), "--json"]).stdout)
            .expect("json");
    assert_eq!(v["runs"][0]["rays_requested"], 500);
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("raymap.json")).expect("manifest"))
            .expect("json");
    assert_eq!(m["runs"][0]["sources"], serde_json::json!([0]));
    assert_eq!(m["runs"][0]["detectors"], serde_json::json!([0]));
}

/// A trace killed with SIGKILL leaves a map whose committed parts all read back whole and
/// equal an uninterrupted run's rays for the ids they hold; `--append` then continues with
/// new ids and removes what the killed writer left half-written.
#[test]
fn sigkill_loses_only_open_parts_and_append_continues() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("killed.raymap");
    // Parts of 4 chunks (32,768 rays), as the scene says, so parts commit within the first
    // second of a long run (the automatic size would give 64 parts of 780 k rays).
    let scene = dir.path().join("prism.toml");
    let text_of = std::fs::read_to_string(example("prism.toml")).expect("example");
    std::fs::write(&scene, format!("{text_of}part_chunks = 4\n")).expect("scene");
    let mut child = Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args([
            "trace",
            scene.to_str().expect("utf8"),
            "-o",
            map.to_str().expect("utf8"),
            "--rays",
            "50000000",
            "--threads",
            "2",
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    // Kill once a few parts are committed (their `rays` files exist).
    let start = std::time::Instant::now();
    loop {
        let committed = std::fs::read_dir(map.join("rays"))
            .map(|d| {
                d.filter_map(Result::ok)
                    .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
                    .count()
            })
            .unwrap_or(0);
        if committed >= 3 || start.elapsed().as_secs() > 60 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().expect("SIGKILL");
    child.wait().expect("reap");

    let m = map.to_str().expect("utf8");
    let verify = raymap(&["verify", m]);
    assert!(verify.status.success(), "{}", text(&verify));
    let info: serde_json::Value =
        serde_json::from_slice(&raymap(&["info", m, "--json"]).stdout).expect("json");
    let rays = info["rays"].as_u64().expect("rays");
    // Only the first 200,000 rays are saved (the scene's `rays`, which `save` defaults to), so
    // part 6 holds 3,392 and, being short, may commit among the first three: count what each
    // committed part must hold.
    let committed: Vec<u64> = std::fs::read_dir(map.join("rays"))
        .expect("rays dir")
        .filter_map(Result::ok)
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let index = name.strip_prefix("part-0000-")?.strip_suffix(".parquet")?;
            index.parse().ok()
        })
        .collect();
    assert!(committed.len() >= 3, "parts committed: {committed:?}");
    let expected: u64 = committed
        .iter()
        .map(|&p| 200_000u64.saturating_sub(p * 32768).min(32768))
        .sum();
    assert_eq!(rays, expected, "rays in the committed parts {committed:?}");
    assert_eq!(info["runs"][0]["complete"], false);

    // The same run stopped cleanly by a time limit holds the same rays for the same ids.
    let clean = dir.path().join("clean.raymap");
    let o = raymap(&[
        "trace",
        scene.to_str().expect("utf8"),
        "-o",
        clean.to_str().expect("utf8"),
        "--rays",
        "50000000",
        "--time-limit",
        "0.5",
        "--threads",
        "2",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let killed = raymap_format::RayMap::open(&map).expect("open killed");
    let clean = raymap_format::RayMap::open(&clean).expect("open clean");
    let mut compared = 0;
    for id in [0u64, 1, 32767, 32768, 65535, 70000] {
        if let (Some(a), Some(b)) = (killed.ray(id).expect("read"), clean.ray(id).expect("read")) {
            assert_eq!(a, b, "ray {id}");
            compared += 1;
        }
    }
    assert!(compared >= 2, "{compared} rays compared");

    let o = raymap(&[
        "trace",
        scene.to_str().expect("utf8"),
        "-o",
        m,
        "--rays",
        "1000",
        "--append",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let after = raymap_format::RayMap::open(&map).expect("open");
    assert!(after.uncommitted().is_empty(), "{:?}", after.uncommitted());
    assert_eq!(after.manifest().runs[1].first_ray_id, 50_000_000);
    assert!(after.ray(50_000_000).expect("read").is_some());
    assert_eq!(after.ray_count(), rays + 1000);
}

#[test]
fn output_from_the_scene_and_a_warning_for_a_dark_detector() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("far.raymap");
    let scene = dir.path().join("far.toml");
    std::fs::write(
        &scene,
        format!(
            "[[sources]]\nname = \"p\"\nkind = \"spot\"\nposition = [0.0, 0.0, 0.0]\ndirection = [0.0, 0.0, 1.0]\nhalf_angle_deg = 10.0\npower_w = 1.0\n[[detectors]]\nname = \"behind\"\ncenter = [0.0, 0.0, -50.0]\nnormal = [0.0, 0.0, 1.0]\nsize = [10.0, 10.0]\nresolution = [2, 2]\n[simulation]\nrays = 1000\noutput = {:?}\n",
            out.to_str().expect("utf8")
        ),
    )
    .expect("write");
    let o = raymap(&["trace", scene.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(out.join("raymap.json").exists());
    assert!(
        text(&o).contains("warning: detector `behind` received no light"),
        "{}",
        text(&o)
    );
    assert!(text(&o).contains("rays ended: left 1000"), "{}", text(&o));
    let o = raymap(&["trace", example("prism.toml").to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("no output: give -o MAP"), "{}", text(&o));
}

#[test]
fn select_and_sql_agree_on_a_traced_lens() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let m = map.to_str().expect("utf8");
    let count = |c: &str| -> u64 {
        stdout_line(&raymap(&["select", m, c, "--count"]))
            .parse()
            .expect("a count")
    };
    // The criterion, select_rays inside SQL, and hand-written SQL give one answer.
    let twice = count("refraction(lens1) >= 2");
    assert!(twice > 100, "{twice}");
    let via_udtf = stdout_line(&raymap(&[
        "sql",
        m,
        "SELECT count(*) AS n FROM select_rays('refraction(lens1) >= 2')",
        "--format",
        "csv",
    ]));
    assert_eq!(via_udtf, format!("n\n{twice}"));
    let by_hand = stdout_line(&raymap(&[
        "sql",
        m,
        "SELECT count(*) AS n FROM (SELECT s.ray_id FROM segments s JOIN objects o ON s.object = o.object \
         WHERE o.name = 'lens1' AND has_event(s.events, 'refraction') GROUP BY s.ray_id HAVING count(*) >= 2)",
        "--format",
        "csv",
    ]));
    assert_eq!(by_hand, format!("n\n{twice}"));

    // NOT over rays without any hit row: complements add up to every ray.
    let inside = count("detected(sensor, ellipse(0.5, 0.5, 0.2, 0.2))");
    let outside = count("not detected(sensor, ellipse(0.5, 0.5, 0.2, 0.2))");
    assert!(inside > 0 && outside > 0, "{inside} {outside}");
    assert_eq!(inside + outside, 3000);

    // --limit gives the first ids of the full selection; -o writes them as Parquet.
    let all = stdout_line(&raymap(&["select", m, "crossed(housing) or tir"]));
    let all: Vec<&str> = all.lines().collect();
    assert!(all.len() > 10, "{}", all.len());
    let first = stdout_line(&raymap(&[
        "select",
        m,
        "crossed(housing) or tir",
        "--limit",
        "7",
    ]));
    assert_eq!(first.lines().collect::<Vec<_>>(), all[..7]);
    let ids = dir.path().join("ids.parquet");
    let o = raymap(&[
        "select",
        m,
        "crossed(housing) or tir",
        "-o",
        ids.to_str().expect("utf8"),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let reader = parquet::file::reader::SerializedFileReader::new(
        std::fs::File::open(&ids).expect("ids file"),
    )
    .expect("parquet");
    use parquet::file::reader::FileReader;
    assert_eq!(
        reader.metadata().file_metadata().num_rows() as usize,
        all.len()
    );

    // The JSON form round-trips through the command line.
    let j = raymap(&[
        "select",
        m,
        "source(white_beam) and not crossed(lens2.edge) and specular",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&j.stdout).expect("json");
    let again = raymap(&["select", m, &v["criterion"].to_string(), "--json"]);
    let w: serde_json::Value = serde_json::from_slice(&again.stdout).expect("json");
    assert_eq!(v["ray_ids"], w["ray_ids"]);
    assert_eq!(v["selected"], w["selected"]);

    let explain = stdout_line(&raymap(&[
        "select",
        m,
        "crossed(lens3.edge) = 1",
        "--explain",
    ]));
    assert!(
        explain.contains("logical_plan") && explain.contains("physical_plan"),
        "{explain}"
    );

    // SQL output formats and a Parquet result.
    let json = stdout_line(&raymap(&[
        "sql",
        m,
        "SELECT name, object FROM objects ORDER BY object",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(v[3]["name"], "housing");
    let table = stdout_line(&raymap(&["sql", m, "SELECT name FROM detectors"]));
    assert!(table.contains("| sensor |"), "{table}");
    let out = dir.path().join("rays.parquet");
    let o = raymap(&[
        "sql",
        m,
        "SELECT * FROM rays WHERE hits > 0",
        "-o",
        out.to_str().expect("utf8"),
    ]);
    assert!(o.status.success() && out.exists(), "{}", text(&o));
}

#[test]
fn query_errors_name_the_column_and_the_tables() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "200");
    let m = map.to_str().expect("utf8");
    let o = raymap(&["select", m, "refraction(lens1) and crossed(lens4)"]);
    assert_eq!(o.status.code(), Some(1));
    let t = text(&o);
    assert!(
        t.contains("column 31")
            && t.contains("unknown object `lens4`")
            && t.contains("did you mean `lens1`"),
        "{t}"
    );
    let o = raymap(&["select", m, "refraction(lens1.rim)"]);
    assert!(
        text(&o).contains("unknown face `rim` of object `lens1`") && text(&o).contains("front"),
        "{}",
        text(&o)
    );
    let o = raymap(&["select", m, "ended(specular)"]);
    assert!(
        text(&o).contains("unknown terminal event `specular`"),
        "{}",
        text(&o)
    );
    let o = raymap(&["sql", m, "SELECT colour FROM segmentz"]);
    assert_eq!(o.status.code(), Some(1));
    let t = text(&o);
    assert!(
        t.contains("segmentz") && t.contains("segments(ray_id, seg, source"),
        "{t}"
    );
    let o = raymap(&["sql", m, "SELECT * FROM select_rays('crossed(nothing)')"]);
    assert!(
        text(&o).contains("unknown object `nothing`"),
        "{}",
        text(&o)
    );
}

#[test]
fn queries_name_a_damaged_part_or_skip_it_when_asked() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "40000");
    let m = map.to_str().expect("utf8");
    common::truncate_half(&map.join("segments/part-0000-000001.parquet"));
    for args in [
        vec!["select", m, "tir", "--count"],
        vec!["sql", m, "SELECT count(*) FROM rays"],
    ] {
        let o = raymap(&args);
        assert_eq!(o.status.code(), Some(1), "{}", text(&o));
        assert!(
            text(&o).contains("part-0000-000001.parquet"),
            "{}",
            text(&o)
        );
    }
    let o = raymap(&[
        "select",
        m,
        "crossed(lens1) or not crossed(lens1)",
        "--count",
        "--skip-damaged",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(String::from_utf8_lossy(&o.stdout).trim(), "32768");
    assert!(
        text(&o).contains("the query sees 32768 of the 40000 saved rays"),
        "{}",
        text(&o)
    );
}

#[test]
fn unwritable_query_output_is_a_clear_error_and_writes_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "200");
    let m = map.to_str().expect("utf8");
    let missing = dir.path().join("no/such/dir/out.parquet");
    let out = missing.to_str().expect("utf8");
    for args in [
        vec!["select", m, "tir", "-o", out],
        vec!["sql", m, "SELECT * FROM rays", "-o", out],
    ] {
        let o = raymap(&args);
        assert_eq!(o.status.code(), Some(1), "{}", text(&o));
        assert!(text(&o).contains("no/such/dir/out.parquet"), "{}", text(&o));
    }
    let o = raymap(&[
        "sql",
        m,
        "SELECT 1",
        "-o",
        dir.path().join("x.csv").to_str().expect("utf8"),
    ]);
    assert!(text(&o).contains("name the file *.parquet"), "{}", text(&o));
    assert!(!dir.path().join("no").exists());
    // The map itself is untouched by failed queries.
    assert!(raymap(&["verify", m]).status.success());
}

/// An append draws new samples and says from which seed; an explicit seed of an earlier
/// run warns before tracing that its histories repeat, and `info` shows both (issue 21).
#[test]
fn append_derives_a_new_seed_and_a_repeated_seed_warns() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "2000");
    let m = map.to_str().expect("utf8");
    let lens = example("lens.toml");
    let append = |extra: &[&str]| {
        let mut args = vec![
            "trace",
            lens.to_str().expect("utf8"),
            "-o",
            m,
            "--append",
            "--rays",
            "1000",
        ];
        args.extend_from_slice(extra);
        let o = raymap(&args);
        assert!(o.status.success(), "{}", text(&o));
        o
    };
    let o = append(&[]);
    let seed = raymap_engine::rng::appended_run_seed(1, 2000);
    assert!(
        String::from_utf8_lossy(&o.stdout).contains(&format!(
            "seed {seed} (new samples: derived from the scene's seed 1 and first ray id 2000)"
        )),
        "{}",
        text(&o)
    );
    assert!(!text(&o).contains("warning"), "{}", text(&o));
    let o = append(&["--seed", "1"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning: ")
            && err.contains("--seed 1 is the seed of run 0 (ids 0..2000)")
            && err.contains(
                "its first 1000 rays (ids 3000..4000) repeat the histories of rays 0..1000"
            ),
        "{err}"
    );
    let info = text(&raymap(&["info", m]));
    assert!(
        info.contains("derived from the scene's seed 1 and first ray id 2000"),
        "{info}"
    );
    assert!(
        info.contains("the seed of run 0: repeats its histories"),
        "{info}"
    );
    // Runs that share a seed are flagged wherever estimates are combined over them.
    let o = raymap(&["detector", m, "sensor"]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(
        String::from_utf8_lossy(&o.stderr).trim(),
        "warning: runs 0 and 2 have the same seed, so run 2 repeats histories of run 0: the standard errors below treat them as independent and are too small"
    );
}

/// A map appended before seeds were derived (both runs with the scene's seed, as the
/// manifest of such a map says) is flagged by `info` and `detector` from the seeds alone.
#[test]
fn maps_appended_with_a_repeated_seed_before_derivation_are_flagged() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "1000");
    let m = map.to_str().expect("utf8");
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
    // What the old tracer wrote: the scene's seed, no params about it.
    let path = map.join("raymap.json");
    let mut manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("read")).expect("json");
    manifest["runs"][1]["seed"] = serde_json::json!(1);
    manifest["runs"][1]["params"]
        .as_object_mut()
        .expect("params")
        .retain(|k, _| k != "seed_derived_from" && k != "repeats_runs");
    std::fs::write(&path, manifest.to_string()).expect("write");
    let info = text(&raymap(&["info", m]));
    assert!(
        info.contains("seed 1 (the seed of run 0: repeats its histories)"),
        "{info}"
    );
    let o = raymap(&["detector", m, "sensor"]);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("warning: runs 0 and 1 have the same seed"),
        "{}",
        text(&o)
    );
}

/// `raymap paths` reads the path index (format 1.3) and gives what rebuilding every ray
/// gives (`--decode`, the reference): the same paths, ray counts and detector flux, with and
/// without `--where`, on the lens (every ray indexed) and on the diffuse keypad, whose first
/// part fills its table so that the rest of its rays are rebuilt (issue 18).
#[test]
fn paths_from_the_index_equal_paths_from_every_ray() {
    let dir = tempfile::tempdir().expect("tmp");
    let lens = traced_lens(dir.path(), "20000");
    let keypad = common::traced_keypad(dir.path(), Some("40000"));
    let info = text(&raymap(&["info", keypad.to_str().expect("utf8")]));
    assert!(
        info.contains("path index: ") && !info.contains("(100.0%)"),
        "the keypad should overflow a table: {info}"
    );
    for map in [&lens, &keypad] {
        let m = map.to_str().expect("utf8");
        for extra in [&[][..], &["--where", "tir"][..]] {
            let run = |decode: bool| -> serde_json::Value {
                let mut args = vec!["paths", m, "--json", "--top", "100000"];
                args.extend_from_slice(extra);
                if decode {
                    args.push("--decode");
                }
                let o = raymap(&args);
                assert!(o.status.success(), "{}", text(&o));
                serde_json::from_slice(&o.stdout).expect("json")
            };
            let (index, decoded) = (run(false), run(true));
            assert_eq!(
                index["selected_rays"], decoded["selected_rays"],
                "{m} {extra:?}"
            );
            assert_eq!(index["distinct_paths"], decoded["distinct_paths"]);
            let rows = |v: &serde_json::Value| -> Vec<(String, u64, f64)> {
                let mut r: Vec<_> = v["paths"]
                    .as_array()
                    .expect("paths")
                    .iter()
                    .map(|p| {
                        (
                            p["criterion"].as_str().expect("criterion").to_string(),
                            p["rays"].as_u64().expect("rays"),
                            p["detector_flux_w"].as_f64().unwrap_or(0.0),
                        )
                    })
                    .collect();
                r.sort_by(|a, b| a.0.cmp(&b.0));
                r
            };
            let (a, b) = (rows(&index), rows(&decoded));
            assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(&b) {
                assert_eq!((&x.0, x.1), (&y.0, y.1), "{m} {extra:?}");
                // The same hit fluxes summed in another order.
                assert!(
                    (x.2 - y.2).abs() <= 1e-12 * y.2.abs(),
                    "{}: {} against {}",
                    x.0,
                    x.2,
                    y.2
                );
            }
        }
    }
}

/// With several detectors and none given, `raymap paths` ranks by the detector that the
/// criterion asks rays to reach (as `--detector` would), and says so; with none named, by
/// ray count, naming the detectors to choose from (issue 36).
#[test]
fn paths_rank_by_the_detector_the_criterion_names() {
    let dir = tempfile::tempdir().expect("tmp");
    let keypad = common::traced_keypad(dir.path(), Some("20000"));
    let m = keypad.to_str().expect("utf8");
    let json = |args: &[&str]| -> serde_json::Value {
        let mut a = vec!["paths", m, "--json", "--top", "30"];
        a.extend_from_slice(args);
        let o = raymap(&a);
        assert!(o.status.success(), "{}", text(&o));
        serde_json::from_slice(&o.stdout).expect("json")
    };
    for (criterion, named) in [
        ("detected(over_key2)", "over_key2"),
        (
            "not detected(over_key1) and detected(over_key3)",
            "over_key3",
        ),
    ] {
        let chosen = json(&["--where", criterion]);
        assert_eq!(chosen["detector"], named, "{criterion}");
        assert_eq!(chosen["detector_chosen"], "named by the criterion");
        let given = json(&["--where", criterion, "--detector", named]);
        assert_eq!(given["detector_chosen"], "given");
        assert_eq!(chosen["paths"], given["paths"], "{criterion}");
        assert!(given["paths"][0]["detector_share"].as_f64().expect("share") > 0.0);
    }
    let none = json(&[]);
    assert_eq!(none["detector"], serde_json::Value::Null);
    assert_eq!(none["detector_chosen"], "none chosen");
    let t = stdout_line(&raymap(&["paths", m, "--top", "1"]));
    assert!(
        t.contains("by ray count (the scene has 4 detectors: name one with --detector over_key1|"),
        "{t}"
    );
    let t = stdout_line(&raymap(&[
        "paths",
        m,
        "--top",
        "1",
        "--where",
        "detected(over_key2)",
    ]));
    assert!(
        t.contains("by flux onto over_key2, the detector the criterion names"),
        "{t}"
    );
}

/// A damaged path table is a warning in `info` (its part counts as not indexed) and damage
/// in `verify`; the rest of the description is still printed.
#[test]
fn info_survives_a_damaged_path_table() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "5000");
    let table = std::fs::read_dir(map.join("paths"))
        .expect("paths dir")
        .next()
        .expect("a table")
        .expect("entry")
        .path();
    std::fs::write(&table, b"not parquet").expect("damage");
    let o = raymap(&["info", map.to_str().expect("utf8")]);
    assert!(o.status.success(), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning: ") && err.contains(&*table.to_string_lossy()),
        "{err}"
    );
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("path index: 0 of 5000 rays"),
        "{}",
        text(&o)
    );
    let o = raymap(&["verify", map.to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
}

/// The end of the stored bytes of column `name` in row group `group` of `file`: the last
/// page's data, which its CRC-32 covers.
fn last_page_byte(file: &Path, group: usize, name: &str) -> usize {
    use parquet::file::reader::FileReader;
    let r = parquet::file::serialized_reader::SerializedFileReader::new(
        std::fs::File::open(file).expect("open"),
    )
    .expect("footer");
    let rg = r.metadata().row_group(group);
    let c = rg
        .columns()
        .iter()
        .find(|c| c.column_path().string() == name)
        .expect("column");
    let start = c.dictionary_page_offset().unwrap_or(c.data_page_offset());
    (start + c.compressed_size()) as usize - 2
}

/// A flipped bit in a page (format 1.5): `verify` names the file, row group and column and
/// exits 1, `verify --repair` deletes nothing for it, a query that reads the page fails
/// naming it, and with `--skip-damaged` the query leaves the part out, says so, and counts
/// what the map without that part counts. `info` tells checked maps from unchecked ones.
#[test]
fn a_damaged_page_is_named_and_its_part_left_out_with_skip_damaged() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = common::traced_lens(dir.path(), "40000");
    let m = map.to_str().expect("utf8");
    let info = text(&raymap(&["info", m]));
    assert!(info.contains("page checksums: every page of the"), "{info}");
    let criterion = "specular(lens1) or specular(lens3)";
    let whole: u64 = stdout_line(&raymap(&["select", m, criterion, "--count", "--no-index"]))
        .parse()
        .expect("count");

    // The expected count without part 1: the same map with that part uncommitted.
    let without = dir.path().join("without.raymap");
    let o = Command::new("cp")
        .args(["-r", m, without.to_str().expect("utf8")])
        .output()
        .expect("cp");
    assert!(o.status.success());
    std::fs::remove_file(without.join("rays/part-0000-000001.parquet")).expect("rm");
    let w = without.to_str().expect("utf8");
    let expected: u64 = stdout_line(&raymap(&["select", w, criterion, "--count", "--no-index"]))
        .parse()
        .expect("count");
    assert!(expected < whole);

    let victim = map.join("segments/part-0000-000001.parquet");
    let at = last_page_byte(&victim, 0, "events");
    let mut bytes = std::fs::read(&victim).expect("read");
    bytes[at] ^= 0x08;
    std::fs::write(&victim, &bytes).expect("write");

    let v = raymap(&["verify", m]);
    let t = text(&v);
    assert_eq!(v.status.code(), Some(1), "{t}");
    assert!(
        t.contains("segments/part-0000-000001.parquet: damaged: row group 0, column `events`")
            && t.contains("page CRC-32 mismatch"),
        "{t}"
    );
    let r = raymap(&["verify", m, "--repair"]);
    assert_eq!(r.status.code(), Some(1), "{}", text(&r));
    assert_eq!(std::fs::read(&victim).expect("still there"), bytes);

    let q = raymap(&["select", m, criterion, "--count", "--no-index"]);
    let t = text(&q);
    assert_eq!(q.status.code(), Some(1), "{t}");
    assert!(
        t.contains("part-0000-000001.parquet") && t.contains("column `events`"),
        "{t}"
    );
    let s = raymap(&[
        "select",
        m,
        criterion,
        "--count",
        "--no-index",
        "--skip-damaged",
    ]);
    let t = text(&s);
    assert!(s.status.success(), "{t}");
    assert_eq!(stdout_line(&s), expected.to_string(), "{t}");
    assert!(
        t.contains("its part is left out and the query runs again")
            && t.contains("1 damaged part(s) left out"),
        "{t}"
    );
    let sql = raymap(&[
        "sql",
        m,
        "SELECT count(*) AS n FROM segments WHERE events > 0",
        "--skip-damaged",
    ]);
    assert!(sql.status.success(), "{}", text(&sql));
}

/// A map written without checksums (as before format 1.5) reads as before, and `info` lists
/// its parts as unchecked.
#[test]
fn a_map_without_checksums_reads_and_is_listed_as_unchecked() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("old.raymap");
    let o = Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args([
            "trace",
            example("prism.toml").to_str().expect("utf8"),
            "-o",
            map.to_str().expect("utf8"),
            "--rays",
            "5000",
        ])
        .env("RAYMAP_PAGE_CRC", "off")
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", text(&o));
    let m = map.to_str().expect("utf8");
    let info = text(&raymap(&["info", m]));
    assert!(
        info.contains("parts unchecked (written before format 1.5, their pages carry no CRC-32)"),
        "{info}"
    );
    let v = raymap(&["verify", m]);
    assert!(v.status.success(), "{}", text(&v));
    let j: serde_json::Value =
        serde_json::from_slice(&raymap(&["info", m, "--json"]).stdout).expect("json");
    assert_eq!(j["page_checksums"]["checked_parts"], 0);
}
