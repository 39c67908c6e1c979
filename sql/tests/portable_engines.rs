//! The portable SQL of criteria that the property tests generate, run by other engines:
//! DuckDB and Apache Spark (pyspark in local mode on 127.0.0.1; both from PyPI through
//! `.ci/deps`, Java 17 for Spark) over the Parquet files of random maps, with and without
//! the path index and with parts past its cap. Each query must select exactly the ids of
//! the reference evaluator. The sample is drawn from a fixed seed, so a failure repeats.

mod common;

use std::process::Command;

use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use raymap_sql::criteria::reference;
use raymap_sql::{QueryOptions, Selector};

/// One map's queries: its directory, the queries and the ids each must select.
struct Case {
    map: std::path::PathBuf,
    queries: Vec<(String, String, Vec<u64>)>,
}

/// Maps of every index kind, each with criteria drawn by the property tests' generators;
/// the portable SQL of `dialect` for each (a path expression without an index that covers
/// every ray has none: that refusal is checked and the criterion left out).
fn cases(dir: &std::path::Path, dialect: &str) -> Vec<Case> {
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[19; 32]),
    );
    let mut out = Vec::new();
    for index in 0..4u8 {
        let rays = common::rays(300)
            .new_tree(&mut runner)
            .expect("rays")
            .current();
        let cap = move |part: u32| match index {
            0 => None,
            1 => Some(1000),
            2 => Some(3),
            _ => part.is_multiple_of(2).then_some(4),
        };
        let root = dir.join(format!("map{index}"));
        let map = common::write_indexed_map(&root, &rays, 50, 2, cap);
        let selector = Selector::new(map, QueryOptions::default()).expect("selector");
        let mut queries = Vec::new();
        while queries.len() < 12 {
            let text = common::criterion()
                .new_tree(&mut runner)
                .expect("criterion")
                .current();
            let Ok(node) = selector.bind(&text) else {
                continue;
            };
            let want = reference::select(selector.map(), &node).expect("reference");
            match selector.portable_sql(&node, dialect) {
                Ok(sql) => queries.push((text, sql, want)),
                Err(e) => assert!(
                    e.to_string()
                        .contains("path expression has portable SQL only"),
                    "{text}: {e}"
                ),
            }
        }
        out.push(Case { map: root, queries });
    }
    // The sample reaches every form the index gives the SQL: counts on the path tables,
    // their union with `segments` over unindexed ranges, and path expressions as keys.
    let all: Vec<&String> = out.iter().flat_map(|c| &c.queries).map(|q| &q.1).collect();
    for (what, needle) in [
        ("the path tables", "paths"),
        ("unindexed ranges", "UNION ALL"),
        ("path keys", r#"."path" IN ("#),
    ] {
        assert!(
            all.iter().any(|q| q.replace('`', "\"").contains(needle)),
            "no query of the sample uses {what}"
        );
    }
    out
}

/// Run the queries file with `engine` (`tools/engines/run_queries.py`), at most 300 s.
fn run_engine(engine: &str, file: &std::path::Path) -> std::process::Output {
    let script =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tools/engines/run_queries.py");
    Command::new("timeout")
        .args(["300", "python3"])
        .arg(script)
        .arg(engine)
        .arg(file)
        .output()
        .expect("python3")
}

/// The queries as `tools/engines/run_queries.py` reads them: per map a `@@ MAP` line, then
/// the queries, each ended by a `;;` line.
fn write_queries(cases: &[Case], file: &std::path::Path) {
    let mut text = String::new();
    for c in cases {
        text += &format!("@@ {}\n", c.map.display());
        for (_, q, _) in &c.queries {
            text += q;
            text += "\n;;\n";
        }
    }
    std::fs::write(file, text).expect("write");
}

fn check(cases: &[Case], stdout: &[u8], engine: &str) {
    let got: Vec<&str> = std::str::from_utf8(stdout).expect("utf8").lines().collect();
    let want: Vec<&(String, String, Vec<u64>)> = cases.iter().flat_map(|c| &c.queries).collect();
    assert_eq!(got.len(), want.len(), "{engine}: one line per query");
    let mut nonempty = 0;
    for (g, (text, sql, ids)) in got.iter().zip(want) {
        let mut g: Vec<u64> = g
            .split(',')
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().expect("an id"))
            .collect();
        g.sort_unstable();
        nonempty += usize::from(!ids.is_empty());
        assert_eq!(&g, ids, "{engine}: {text}\n{sql}");
    }
    assert!(
        nonempty >= 6,
        "{nonempty} criteria select rays: a weak sample"
    );
}

#[test]
fn duckdb_runs_the_portable_sql_of_generated_criteria() {
    let dir = tempfile::tempdir().expect("tmp");
    let cases = cases(dir.path(), "duckdb");
    let file = dir.path().join("queries.sql");
    write_queries(&cases, &file);
    let o = run_engine("duckdb", &file);
    assert!(
        o.status.success(),
        "DuckDB: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    check(&cases, &o.stdout, "DuckDB");
}

#[test]
fn spark_runs_the_portable_sql_of_generated_criteria() {
    let dir = tempfile::tempdir().expect("tmp");
    let cases = cases(dir.path(), "spark");
    let file = dir.path().join("queries.sql");
    write_queries(&cases, &file);
    let o = run_engine("spark", &file);
    assert!(
        o.status.success(),
        "Spark: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    check(&cases, &o.stdout, "Spark");
}
