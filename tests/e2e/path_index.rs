//! The index of unique paths (format 1.3) is exact: every indexed ray's key leads to its
//! own step sequence, each path's ray count is the number of rays that carry its key, and a
//! ray is left unindexed only when its part's table was full and did not hold its path.

use std::collections::HashMap;

use arrow_array::Array;
use arrow_array::cast::AsArray;
use arrow_array::types::UInt64Type;
use raymap_engine::{TraceOptions, trace};
use raymap_format::paths::{PathStep, path_cap, split_path_key};
use raymap_format::{RayMap, Table};

use super::example;

/// Per part: its path table as key -> (steps, rays), and every ray's key.
type Index = Vec<(HashMap<u64, (Vec<PathStep>, u64)>, Vec<(u64, Option<u64>)>)>;

fn index_of(map: &RayMap) -> Index {
    map.parts()
        .iter()
        .map(|p| {
            let file = p
                .paths
                .as_ref()
                .expect("every part of a 1.3 trace has a path table");
            // Steps out of order would be an error of the decoder.
            let table: HashMap<u64, (Vec<PathStep>, u64)> =
                raymap_format::reader::read_path_table(file)
                    .expect("paths")
                    .into_iter()
                    .map(|t| (t.key, (t.steps, t.rays)))
                    .collect();
            let f = std::fs::File::open(&p.file(Table::Rays).path).expect("rays file");
            let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(f)
                .expect("reader")
                .build()
                .expect("reader");
            let mut keys = Vec::new();
            for b in reader {
                let b = b.expect("batch");
                let id = b.column_by_name("ray_id").expect("ray_id");
                let path = b.column_by_name("path").expect("path");
                let (id, path) = (
                    id.as_primitive::<UInt64Type>(),
                    path.as_primitive::<UInt64Type>(),
                );
                for i in 0..b.num_rows() {
                    keys.push((id.value(i), path.is_valid(i).then(|| path.value(i))));
                }
            }
            (table, keys)
        })
        .collect()
}

/// Check the index of `map` against the rays themselves; returns (indexed, all) rays.
fn check(map: &RayMap) -> (u64, u64) {
    let index = index_of(map);
    // Every saved ray's steps, decoded once in id order.
    let steps_of: HashMap<u64, Vec<PathStep>> = map
        .rays()
        .map(|r| {
            let r = r.expect("ray");
            let steps = r.vertices.iter().map(PathStep::from).collect();
            (r.id, steps)
        })
        .collect();
    let (mut indexed, mut all) = (0, 0);
    for ((table, keys), part) in index.iter().zip(map.parts()) {
        let cap = path_cap(part.rays());
        assert!(table.len() <= cap);
        let mut counts: HashMap<u64, u64> = HashMap::new();
        for &(id, key) in keys {
            all += 1;
            let steps = &steps_of[&id];
            match key {
                Some(k) => {
                    indexed += 1;
                    let (run, p, _) = split_path_key(k);
                    assert_eq!((run, p), (part.run, part.index), "ray {id}: key {k}");
                    assert_eq!(&table[&k].0, steps, "ray {id}: its path's steps");
                    *counts.entry(k).or_default() += 1;
                }
                None => {
                    assert_eq!(table.len(), cap, "ray {id} unindexed below the cap");
                    assert!(
                        !table.values().any(|(s, _)| s == steps),
                        "ray {id}: unindexed although its path is in the table"
                    );
                }
            }
        }
        for (k, (_, rays)) in table {
            assert_eq!(counts.get(k), Some(rays), "path {k}: its ray count");
        }
    }
    (indexed, all)
}

/// The lens example, 20,000 rays in 5 parts of 4 chunks, traced into `dir/lens.raymap`.
fn traced_lens(dir: &std::path::Path) -> std::path::PathBuf {
    let scene = example(
        "examples/lens.toml",
        &[(
            "rays = 500000",
            "rays = 20000\nchunk_rays = 1000\npart_chunks = 4",
        )],
    );
    let out = dir.join("lens.raymap");
    trace(&scene, &out, &TraceOptions::default()).expect("trace");
    out
}

#[test]
fn the_lens_index_is_exact_and_covers_every_ray() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = traced_lens(dir.path());
    let map = RayMap::open(&out).expect("open");
    assert_eq!(map.parts().len(), 5);
    assert_eq!(check(&map), (20_000, 20_000));

    // A damaged path table is reported by verify, naming its file.
    let file = map.parts()[1].paths.clone().expect("table");
    let bytes = std::fs::read(&file).expect("read");
    std::fs::write(&file, &bytes[..bytes.len() / 2]).expect("truncate");
    let (problems, _) = RayMap::open(&out).expect("open").verify();
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(
        problems[0]
            .to_string()
            .contains(&file.display().to_string()),
        "{}",
        problems[0]
    );
}

/// The keypad's diffuse light guide gives most rays a path of their own: one part of
/// 30,000 rays fills its table, and the rest are left unindexed, exactly those whose path
/// the table does not hold.
#[test]
fn a_diffuse_part_fills_its_table_and_indexes_no_more() {
    let scene = example(
        "examples/keypad/keypad.toml",
        &[(
            "[simulation]",
            "[simulation]\nchunk_rays = 1000\npart_chunks = 30",
        )],
    );
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("keypad.raymap");
    trace(
        &scene,
        &out,
        &TraceOptions {
            rays: Some(30_000),
            ..Default::default()
        },
    )
    .expect("trace");
    let map = RayMap::open(&out).expect("open");
    assert_eq!(map.parts().len(), 1);
    let (indexed, all) = check(&map);
    assert_eq!(all, 30_000);
    assert!(
        indexed < all && indexed > all / 2,
        "{indexed} of {all} indexed"
    );
}

/// On the lens every ray is indexed: whole-tree criteria and path expressions are decided
/// on the path tables without reading `segments` (the plan says so), a triangle leaf still
/// reads `segments`, and every criterion selects what it selects without the index.
#[test]
fn criteria_on_the_lens_index_read_no_segments_and_select_the_same_rays() {
    use raymap_sql::{QueryOptions, Selector};
    let dir = tempfile::tempdir().expect("tmp");
    let out = traced_lens(dir.path());
    let open = |path_index| {
        let options = QueryOptions {
            path_index,
            ..QueryOptions::default()
        };
        Selector::new(RayMap::open(&out).expect("open"), options).expect("selector")
    };
    let (with, without) = (open(true), open(false));
    let decided = "decided per path by the path index (segments not read)";
    for (text, on_index) in [
        ("refraction(lens1) >= 2 and not tir(lens2)", true),
        (
            "(specular(lens1) or specular(lens3)) and not crossed(housing)",
            true,
        ),
        ("not refraction(lens1, medium N-SK16)", true),
        (
            "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
            true,
        ),
        ("path(emitted, (refraction)+, detected)", true),
        ("crossed(lens1.front#0) = 0", false),
    ] {
        let node = with.bind(text).expect("bind");
        let explain = with
            .explain(with.plan(&node, None).expect("plan"))
            .expect("explain");
        assert_eq!(explain.contains(decided), on_index, "{text}:\n{explain}");
        let (a, b) = (
            with.select(&node, None).expect("select"),
            without.select(&node, None).expect("select"),
        );
        assert_eq!(a, b, "{text}");
        assert!(
            !a.is_empty() || text.contains("#0"),
            "{text} selects no ray"
        );
        // SQL's select_rays takes every criterion, path expressions included.
        let sql = format!("SELECT count(*) AS n FROM select_rays('{text}')");
        let batches = with
            .collect(with.sql_plan(&sql).expect("sql"))
            .expect("run");
        let n = batches[0]
            .column(0)
            .as_primitive::<arrow_array::types::Int64Type>()
            .value(0);
        assert_eq!(n as usize, a.len(), "{sql}");
    }
}

/// Format 1.7: each part's path flux table holds, per path and detector, the number of its
/// rays' saved hits, their flux and its square, and per colour channel the same weighted by
/// the ray's stored colour at the hit, exactly as the part's own rays give them (summed
/// here from the decoded rays); `verify` finds a table that disagrees with its hits.
#[test]
fn the_path_flux_tables_hold_each_paths_hits() {
    use raymap_format::paths::DetectorSums;
    let dir = tempfile::tempdir().expect("tmp");
    let out = traced_lens(dir.path());
    let map = RayMap::open(&out).expect("open");
    let channels = map.manifest().runs[0].colour.channels();
    assert!(channels > 1, "the lens example is spectral");
    let mut rays_on_flux_paths = 0;
    for (pi, part) in map.parts().iter().enumerate() {
        let keys = part.path_keys().expect("keys");
        let mut expected: std::collections::BTreeMap<(u64, u16), DetectorSums> = Default::default();
        for c in map.chunks().iter().filter(|c| c.part == pi) {
            for r in map.chunk_rays(c).expect("rays") {
                let key = keys.keys[keys.position(r.id).expect("ray in part")];
                assert_ne!(
                    key,
                    raymap_format::reader::NO_KEY,
                    "every lens ray is indexed"
                );
                for h in &r.hits {
                    let e = expected
                        .entry((key, h.detector))
                        .or_insert_with(|| DetectorSums::new(h.detector, channels));
                    let w = f64::from(h.flux);
                    e.hits += 1;
                    e.flux += w;
                    e.flux_sq += w * w;
                    let colour = r
                        .colours
                        .iter()
                        .rev()
                        .find(|c| c.seg <= h.seg)
                        .expect("a colour from seg 0");
                    for (k, &q) in colour.channels.iter().enumerate() {
                        let ck = f64::from(q) / 65535.0;
                        e.channel_flux[k] += w * ck;
                        e.channel_flux_sq[k] += w * w * ck;
                    }
                }
                let mut detectors: Vec<u16> = r.hits.iter().map(|h| h.detector).collect();
                detectors.sort_unstable();
                detectors.dedup();
                for d in detectors {
                    let n = r.hits.iter().filter(|h| h.detector == d).count() as u32;
                    let e = expected.get_mut(&(key, d)).expect("added above");
                    e.rays += 1;
                    e.min_hits = e.min_hits.min(n);
                    e.max_hits = e.max_hits.max(n);
                }
            }
        }
        let file = part
            .path_flux
            .clone()
            .expect("a 1.7 part has its path flux table");
        let rows = raymap_format::reader::read_path_flux(&file).expect("read");
        assert_eq!(rows.len(), expected.len(), "{}", file.display());
        for r in &rows {
            let e = &expected[&(r.key, r.sums.detector)];
            assert_eq!(
                (r.sums.hits, r.sums.rays, r.sums.min_hits, r.sums.max_hits),
                (e.hits, e.rays, e.min_hits, e.max_hits),
                "path {}",
                r.key
            );
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-300);
            assert!(
                close(r.sums.flux, e.flux) && close(r.sums.flux_sq, e.flux_sq),
                "path {}: {:?} against {e:?}",
                r.key,
                r.sums
            );
            for k in 0..channels {
                assert!(
                    close(r.sums.channel_flux[k], e.channel_flux[k])
                        && close(r.sums.channel_flux_sq[k], e.channel_flux_sq[k]),
                    "path {} channel {k}: {:?} against {e:?}",
                    r.key,
                    r.sums
                );
            }
            // The channels add up to the whole, within the colours' quantization.
            let sum: f64 = r.sums.channel_flux.iter().sum();
            assert!(
                (sum - r.sums.flux).abs() <= r.sums.flux * channels as f64 * 0.5 / 65535.0,
                "path {}",
                r.key
            );
            rays_on_flux_paths += 1;
        }
    }
    assert!(rays_on_flux_paths > 10, "{rays_on_flux_paths} rows");
    assert!(RayMap::open(&out).expect("open").verify().0.is_empty());

    // One path's flux changed in its table (the file rewritten whole, a valid Parquet
    // file): verify names the file and the path.
    let file = map.parts()[2].path_flux.clone().expect("table");
    let f = std::fs::File::open(&file).expect("open");
    let batches: Vec<arrow_array::RecordBatch> =
        parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(f)
            .expect("reader")
            .build()
            .expect("reader")
            .map(|b| b.expect("batch"))
            .collect();
    let b = &batches[0];
    let flux = b
        .column_by_name("flux")
        .expect("flux")
        .as_primitive::<arrow_array::types::Float64Type>();
    let mut values: Vec<f64> = flux.values().to_vec();
    values[0] *= 1.5;
    let mut columns = b.columns().to_vec();
    columns[b.schema().index_of("flux").expect("flux")] =
        std::sync::Arc::new(arrow_array::Float64Array::from(values));
    let changed = arrow_array::RecordBatch::try_new(b.schema(), columns).expect("batch");
    let mut w = parquet::arrow::ArrowWriter::try_new(
        std::fs::File::create(&file).expect("create"),
        b.schema(),
        None,
    )
    .expect("writer");
    w.write(&changed).expect("write");
    w.close().expect("close");
    let (problems, _) = RayMap::open(&out).expect("open").verify();
    assert_eq!(problems.len(), 1, "{problems:?}");
    let text = problems[0].to_string();
    assert!(
        text.contains(&file.display().to_string()) && text.contains("the part's hits give"),
        "{text}"
    );
}

/// The viewer's live line on the lens: a criterion the index decides whole is counted and
/// its flux summed from the path tables (the answer says so), equal to what the ray by ray
/// plan and `detector --where` give; one the index does not decide gets no such answer.
#[test]
fn count_and_flux_of_whole_tree_criteria_come_from_the_path_tables() {
    use raymap_sql::{QueryOptions, Selector};
    let dir = tempfile::tempdir().expect("tmp");
    let out = traced_lens(dir.path());
    let s = Selector::new(RayMap::open(&out).expect("open"), QueryOptions::default())
        .expect("selector");
    for text in [
        "refraction(lens1) >= 2 and not tir(lens2)",
        "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
        "(specular(lens1) or specular(lens3)) and not crossed(housing)",
        // A detector leaf: on the lens every ray of a path that ends on the sensor
        // registered there once, so the path flux tables settle it path by path.
        "detected(sensor)",
        "not detected(sensor) or specular(lens1)",
    ] {
        let node = s.bind(text).expect("bind");
        let a = raymap_sql::on_paths::answer(&s, &node, true)
            .expect("answer")
            .expect("decided on the paths");
        assert!(
            a.explain().contains("flux from the path flux tables"),
            "{}",
            a.explain()
        );
        assert_eq!(
            a.rays,
            s.select(&node, None).expect("select").len() as u64,
            "{text}"
        );
        let grid = raymap_sql::detector::selected_grid(&s, "sensor", text)
            .expect("grid")
            .totals();
        let (f, e) = a.flux.as_ref().expect("flux")[0];
        assert!(grid.flux_w > 0.0, "{text}");
        assert!(
            (f - grid.flux_w).abs() <= 1e-12 * grid.flux_w,
            "{text}: {f} W against {} W",
            grid.flux_w
        );
        assert!(
            (e - grid.flux_std_error_w).abs() <= 1e-9 * grid.flux_std_error_w,
            "{text}: {e} W against {} W",
            grid.flux_std_error_w
        );
    }
    // Not functions of the path: a source, a region of the detector.
    for text in [
        "source(white_beam) and refraction(lens1)",
        "detected(sensor, rect(0.4, 0.4, 0.6, 0.6))",
    ] {
        let node = s.bind(text).expect("bind");
        assert!(
            raymap_sql::on_paths::answer(&s, &node, true)
                .expect("answer")
                .is_none(),
            "{text}"
        );
    }
}
