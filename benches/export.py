#!/usr/bin/env python3
"""Exports at the speed of the scan (issue 35): `raymap export` of a selection to Parquet,
glTF and PNG, side by side with DuckDB writing the same rows, in one run on one machine.

    python3 benches/export.py --map /tmp/raymap-bench/lens5m.raymap            # --limit 500000
    python3 benches/export.py --map M --where "detected(sensor)" --limit 0      # every selected ray
    python3 benches/export.py --map M --before /tmp/raymap-old                  # two binaries

For each output kind the command is timed from start to exit (best of --repeat), and the
rate is given in the units of the goals: rows (vertices) per second for Parquet and glTF,
segments per second for the picture. DuckDB's figure is the same rows: it reads the map's
`segments` table, keeps the rows of the rays the Parquet export holds (their ids handed over
as a Parquet file, not counted), joins the object, face, medium and source names, sorts by
ray id and vertex, and writes zstd Parquet (`COPY ... TO`), on all cores.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from suite import cpu_model  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))


def timed(cmd, repeat):
    best, out = None, ""
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True)
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed:\n{p.stderr}")
        best = dt if best is None else min(best, dt)
        out = p.stdout
    return best, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--map", required=True)
    ap.add_argument("--where", default=None, help="criterion (default: every saved ray)")
    ap.add_argument("--limit", type=int, default=500_000, help="0: no limit")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--before", help="an older raymap binary, measured in the same run")
    ap.add_argument("--kinds", default="parquet,glb,png")
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    import duckdb
    import pyarrow.parquet as pq

    raymap = os.environ.get("RAYMAP", os.path.join(TARGET, "release", "raymap"))
    work = a.work or tempfile.mkdtemp(prefix="raymap-export-bench-")
    print(f"machine: {os.cpu_count()} cores, {cpu_model()}; duckdb {duckdb.__version__}")
    sel = f"`--where {a.where}`" if a.where else "every saved ray"
    print(f"map: {a.map}; selection: {sel}" + (f", `--limit {a.limit}`" if a.limit else ""))
    print()
    binaries = [("raymap", raymap)] + ([("before", a.before)] if a.before else [])
    results = {}
    for kind in a.kinds.split(","):
        for name, binary in binaries:
            out = os.path.join(work, f"{name}.{kind}")
            cmd = [binary, "export", a.map, "-o", out]
            if a.where:
                cmd += ["--where", a.where]
            if a.limit:
                cmd += ["--limit", str(a.limit)]
            if kind == "png":
                cmd += ["--view", "x"]
            if os.path.exists(out):
                os.remove(out)
            t, said = timed(cmd, a.repeat)
            m = re.search(r"exported (\d+) rays \((\d+) segments\)", said)
            rays, segments = int(m.group(1)), int(m.group(2))
            results[(kind, name)] = (t, rays, segments)

    # DuckDB: the same rays' rows of `segments`, names joined, sorted, written as zstd Parquet.
    ids = pq.read_table(os.path.join(work, "raymap.parquet"), columns=["ray_id"])
    rows = ids.num_rows
    ids_path = os.path.join(work, "ids.parquet")
    con = duckdb.connect()
    con.execute(f"COPY (SELECT DISTINCT ray_id FROM read_parquet('{os.path.join(work, 'raymap.parquet')}')) "
                f"TO '{ids_path}' (FORMAT parquet)")
    scene = json.load(open(os.path.join(a.map, "raymap.json")))["scene"]
    con.execute("CREATE TABLE objects (id USMALLINT, name VARCHAR)")
    con.execute("CREATE TABLE faces (object USMALLINT, face USMALLINT, name VARCHAR)")
    con.execute("CREATE TABLE media (id USMALLINT, name VARCHAR)")
    con.execute("CREATE TABLE sources (id USMALLINT, name VARCHAR)")
    for i, o in enumerate(scene["objects"]):
        con.execute("INSERT INTO objects VALUES (?, ?)", [i, o["name"]])
        for k, f in enumerate(o["faces"]):
            con.execute("INSERT INTO faces VALUES (?, ?, ?)", [i, k, f["name"]])
    for i, m in enumerate(scene["media"]):
        con.execute("INSERT INTO media VALUES (?, ?)", [i, m["name"]])
    for i, s in enumerate(scene["sources"]):
        con.execute("INSERT INTO sources VALUES (?, ?)", [i, s["name"]])
    duck_out = os.path.join(work, "duckdb.parquet")
    q = f"""COPY (
      SELECT s.ray_id, s.seg, src.name AS source, s.x, s.y, s.z, o.name AS object, f.name AS face,
             s.triangle, s.nx, s.ny, s.nz, s.events, m.name AS medium, s.flux, s.hits
      FROM read_parquet('{os.path.join(a.map, 'segments', '*.parquet')}') s
      SEMI JOIN read_parquet('{ids_path}') i ON s.ray_id = i.ray_id
      LEFT JOIN objects o ON o.id = s.object
      LEFT JOIN faces f ON f.object = s.object AND f.face = s.face
      LEFT JOIN media m ON m.id = s.medium
      LEFT JOIN sources src ON src.id = s.source
      ORDER BY s.ray_id, s.seg
    ) TO '{duck_out}' (FORMAT parquet, COMPRESSION zstd)"""
    best = None
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        con.execute(q)
        dt = time.perf_counter() - t0
        best = dt if best is None else min(best, dt)
    duck_rows = pq.ParquetFile(duck_out).metadata.num_rows
    if duck_rows != rows:
        sys.exit(f"DuckDB wrote {duck_rows} rows, raymap {rows}")
    duck_rate = rows / best

    head = "| output | rays | rows or segments | raymap s | rate |"
    sep = "|---|---|---|---|---|"
    if a.before:
        head += " before s | before rate | speed-up |"
        sep += "---|---|---|"
    print(head + " goal |")
    print(sep + "---|")
    goals = {"parquet": f"5x DuckDB = {5 * duck_rate / 1e6:.2f} M rows/s",
             "glb": "5 M vertices/s", "png": "2 M segments/s"}
    for kind in a.kinds.split(","):
        t, rays, segments = results[(kind, "raymap")]
        n, unit = (segments, "segments") if kind == "png" else (rows, "rows")
        line = f"| `.{kind}` | {rays:,} | {n:,} {unit} | {t:.2f} | {n / t / 1e6:.2f} M/s |"
        if a.before:
            tb = results[(kind, "before")][0]
            line += f" {tb:.2f} | {n / tb / 1e6:.2f} M/s | {tb / t:.1f}x |"
        print(line + f" {goals.get(kind, '')} |")
    print(f"| DuckDB: the same `segments` rows, names joined, sorted, zstd Parquet | {rays:,} | "
          f"{rows:,} rows | {best:.2f} | {duck_rate / 1e6:.2f} M/s |"
          + (" | | |" if a.before else "") + " |")
    t = results[("parquet", "raymap")][0] if ("parquet", "raymap") in results else None
    if t:
        print(f"\nParquet: raymap {rows / t / 1e6:.2f} M rows/s = {rows / t / duck_rate:.2f}x DuckDB's rate")


if __name__ == "__main__":
    main()
