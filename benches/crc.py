#!/usr/bin/env python3
"""What checking page checksums costs: the same map with and without CRC-32s, side by side.

    cargo build --release -p raymap-cli        # or RAYMAP=path/to/raymap
    python3 benches/crc.py [--rays 50000000] [--repeat 3] [--dir DIR]

Traces examples/lens.toml (every ray saved) twice with the same seed: once as raymap writes
maps (every page with its CRC-32, which every read checks) and once with
`RAYMAP_PAGE_CRC=off`, which writes the same pages without the field, so that the same
binary reads them unchecked (as it reads maps written before format 1.5). Then times, in
alternation, a full-scan criterion (`raymap select --count --no-index`, every `segments` row
read) and `raymap verify` on both, and prints a Markdown table of the best of N wall seconds
and the ratio checked / unchecked.
"""

import argparse
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selection  # noqa: E402  (the binary)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FULL_SCAN = "(specular(lens1) or specular(lens3)) and not crossed(housing)"


def run(args, env=None):
    t = time.time()
    subprocess.run([selection.RAYMAP, *args], check=True, capture_output=True, text=True,
                   env={**os.environ, **(env or {})})
    return time.time() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=50_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dir", default=None, help="where the two maps go (default: a temp dir)")
    a = ap.parse_args()
    work = a.dir or tempfile.mkdtemp(prefix="raymap-crc-")
    scene = os.path.join(ROOT, "examples", "lens.toml")
    maps = {}
    for name, env in [("checked", {}), ("unchecked", {"RAYMAP_PAGE_CRC": "off"})]:
        out = os.path.join(work, f"{name}.raymap")
        shutil.rmtree(out, ignore_errors=True)
        t = run(["trace", scene, "-o", out, "--rays", str(a.rays), "--save", str(a.rays)], env)
        print(f"traced {name}: {t:.1f} s", file=sys.stderr)
        maps[name] = out
    rows = []
    for label, args in [
        (f"full scan `select --count --no-index \"{FULL_SCAN}\"`",
         lambda m: ["select", m, FULL_SCAN, "--count", "--no-index"]),
        ("`verify` (every page and every ray)", lambda m: ["verify", m]),
    ]:
        best = {}
        for _ in range(a.repeat):
            for name, m in maps.items():
                t = run(args(m))
                best[name] = min(best.get(name, t), t)
        rows.append((label, best["unchecked"], best["checked"]))
    print(f"\n{a.rays:,} rays, lens example; {os.cpu_count()} cores ({platform.processor() or platform.machine()}), "
          f"best of {a.repeat}, {time.strftime('%Y-%m-%d')}\n")
    print("| work | without CRC (s) | with CRC checked (s) | checked / unchecked |")
    print("|---|---|---|---|")
    for label, u, c in rows:
        print(f"| {label} | {u:.2f} | {c:.2f} | {c / u:.3f} |")
    if not a.dir:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
