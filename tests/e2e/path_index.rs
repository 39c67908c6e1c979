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
