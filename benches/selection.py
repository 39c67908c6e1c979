#!/usr/bin/env python3
"""Selection throughput: `raymap select` against DuckDB on the same Parquet files, one run.

    cargo build --release -p raymap-cli        # or RAYMAP=path/to/raymap
    python3 -m pip install duckdb
    python3 benches/selection.py [--rays 3000000] [--map DIR] [--repeat 3]

Traces examples/lens.toml into a ray map (unless --map names one), then for every criterion
runs `raymap select --count` and the equivalent hand-written DuckDB SQL over
MAP/segments/*.parquet (and rays/hits), checks that both count the same rays, and prints a
Markdown table: best-of-N seconds and segment rows per second for both, and their ratio.
DuckDB runs in this process with as many threads as raymap; raymap's time is the query time
it reports on stderr (map open and planning included, process start excluded), and the
wall time of the whole command is given too.
"""

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The build cache of `.ci/run` and the README, unless the caller names another: a build into
# ./target would be a cold DataFusion build (about 30 minutes on 2 cores). Set in the
# environment so that the `cargo build` of the suite uses it too.
TARGET = os.environ.setdefault("CARGO_TARGET_DIR",
                               os.path.expanduser("~/.cache/raymap-target"))
RAYMAP = os.environ.get("RAYMAP", os.path.join(TARGET, "release", "raymap"))


def ids(manifest):
    scene = manifest["scene"]
    obj = {o["name"]: i for i, o in enumerate(scene["objects"])}
    face = {
        (o["name"], f["name"]): j
        for o in scene["objects"]
        for j, f in enumerate(o["faces"])
    }
    det = {d["name"]: i for i, d in enumerate(scene["detectors"])}
    return obj, face, det


def cases(manifest):
    """(name, criterion, DuckDB SQL counting the same rays)."""
    obj, face, det = ids(manifest)
    o1, o2, o3, housing = obj["lens1"], obj["lens2"], obj["lens3"], obj["housing"]
    edge3 = face[("lens3", "edge")]
    sensor = det["sensor"]
    refr, tir, spec = 1 << 3, 1 << 5, 1 << 1
    S = "read_parquet('{m}/segments/*.parquet')"
    R = "read_parquet('{m}/rays/*.parquet')"
    H = "read_parquet('{m}/hits/*.parquet')"
    return [
        (
            "selective: crossed a face (object = 2 and face = 2)",
            "crossed(lens3.edge)",
            f"SELECT count(DISTINCT ray_id) FROM {S} WHERE object = {o3} AND face = {edge3}",
        ),
        (
            "whole tree: count and negation per ray",
            "refraction(lens1) >= 2 and not tir(lens2)",
            f"SELECT count(*) FROM (SELECT ray_id FROM {S} GROUP BY ray_id "
            f"HAVING sum(CASE WHEN object = {o1} AND events & {refr} <> 0 THEN 1 ELSE 0 END) >= 2 "
            f"AND NOT bool_or(object = {o2} AND events & {tir} <> 0))",
        ),
        (
            "whole tree: OR of places, NOT crossed",
            "(specular(lens1) or specular(lens3)) and not crossed(housing)",
            f"SELECT count(*) FROM (SELECT ray_id FROM {S} GROUP BY ray_id "
            f"HAVING bool_or((object = {o1} OR object = {o3}) AND events & {spec} <> 0) "
            f"AND NOT bool_or(object = {housing}))",
        ),
        (
            "summary table alone: event anywhere and a detector",
            "tir and detected(sensor)",
            f"SELECT count(*) FROM {R} WHERE events & {tir} <> 0 AND detectors & {1 << sensor} <> 0",
        ),
        (
            "path expression: a two-bounce ghost",
            "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
            # Each vertex as a token <...> with E (emitted), S (specular on a lens), D
            # (detected); the expression as a regular expression over the tokens.
            f"SELECT count(*) FROM (SELECT ray_id, string_agg('<' || "
            f"(CASE WHEN events & 1 <> 0 THEN 'E' ELSE '' END) || "
            f"(CASE WHEN events & {spec} <> 0 AND object IN ({o1}, {o2}, {o3}) THEN 'S' ELSE '' END) || "
            f"(CASE WHEN events & {1 << 8} <> 0 THEN 'D' ELSE '' END) || '>', '' ORDER BY seg) AS w "
            f"FROM {S} GROUP BY ray_id) WHERE regexp_full_match(w, "
            f"'<[^>]*E[^>]*>(<[^>]*>)*<[^>]*S[^>]*>(<[^>]*>)*<[^>]*S[^>]*>(<[^>]*>)*<[^>]*D[^>]*>')",
        ),
        (
            "detector region (hits)",
            "detected(sensor, ellipse(0.5, 0.5, 0.1, 0.1))",
            f"SELECT count(DISTINCT ray_id) FROM {H} WHERE detector = {sensor} AND "
            f"((u / 65535.0 - 0.5) / 0.1) ** 2 + ((v / 65535.0 - 0.5) / 0.1) ** 2 <= 1",
        ),
    ]


def index_sql(manifest):
    """criterion -> DuckDB SQL over the path index (format 1.3) counting the same rays: the
    fair peer of raymap's indexed count, deciding the tree once per unique path of `paths`
    and summing the selected paths' ray counts (`paths.rays`), as `raymap select --count`
    does. Exact only where every ray has a path key (the lens: 100 % indexed); the keypad's
    unindexed rays would need `segments`."""
    obj, face, det = ids(manifest)
    o1, o2, o3, housing = obj["lens1"], obj["lens2"], obj["lens3"], obj["housing"]
    refr, tir, spec = 1 << 3, 1 << 5, 1 << 1
    P = "read_parquet('{m}/paths/*.parquet')"

    def join(having):
        return (f"SELECT sum(n) FROM (SELECT path, max(rays) AS n FROM {P} GROUP BY path "
                f"HAVING {having})")

    return {
        "refraction(lens1) >= 2 and not tir(lens2)": join(
            f"sum(CASE WHEN object = {o1} AND events & {refr} <> 0 THEN 1 ELSE 0 END) >= 2 "
            f"AND NOT bool_or(object = {o2} AND events & {tir} <> 0)"),
        "(specular(lens1) or specular(lens3)) and not crossed(housing)": join(
            f"bool_or((object = {o1} OR object = {o3}) AND events & {spec} <> 0) "
            f"AND NOT bool_or(coalesce(object = {housing}, false))"),
    }


def run_raymap(args, repeat):
    best, wall_best, out = None, None, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = subprocess.run([RAYMAP] + args, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if p.returncode != 0:
            sys.exit(f"raymap {' '.join(args)} failed:\n{p.stderr}")
        m = re.search(r"in ([0-9.]+) s", p.stderr)
        t = float(m.group(1)) if m else wall
        best = t if best is None else min(best, t)
        wall_best = wall if wall_best is None else min(wall_best, wall)
        out = p.stdout
    return best, wall_best, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=3_000_000)
    ap.add_argument("--map", default="/tmp/raymap-bench/lens.raymap")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threads", type=int, default=os.cpu_count())
    ap.add_argument("--json", help="also write the results here")
    a = ap.parse_args()
    import duckdb

    if not os.path.exists(os.path.join(a.map, "raymap.json")):
        os.makedirs(os.path.dirname(a.map), exist_ok=True)
        subprocess.run(
            [RAYMAP, "trace", os.path.join(ROOT, "examples/lens.toml"), "-o", a.map,
             "--rays", str(a.rays), "--save", str(a.rays)],
            check=True,
        )
    manifest = json.load(open(os.path.join(a.map, "raymap.json")))
    info = json.loads(subprocess.run([RAYMAP, "info", a.map, "--json"], capture_output=True,
                                     text=True, check=True).stdout)
    segments = info["tables"]["segments"]["rows"]
    rays = info["rays"]
    con = duckdb.connect()
    con.execute(f"SET threads = {a.threads}")
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    print(f"machine: {a.threads} threads of {os.cpu_count()} cores, {cpu}; {platform.platform()}")
    print(f"map: {a.map}: {rays} rays, {segments} segment rows; duckdb {duckdb.__version__}")
    print()
    indexed = info.get("path_index", {}).get("rays_indexed") == rays
    peers = index_sql(manifest) if indexed else {}

    def duckdb_best(q, n, what):
        best = None
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            dn = con.execute(q).fetchone()[0]
            dt = time.perf_counter() - t0
            best = dt if best is None else min(best, dt)
        if dn != n:
            sys.exit(f"{what}: raymap selected {n} rays, DuckDB {dn}")
        return best

    print("| criterion | selected | raymap s (wall) | raymap `--no-index` s | index speed-up | "
          "DuckDB over segments s | raymap / DuckDB | DuckDB on the index s | raymap / DuckDB on the index |")
    print("|---|---|---|---|---|---|---|---|---|")
    results = []
    for name, crit, sql in cases(manifest):
        args = ["select", a.map, crit, "--count", "--threads", str(a.threads)]
        t, wall, out = run_raymap(args, a.repeat)
        t_old, _, out_old = run_raymap(args + ["--no-index"], a.repeat)
        n = int(out.strip())
        if int(out_old.strip()) != n:
            sys.exit(f"{crit}: {n} rays with the index, {out_old.strip()} without")
        d_best = duckdb_best(sql.format(m=a.map), n, crit)
        d_index = duckdb_best(peers[crit].format(m=a.map), n, crit + " (index)") if crit in peers else None
        results.append(dict(name=name, criterion=crit, selected=n, raymap_s=t, raymap_wall_s=wall,
                            raymap_no_index_s=t_old, duckdb_s=d_best, duckdb_index_s=d_index))
        idx = f"{d_index:.3f} | {d_index / t:.2f}x" if d_index else "| "
        print(f"| {name}: `{crit}` | {n} | {t:.3f} ({wall:.3f}) | {t_old:.3f} | {t_old / t:.1f}x | "
              f"{d_best:.3f} | {d_best / t:.2f}x | {idx} |")
    # --limit: the paper's requested ray count.
    for crit in ["crossed(lens3.edge)", "refraction(lens1) >= 2 and not tir(lens2)"]:
        t, wall, out = run_raymap(["select", a.map, crit, "--limit", "1000", "--count",
                                   "--threads", str(a.threads)], a.repeat)
        results.append(dict(name="limit 1000", criterion=crit, selected=int(out.strip()),
                            raymap_s=t, raymap_wall_s=wall))
        print(f"| `--limit 1000`: `{crit}` | {out.strip()} | {t:.3f} ({wall:.3f}) | | | | |")
    if a.json:
        json.dump(dict(rays=rays, segments=segments, threads=a.threads, cpu=cpu, results=results),
                  open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
