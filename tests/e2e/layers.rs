//! Layers that do not reach back: `format` knows neither the tracer nor DataFusion, the
//! engine knows no SQL, the SQL crate no tracer. Checked on the manifests, so a wrong-way
//! dependency fails here before it is ever used.

use super::root;

fn dependencies(krate: &str) -> Vec<String> {
    let text = std::fs::read_to_string(root().join(krate).join("Cargo.toml")).expect("manifest");
    let mut deps = Vec::new();
    let mut in_deps = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
            continue;
        }
        if in_deps
            && !line.is_empty()
            && !line.starts_with('#')
            && let Some(name) = line.split(['=', '.', ' ']).next()
        {
            deps.push(name.to_string());
        }
    }
    deps
}

#[test]
fn format_depends_on_arrow_parquet_and_serde_only() {
    let allowed = [
        "arrow-array",
        "arrow-schema",
        "arrow-buffer",
        "arrow-select",
        "parquet",
        "serde",
        "serde_json",
        // parquet's own page codec and page buffer type, used by the format's column
        // encoder (format/src/encode.rs): no new library in the build.
        "zstd",
        "bytes",
    ];
    for d in dependencies("format") {
        assert!(
            allowed.contains(&d.as_str()),
            "format must not depend on `{d}`"
        );
    }
}

#[test]
fn engine_and_sql_do_not_know_each_other() {
    let engine = dependencies("engine");
    assert!(
        !engine
            .iter()
            .any(|d| d.contains("datafusion") || d == "raymap-sql"),
        "{engine:?}"
    );
    let sql = dependencies("sql");
    assert!(!sql.iter().any(|d| d == "raymap-engine"), "{sql:?}");
    assert!(
        dependencies("format")
            .iter()
            .all(|d| !d.starts_with("raymap-"))
    );
}

#[test]
fn view_knows_the_format_only() {
    // Pictures, glTF and Parquet exports are drawn from decoded rays: no tracer, no SQL.
    let allowed = [
        "raymap-format",
        "png",
        "arrow-array",
        "arrow-schema",
        "parquet",
        "glam",
        "serde_json",
    ];
    for d in dependencies("view") {
        assert!(
            allowed.contains(&d.as_str()),
            "view must not depend on `{d}`"
        );
    }
}
