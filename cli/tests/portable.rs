//! `raymap select --sql duckdb|spark`: the criterion as SQL that DuckDB and Apache Spark run
//! over the map's own Parquet files, selecting the ids `raymap select` selects: every kind of
//! leaf, and trees of them drawn at random (issue 19).

mod common;

use common::{raymap, stdout_line, text, traced_lens};
use std::process::Command;

/// Every kind of leaf the portable SQL covers, and trees of them.
const CRITERIA: &[&str] = &[
    "refraction(lens1) >= 2 and not tir(lens2)",
    "detected(sensor)",
    "detected(sensor, rect(0.4, 0.6, 0.6, 0.8))",
    "not detected(sensor, ellipse(0.5, 0.7, 0.1, 0.1))",
    "detected(sensor, ellipse(0.5, 0.72, 0.01, 0.02)) and refraction(lens1) >= 2",
    "source(white_beam) and not crossed(housing)",
    "ended(absorbed, housing)",
    "ended(left)",
    "(specular(lens1) or specular(lens3)) and not crossed(housing)",
    "crossed(lens2.back) = 1",
    "diffuse|specular >= 2 or tir",
    "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
    "path(emitted, any*, diffuse(housing), any*) or path(any*, refraction(lens2.front), any*, left)",
    "path(emitted, refraction+dispersion(lens1.front), refraction(lens1.back), refraction(lens2.front), refraction(lens2.back), refraction(lens3.front), refraction+detected(lens3.back), absorbed+detected)",
];

/// `n` criteria drawn from a fixed seed: AND/OR/NOT trees of two or three of [`CRITERIA`]
/// (the exact path aside, which would make most trees empty).
fn random_trees(n: usize) -> Vec<String> {
    let mut seed = 19u64;
    let mut next = |m: usize| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) as usize) % m
    };
    let leaves = &CRITERIA[..CRITERIA.len() - 1];
    (0..n)
        .map(|_| {
            let mut t = format!("({})", leaves[next(leaves.len())]);
            for _ in 0..1 + next(2) {
                let op = ["and", "or", "and not", "or not"][next(4)];
                t = format!("({t} {op} ({}))", leaves[next(leaves.len())]);
            }
            t
        })
        .collect()
}

/// The criteria's emitted queries of `dialect` as `tools/engines/run_queries.py` reads them
/// (`@@ MAP`, then each query ended by a `;;` line), and raymap's ids.
fn queries(m: &str, dialect: &str, criteria: &[String]) -> (String, Vec<String>) {
    let mut queries = format!("@@ {m}\n");
    let mut want = Vec::new();
    for c in criteria {
        queries += &stdout_line(&raymap(&["select", m, c, "--sql", dialect]));
        queries += "\n;;\n";
        let ids: Vec<String> = stdout_line(&raymap(&["select", m, c]))
            .lines()
            .map(str::to_string)
            .collect();
        want.push(ids.join(","));
    }
    (queries, want)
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

/// Spark (pyspark in local mode on 127.0.0.1, from PyPI through `.ci/deps`; Java 17) runs the
/// `spark` dialect over the same files: the same ids for every leaf kind and for random
/// trees. Spark reads the u64 masks as DECIMAL(20,0); the dialect tests their bits on the
/// two's-complement BIGINT, and the masks here include objects past bit 31.
#[test]
fn spark_selects_the_same_rays_from_the_emitted_sql() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let mut criteria: Vec<String> = CRITERIA.iter().map(|c| c.to_string()).collect();
    criteria.extend(random_trees(12));
    let (sql, want) = queries(m, "spark", &criteria);
    assert!(
        sql.contains("`rays`") && sql.contains("AS BIGINT) &"),
        "{sql}"
    );
    let file = dir.path().join("queries.sql");
    std::fs::write(&file, &sql).expect("write");
    let o = run_engine("spark", &file);
    assert!(o.status.success(), "Spark: {}", text(&o));
    let got: Vec<&str> = std::str::from_utf8(&o.stdout)
        .expect("utf8")
        .lines()
        .collect();
    assert_eq!(got.len(), criteria.len(), "{}", text(&o));
    let mut nonempty = 0;
    for ((c, g), w) in criteria.iter().zip(&got).zip(&want) {
        nonempty += usize::from(!w.is_empty());
        assert_eq!(g, w, "{c}");
    }
    assert!(
        nonempty >= criteria.len() * 2 / 3,
        "{nonempty} of {} criteria select rays",
        criteria.len()
    );
}

#[test]
fn duckdb_selects_the_same_rays_from_the_emitted_sql() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let mut criteria: Vec<String> = CRITERIA.iter().map(|c| c.to_string()).collect();
    let random = random_trees(12);
    criteria.extend(random.iter().cloned());
    let (queries, want) = queries(m, "duckdb", &criteria);
    let file = dir.path().join("queries.sql");
    std::fs::write(&file, &queries).expect("write");
    let o = run_engine("duckdb", &file);
    assert!(o.status.success(), "{}", text(&o));
    let got: Vec<&str> = std::str::from_utf8(&o.stdout)
        .expect("utf8")
        .lines()
        .collect();
    assert_eq!(got.len(), criteria.len());
    for ((c, g), w) in criteria.iter().zip(&got).zip(&want) {
        assert!(
            !w.is_empty() || random.contains(c),
            "{c} selects nothing: a weak test"
        );
        assert_eq!(g, w, "{c}");
    }
    // Every ray of this map has a path key: the queries count on the path tables, and no
    // query reads `segments`.
    assert!(
        queries.contains(r#"FROM "paths""#) && !queries.contains(r#"FROM "segments""#),
        "{queries}"
    );
    let o = raymap(&["select", m, "detected(sensor)", "--sql", "sparql"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).contains("duckdb, postgres or spark"),
        "{}",
        text(&o)
    );
}
