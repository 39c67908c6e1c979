#!/usr/bin/env python3
"""The viewer's answers at scale, measured through the HTTP API as the page asks them.

    python3 benches/viewer.py --map lens50m.raymap            # an existing map
    python3 benches/viewer.py --rays 5000000 --out /tmp/l5m   # traces the lens example first
    python3 benches/viewer.py --map M --before /tmp/raymap-old # the same requests, two binaries

Starts `raymap serve` (RAYMAP, default target/release/raymap) on 127.0.0.1, and for each
criterion times, over --repeat runs (median), from request to the last byte:
- /api/count (the live count and its flux line: the time to the count, and to the end);
- /api/trajectories at --limits (the rays drawn), with the vertices they hold and the rate;
and `raymap export --limit` to Parquet beside them. With --before, every figure is measured
with both binaries in the same run, one after the other, for ratios on the same machine.
"""

import argparse
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from suite import cpu_model  # noqa: E402  (the machine, as the suite names it)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))

CRITERIA = [
    ("all rays", ""),
    ("detected(sensor)", "detected(sensor)"),
    ("refraction(lens1) >= 2 and not tir(lens2)", "refraction(lens1) >= 2 and not tir(lens2)"),
    (
        "two-bounce ghost paths",
        "path(emitted, any*, specular(lens*), any*, specular(lens*), any*, detected(sensor))",
    ),
]


class Server:
    def __init__(self, binary, map_path):
        self.proc = subprocess.Popen(
            [binary, "serve", map_path, "--port", "0"],
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        line = self.proc.stdout.readline()
        url = line.split(" at ", 1)[1].strip()
        self.base = url.split("/?", 1)[0]
        self.token = url.split("token=", 1)[1]

    def post(self, path, body):
        req = urllib.request.Request(
            self.base + path,
            data=json.dumps(body).encode(),
            headers={"Authorization": f"Bearer {self.token}", "Content-Type": "application/json"},
        )
        t0 = time.perf_counter()
        with urllib.request.urlopen(req, timeout=600) as r:
            body = r.read()
        return body, time.perf_counter() - t0

    def close(self):
        self.proc.terminate()
        self.proc.wait(timeout=30)


def wire_meta(buf):
    h = struct.unpack_from("<I", buf, 4)[0]
    return json.loads(buf[8 : 8 + h])


def median(xs):
    return statistics.median(xs)


def count_request(s, c):
    body, t = s.post("/api/count", {"criterion": c})
    lines = [json.loads(x) for x in body.decode().splitlines() if x.strip()]
    return next(x["rays"] for x in lines if "rays" in x), t


def trajectories(s, c, limit):
    buf, t = s.post("/api/trajectories", {"criterion": c, "limit": limit})
    meta = wire_meta(buf)
    arrays = {a["name"]: a for a in meta["arrays"]}
    return meta["rays_shown"], arrays["positions"]["length"] // 3, t


def measure(binary, map_path, limits, repeat):
    """Each repeat on fresh servers (a server keeps the counts it has made): the viewer's
    order, the count with its flux line and then the rays (whose count is then known), and
    the rays asked first (their count made by the request)."""
    times = {}
    facts = {}

    def rays(s, name, c, limit, when):
        key = (name, f"trajectories, limit {limit:,}, {when}")
        shown, vertices, t = trajectories(s, c, limit)
        times.setdefault(key, []).append(t)
        facts[key] = (shown, vertices)

    for _ in range(repeat):
        s = Server(binary, map_path)
        try:
            for name, c in CRITERIA:
                n, t = count_request(s, c)
                times.setdefault((name, "count + flux"), []).append(t)
                facts[(name, "count + flux")] = (n, None)
                for limit in limits:
                    rays(s, name, c, limit, "after the count")
        finally:
            s.close()
        s = Server(binary, map_path)
        try:
            for name, c in CRITERIA:
                rays(s, name, c, max(limits), "asked first")
        finally:
            s.close()
    order = [(n, w) for n, _ in CRITERIA for (n2, w) in times if n2 == n]
    return [(n, w, *facts[(n, w)], median(times[(n, w)])) for n, w in order]


def export_times(binary, map_path, limit, repeat):
    out = []
    for name, c in CRITERIA:
        times = []
        for _ in range(repeat):
            with tempfile.TemporaryDirectory() as d:
                args = [binary, "export", map_path, "-o", os.path.join(d, "x.parquet"), "--limit", str(limit)]
                if c:
                    args += ["--where", c]
                t0 = time.perf_counter()
                subprocess.run(args, check=True, capture_output=True)
                times.append(time.perf_counter() - t0)
        out.append((name, f"CLI export --limit {limit:,} (.parquet)", None, None, median(times)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--map", help="an existing ray map of the lens example")
    ap.add_argument("--rays", type=int, default=5_000_000, help="rays to trace when --map is not given")
    ap.add_argument("--out", default="/tmp/raymap-bench/viewer-lens.raymap", help="where to trace it")
    ap.add_argument("--limits", default="2000,20000")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--before", help="a second raymap binary to measure beside")
    ap.add_argument("--before-repeat", type=int, default=1, help="runs of each request with --before")
    ap.add_argument("--no-export", action="store_true")
    a = ap.parse_args()
    binary = os.environ.get("RAYMAP", os.path.join(TARGET, "release", "raymap"))
    path = a.map
    if not path:
        path = a.out
        if not os.path.exists(path):
            os.makedirs(os.path.dirname(path), exist_ok=True)
            subprocess.run(
                [binary, "trace", os.path.join(ROOT, "examples/lens.toml"), "-o", path, "--rays", str(a.rays), "--save", str(a.rays)],
                check=True,
            )
    limits = [int(x) for x in a.limits.split(",")]
    info = json.loads(subprocess.run([binary, "info", path, "--json"], check=True, capture_output=True, text=True).stdout)
    binaries = [("this build", binary)] + ([("before", a.before)] if a.before else [])
    results = {}
    for label, b in binaries:
        repeat = a.repeat if label == "this build" else a.before_repeat
        rows = measure(b, path, limits, repeat)
        if not a.no_export:
            rows += export_times(b, path, max(limits), repeat)
        results[label] = rows
    print(f"{os.cpu_count()} cores, {cpu_model()}; {time.strftime('%Y-%m-%d')}; map {path}: "
          f"{info.get('rays', '?'):,} rays; median of {a.repeat}"
          + (f" ({a.before_repeat} for before)" if a.before else ""))
    head = "| criterion | request | rays | vertices | " + " | ".join(f"{l} (s)" for l, _ in binaries)
    if a.before:
        head += " | ratio | M vertices/s (this build)"
    else:
        head += " | M vertices/s"
    print(head + " |")
    print("|" + "---|" * (head.count("|") - 0))
    for i, (name, what, rays, vertices, t) in enumerate(results["this build"]):
        cells = [name, what, f"{rays:,}" if rays is not None else "", f"{vertices:,}" if vertices else ""]
        cells.append(f"{t:.3f}")
        if a.before:
            tb = results["before"][i][4]
            cells += [f"{tb:.3f}", f"{tb / t:.1f}x"]
        cells.append(f"{vertices / t / 1e6:.2f}" if vertices else "")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
