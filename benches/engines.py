#!/usr/bin/env python3
"""The suite's criteria on raymap, DuckDB and Spark over the same ray map, in one run.

    cargo build --release -p raymap-cli                 # or RAYMAP=path/to/raymap
    .ci/deps                                            # duckdb, pyspark
    python3 benches/engines.py [--rays 50000000] [--map DIR]

Traces examples/lens.toml (all rays saved) unless --map names a map; then for every criterion
of benches/selection.py, counts the selected rays with `raymap select --count`, with DuckDB
running `raymap select --sql duckdb` and with Spark in local mode (local[2], 127.0.0.1)
running `--sql spark`, all over the map's own Parquet files, each engine twice: the SQL made
with the path index and the SQL made without it (`--no-index`, which path expressions do not
have); checks that all counts agree; prints a Markdown table of wall seconds (Spark's session
start is timed once, apart). One run: the machine's speed drifts, so compare the columns, not
runs of different days.
"""

import argparse
import os
import platform
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selection  # noqa: E402  (the suite's criteria, the binary, the build cache)


def raymap(*args):
    return subprocess.run([selection.RAYMAP, *args], check=True, capture_output=True, text=True).stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=50_000_000)
    ap.add_argument("--map")
    a = ap.parse_args()
    m = a.map or f"/tmp/raymap-engines-{a.rays}.raymap"
    if not os.path.exists(m):
        t = time.time()
        raymap("trace", os.path.join(selection.ROOT, "examples/lens.toml"), "-o", m,
               "--rays", str(a.rays), "--save", str(a.rays))
        print(f"traced {a.rays} rays in {time.time() - t:.1f} s", file=sys.stderr)
    import json
    manifest = json.load(open(os.path.join(m, "raymap.json")))
    cases = selection.cases(manifest)

    import duckdb
    con = duckdb.connect()
    for t in ["segments", "hits", "rays", "paths"]:
        con.execute(f"CREATE VIEW {t} AS SELECT * FROM read_parquet('{m}/{t}/*.parquet')")

    os.environ["SPARK_LOCAL_IP"] = "127.0.0.1"
    from pyspark.sql import SparkSession
    t = time.time()
    spark = (SparkSession.builder.master("local[2]").appName("raymap-bench")
             .config("spark.driver.host", "127.0.0.1").config("spark.driver.bindAddress", "127.0.0.1")
             .config("spark.ui.enabled", "false").config("spark.driver.memory", "8g")
             .getOrCreate())
    spark.sparkContext.setLogLevel("ERROR")
    for tname in ["segments", "hits", "rays", "paths"]:
        spark.read.parquet(f"{m}/{tname}").createOrReplaceTempView(tname)
    spark_start = time.time() - t

    def duck(q):
        t = time.time()
        n = con.execute(f"SELECT count(*) FROM ({q})").fetchone()[0]
        return n, time.time() - t

    def spark_count(q):
        t = time.time()
        n = spark.sql(f"SELECT count(*) FROM ({q}) AS q").collect()[0][0]
        return n, time.time() - t

    rows = []
    for name, criterion, _ in cases:
        t = time.time()
        out = raymap("select", m, criterion, "--count")
        t_raymap = time.time() - t
        n = int(out.split()[0])
        times = []
        for flags in ([], ["--no-index"]):
            for dialect, run in (("duckdb", duck), ("spark", spark_count)):
                q = subprocess.run([selection.RAYMAP, "select", m, criterion, "--sql", dialect, *flags],
                                   capture_output=True, text=True)
                if q.returncode != 0:
                    times.append(None)  # a path expression without the index: no SQL
                    continue
                got, secs = run(q.stdout.strip())
                if got != n:
                    sys.exit(f"{criterion} {flags}: raymap {n}, {dialect} {got}")
                times.append(secs)
        rows.append((criterion, n, t_raymap, *times))
    spark.stop()
    print(f"{manifest['runs'][0]['rays_requested']:,} rays; {os.cpu_count()} cores, "
          f"{platform.processor() or platform.machine()}; Spark session start {spark_start:.1f} s (not in the table)\n")
    print("| criterion | rays selected | raymap (s) | DuckDB, index (s) | Spark, index (s) | DuckDB, no index (s) | Spark, no index (s) |")
    print("|---|---|---|---|---|---|---|")
    f = lambda x: "—" if x is None else f"{x:.2f}"
    for c, n, tr, di, si, dn, sn in rows:
        print(f"| `{c}` | {n:,} | {tr:.2f} | {f(di)} | {f(si)} | {f(dn)} | {f(sn)} |")

if __name__ == "__main__":
    main()
