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

/// The README's example (`cargo run --release -p raymap-cli`) and its tests (`cargo test
/// --workspace --release`) resolve every shared package with the same features, so that a
/// newcomer compiles Arrow and DataFusion once (issue 22). A test dependency that turns on a
/// feature of a shared package fails here, naming it; the fix is to name that feature in the
/// workspace manifest for normal builds too.
#[test]
fn example_and_test_builds_resolve_the_same_features() {
    // Package -> the feature sets it is built with (a package built for the host, as a
    // build-script or proc-macro dependency, may have a second one).
    type Features = std::collections::BTreeMap<String, std::collections::BTreeSet<String>>;
    let tree = |args: &[&str]| -> Features {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let o = std::process::Command::new(cargo)
            .current_dir(root())
            .args([
                "tree",
                "--offline",
                "--locked",
                "--prefix",
                "none",
                "-f",
                "{p}|{f}",
            ])
            .args(args)
            .output()
            .expect("run cargo tree");
        assert!(
            o.status.success(),
            "cargo tree {args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let mut out = Features::new();
        for l in String::from_utf8_lossy(&o.stdout).lines() {
            if let Some((p, f)) = l.trim_end_matches(" (*)").split_once('|') {
                out.entry(p.to_string())
                    .or_default()
                    .insert(f.trim().to_string());
            }
        }
        out
    };
    let example = tree(&["-p", "raymap-cli", "-e", "no-dev"]);
    let tests = tree(&["--workspace"]);
    assert!(example.len() > 100, "{} packages", example.len());
    for (package, features) in &example {
        let in_tests = tests.get(package);
        assert_eq!(
            in_tests,
            Some(features),
            "{package}: features {features:?} in the example build, {in_tests:?} in the test build"
        );
    }
}
