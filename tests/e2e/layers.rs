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
        // The CRC-32 of page checksums (format 1.5): the crate parquet's `crc` feature uses,
        // no new library in the build.
        "crc32fast",
        // Not imported: it only pins the features that the tests' proptest turns on in the
        // getrandom under Arrow, so that every build compiles Arrow once (issue 22).
        "getrandom",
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
fn the_object_store_client_sits_on_the_format_alone() {
    // The format reads `s3://` through its own trait; the client (object_store) is below
    // the query library, which hands it to DataFusion, and knows no tracer and no SQL.
    let store = dependencies("store");
    assert!(store.iter().any(|d| d == "raymap-format"), "{store:?}");
    assert!(
        !store
            .iter()
            .any(|d| d.contains("datafusion") || (d.starts_with("raymap-") && d != "raymap-format")),
        "{store:?}"
    );
    assert!(
        !dependencies("format")
            .iter()
            .any(|d| d == "object_store" || d == "tokio"),
        "format must stay free of the client"
    );
    assert!(dependencies("sql").iter().any(|d| d == "raymap-store"));
}

#[test]
fn view_knows_the_format_only() {
    // Pictures, glTF and Parquet exports are drawn from the map's decoded rows: no tracer,
    // no SQL. Arrow's buffers build the export's columns; rayon draws a picture's bands and
    // encodes a row group's columns side by side; ab_glyph rasterizes the labels' font.
    let allowed = [
        "raymap-format",
        "png",
        "ab_glyph",
        "arrow-array",
        "arrow-schema",
        "arrow-buffer",
        "rayon",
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

#[test]
fn the_server_sits_above_the_libraries_and_below_the_cli() {
    // The server answers from the query and view libraries; the tracer is not its business.
    let serve = dependencies("serve");
    for d in ["raymap-format", "raymap-sql", "raymap-view"] {
        assert!(serve.iter().any(|x| x == d), "{serve:?}");
    }
    assert!(!serve.iter().any(|d| d == "raymap-engine"), "{serve:?}");
    for krate in ["format", "engine", "sql", "view"] {
        assert!(
            !dependencies(krate).iter().any(|d| d == "raymap-serve"),
            "{krate} must not depend on the server"
        );
    }
}

#[test]
fn the_importer_sits_above_the_engine_and_below_the_cli() {
    // A lens file becomes a scene: the importer knows the engine's shapes and glasses, and
    // neither SQL nor the server; only the CLI uses it.
    let import = dependencies("import");
    assert!(import.iter().any(|d| d == "raymap-engine"), "{import:?}");
    assert!(
        !import.iter().any(|d| d == "raymap-sql"
            || d == "raymap-serve"
            || d == "raymap-view"
            || d.contains("datafusion")),
        "{import:?}"
    );
    for krate in ["format", "engine", "sql", "view", "serve"] {
        assert!(
            !dependencies(krate).iter().any(|d| d == "raymap-import"),
            "{krate} must not depend on the importer"
        );
    }
    assert!(dependencies("cli").iter().any(|d| d == "raymap-import"));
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
    let tests = tree(&["--workspace"]);
    // The README's example, and the Python package's build (`pip install ./python` builds
    // `-p raymap-python` alone; issue 34: no second build of Arrow or DataFusion).
    for package_build in ["raymap-cli", "raymap-python"] {
        let example = tree(&["-p", package_build, "-e", "no-dev"]);
        assert!(example.len() > 100, "{} packages", example.len());
        for (package, features) in &example {
            let in_tests = tests.get(package);
            assert_eq!(
                in_tests,
                Some(features),
                "{package}: features {features:?} in the build of {package_build}, {in_tests:?} in the test build"
            );
        }
    }
}

/// The Python package sits on top: it uses the libraries (never the CLI, whose logic it would
/// then have to run as a program), and nothing depends on it.
#[test]
fn the_python_package_sits_above_the_libraries() {
    let python = dependencies("python");
    for lib in [
        "raymap-format",
        "raymap-sql",
        "raymap-engine",
        "raymap-view",
    ] {
        assert!(python.iter().any(|d| d == lib), "python/ uses {lib}");
    }
    assert!(!python.iter().any(|d| d == "raymap-cli"));
    for krate in [
        "format", "engine", "import", "sql", "view", "serve", "cli", "store",
    ] {
        assert!(
            !dependencies(krate).iter().any(|d| d == "raymap-python"),
            "{krate} depends on the Python package"
        );
    }
}

/// The top-level modules of each crate and the ones they name (`crate::NAME` outside
/// comments); a module's own files count as the module.
fn module_graph(
    krate: &str,
) -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let src = root().join(krate).join("src");
    let mut graph = std::collections::BTreeMap::<String, std::collections::BTreeSet<String>>::new();
    let mut stack = vec![src.clone()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("read src") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            if p.extension().is_none_or(|x| x != "rs") {
                continue;
            }
            let rel = p.strip_prefix(&src).expect("under src");
            let first = rel.iter().next().expect("name").to_string_lossy();
            let module = first.trim_end_matches(".rs").to_string();
            if module == "lib" || module == "main" {
                continue;
            }
            let text = std::fs::read_to_string(&p).expect("read");
            let uses = graph.entry(module.clone()).or_default();
            for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
                for (i, _) in line.match_indices("crate::") {
                    let name: String = line[i + 7..]
                        .chars()
                        .take_while(|c| c.is_ascii_lowercase() || *c == '_' || c.is_ascii_digit())
                        .collect();
                    if !name.is_empty() && name != module {
                        uses.insert(name);
                    }
                }
            }
        }
    }
    graph
}

/// Files inside a crate do not import each other in circles: each crate's modules form a
/// layered graph (the brief; `sql`'s compile, evaluate, register and select did, and so did
/// `format`'s reader, writer and manifest and `engine`'s tracer and dictionary).
#[test]
fn modules_within_each_crate_do_not_import_in_circles() {
    for krate in [
        "format", "engine", "import", "sql", "view", "serve", "cli", "python",
    ] {
        let graph = module_graph(krate);
        // Depth-first search for a back edge, reporting the cycle it closes.
        fn visit(
            n: &str,
            graph: &std::collections::BTreeMap<String, std::collections::BTreeSet<String>>,
            path: &mut Vec<String>,
            done: &mut std::collections::BTreeSet<String>,
        ) -> Option<Vec<String>> {
            if let Some(i) = path.iter().position(|p| p == n) {
                let mut cycle = path[i..].to_vec();
                cycle.push(n.to_string());
                return Some(cycle);
            }
            if done.contains(n) {
                return None;
            }
            path.push(n.to_string());
            for m in graph.get(n).into_iter().flatten() {
                if let Some(c) = visit(m, graph, path, done) {
                    return Some(c);
                }
            }
            path.pop();
            done.insert(n.to_string());
            None
        }
        let mut done = std::collections::BTreeSet::new();
        for n in graph.keys() {
            if let Some(cycle) = visit(n, &graph, &mut Vec::new(), &mut done) {
                panic!(
                    "{krate}: modules import each other in a circle: {}",
                    cycle.join(" -> ")
                );
            }
        }
        assert!(graph.len() >= 3, "{krate}: {graph:?}");
    }
}
