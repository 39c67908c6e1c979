//! `raymap select --sql duckdb`: the criterion as SQL that DuckDB runs over the map's own
//! Parquet files, selecting the ids `raymap select` selects (a first step of issue 19).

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
    "path(emitted, refraction+dispersion(lens1.front), refraction(lens1.back), refraction(lens2.front), refraction(lens2.back), refraction(lens3.front), refraction+detected(lens3.back), absorbed+detected)",
];

const DUCKDB: &str = r#"
import duckdb, sys
m, sql_file = sys.argv[1], sys.argv[2]
con = duckdb.connect()
for t in ["segments", "hits", "rays"]:
    con.execute(f"CREATE VIEW {t} AS SELECT * FROM read_parquet('{m}/{t}/*.parquet')")
for q in open(sql_file).read().split("\n;;\n"):
    if q.strip():
        print(",".join(str(r[0]) for r in con.execute(q).fetchall()))
"#;

#[test]
fn duckdb_selects_the_same_rays_from_the_emitted_sql() {
    let ok = Command::new("python3")
        .args(["-c", "import duckdb"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        ok,
        "python3 cannot import duckdb: run the README's test command (`.ci/deps` installs it)"
    );
    let dir = tempfile::tempdir().expect("tmp");
    let map = traced_lens(dir.path(), "20000");
    let m = map.to_str().expect("utf8");
    let mut queries = String::new();
    let mut want = Vec::new();
    for c in CRITERIA {
        queries += &stdout_line(&raymap(&["select", m, c, "--sql", "duckdb"]));
        queries += "\n;;\n";
        let ids: Vec<String> = stdout_line(&raymap(&["select", m, c]))
            .lines()
            .map(str::to_string)
            .collect();
        want.push(ids.join(","));
    }
    let file = dir.path().join("queries.sql");
    std::fs::write(&file, &queries).expect("write");
    let o = Command::new("python3")
        .args(["-c", DUCKDB, m, file.to_str().expect("utf8")])
        .output()
        .expect("python3");
    assert!(o.status.success(), "{}", text(&o));
    let got: Vec<&str> = std::str::from_utf8(&o.stdout)
        .expect("utf8")
        .lines()
        .collect();
    assert_eq!(got.len(), CRITERIA.len());
    for ((c, g), w) in CRITERIA.iter().zip(&got).zip(&want) {
        assert!(!w.is_empty(), "{c} selects nothing: a weak test");
        assert_eq!(g, w, "{c}");
    }
    // Path expressions have no portable form yet: a clear error.
    let o = raymap(&[
        "select",
        m,
        "path(emitted, any*, detected(sensor))",
        "--sql",
        "duckdb",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("no portable SQL"), "{}", text(&o));
    let o = raymap(&["select", m, "detected(sensor)", "--sql", "spark"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("duckdb or postgres"), "{}", text(&o));
}
