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

/// Every saved ray's vertex positions (bit patterns), by run: a ray's history as stored.
fn histories_by_run(map: &RayMap) -> Vec<std::collections::HashSet<Vec<[u32; 3]>>> {
    let runs = &map.manifest().runs;
    let mut out = vec![std::collections::HashSet::new(); runs.len()];
    for r in map.rays() {
        let r = r.expect("ray");
        let run = runs
            .iter()
            .position(|x| (x.first_ray_id..x.first_ray_id + x.rays_requested).contains(&r.id))
            .expect("run of ray");
        let path: Vec<[u32; 3]> = r
            .vertices
            .iter()
            .map(|v| v.position.map(f32::to_bits))
            .collect();
        out[run].insert(path);
    }
    out
}

/// Issue 21: an appended run without `--seed` draws new samples (its seed derives from the
/// scene's and its first ray id), while an explicit seed of an earlier run repeats that run's
/// histories and says so. The comparison covers every saved ray's positions; the explicit
/// case shows that the comparison does find repeats.
#[test]
fn appended_runs_share_no_history_unless_the_seed_is_repeated_on_purpose() {
    let scene = prism();
    let dir = tempfile::tempdir().expect("tmp");
    let map = dir.path().join("m.raymap");
    let rays = |n, append, seed| TraceOptions {
        rays: Some(n),
        append,
        seed,
        ..Default::default()
    };
    let first = trace(&scene, &map, &rays(3000, false, None)).expect("first");
    assert_eq!(first.seed, 1, "a new map keeps the scene's seed");
    let second = trace(&scene, &map, &rays(3000, true, None)).expect("append");
    assert!(second.warnings.is_empty(), "{:?}", second.warnings);
    assert_eq!(
        second.seed,
        raymap_engine::rng::appended_run_seed(1, 3000),
        "the documented rule"
    );
    let third = trace(&scene, &map, &rays(2000, true, Some(1))).expect("explicit seed");
    assert_eq!(third.seed, 1);
    assert_eq!(third.warnings.len(), 1, "{:?}", third.warnings);
    assert!(
        third.warnings[0].contains("run 0 (ids 0..3000)")
            && third.warnings[0].contains("first 2000 rays (ids 6000..8000) repeat"),
        "{}",
        third.warnings[0]
    );

    let m = RayMap::open(&map).expect("open");
    let runs = &m.manifest().runs;
    assert_eq!(runs[2].params["repeats_runs"], serde_json::json!([0]));
    assert_eq!(
        runs[1].params["seed_derived_from"],
        serde_json::json!({"scene_seed": 1, "first_ray_id": 3000})
    );
    let h = histories_by_run(&m);
    assert_eq!(
        (h[0].len(), h[1].len(), h[2].len()),
        (3000, 3000, 2000),
        "every ray of a run has its own history"
    );
    assert_eq!(
        h[0].intersection(&h[1]).count(),
        0,
        "an appended run repeats no history of the first"
    );
    assert_eq!(h[2].intersection(&h[1]).count(), 0);
    assert_eq!(
        h[2].intersection(&h[0]).count(),
        2000,
        "the explicit seed of run 0 repeats its first 2000 histories"
    );
}

/// Appended runs are traced the same with any thread count too.
#[test]
fn appended_runs_are_identical_for_any_thread_count() {
    let scene = prism();
    let dir = tempfile::tempdir().expect("tmp");
    let mut maps = Vec::new();
    for threads in [1, 3] {
        let out = dir.path().join(format!("t{threads}.raymap"));
        for append in [false, true] {
            let opts = TraceOptions {
                rays: Some(5000),
                threads: Some(threads),
                append,
                ..Default::default()
            };
            trace(&scene, &out, &opts).expect("trace");
        }
        maps.push(files(&out));
    }
    assert!(
        maps[0] == maps[1],
        "appended maps differ between 1 and 3 threads"
    );
}
