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
            "detector region (hits)",
            "detected(sensor, ellipse(0.5, 0.5, 0.1, 0.1))",
            f"SELECT count(DISTINCT ray_id) FROM {H} WHERE detector = {sensor} AND "
            f"((u / 65535.0 - 0.5) / 0.1) ** 2 + ((v / 65535.0 - 0.5) / 0.1) ** 2 <= 1",
        ),
    ]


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
    print("| criterion | selected | raymap s (wall) | raymap M seg/s | DuckDB s | DuckDB M seg/s | raymap / DuckDB speed |")
    print("|---|---|---|---|---|---|---|")
    results = []
    for name, crit, sql in cases(manifest):
        t, wall, out = run_raymap(["select", a.map, crit, "--count", "--threads", str(a.threads)], a.repeat)
        n = int(out.strip())
        q = sql.format(m=a.map)
        d_best = None
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            dn = con.execute(q).fetchone()[0]
            dt = time.perf_counter() - t0
            d_best = dt if d_best is None else min(d_best, dt)
        if dn != n:
            sys.exit(f"{crit}: raymap selected {n} rays, DuckDB {dn}")
        results.append(dict(name=name, criterion=crit, selected=n, raymap_s=t, raymap_wall_s=wall,
                            duckdb_s=d_best))
        print(f"| {name}: `{crit}` | {n} | {t:.3f} ({wall:.3f}) | {segments / t / 1e6:.0f} | "
              f"{d_best:.3f} | {segments / d_best / 1e6:.0f} | {d_best / t:.2f}x |")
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
