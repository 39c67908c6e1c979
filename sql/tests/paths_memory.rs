//! `paths --where` streams: the memory a path tally takes does not grow with the number of
//! rays its criterion selects (issue 30). The ids of a selection took 8 bytes a ray (400 MB at
//! 50 M rays) when they were collected before the tally.
//!
//! Measured with a counting global allocator (`peak_alloc`; this binary holds this one test, so nothing
//! else allocates meanwhile): the peak of heap bytes in use during `path_list`, above what
//! was in use when it started, for two criteria of the same shape on one map, one selecting
//! nine rays in ten and one selecting one in ten.

mod common;

use peak_alloc::PeakAlloc;
use raymap_format::*;
use raymap_sql::paths::{PathQuery, path_list};
use raymap_sql::{QueryOptions, Selector};

#[global_allocator]
static HEAP: PeakAlloc = PeakAlloc;

/// Peak heap bytes in use while `f` runs, above those in use when it started.
fn peak_above_start<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let start = HEAP.current_usage();
    HEAP.reset_peak_usage();
    let out = f();
    (out, HEAP.peak_usage().saturating_sub(start))
}

fn vertex(events: u32, place: Option<(u16, u16)>) -> Vertex {
    Vertex {
        object: place.map(|p| p.0),
        face: place.map(|p| p.1),
        triangle: None,
        position: [1.0, 2.0, 3.0],
        normal: None,
        events,
        medium: 0,
        flux: 0.5,
    }
}

/// Ray `id`: one in ten crosses `barrel.inner`, the others `lens.front`; two paths in all.
fn ray(id: u64) -> RayRecord {
    let place = if id.is_multiple_of(10) {
        (1, 0)
    } else {
        (0, 0)
    };
    RayRecord {
        id,
        source: 0,
        flux_emitted: 1.0,
        vertices: vec![
            vertex(Event::Emitted.bit(), None),
            vertex(Event::Refraction.bit(), Some(place)),
            vertex(Event::LeftScene.bit(), None),
        ],
        colours: vec![],
        hits: vec![],
    }
}

#[test]
fn a_path_tally_does_not_grow_with_the_selection() {
    let dir = tempfile::tempdir().expect("tempdir");
    let n: u64 = 2_000_000;
    let map = common::write_generated_map(dir.path(), n, 8192, 16, ray);
    let selector = Selector::new(
        RayMap::open(map.root()).expect("open"),
        QueryOptions::default(),
    )
    .expect("selector");
    let tally = |criterion: &str| {
        let node = selector.bind(criterion).expect("bind");
        let (list, peak) = peak_above_start(|| {
            path_list(
                &selector,
                &PathQuery {
                    criterion: Some(&node),
                    top: 10,
                    detector: None,
                    decode: false,
                },
            )
            .expect("paths")
        });
        (list.selected_rays, list.distinct_paths, peak)
    };
    // Once first: caches that live as long as the selector are filled then, not counted.
    tally("crossed(barrel.inner)");
    let (many, many_paths, many_peak) = tally("crossed(lens.front)");
    let (few, few_paths, few_peak) = tally("crossed(barrel.inner)");
    assert_eq!((many, few), (n / 10 * 9, n / 10));
    assert_eq!((many_paths, few_paths), (1, 1));
    // Collecting the ids would take 8 bytes for each of the 1,600,000 rays the first selects
    // beyond the second: 12.8 MB more. A tally that streams needs about the same for both (one
    // bit per saved ray, allocated for every part either selects from; the query's batches in
    // flight, fuller for the wider selection: 0.6-0.9 MB more at 1 M and 2 M rays). Allowed:
    // a byte a ray, an eighth of what the ids took.
    let extra = many_peak.saturating_sub(few_peak);
    assert!(
        extra <= (many - few) as usize,
        "the tally of {many} rays peaked {extra} bytes above that of {few} rays \
         ({many_peak} against {few_peak})"
    );
}
