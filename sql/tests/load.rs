//! Load: a memory budget far below what a query holds, and many readers of one map at once.

mod common;

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;
use raymap_sql::criteria::reference;
use raymap_sql::{CriterionPlan, QueryOptions, Selector};

/// A deterministic random map of `n` rays.
fn map(dir: &std::path::Path, n: usize) -> raymap_format::RayMap {
    let mut runner = TestRunner::deterministic();
    let rays: Vec<_> = (0..n)
        .map(|i| {
            let mut r = common::ray(i as u64)
                .new_tree(&mut runner)
                .expect("ray")
                .current();
            r.id = i as u64;
            r
        })
        .collect();
    common::write_map(dir, &rays, 4096, 2)
}

fn s_bind(m: &raymap_format::RayMap, criterion: &str) -> raymap_sql::Node {
    Selector::new(
        raymap_format::RayMap::open(m.root()).expect("open"),
        QueryOptions::default(),
    )
    .expect("selector")
    .bind(criterion)
    .expect("bind")
}

const WHOLE_TREE: &str = "(refraction(lens) >= 2 or crossed(barrel.inner)) and not tir(guide) and not detected(sensor, rect(0, 0, 0.5, 0.5))";

#[test]
fn a_query_larger_than_its_memory_budget_completes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map(dir.path(), 60_000);
    let node = Selector::new(
        raymap_format::RayMap::open(m.root()).expect("open"),
        QueryOptions::default(),
    )
    .expect("selector")
    .bind(WHOLE_TREE)
    .expect("bind");
    let expected = reference::select(&m, &node).expect("reference");
    assert!(expected.len() > 1000, "{}", expected.len());
    // 4 MiB: less than the segments table's fixed-width columns alone (ray_id, x, y, z,
    // events, flux: 28 bytes a row), so a plan that held the table (or a hash table over
    // its rays) would not fit; a streaming one needs a few batches.
    let budget = 4 << 20;
    let rows = m.row_count(raymap_format::Table::Segments) as usize;
    assert!(rows * 28 > budget, "{rows} rows");
    // On one thread too: a one-partition plan once hash-joined every ray (1.9 GB at 50 M)
    // for criteria based on `rays` such as a NOT. Every plan must stream instead: the
    // per-ray evaluator, or merge joins.
    let not_common = s_bind(&m, "not refraction(lens)");
    for (plan, shape) in [
        (CriterionPlan::Auto, "PerRayExec"),
        (CriterionPlan::PerRay, "PerRayExec"),
        (CriterionPlan::Joins, "SortMergeJoin"),
    ] {
        for partitions in [1, 2] {
            let s = Selector::new(
                raymap_format::RayMap::open(m.root()).expect("open"),
                QueryOptions {
                    partitions,
                    plan,
                    ..QueryOptions::default()
                },
            )
            .expect("selector");
            let logical = s.plan(&not_common, None).expect("plan");
            let text = s.explain(logical).expect("explain");
            assert!(
                text.contains(shape)
                    && !text.contains("HashJoinExec")
                    && !text.contains("RepartitionExec")
                    && !text.contains("SortExec:"),
                "{plan:?}, {partitions} partition(s):\n{text}"
            );
        }
        for partitions in [1, 2] {
            let tight = QueryOptions {
                partitions,
                memory_limit: budget,
                plan,
                ..QueryOptions::default()
            };
            let s = Selector::new(raymap_format::RayMap::open(m.root()).expect("open"), tight)
                .expect("selector");
            assert_eq!(
                s.select(&node, None).expect("select within 4 MiB"),
                expected,
                "{plan:?}, {partitions} partition(s)"
            );
        }
    }
    let tight = QueryOptions {
        partitions: 2,
        memory_limit: budget,
        ..QueryOptions::default()
    };
    let s = Selector::new(raymap_format::RayMap::open(m.root()).expect("open"), tight)
        .expect("selector");
    // SQL that must hold every ray's group: spills or fails with a clear message, no crash.
    let plan = s
        .sql_plan(
            "SELECT ray_id, count(*) AS n FROM segments GROUP BY ray_id ORDER BY n DESC, ray_id",
        )
        .expect("plan");
    match s.collect(plan) {
        Ok(batches) => {
            let rows: usize = batches.iter().map(|b| b.num_rows()).sum();
            assert_eq!(rows, 60_000);
        }
        Err(e) => assert!(e.to_string().contains("Resources exhausted"), "{e}"),
    }
}

#[test]
fn concurrent_readers_agree() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map(dir.path(), 5_000);
    let criteria = [
        WHOLE_TREE,
        "source(lamp) and specular(surface paint) = 1",
        "ended(left, medium PMMA) or not crossed(lens)",
    ];
    let one: Vec<Vec<u64>> = {
        let s = Selector::new(
            raymap_format::RayMap::open(m.root()).expect("open"),
            QueryOptions::default(),
        )
        .expect("selector");
        criteria
            .iter()
            .map(|c| s.select(&s.bind(c).expect("bind"), None).expect("select"))
            .collect()
    };
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..6)
            .map(|k| {
                let (root, one, criteria) = (m.root(), &one, &criteria);
                scope.spawn(move || {
                    let s = Selector::new(
                        raymap_format::RayMap::open(root).expect("open"),
                        QueryOptions {
                            partitions: 1 + k % 2,
                            ..QueryOptions::default()
                        },
                    )
                    .expect("selector");
                    for (c, want) in criteria.iter().zip(one).cycle().skip(k).take(6) {
                        let got = s.select(&s.bind(c).expect("bind"), None).expect("select");
                        assert_eq!(&got, want, "{c}");
                    }
                })
            })
            .collect();
        for h in handles {
            h.join().expect("reader thread");
        }
    });
}

#[test]
fn progress_reports_rows_of_the_scanned_tables_and_the_same_answer() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map(dir.path(), 20_000);
    let s = Selector::new(
        raymap_format::RayMap::open(m.root()).expect("open"),
        QueryOptions::default(),
    )
    .expect("selector");
    let node = s.bind(WHOLE_TREE).expect("bind");
    let mut reports = Vec::new();
    let ids = s
        .select_with_progress(&node, None, |done, total| reports.push((done, total)))
        .expect("select");
    assert_eq!(ids, s.select(&node, None).expect("select"));
    // The criterion reads segments, hits and the rays summary (which decides
    // `crossed(barrel.inner)` from its `faces` mask).
    let total = m.row_count(raymap_format::Table::Segments)
        + m.row_count(raymap_format::Table::Hits)
        + m.row_count(raymap_format::Table::Rays);
    for (done, t) in reports {
        assert_eq!(t, total);
        assert!(done <= total, "{done} of {total}");
    }
}

/// `auto` plans the per-ray evaluator, except where one table decides the tree alone (a
/// detector region): there the joins plan reads `hits` only. Forced per-ray, the evaluator
/// is then driven by `hits` and does not read `rays`. All three give the same rays.
#[test]
fn auto_picks_the_plan_by_what_decides_the_tree() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map(dir.path(), 2_000);
    let explain = |plan, text: &str| {
        let s = Selector::new(
            raymap_format::RayMap::open(m.root()).expect("open"),
            QueryOptions {
                plan,
                ..QueryOptions::default()
            },
        )
        .expect("selector");
        let node = s.bind(text).expect("bind");
        let ids = s.select(&node, None).expect("select");
        (
            s.explain(s.plan(&node, None).expect("plan"))
                .expect("explain"),
            ids,
        )
    };
    let region = "detected(sensor, rect(0, 0, 0.5, 0.5))";
    let (auto, a) = explain(CriterionPlan::Auto, region);
    assert!(
        !auto.contains("PerRayExec") && auto.contains("AggregateExec"),
        "{auto}"
    );
    let (forced, b) = explain(CriterionPlan::PerRay, region);
    assert!(
        forced.contains("driven by counted 1") && !forced.contains("/rays/"),
        "{forced}"
    );
    assert_eq!(a, b);
    let expected = reference::select(&m, &s_bind(&m, region)).expect("reference");
    assert!(!expected.is_empty());
    assert_eq!(a, expected);
    let (auto, _) = explain(CriterionPlan::Auto, WHOLE_TREE);
    assert!(
        auto.contains("PerRayExec") && auto.contains("/rays/"),
        "{auto}"
    );
}
