//! Maps of an earlier format minor stay queryable: the 1.0 fixture (no `rays.faces`) reads
//! through SQL with nulls in the added column, and criteria that would use it fall back to
//! `segments` there.

use std::path::Path;

use arrow_array::cast::AsArray;
use arrow_array::types::Int64Type;
use raymap_sql::{QueryOptions, Selector, map_tables};

#[test]
fn a_1_0_map_has_null_faces_and_is_not_decided_by_them() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../format/tests/data/1.0/small.raymap");
    let map = raymap_format::RayMap::open(&root).expect("open the 1.0 fixture");
    let tables = map_tables(&map, QueryOptions::default()).expect("tables");
    assert!(!tables.ray_faces, "a 1.0 map has no faces mask");
    let s = Selector::new(map, QueryOptions::default()).expect("selector");
    let plan = s
        .sql_plan("SELECT count(*) AS n, count(faces) AS f FROM rays")
        .expect("plan");
    let batches = s.collect(plan).expect("run");
    let b = &batches[0];
    let n = b.column(0).as_primitive::<Int64Type>().value(0);
    let f = b.column(1).as_primitive::<Int64Type>().value(0);
    assert_eq!((n, f), (20, 0), "20 rays, all with a null faces mask");
}

/// Copy a directory tree.
fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for e in std::fs::read_dir(from).expect("read dir") {
        let e = e.expect("entry");
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).expect("copy");
        }
    }
}

/// A 1.3 run appended to a 1.0 map (format 1.3 adds `rays.path` and the `paths` tables):
/// the old parts read with null path keys, the new one's keys join to its path table, and
/// `paths` holds only the new part's paths.
#[test]
fn a_1_3_run_appended_to_a_1_0_map_indexes_only_its_own_rays() {
    use raymap_format::{ChunkBuilder, ColourSpace, Event, MapWriter, RayRecord, RunInfo, Vertex};
    let dir = tempfile::tempdir().expect("tmp");
    let root = dir.path().join("m.raymap");
    copy_dir(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../format/tests/data/1.0/small.raymap"),
        &root,
    );
    let w = MapWriter::append(&root, RunInfo::new(ColourSpace::Rgb, 5, 6), |_, _| Ok(()))
        .expect("append");
    let first = w.run().first_ray_id;
    let mut b = ChunkBuilder::new(3);
    b.start_part(w.run().run, 0, 6);
    for i in 0..6u64 {
        let v = Vertex {
            object: None,
            face: None,
            triangle: None,
            position: [i as f32, 0.0, 0.0],
            normal: None,
            events: Event::Emitted.bit(),
            medium: 0,
            flux: 1.0,
        };
        // Two paths: three rays end at once, three after a second vertex.
        let end = Vertex {
            events: Event::LeftScene.bit(),
            ..v
        };
        let vertices = if i % 2 == 0 {
            vec![v, end]
        } else {
            vec![v, v, end]
        };
        b.push(&RayRecord {
            id: first + i,
            source: 0,
            flux_emitted: 1.0,
            vertices,
            colours: vec![raymap_format::ColourChange {
                seg: 0,
                channels: vec![21845, 21845, 21845],
            }],
            hits: vec![],
        })
        .expect("push");
    }
    let mut part = w.part(0).expect("part");
    part.write_chunk(&b.finish().expect("chunk"))
        .expect("write");
    part.set_paths(b.take_paths().expect("paths").expect("indexed"));
    part.finish().expect("commit");
    w.finish(6, Default::default()).expect("finish");

    let map = raymap_format::RayMap::open(&root).expect("open");
    let s = Selector::new(map, QueryOptions::default()).expect("selector");
    let one = |q: &str| -> Vec<i64> {
        let b = &s.collect(s.sql_plan(q).expect("plan")).expect("run")[0];
        (0..b.num_columns())
            .map(|c| b.column(c).as_primitive::<Int64Type>().value(0))
            .collect()
    };
    assert_eq!(one("SELECT count(*), count(path) FROM rays"), [26, 6]);
    assert_eq!(
        one("SELECT count(DISTINCT path), count(*) FROM paths"),
        [2, 5],
        "two paths of 2 and 3 steps"
    );
    // The plain join another engine would write: every indexed ray has as many vertices
    // as its path has steps.
    assert_eq!(
        one("SELECT count(*) FROM rays r JOIN \
             (SELECT path, count(*) AS steps FROM paths GROUP BY path) p ON p.path = r.path \
             WHERE CAST(r.segments AS BIGINT) = p.steps"),
        [6]
    );
    assert_eq!(
        one("SELECT CAST(sum(n) AS BIGINT) FROM (SELECT max(rays) AS n FROM paths GROUP BY path)"),
        [6]
    );

    // Criteria over the mixed map: the old parts' rays (no `path` column in their files)
    // count `segments`, the new part's use its table; the same rays as without the index
    // and as the reference, and the same counts.
    let map = raymap_format::RayMap::open(&root).expect("open");
    let options = |path_index, path_index_always| QueryOptions {
        path_index,
        path_index_always,
        ..QueryOptions::default()
    };
    let selectors = [
        options(true, false),
        options(true, true),
        options(false, false),
    ]
    .map(|o| Selector::new(raymap_format::RayMap::open(&root).expect("open"), o).expect("s"));
    for text in [
        "emitted and not left",
        "left",
        "path(emitted, any*, left)",
        "path(emitted, emitted, left)",
        "not path(emitted, left)",
    ] {
        let node = selectors[0].bind(text).expect("bind");
        let expected = raymap_sql::criteria::reference::select(&map, &node).expect("reference");
        for s in &selectors {
            assert_eq!(s.select(&node, None).expect("select"), expected, "{text}");
            assert_eq!(
                s.count(&node, None).expect("count"),
                expected.len() as u64,
                "{text}"
            );
        }
    }
}
