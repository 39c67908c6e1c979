//! The same scene, seed and ray count give the same ray map with any thread count, and an
//! appended run continues with new ids.

use raymap_engine::{Scene, TraceOptions, trace};
use raymap_format::RayMap;

use super::{files, root};

fn prism() -> Scene {
    let path = root().join("examples/prism.toml");
    let text = std::fs::read_to_string(&path).expect("example") + "\n"; // the example as shipped, with small chunks so that parts interleave
    let text = text.replace(
        "rays = 200000",
        "rays = 30000\nchunk_rays = 1000\npart_chunks = 3",
    );
    Scene::parse(&path, &text).expect("scene")
}

#[test]
fn one_and_two_threads_write_identical_files() {
    let scene = prism();
    let dir = tempfile::tempdir().expect("tmp");
    let mut maps = Vec::new();
    for threads in [1, 2, 3] {
        let out = dir.path().join(format!("t{threads}.raymap"));
        let opts = TraceOptions {
            threads: Some(threads),
            ..Default::default()
        };
        let s = trace(&scene, &out, &opts).expect("trace");
        assert_eq!(s.rays_traced, 30_000);
        maps.push(files(&out));
    }
    assert!(
        maps[0].len() >= 4 * 10,
        "10 parts of 4 tables expected, got {}",
        maps[0].len()
    );
    // Parts finish out of order with several threads; the files (detector sums included)
    // must not show it.
    for (threads, map) in [2, 3].iter().zip(&maps[1..]) {
        assert_eq!(maps[0].len(), map.len());
        for (a, b) in maps[0].iter().zip(map) {
            assert_eq!(a.0, b.0);
            assert!(
                a.1 == b.1,
                "{} differs between 1 and {threads} threads",
                a.0
            );
        }
    }
}

#[test]
fn seeds_change_the_rays() {
    let scene = prism();
    let dir = tempfile::tempdir().expect("tmp");
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    trace(
        &scene,
        &a,
        &TraceOptions {
            rays: Some(2000),
            ..Default::default()
        },
    )
    .expect("a");
    trace(
        &scene,
        &b,
        &TraceOptions {
            rays: Some(2000),
            seed: Some(99),
            ..Default::default()
        },
    )
    .expect("b");
    let ra = RayMap::open(&a)
        .expect("open")
        .ray(5)
        .expect("read")
        .expect("ray 5");
    let rb = RayMap::open(&b)
        .expect("open")
        .ray(5)
        .expect("read")
        .expect("ray 5");
    assert_ne!(ra.vertices[0].position, rb.vertices[0].position);
}

#[test]
fn append_continues_with_new_ids_and_equals_a_longer_run_per_id() {
    let scene = prism();
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("m.raymap");
    trace(
        &scene,
        &map,
        &TraceOptions {
            rays: Some(3000),
            ..Default::default()
        },
    )
    .expect("first");
    let s = trace(
        &scene,
        &map,
        &TraceOptions {
            rays: Some(2000),
            seed: Some(2),
            append: true,
            ..Default::default()
        },
    )
    .expect("append");
    assert_eq!(s.first_ray_id, 3000);
    let m = RayMap::open(&map).expect("open");
    assert_eq!(m.manifest().runs.len(), 2);
    assert_eq!(m.ray_count(), 5000);
    let ids: Vec<u64> = m.rays().map(|r| r.expect("ray").id).collect();
    assert_eq!(ids, (0..5000).collect::<Vec<_>>());
    assert_eq!(
        m.detector_results().expect("results").len(),
        2,
        "one results file per run"
    );

    // The first run's rays are those of an uninterrupted run of the same settings.
    let alone = dir.path().join("alone.raymap");
    trace(
        &scene,
        &alone,
        &TraceOptions {
            rays: Some(3000),
            ..Default::default()
        },
    )
    .expect("alone");
    let a = RayMap::open(&alone).expect("open");
    for id in [0u64, 1234, 2999] {
        assert_eq!(a.ray(id).expect("read"), m.ray(id).expect("read"));
    }

    // Appending a different scene is refused and leaves the map as it was.
    let other_text = std::fs::read_to_string(root().join("examples/prism.toml"))
        .expect("read")
        .replace("apex_deg = 60.0", "apex_deg = 50.0");
    let other = Scene::parse(&root().join("examples/prism.toml"), &other_text).expect("scene");
    let before = files(&map);
    let err = trace(
        &other,
        &map,
        &TraceOptions {
            rays: Some(10),
            append: true,
            ..Default::default()
        },
    )
    .expect_err("different scene");
    assert!(err.to_string().contains("different scene"), "{err}");
    assert!(
        files(&map) == before,
        "a refused append must not touch the map"
    );
}
