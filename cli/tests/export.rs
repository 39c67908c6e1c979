//! Showing the selection end to end on the shipped lens example: every `raymap export` kind,
//! checked against the map (Parquet round trip), the glTF spec (a validating reader and the
//! buffer layout) and the pixels (PNG); `raymap detector --where` against the accumulated
//! image; `raymap paths` against `raymap select`.

mod common;

use common::{raymap, stdout_line, text, traced_lens};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use raymap_sql::datafusion::arrow::array::{
    Array, DictionaryArray, Float32Array, ListArray, StringArray, UInt16Array, UInt64Array,
};
use raymap_sql::datafusion::arrow::datatypes::UInt16Type;
use std::collections::BTreeMap;
use std::path::Path;

const SELECTION: &str = "detected(sensor) and refraction(lens2) >= 2";

fn ids_of(map: &str, criterion: &str) -> Vec<u64> {
    let o = raymap(&["select", map, criterion]);
    stdout_line(&o)
        .lines()
        .filter(|l| !l.is_empty())
        .map(|l| l.parse().expect("id"))
        .collect()
}

fn export(map: &str, out: &Path, extra: &[&str]) -> String {
    let mut args = vec!["export", map, "-o", out.to_str().expect("utf8")];
    args.extend_from_slice(extra);
    let o = raymap(&args);
    assert!(o.status.success(), "{}", text(&o));
    text(&o)
}

/// "exported N rays (M segments)" from the command's output.
fn exported(out: &str) -> (u64, u64) {
    let n = |after: &str, before: &str| -> u64 {
        let s = &out[out.find(after).expect("count") + after.len()..];
        s[..s.find(before).expect("end")]
            .trim()
            .parse()
            .expect("number")
    };
    (n("exported ", " rays"), n("rays (", " segments"))
}

#[test]
fn parquet_export_round_trips_against_the_map() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "4000");
    let m = map.to_str().expect("utf8");
    let out = dir.path().join("selected.parquet");
    let said = export(m, &out, &["--where", SELECTION]);
    let ids = ids_of(m, SELECTION);
    assert!(
        ids.len() > 100,
        "the selection should not be trivial: {}",
        ids.len()
    );
    assert_eq!(exported(&said).0, ids.len() as u64, "{said}");

    // Every row, grouped by ray, against the ray as the map stores it.
    let file = std::fs::File::open(&out).expect("export written");
    let reader = ParquetRecordBatchReaderBuilder::try_new(file)
        .expect("parquet")
        .build()
        .expect("reader");
    // Per ray, per row: seg, position, events, flux, object, hits.
    type Row = (u16, [f32; 3], String, f32, Option<String>, usize);
    let mut rows: BTreeMap<u64, Vec<Row>> = BTreeMap::new();
    for batch in reader {
        let b = batch.expect("batch");
        let col = |n: &str| b.column_by_name(n).unwrap_or_else(|| panic!("column {n}"));
        let ray = col("ray_id")
            .as_any()
            .downcast_ref::<UInt64Array>()
            .expect("u64");
        let seg = col("seg")
            .as_any()
            .downcast_ref::<UInt16Array>()
            .expect("u16");
        let xyz: Vec<&Float32Array> = ["x", "y", "z"]
            .iter()
            .map(|c| col(c).as_any().downcast_ref::<Float32Array>().expect("f32"))
            .collect();
        let flux = col("flux")
            .as_any()
            .downcast_ref::<Float32Array>()
            .expect("f32");
        let events = col("events")
            .as_any()
            .downcast_ref::<ListArray>()
            .expect("list");
        let object = col("object")
            .as_any()
            .downcast_ref::<DictionaryArray<UInt16Type>>()
            .expect("names as a dictionary");
        let object = object.downcast_dict::<StringArray>().expect("utf8 names");
        use raymap_sql::datafusion::arrow::array::ArrayAccessor;
        let hits = col("hits")
            .as_any()
            .downcast_ref::<ListArray>()
            .expect("list");
        for i in 0..b.num_rows() {
            let ev = events.value(i);
            let ev = ev.as_any().downcast_ref::<StringArray>().expect("names");
            let names: Vec<&str> = (0..ev.len()).map(|k| ev.value(k)).collect();
            rows.entry(ray.value(i)).or_default().push((
                seg.value(i),
                [xyz[0].value(i), xyz[1].value(i), xyz[2].value(i)],
                names.join("+"),
                flux.value(i),
                object.is_valid(i).then(|| object.value(i).to_string()),
                hits.value(i).len(),
            ));
        }
    }
    assert_eq!(rows.keys().copied().collect::<Vec<_>>(), ids);
    let rm = raymap_format::RayMap::open(&map).expect("open");
    let dict = &rm.manifest().scene;
    for (id, got) in &rows {
        let ray = rm.ray(*id).expect("read").expect("saved");
        assert_eq!(got.len(), ray.vertices.len(), "ray {id}");
        for (k, (row, v)) in got.iter().zip(&ray.vertices).enumerate() {
            assert_eq!(usize::from(row.0), k);
            assert_eq!(row.1, v.position, "ray {id} vertex {k}");
            assert_eq!(row.2, raymap_format::event_names(v.events).join("+"));
            assert_eq!(row.3, v.flux);
            let name = v.object.map(|o| dict.objects[usize::from(o)].name.clone());
            assert_eq!(row.4, name);
            let hits = ray.hits.iter().filter(|h| usize::from(h.seg) == k).count();
            assert_eq!(row.5, hits, "ray {id} vertex {k} hits");
        }
    }

    // Other engines read it as it is.
    let script = format!(
        "import pyarrow.parquet as pq\nt = pq.read_table({:?})\nprint(t.num_rows, len(set(t.column('ray_id').to_pylist())), t.schema.field('hits').type)",
        out.to_str().expect("utf8")
    );
    let o = std::process::Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("python3 must be installed (see README)");
    assert!(o.status.success(), "{}", text(&o));
    let total: usize = rows.values().map(Vec::len).sum();
    let t = String::from_utf8_lossy(&o.stdout);
    assert!(
        t.starts_with(&format!(
            "{total} {} list<item: struct<detector: string",
            ids.len()
        )),
        "{t}"
    );
}

/// The rows of an export as the per-ray report gives them (`docs/export.md`): what the
/// columnar export must equal, a JSON line per row.
fn report_rows(map: &Path, ids: &[u64]) -> String {
    let rm = raymap_format::RayMap::open(map).expect("open");
    let mut out = String::new();
    let nan = |x: f64| {
        if x.is_nan() {
            serde_json::json!("NaN")
        } else {
            serde_json::json!(x)
        }
    };
    for &id in ids {
        let r = raymap_format::report::report(&rm, id)
            .expect("read")
            .expect("saved");
        let mut before = r.flux_emitted_w;
        for v in &r.vertices {
            let s = v.segment.as_ref();
            let row = serde_json::json!({
                "ray_id": r.ray_id, "seg": v.index, "run": r.run, "source": r.source,
                "x": v.position[0], "y": v.position[1], "z": v.position[2],
                "end_x": s.map(|s| s.end[0]), "end_y": s.map(|s| s.end[1]),
                "end_z": s.map(|s| s.end[2]),
                "dir_x": s.map(|s| s.direction[0]), "dir_y": s.map(|s| s.direction[1]),
                "dir_z": s.map(|s| s.direction[2]), "length": s.map(|s| s.length_mm),
                "events": v.events, "object": v.object, "face": v.face,
                "triangle": v.triangle,
                "normal_x": v.normal.map(|n| n[0]), "normal_y": v.normal.map(|n| n[1]),
                "normal_z": v.normal.map(|n| n[2]),
                "medium": s.map(|s| s.medium.clone()),
                "refractive_index": s.map(|s| nan(s.refractive_index)),
                "absorption_per_mm": s.map(|s| s.absorption_per_mm),
                "flux_before": before, "flux": v.flux_w, "colour": v.colour,
                "wavelength_nm": v.wavelength_nm,
                "hits": s.map_or(Vec::new(), |s| s.hits.iter().map(|h| serde_json::json!({
                    "detector": h.detector, "cell_x": h.cell[0], "cell_y": h.cell[1],
                    "u": h.u, "v": h.v, "cos": h.cos, "flux": h.flux_w,
                })).collect()),
            });
            before = v.flux_w;
            out.push_str(&row.to_string());
            out.push('\n');
        }
    }
    out
}

/// The ray ids of an export, ascending.
fn exported_ids(out: &Path) -> Vec<u64> {
    let file = std::fs::File::open(out).expect("export written");
    let reader = ParquetRecordBatchReaderBuilder::try_new(file)
        .expect("parquet")
        .build()
        .expect("reader");
    let mut ids = Vec::new();
    for batch in reader {
        let b = batch.expect("batch");
        let c = b.column_by_name("ray_id").expect("ray_id");
        let c = c.as_any().downcast_ref::<UInt64Array>().expect("u64");
        ids.extend(c.values().iter().copied());
    }
    ids.dedup();
    ids
}

/// The columnar export (a chunk's rows at a time, `view/src/table.rs`) read back by pyarrow
/// and by DuckDB equals, row for row and column for column, what the per-ray report gives:
/// on the lens (spectral, analytic faces, exact normals) and the keypad (RGB, meshes, four
/// detectors), for a criterion, for every ray, and for a sample of whole chunks.
#[test]
fn parquet_export_equals_the_report_in_pyarrow_and_duckdb() {
    let dir = tempfile::tempdir().expect("tmp");
    let lens = traced_lens(dir.path(), "6000");
    let keypad = common::traced_keypad(dir.path(), Some("3000"));
    let script = common::example("../cli/tests/scripts/export_equals_report.py");
    let cases: [(&Path, &str, &[&str]); 4] = [
        (&lens, "lens-selected", &["--where", SELECTION]),
        (&lens, "lens-sample", &["--limit", "1500"]),
        (&keypad, "keypad-all", &[]),
        (
            &keypad,
            "keypad-detected",
            &["--where", "detected(over_key1) or crossed(key4)"],
        ),
    ];
    for (map, name, args) in cases {
        let out = dir.path().join(format!("{name}.parquet"));
        let said = export(map.to_str().expect("utf8"), &out, args);
        let ids = exported_ids(&out);
        assert_eq!(exported(&said).0, ids.len() as u64, "{name}: {said}");
        assert!(
            ids.len() > 50,
            "{name}: too few rays to mean much: {}",
            ids.len()
        );
        let expected = dir.path().join(format!("{name}.jsonl"));
        std::fs::write(&expected, report_rows(map, &ids)).expect("expected rows");
        let o = std::process::Command::new("python3")
            .arg(&script)
            .args([&out, &expected])
            .output()
            .expect("python3 must be installed (see README)");
        assert!(o.status.success(), "{name}: {}", text(&o));
        let t = String::from_utf8_lossy(&o.stdout);
        assert!(
            t.contains("pyarrow: ") && t.contains("duckdb: "),
            "{name}: {t}"
        );
        assert!(
            t.contains("page index True, statistics True"),
            "{name}: {t}"
        );
    }
}

#[test]
fn gltf_and_glb_follow_the_spec() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "2000");
    let m = map.to_str().expect("utf8");
    for name in ["rays.glb", "rays.gltf"] {
        let out = dir.path().join(name);
        let said = export(
            m,
            &out,
            &[
                "--where",
                "detected(sensor)",
                "--limit",
                "200",
                "--colour-by",
                "event",
            ],
        );
        let (rays, segments) = exported(&said);
        assert_eq!(rays, 200, "{said}");
        let bytes = std::fs::read(&out).expect("written");
        // The validating reader: JSON schema, indices, accessor and buffer view bounds.
        let gltf = gltf::Gltf::from_slice(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let blob_len = match name.ends_with(".glb") {
            true => gltf.blob.as_ref().expect("glb BIN chunk").len(),
            false => std::fs::metadata(dir.path().join("rays.bin"))
                .expect("bin")
                .len() as usize,
        };
        let buffer = gltf.buffers().next().expect("one buffer");
        assert!(buffer.length() <= blob_len && blob_len - buffer.length() < 4);
        let names: Vec<&str> = gltf.meshes().filter_map(|m| m.name()).collect();
        for object in [
            "lens1",
            "lens2",
            "lens3",
            "housing",
            "detector sensor",
            "rays",
        ] {
            assert!(names.contains(&object), "{name}: meshes {names:?}");
        }
        for view in gltf.views() {
            assert!(view.offset() + view.length() <= buffer.length());
        }
        let rays_mesh = gltf
            .meshes()
            .find(|m| m.name() == Some("rays"))
            .expect("rays");
        let prim = rays_mesh.primitives().next().expect("primitive");
        assert_eq!(prim.mode(), gltf::mesh::Mode::Lines);
        let pos = prim.get(&gltf::Semantic::Positions).expect("POSITION");
        assert_eq!(pos.count() as u64, 2 * segments, "two vertices per segment");
        let col = prim.get(&gltf::Semantic::Colors(0)).expect("COLOR_0");
        assert!(col.normalized() && col.count() == pos.count());
        let view = pos.view().expect("view");
        assert_eq!(view.stride(), Some(16));
        // Every accessor's last element lies inside its view.
        for a in gltf.accessors() {
            let v = a.view().expect("view");
            let stride = v.stride().unwrap_or(a.size());
            assert!(
                a.offset() + stride * (a.count() - 1) + a.size() <= v.length(),
                "accessor {}",
                a.index()
            );
        }
    }
}

fn decode_png(path: &Path) -> (usize, usize, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).expect("png written"),
    ));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

#[test]
fn png_and_svg_show_the_selected_rays() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "2000");
    let m = map.to_str().expect("utf8");
    let png_path = dir.path().join("rays.png");
    export(
        m,
        &png_path,
        &[
            "--where",
            "detected(sensor)",
            "--colour-by",
            "source",
            "--ray-alpha",
            "1",
            "--size",
            "800x400",
        ],
    );
    let (w, h, px) = decode_png(&png_path);
    assert_eq!((w, h), (800, 400));
    // The only source's colour is the first of the palette; count pixels that are it.
    let source = raymap_view::colour::category(0);
    let ray_pixels = px.chunks(3).filter(|p| *p == source).count();
    assert!(ray_pixels > 2000, "rays drawn: {ray_pixels} pixels");
    // Rays reaching the sensor converge: the right third of the picture (behind the lens,
    // towards the sensor) holds fewer ray pixels per column than the left (the wide beam).
    let column_count = |x0: usize, x1: usize| {
        (x0..x1)
            .map(|x| {
                (0..h)
                    .filter(|&y| px[(y * w + x) * 3..][..3] == source)
                    .count()
            })
            .sum::<usize>() as f64
            / (x1 - x0) as f64
    };
    let (left, right) = (column_count(40, 120), column_count(620, 700));
    assert!(
        left > 2.0 * right && right > 0.0,
        "beam {left} px/column, focus {right}"
    );

    // An empty selection is still a picture: the scene, no rays.
    let empty = dir.path().join("none.png");
    let said = export(
        m,
        &empty,
        &[
            "--where",
            "source(white_beam) and not source(white_beam)",
            "--size",
            "800x400",
        ],
    );
    assert!(said.contains("exported 0 rays"), "{said}");
    let (_, _, px) = decode_png(&empty);
    assert_eq!(px.chunks(3).filter(|p| *p == source).count(), 0);
    assert!(
        px.chunks(3).any(|p| p != px[..3].as_ref()),
        "the geometry is drawn"
    );

    let svg = dir.path().join("rays.svg");
    let said = export(
        m,
        &svg,
        &[
            "--limit",
            "30",
            "--colour-by",
            "object",
            "--geometry",
            "shaded",
        ],
    );
    let (_, segments) = exported(&said);
    let s = std::fs::read_to_string(&svg).expect("svg");
    assert!(s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\"") && s.ends_with("</svg>\n"));
    let lines = s.matches("<line ").count() as u64;
    assert!(
        lines >= segments.min(1) && s.contains(">lens1</text>"),
        "{lines} lines for {segments} segments"
    );
}

#[test]
fn export_errors_name_the_problem_and_write_nothing() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "500");
    let m = map.to_str().expect("utf8");
    let o = raymap(&[
        "export",
        m,
        "-o",
        dir.path().join("rays.obj").to_str().expect("utf8"),
    ]);
    assert!(
        !o.status.success() && text(&o).contains("`.obj` is none of them"),
        "{}",
        text(&o)
    );
    let out = dir.path().join("rays.png");
    let o = raymap(&[
        "export",
        m,
        "-o",
        out.to_str().expect("utf8"),
        "--where",
        "crossed(lens4)",
    ]);
    assert!(
        !o.status.success()
            && text(&o).contains("unknown object `lens4`")
            && text(&o).contains("column 9"),
        "{}",
        text(&o)
    );
    let o = raymap(&[
        "export",
        m,
        "-o",
        out.to_str().expect("utf8"),
        "--view",
        "w",
    ]);
    assert!(
        text(&o).contains("--view w: expected x, y, z"),
        "{}",
        text(&o)
    );
    let o = raymap(&["export", m, "-o", "/nonexistent-dir/rays.glb"]);
    assert!(
        !o.status.success() && text(&o).contains("/nonexistent-dir/"),
        "{}",
        text(&o)
    );
    assert!(!out.exists());
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("lens.raymap")],
        "nothing else written"
    );
}

fn json_of(args: &[&str]) -> serde_json::Value {
    let o = raymap(args);
    assert!(o.status.success(), "{}", text(&o));
    serde_json::from_slice(&o.stdout).expect("json")
}

fn cells(v: &serde_json::Value) -> Vec<f64> {
    v["grid"]["flux_w"]
        .as_array()
        .expect("cells")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

#[test]
fn detector_where_splits_the_accumulated_image() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let m = map.to_str().expect("utf8");
    let all = json_of(&["detector", m, "sensor", "--format", "json"]);
    // Every ray is saved here, so the light of the rays that reached the sensor is all of it.
    let reached = json_of(&[
        "detector",
        m,
        "sensor",
        "--format",
        "json",
        "--where",
        "detected(sensor)",
    ]);
    let (a, r) = (cells(&all), cells(&reached));
    let total: f64 = a.iter().sum();
    assert!(total > 0.1, "the sensor sees the beam: {total}");
    for (i, (x, y)) in a.iter().zip(&r).enumerate() {
        assert!(
            (x - y).abs() <= 1e-6 * total,
            "cell {i}: accumulated {x}, from hits {y}"
        );
    }
    let se = |v: &serde_json::Value| v["totals"]["flux_std_error_w"].as_f64().expect("se");
    assert!(
        (se(&all) - se(&reached)).abs() <= 1e-3 * se(&all),
        "{} vs {}",
        se(&all),
        se(&reached)
    );
    // A criterion and its negation split the image.
    let c = "detected(sensor, rect(0.5, 0, 1, 1))";
    let yes = cells(&json_of(&[
        "detector", m, "sensor", "--format", "json", "--where", c,
    ]));
    let no = cells(&json_of(&[
        "detector",
        m,
        "sensor",
        "--format",
        "json",
        "--where",
        &format!("not ({c})"),
    ]));
    let part: f64 = yes.iter().sum();
    assert!(
        part > 0.01 * total && part < 0.999 * total,
        "a real split: {part} of {total}"
    );
    for i in 0..a.len() {
        assert!((yes[i] + no[i] - a[i]).abs() <= 1e-6 * total, "cell {i}");
    }
    // The numbers as files.
    let png = dir.path().join("g.png");
    let csv = dir.path().join("g.csv");
    let pq = dir.path().join("g.parquet");
    let o = raymap(&[
        "detector",
        m,
        "sensor",
        "--where",
        c,
        "-o",
        png.to_str().expect("utf8"),
        "-o",
        csv.to_str().expect("utf8"),
        "-o",
        pq.to_str().expect("utf8"),
    ]);
    assert!(
        o.status.success() && text(&o).contains("light of the saved rays where"),
        "{}",
        text(&o)
    );
    assert!(decode_png(&png).0 > 200);
    let lines = std::fs::read_to_string(&csv).expect("csv").lines().count();
    assert_eq!(lines, a.len() + 1);
    let rows: usize =
        ParquetRecordBatchReaderBuilder::try_new(std::fs::File::open(&pq).expect("pq"))
            .expect("parquet")
            .build()
            .expect("reader")
            .map(|b| b.expect("batch").num_rows())
            .sum();
    assert_eq!(rows, a.len());
    let bad = raymap(&[
        "detector",
        m,
        "sensor",
        "-o",
        dir.path().join("g.jpg").to_str().expect("utf8"),
    ]);
    assert!(
        !bad.status.success() && text(&bad).contains("g.jpg: the grid is written as"),
        "{}",
        text(&bad)
    );
    let bad = raymap(&["detector", m, "sensor", "--where", "detected(sensr)"]);
    assert!(
        text(&bad).contains("did you mean `sensor`"),
        "{}",
        text(&bad)
    );
}

#[test]
fn paths_print_criteria_that_select_exactly_their_rays() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "3000");
    let m = map.to_str().expect("utf8");
    let v = json_of(&["paths", m, "--top", "100000", "--json"]);
    let paths = v["paths"].as_array().expect("paths");
    assert_eq!(v["selected_rays"], 3000);
    assert_eq!(paths.len() as u64, v["distinct_paths"].as_u64().expect("n"));
    assert!(
        paths.len() > 5,
        "a lens has more than a few light paths: {}",
        paths.len()
    );
    // Every ray is on exactly one path, and every detected watt on one path.
    let rays: u64 = paths
        .iter()
        .map(|p| p["rays"].as_u64().expect("rays"))
        .sum();
    assert_eq!(rays, 3000);
    let share: f64 = paths
        .iter()
        .map(|p| p["detector_share"].as_f64().expect("share"))
        .sum();
    assert!((share - 1.0).abs() < 1e-6, "shares sum to {share}");
    // Ranked by flux onto the sensor; the top ones' criteria select exactly their rays.
    let flux: Vec<f64> = paths
        .iter()
        .map(|p| p["detector_flux_w"].as_f64().expect("w"))
        .collect();
    assert!(flux.windows(2).all(|w| w[0] >= w[1]));
    for p in paths.iter().take(4) {
        let c = p["criterion"].as_str().expect("criterion");
        let n: u64 = stdout_line(&raymap(&["select", m, c, "--count"]))
            .parse()
            .expect("count");
        assert_eq!(n, p["rays"].as_u64().expect("rays"), "{c}");
    }
    // Within a selection, as text.
    let o = raymap(&["paths", m, "--where", "specular", "--top", "3"]);
    let t = text(&o);
    assert!(
        o.status.success()
            && t.contains("where specular follow")
            && t.contains("   path(emitted, "),
        "{t}"
    );
    let bad = raymap(&["paths", m, "--detector", "sensr"]);
    assert!(text(&bad).contains("no detector `sensr`"), "{}", text(&bad));
}
