//! Sharded tracing (`raymap trace --shard K/N`) and `raymap merge`: the shards of a run
//! merge into the map that one machine traces, file for file; a killed shard is traced
//! again alone; shards of different runs are refused, naming the difference.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use common::{example, manifest, map_files as files, raymap, text};

// 31 chunks of 8,192 rays, 4 a part: 8 parts. The prism saves the first 200,000 rays, so the
// last part is traced but not saved: only its detector grid reaches the merged map.
const RAYS: &str = "250000";

fn p(path: &Path) -> &str {
    path.to_str().expect("utf8")
}

fn trace(dir: &Path, name: &str, extra: &[&str]) -> PathBuf {
    trace_rays(dir, name, RAYS, extra)
}

fn trace_rays(dir: &Path, name: &str, rays: &str, extra: &[&str]) -> PathBuf {
    let out = dir.join(name);
    let scene = example("prism.toml");
    let mut args = vec!["trace", p(&scene), "-o", p(&out), "--rays", rays];
    args.extend_from_slice(extra);
    let o = raymap(&args);
    assert!(o.status.success(), "{}", text(&o));
    out
}

fn merge(shards: &[PathBuf], out: &Path) -> std::process::Output {
    let mut args = vec!["merge".to_string()];
    args.extend(shards.iter().map(|s| p(s).to_string()));
    args.extend(["-o".to_string(), p(out).to_string()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    raymap(&args)
}

#[test]
fn shards_merge_into_the_single_machine_map() {
    let dir = tempfile::tempdir().expect("tmp");
    let single = trace(dir.path(), "single", &[]);
    let want = files(&single);
    assert_eq!(
        want.iter().filter(|(n, _)| n.starts_with("rays/")).count(),
        7,
        "7 saved parts"
    );
    for n in [1u32, 2, 3, 7] {
        let shards: Vec<PathBuf> = (0..n)
            .rev()
            .map(|k| {
                trace(
                    dir.path(),
                    &format!("s{k}of{n}"),
                    &["--shard", &format!("{k}/{n}"), "--threads", "1"],
                )
            })
            .collect();
        let merged = dir.path().join(format!("merged{n}"));
        let o = merge(&shards, &merged);
        assert!(o.status.success(), "{}", text(&o));
        let got = files(&merged);
        assert_eq!(
            got.iter().map(|f| &f.0).collect::<Vec<_>>(),
            want.iter().map(|f| &f.0).collect::<Vec<_>>(),
            "N = {n}: the same files"
        );
        for (g, w) in got.iter().zip(&want) {
            assert!(g.1 == w.1, "N = {n}: {} differs", g.0);
        }
        assert_eq!(
            manifest(&merged),
            manifest(&single),
            "N = {n}: the manifest"
        );
        // The merged map reads as the single one.
        let a = text(&raymap(&["detector", p(&merged), "screen"]));
        let b = text(&raymap(&["detector", p(&single), "screen"]));
        assert_eq!(a.replace(p(&merged), ""), b.replace(p(&single), ""));
    }
}

#[test]
fn a_shard_alone_says_so_and_reads() {
    let dir = tempfile::tempdir().expect("tmp");
    let s = trace(dir.path(), "s1", &["--shard", "1/3"]);
    let t = text(&raymap(&["info", p(&s)]));
    assert!(
        t.contains("shard 1 of 3 (parts 1, 4, 7 of 8)") && t.contains("raymap merge"),
        "{t}"
    );
    let t = text(&raymap(&["verify", p(&s)]));
    assert!(
        t.contains("is shard 1 of 3") && t.contains("ok: 2 parts"),
        "{t}"
    );
    let o = raymap(&["select", p(&s), "detected(screen)", "--count"]);
    assert!(o.status.success(), "{}", text(&o));
}

#[test]
fn a_killed_shard_is_traced_again_alone() {
    let dir = tempfile::tempdir().expect("tmp");
    // 2,000,000 rays: 62 parts, 31 a shard, so that the kill lands while shard 1 traces.
    let rays = "2000000";
    let single = trace_rays(dir.path(), "single", rays, &[]);
    let s0 = trace_rays(dir.path(), "s0", rays, &["--shard", "0/2"]);
    // Shard 1, killed once its first part is committed.
    let killed = dir.path().join("s1-killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_raymap"))
        .args([
            "trace",
            p(&example("prism.toml")),
            "-o",
            p(&killed),
            "--rays",
            rays,
            "--shard",
            "1/2",
            "--threads",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let start = std::time::Instant::now();
    loop {
        let committed = std::fs::read_dir(killed.join("rays")).map_or(0, |d| d.count());
        if committed >= 1 || start.elapsed().as_secs() > 60 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().expect("kill");
    let _ = child.wait();
    let o = merge(&[s0.clone(), killed.clone()], &dir.path().join("m1"));
    let t = text(&o);
    assert!(
        !o.status.success()
            && t.contains("shard 1 of 2 was interrupted")
            && t.contains("--shard 1/2"),
        "the killed shard must be refused (if it finished before the kill, this machine is too fast for the test's 31 parts): {t}"
    );
    assert!(!dir.path().join("m1").exists());
    // Traced again alone, into a fresh directory; shard 0 is not traced again.
    let s1 = trace_rays(dir.path(), "s1", rays, &["--shard", "1/2"]);
    let merged = dir.path().join("m2");
    let o = merge(&[s0, s1], &merged);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(files(&merged), files(&single));
}

#[test]
fn shards_of_different_runs_are_refused() {
    let dir = tempfile::tempdir().expect("tmp");
    let s0 = trace(dir.path(), "s0", &["--shard", "0/2"]);
    let s1 = trace(dir.path(), "s1", &["--shard", "1/2"]);
    let cases: Vec<(PathBuf, &str)> = vec![
        (
            trace(dir.path(), "seed", &["--shard", "1/2", "--seed", "5"]),
            "seed 1 against 5",
        ),
        (
            {
                let out = dir.path().join("rays");
                let o = raymap(&[
                    "trace",
                    p(&example("prism.toml")),
                    "-o",
                    p(&out),
                    "--rays",
                    "200000",
                    "--shard",
                    "1/2",
                ]);
                assert!(o.status.success(), "{}", text(&o));
                out
            },
            "ray count 250000 against 200000",
        ),
        (
            {
                let out = dir.path().join("lens");
                let o = raymap(&[
                    "trace",
                    p(&example("lens.toml")),
                    "-o",
                    p(&out),
                    "--rays",
                    RAYS,
                    "--shard",
                    "1/2",
                ]);
                assert!(o.status.success(), "{}", text(&o));
                out
            },
            "they trace different scenes (scene `prism` against `lens` differ)",
        ),
        (
            trace(dir.path(), "three", &["--shard", "1/3"]),
            "shard count 2 against 3",
        ),
        (trace(dir.path(), "whole", &[]), "not a shard"),
    ];
    for (other, why) in cases {
        let out = dir.path().join("m");
        let o = merge(&[s0.clone(), other.clone()], &out);
        let t = text(&o);
        assert!(
            !o.status.success() && t.contains(why),
            "{}: expected `{why}` in {t}",
            other.display()
        );
        assert!(!out.exists(), "nothing written");
    }
    // A shard missing a part's detector grid fails midway: nothing is left behind, not
    // even the hidden directory the merge builds in.
    let gone = s1.join("detector_parts").join("part-0000-000001.parquet");
    let kept = std::fs::read(&gone).expect("a detector part");
    std::fs::remove_file(&gone).expect("remove");
    let t = text(&merge(&[s0.clone(), s1.clone()], &dir.path().join("m")));
    assert!(t.contains("part 1 has no detector grid"), "{t}");
    assert!(!dir.path().join("m").exists() && !dir.path().join(".m.merging").exists());
    std::fs::write(&gone, kept).expect("restore");
    let t = text(&merge(std::slice::from_ref(&s0), &dir.path().join("m")));
    assert!(t.contains("shard 1 of 2 is missing"), "{t}");
    let t = text(&merge(
        &[s0.clone(), s0.clone(), s1.clone()],
        &dir.path().join("m"),
    ));
    assert!(t.contains("are both shard 0 of 2"), "{t}");
    let t = text(&raymap(&[
        "trace",
        p(&example("prism.toml")),
        "-o",
        p(&dir.path().join("x")),
        "--shard",
        "2/2",
    ]));
    assert!(t.contains("K runs from 0 to N - 1"), "{t}");
    let t = text(&raymap(&[
        "trace",
        p(&example("prism.toml")),
        "-o",
        p(&s0),
        "--shard",
        "0/2",
        "--append",
    ]));
    assert!(t.contains("cannot --append"), "{t}");
}

/// The Slurm array script of `examples/distributed`, run here task by task as Slurm would
/// (its environment variables set), merges into the single-machine map; the Kubernetes
/// Indexed Job traces as many shards as it has completions.
#[test]
fn the_cluster_examples_trace_the_run() {
    let dir = tempfile::tempdir().expect("tmp");
    let single = trace(dir.path(), "single", &[]);
    let script = example("distributed/slurm-shards.sh");
    let out = dir.path().join("run");
    let n = 3;
    for k in 0..n {
        let o = Command::new("bash")
            .arg(&script)
            .env("RAYMAP", env!("CARGO_BIN_EXE_raymap"))
            .env("SCENE", example("prism.toml"))
            .env("OUT", &out)
            .env("RAYS", RAYS)
            .env("SLURM_ARRAY_TASK_COUNT", n.to_string())
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .output()
            .expect("bash");
        assert!(o.status.success(), "task {k}: {}", text(&o));
    }
    let shards: Vec<PathBuf> = (0..n).map(|k| out.join(format!("shard-{k}"))).collect();
    let merged = out.join("map");
    let o = merge(&shards, &merged);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(files(&merged), files(&single));

    let k8s = std::fs::read_to_string(example("distributed/k8s-shards.yaml")).expect("yaml");
    let completions: u32 = k8s
        .lines()
        .find_map(|l| l.trim().strip_prefix("completions: "))
        .and_then(|v| v.parse().ok())
        .expect("completions");
    assert!(
        k8s.contains(&format!("--shard $JOB_COMPLETION_INDEX/{completions}")),
        "the Job's shard count must equal its completions ({completions})"
    );
    assert!(
        k8s.contains("completionMode: Indexed") && k8s.contains("raymap merge /data/run/shard-*")
    );
}

/// `select --parts K/N`: a selection run as N shares (the distributable leaf of
/// docs/distributed.md); the shares' ids together are the whole selection, each once.
#[test]
fn a_selection_runs_as_shares_of_the_parts() {
    let dir = tempfile::tempdir().expect("tmp");
    let map = trace(dir.path(), "map", &[]);
    let m = p(&map);
    let criterion = "detected(screen) and not refraction(prism) >= 3";
    let ids = |extra: &[&str]| -> Vec<u64> {
        let mut args = vec!["select", m, criterion];
        args.extend_from_slice(extra);
        let o = raymap(&args);
        assert!(o.status.success(), "{}", text(&o));
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .map(|l| l.trim().parse().expect("an id"))
            .collect()
    };
    let whole = ids(&[]);
    assert!(whole.len() > 1000, "{} rays: a weak test", whole.len());
    for n in [1u32, 3, 7] {
        let mut shares: Vec<u64> = Vec::new();
        for k in 0..n {
            let share = ids(&["--parts", &format!("{k}/{n}")]);
            assert!(share.windows(2).all(|w| w[0] < w[1]), "ascending");
            shares.extend(share);
        }
        shares.sort_unstable();
        assert_eq!(shares, whole, "{n} shares");
    }
    let o = raymap(&["select", m, criterion, "--parts", "0/2", "--sql", "duckdb"]);
    assert!(
        !o.status.success() && text(&o).contains("--parts selects a share"),
        "{}",
        text(&o)
    );
    let o = raymap(&["select", m, criterion, "--parts", "2/2"]);
    assert!(
        !o.status.success() && text(&o).contains("K runs from 0 to N - 1"),
        "{}",
        text(&o)
    );
}
