#!/usr/bin/env python3
"""The Python package's cost beside the CLI's, one run (issue 34's goals):

    cargo build --release -p raymap-cli && pip install ./python
    python3 benches/python.py [--rays 5000000] [--map DIR] [--repeat 5]

Traces examples/lens.toml into a ray map (unless --map names one), then for each criterion
compares the CLI's own query time, as `raymap select --count` and `raymap select -o
ids.parquet` report it on stderr ("selected N of M rays in X s": the selection once the map
is open, process start and map opening left out), with the time of `m.count(c)` and
`m.select(c)` on a map opened afresh in this interpreter for each call (parse, bind, plan
and run; the ids handed over as an Arrow array), medians of
--repeat alternating runs. Then the handover of the largest selection to numpy and pyarrow
(the goal: a million ids in under 10 ms beyond the query). Prints a Markdown table with the
machine.
"""

import argparse
import os
import platform
import re
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.setdefault("CARGO_TARGET_DIR", os.path.expanduser("~/.cache/raymap-target"))
RAYMAP = os.environ.get("RAYMAP", os.path.join(TARGET, "release", "raymap"))
CRITERIA = [
    "detected(sensor)",
    "refraction(lens1) >= 2 and detected(sensor)",
    "specular(lens2) or specular(lens3)",
    "refraction(lens1) >= 2 and not tir(lens2)",
]


def cli_seconds(map_dir, criterion, count):
    args = [RAYMAP, "select", map_dir, criterion]
    args += ["--count"] if count else ["-o", os.path.join(map_dir, "..", "bench-ids.parquet")]
    p = subprocess.run(args, capture_output=True, text=True, check=True)
    m = re.search(r"selected (\d+) of \d+ rays in ([0-9.]+) s", p.stderr)
    return int(m.group(1)), float(m.group(2))


def machine():
    cpu = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {cpu}, {platform.system()}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=5_000_000)
    ap.add_argument("--map")
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    import numpy as np
    import pyarrow as pa
    import raymap

    map_dir = a.map or os.path.join(ROOT, "target", f"bench-python-lens-{a.rays}.raymap")
    if not os.path.isdir(map_dir):
        subprocess.run([RAYMAP, "trace", os.path.join(ROOT, "examples", "lens.toml"), "-o", map_dir,
                        "--rays", str(a.rays)], check=True)
    m = raymap.open(map_dir)
    print(f"map {map_dir}: {m.rays} rays; {machine()}; raymap {raymap.__version__}\n")
    print("| criterion | rays | CLI count s | Python count s | ratio | CLI select s | Python select s | ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    largest = None
    for c in CRITERIA:
        cc, pc, cs, ps = [], [], [], []
        for _ in range(a.repeat):
            n, s = cli_seconds(map_dir, c, True)
            cc.append(s)
            # A map opened afresh for each call, as each CLI run opens its own: a selector
            # keeps the whole counts it made, and a second count of a criterion is free.
            m = raymap.open(map_dir)
            t = time.perf_counter()
            assert m.count(c) == n
            pc.append(time.perf_counter() - t)
            n2, s = cli_seconds(map_dir, c, False)
            cs.append(s)
            m = raymap.open(map_dir)
            t = time.perf_counter()
            ids = m.select(c)
            ps.append(time.perf_counter() - t)
            assert len(ids) == n2 == n
        if largest is None or len(ids) > len(largest[1]):
            largest = (c, ids)
        med = statistics.median
        print(f"| `{c}` | {n} | {med(cc):.3f} | {med(pc):.3f} | {med(pc) / med(cc):.3f} "
              f"| {med(cs):.3f} | {med(ps):.3f} | {med(ps) / med(cs):.3f} |")
    c, ids = largest
    to_np, to_pa = [], []
    for _ in range(50):
        t = time.perf_counter()
        arr = np.asarray(ids)
        to_np.append(time.perf_counter() - t)
        t = time.perf_counter()
        pa.array(ids)
        to_pa.append(time.perf_counter() - t)
    assert arr.size == len(ids)
    print(f"\n{len(ids)} ids of `{c}` to numpy: median {1e3 * statistics.median(to_np):.4f} ms, "
          f"to pyarrow: {1e3 * statistics.median(to_pa):.4f} ms (no copy: the same buffer)")


if __name__ == "__main__":
    sys.exit(main())
