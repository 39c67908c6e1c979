#!/usr/bin/env python3
"""Run raymap's portable SQL on another engine, for the tests that compare its ids.

    python3 tools/engines/run_queries.py duckdb|spark QUERIES

QUERIES holds blocks `@@ MAP` (a ray map directory) followed by queries, each ended by a line
`;;`. For each map the engine gets views named as raymap's tables (`segments`, `hits`, `rays`,
`paths`) over the map's own Parquet files (an empty `paths` where the map has no path index),
then runs its queries and prints one line per query: the selected ids, comma-separated.
Spark runs in local mode (local[2]) bound to 127.0.0.1.
"""

import glob
import os
import sys

TABLES = ["segments", "hits", "rays", "paths"]


def blocks(path):
    out = []
    for block in open(path).read().split("@@ ")[1:]:
        head, _, rest = block.partition("\n")
        out.append((head.strip(), [q for q in rest.split("\n;;\n") if q.strip()]))
    return out


def files(m, t):
    return sorted(glob.glob(f"{m}/{t}/*.parquet"))


def need(module):
    """Import `module`, or stop saying how to get it (the tests print this)."""
    try:
        return __import__(module)
    except ImportError:
        sys.exit(f"python3 cannot import {module}: run the README's test command (`.ci/deps` installs it)")


def duckdb_runs(maps):
    duckdb = need("duckdb")
    for m, queries in maps:
        con = duckdb.connect()
        for t in TABLES:
            if files(m, t):
                con.execute(f"CREATE VIEW {t} AS SELECT * FROM read_parquet({files(m, t)!r})")
            else:
                con.execute(f"CREATE TABLE {t} (path UBIGINT, rays UBIGINT, seg USMALLINT, events UINTEGER, "
                            "object USMALLINT, face USMALLINT, medium USMALLINT)")
        for q in queries:
            print(",".join(str(r[0]) for r in con.execute(q).fetchall()), flush=True)


def spark_runs(maps):
    need("pyspark")
    import shutil
    import subprocess
    if not shutil.which("java") or subprocess.run(["java", "-version"], capture_output=True).returncode:
        sys.exit("Spark needs Java (17): `java -version` failed")
    os.environ["SPARK_LOCAL_IP"] = "127.0.0.1"
    from pyspark.sql import SparkSession
    spark = (SparkSession.builder.master("local[2]").appName("raymap-test")
             .config("spark.driver.host", "127.0.0.1").config("spark.driver.bindAddress", "127.0.0.1")
             .config("spark.ui.enabled", "false").config("spark.sql.shuffle.partitions", "4")
             .getOrCreate())
    spark.sparkContext.setLogLevel("ERROR")
    for m, queries in maps:
        for t in TABLES:
            if files(m, t):
                spark.read.parquet(f"{m}/{t}").createOrReplaceTempView(t)
            else:
                spark.sql("SELECT CAST(NULL AS DECIMAL(20,0)) AS path, CAST(NULL AS DECIMAL(20,0)) AS rays, "
                          "CAST(NULL AS INT) AS seg, CAST(NULL AS BIGINT) AS events, CAST(NULL AS INT) AS object, "
                          "CAST(NULL AS INT) AS face, CAST(NULL AS INT) AS medium WHERE false"
                          ).createOrReplaceTempView(t)
        for q in queries:
            print(",".join(str(r[0]) for r in spark.sql(q).collect()), flush=True)
    spark.stop()


if __name__ == "__main__":
    engine, path = sys.argv[1], sys.argv[2]
    {"duckdb": duckdb_runs, "spark": spark_runs}[engine](blocks(path))
