//! Damaged maps: each kind of damage has its own test and its own message, and the parts
//! that are not damaged stay readable.

use std::path::{Path, PathBuf};

use raymap_format::*;

/// A map of two runs' worth of parts: 3 parts of 2 chunks of 5 rays.
fn sample_map(dir: &Path) -> PathBuf {
    let root = dir.join("map");
    let mut info = RunInfo::new(ColourSpace::Rgb, 1, 30);
    info.chunk_rays = 5;
    info.part_chunks = 2;
    let writer = MapWriter::create(
        &root,
        Manifest::new(SceneDictionary::default(), "test"),
        info,
    )
    .expect("create");
    let mut b = ChunkBuilder::new(3);
    for p in 0..3u32 {
        let mut part = writer.part(p).expect("part");
        for c in 0..2u64 {
            for i in 0..5u64 {
                let id = u64::from(p) * 10 + c * 5 + i;
                let v = Vertex {
                    object: Some(1),
                    face: Some(0),
                    triangle: Some(id as u32),
                    position: [id as f32, 0.0, 1.0],
                    normal: Some([0, 0, 32767]),
                    events: Event::Emitted.bit(),
                    medium: 0,
                    flux: 1.0,
                };
                let end = Vertex {
                    events: Event::SurfaceAbsorption.bit(),
                    ..v
                };
                b.push(&RayRecord {
                    id,
                    source: 0,
                    flux_emitted: 1.0,
                    vertices: vec![v, end],
                    colours: vec![ColourChange {
                        seg: 0,
                        channels: vec![21845, 21845, 21845],
                    }],
                    hits: vec![Hit {
                        seg: 0,
                        detector: 0,
                        cell: [1, 1],
                        cos: 65535,
                        uv: [1, 2],
                        flux: 1.0,
                    }],
                })
                .expect("push");
            }
            part.write_chunk(&b.finish().expect("finish"))
                .expect("write");
        }
        part.finish().expect("commit");
    }
    writer.finish(30, Default::default()).expect("finish run");
    root
}

fn part_path(root: &Path, table: Table, index: u32) -> PathBuf {
    root.join(table.name())
        .join(format!("part-0000-{index:06}.parquet"))
}

fn message(e: Error) -> String {
    e.to_string()
}

#[test]
fn truncated_part_is_named_and_other_parts_stay_readable() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    let victim = part_path(&root, Table::Segments, 1);
    let len = std::fs::metadata(&victim).expect("meta").len();
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(&victim)
        .expect("open");
    f.set_len(len / 2).expect("truncate");

    let err = message(RayMap::open(&root).expect_err("a truncated part must not open silently"));
    assert!(err.contains("part-0000-000001.parquet"), "{err}");
    assert!(err.contains("truncated"), "{err}");

    let map = RayMap::open_with(
        &root,
        OpenOptions {
            skip_damaged: true,
            ..OpenOptions::default()
        },
    )
    .expect("skip");
    assert_eq!(map.damaged().len(), 1);
    assert_eq!(map.ray_count(), 20);
    let ids: Vec<u64> = map.rays().map(|r| r.expect("ray").id).collect();
    assert_eq!(ids, (0..10).chain(20..30).collect::<Vec<_>>());
}

#[test]
fn corrupted_page_is_found_by_verify() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    let victim = part_path(&root, Table::Segments, 2);
    let mut bytes = std::fs::read(&victim).expect("read");
    // Overwrite the first data page's bytes (after the 4-byte magic), leaving the footer.
    for b in bytes.iter_mut().skip(4).take(200) {
        *b = 0xA5;
    }
    std::fs::write(&victim, bytes).expect("write");
    let map = RayMap::open(&root).expect("the footer is intact, so the map opens");
    let (problems, rays) = map.verify();
    assert_eq!(problems.len(), 1, "{problems:?}");
    let msg = problems[0].to_string();
    assert!(
        msg.contains("part-0000-000002.parquet") && msg.contains("damaged"),
        "{msg}"
    );
    assert_eq!(rays, 20, "the two intact parts decode");
}

#[test]
fn missing_table_file_of_a_committed_part() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    std::fs::remove_file(part_path(&root, Table::Hits, 0)).expect("rm");
    let err = message(RayMap::open(&root).expect_err("missing file"));
    assert!(
        err.contains("hits") && err.contains("part-0000-000000.parquet") && err.contains("missing"),
        "{err}"
    );
}

#[test]
fn uncommitted_part_is_invisible_and_removed_by_append() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    // A killed writer: segments renamed, rays never committed.
    std::fs::remove_file(part_path(&root, Table::Rays, 2)).expect("rm");
    std::fs::write(
        root.join("segments").join(".part-0000-000009.parquet.tmp"),
        b"half",
    )
    .expect("tmp");
    let map = RayMap::open(&root).expect("open");
    assert_eq!(map.ray_count(), 20);
    assert_eq!(map.uncommitted().len(), 3, "{:?}", map.uncommitted());
    let w = MapWriter::append(&root, RunInfo::new(ColourSpace::Rgb, 2, 5), |_, _| Ok(()))
        .expect("append");
    assert_eq!(
        w.run().first_ray_id,
        30,
        "new ids follow every id the manifest handed out"
    );
    drop(w);
    let map = RayMap::open(&root).expect("open");
    assert!(map.uncommitted().is_empty());
    assert!(
        !root
            .join("segments")
            .join(".part-0000-000009.parquet.tmp")
            .exists()
    );
}

#[test]
fn newer_major_version_is_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    let path = root.join("raymap.json");
    let text = std::fs::read_to_string(&path).expect("read");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("json");
    v["version"]["major"] = serde_json::json!(FORMAT_MAJOR + 1);
    std::fs::write(&path, v.to_string()).expect("write");
    let err = message(RayMap::open(&root).expect_err("newer"));
    assert!(
        err.contains("version 2.x") && err.contains("upgrade"),
        "{err}"
    );
}

#[test]
fn not_a_ray_map() {
    let dir = tempfile::tempdir().expect("tmp");
    let err = message(RayMap::open(dir.path()).expect_err("empty dir"));
    assert!(
        err.contains("is not a ray map") && err.contains("raymap.json"),
        "{err}"
    );
    let err = message(RayMap::open(dir.path().join("nope")).expect_err("no dir"));
    assert!(err.contains("no such directory"), "{err}");
    std::fs::write(dir.path().join("raymap.json"), "{\"format\": \"other\"}").expect("write");
    let err = message(RayMap::open(dir.path()).expect_err("other format"));
    assert!(err.contains("\"format\""), "{err}");
    std::fs::write(dir.path().join("raymap.json"), "{ not json").expect("write");
    let err = message(RayMap::open(dir.path()).expect_err("bad json"));
    assert!(err.contains("line 1 column 3"), "{err}");
}

#[test]
fn foreign_parquet_file_in_a_table_directory() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    // A rays file copied over a segments file: valid Parquet, wrong table.
    std::fs::copy(
        part_path(&root, Table::Rays, 0),
        part_path(&root, Table::Segments, 0),
    )
    .expect("cp");
    let err = message(RayMap::open(&root).expect_err("wrong table"));
    assert!(err.contains("not a `segments` table file"), "{err}");
}

#[test]
fn create_refuses_an_existing_map() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    let before = std::fs::read(root.join("raymap.json")).expect("read");
    let err = MapWriter::create(
        &root,
        Manifest::new(SceneDictionary::default(), "t"),
        RunInfo::new(ColourSpace::Rgb, 1, 1),
    )
    .expect_err("exists");
    assert!(matches!(err, Error::AlreadyExists { .. }));
    assert_eq!(
        std::fs::read(root.join("raymap.json")).expect("read"),
        before,
        "untouched"
    );
}

#[test]
fn remove_uncommitted_cleans_what_other_readers_would_see() {
    let dir = tempfile::tempdir().expect("tmp");
    let root = sample_map(dir.path());
    std::fs::remove_file(part_path(&root, Table::Rays, 1)).expect("rm");
    std::fs::write(
        root.join("hits").join(".part-0000-000007.parquet.tmp"),
        b"x",
    )
    .expect("tmp");
    let removed = MapWriter::remove_uncommitted(&root).expect("repair");
    assert_eq!(removed.len(), 4, "{removed:?}");
    assert!(!part_path(&root, Table::Segments, 1).exists());
    let map = RayMap::open(&root).expect("open");
    assert!(map.uncommitted().is_empty());
    assert_eq!(map.ray_count(), 20);
    assert!(
        MapWriter::remove_uncommitted(&root)
            .expect("again")
            .is_empty()
    );
    assert!(
        MapWriter::remove_uncommitted(dir.path()).is_err(),
        "not a ray map"
    );
}
