#!/usr/bin/env python3
"""The end-to-end benchmark suite: every figure of the paper, ours and DuckDB's, one run.

    python3 benches/suite.py            # about 12 minutes on 2 cores (plus a release build)
    python3 benches/suite.py --quick    # 3 M rays instead of 50 M, one repeat: ~3 minutes

Builds `raymap` (release) unless RAYMAP names a binary, installs DuckDB from the package
registry if it is missing, then measures on this machine:

- tracing with saving on and off, lens and keypad examples, 1 and 2 threads;
- storage: bytes per segment row per table, RGB and spectral;
- selection on a 50 M-ray lens map (the paper's size): five criteria (a selective face hit, a
  count condition, an OR of places with a NOT, a detector ellipse, the NOT of a common event),
  `raymap select --count` against hand-written DuckDB SQL over the same Parquet files, both on
  1 and 2 threads, equal counts checked, peak memory; `--limit 1000` latency;
- the physical limit per query: the compressed bytes of the columns it reads, the time `cat`
  takes to read those files, and the time pyarrow (Arrow C++) takes to decompress and decode
  the same columns.

Times are medians over `--repeat` runs; ratios come from the same run. The results replace the
block between `<!-- suite:begin -->` and `<!-- suite:end -->` in docs/performance.md, the
thread-scaling chart is docs/images/thread-scaling.svg, and the raw numbers go to
--json (default /tmp/raymap-bench/suite.json).
"""

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selection  # noqa: E402  (the criteria and their DuckDB SQL)

ROOT = selection.ROOT
PAPER = {
    "trace_save": 396_720,
    "trace_nosave": 1_200_000,
    "bytes_per_segment": 13.0,
    "scan_segments": 450e6,
    "scan_s": 40.0,
}


def sh(args, **kw):
    p = subprocess.run(args, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    return p


def timed(args):
    """Run under /usr/bin/time: (stdout, stderr, wall s, peak RSS MB)."""
    t0 = time.perf_counter()
    p = sh(["/usr/bin/time", "-f", "peak_kb=%M"] + args)
    wall = time.perf_counter() - t0
    m = re.search(r"peak_kb=(\d+)", p.stderr)
    return p.stdout, p.stderr, wall, (int(m.group(1)) / 1024 if m else float("nan"))


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def trace(raymap, scene, out, rays, save, threads, colour=None):
    """One `raymap trace`: its own summary (rays/s over its trace time, rows)."""
    args = [raymap, "trace", scene, "-o", out, "--rays", str(rays), "--save", str(save),
            "--threads", str(threads)]
    if colour:
        args += ["--colour", colour]
    sh(["rm", "-rf", out])
    stdout, _, wall, peak = timed(args)
    m = re.search(r"in ([0-9.]+) s: ([0-9]+) rays/s; saved (\d+) rays, (\d+) segment rows",
                  stdout)
    if not m:
        sys.exit(f"unexpected trace output:\n{stdout}")
    seconds, rows = float(m.group(1)), int(m.group(4))
    return dict(seconds=seconds, rays_per_s=rays / seconds, rows=rows, wall=wall, peak_mb=peak)


def median_of(f, repeat):
    runs = [f() for _ in range(repeat)]
    runs.sort(key=lambda r: r["seconds"])
    return runs[len(runs) // 2]


def section_trace(a, raymap, results):
    rows = []
    for name, scene, rays in [("lens", "examples/lens.toml", a.trace_rays),
                              ("keypad", "examples/keypad/keypad.toml", a.trace_rays // 5)]:
        scene = os.path.join(ROOT, scene)
        out = os.path.join(a.work, f"trace-{name}.raymap")
        for threads in (1, 2):
            on = median_of(lambda: trace(raymap, scene, out, rays, rays, threads), a.repeat)
            off = median_of(lambda: trace(raymap, scene, out, rays, 0, threads), a.repeat)
            rows.append(dict(example=name, threads=threads, rays=rays, on=on, off=off,
                             rows_per_ray=on["rows"] / rays))
    results["trace"] = rows


def info(raymap, path):
    return json.loads(sh([raymap, "info", path, "--json"]).stdout)


def section_storage(a, raymap, results):
    rows = []
    scene = os.path.join(ROOT, "examples/lens.toml")
    for colour in ("rgb", "spectral"):
        out = os.path.join(a.work, f"storage-{colour}.raymap")
        trace(raymap, scene, out, a.trace_rays, a.trace_rays, 2, colour)
        i = info(raymap, out)
        rows.append(dict(colour=colour, total=i["bytes_per_segment"],
                         tables={k: v["bytes_per_segment"] for k, v in i["tables"].items()}))
    results["storage"] = rows


# The columns each criterion reads (what a scan has to fetch and decompress).
COLUMNS = {
    # Decided by the per-ray faces mask (format 1.2): the rays table, not segments.
    "crossed(lens3.edge)": ("rays", ["ray_id", "faces"]),
    "refraction(lens1) >= 2 and not tir(lens2)": ("segments", ["ray_id", "object", "events"]),
    "(specular(lens1) or specular(lens3)) and not crossed(housing)":
        ("segments", ["ray_id", "object", "events"]),
    "detected(sensor, ellipse(0.5, 0.5, 0.1, 0.1))": ("hits", ["ray_id", "detector", "u", "v"]),
    "not refraction(lens1)": ("segments", ["ray_id", "object", "events"]),
}


def scale_cases(manifest):
    """selection.cases without the summary-only one, plus the NOT of a common event."""
    obj, face, _ = selection.ids(manifest)
    picked = [c for c in selection.cases(manifest) if c[1] in COLUMNS]
    # The same question for DuckDB written against the summary column raymap reads, so the
    # comparison is of engines and not only of the data layout.
    o3, e3 = obj["lens3"], face[("lens3", "edge")]
    picked.insert(1, (
        "selective, DuckDB also reading rays.faces",
        "crossed(lens3.edge)",
        f"SELECT count(*) FROM read_parquet('{{m}}/rays/*.parquet') "
        f"WHERE faces & {1 << (8 * o3 + e3)} <> 0",
    ))
    S = "read_parquet('{m}/segments/*.parquet')"
    picked.append((
        "NOT of a common event",
        "not refraction(lens1)",
        f"SELECT count(*) FROM (SELECT ray_id FROM {S} GROUP BY ray_id "
        f"HAVING NOT bool_or(object = {obj['lens1']} AND events & {1 << 3} <> 0))",
    ))
    return picked


def raymap_select(raymap, path, crit, threads, extra=()):
    stdout, stderr, wall, peak = timed([raymap, "select", path, crit, "--count", "--threads",
                                        str(threads), *extra])
    m = re.search(r"in ([0-9.]+) s", stderr)
    return dict(seconds=float(m.group(1)) if m else wall, wall=wall, peak_mb=peak,
                count=int(stdout.strip()))


def duckdb_count(con, sql, threads):
    con.execute(f"SET threads = {threads}")
    t0 = time.perf_counter()
    n = con.execute(sql).fetchone()[0]
    return dict(seconds=time.perf_counter() - t0, count=n)


def files_of(path, table):
    d = os.path.join(path, table)
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".parquet"))


def section_selection(a, raymap, results):
    import duckdb
    import pyarrow.parquet as pq

    path = a.map or os.path.join(a.work, f"lens-{a.scale_rays // 1_000_000}m.raymap")
    if not os.path.exists(os.path.join(path, "raymap.json")):
        t = trace(raymap, os.path.join(ROOT, "examples/lens.toml"), path, a.scale_rays,
                  a.scale_rays, 2)
        results["scale_trace"] = t
    i = info(raymap, path)
    segments = i["tables"]["segments"]["rows"]
    results["scale_map"] = dict(path=path, rays=i["rays"], segments=segments, bytes=i["bytes"])
    manifest = json.load(open(os.path.join(path, "raymap.json")))
    con = duckdb.connect()
    rows = []
    for name, crit, sql in scale_cases(manifest):
        q = sql.format(m=path)
        r = {}
        for threads in (2, 1):
            reps = a.repeat if threads == 2 else 1
            r[f"raymap_{threads}"] = median_of(
                lambda: raymap_select(raymap, path, crit, threads), reps)
            r[f"duckdb_{threads}"] = median_of(lambda: duckdb_count(con, q, threads), reps)
            if threads == 2:
                # The same criterion planned as DataFusion aggregates and merge joins (the
                # plan before the per-ray evaluator), side by side.
                r["joins_2"] = median_of(
                    lambda: raymap_select(raymap, path, crit, 2, ("--plan", "joins")), reps)
                if r["joins_2"]["count"] != r["raymap_2"]["count"]:
                    sys.exit(f"{crit}: per-ray {r['raymap_2']['count']} rays, "
                             f"joins {r['joins_2']['count']}")
            if r[f"raymap_{threads}"]["count"] != r[f"duckdb_{threads}"]["count"]:
                sys.exit(f"{crit}: raymap {r[f'raymap_{threads}']['count']} rays, "
                         f"DuckDB {r[f'duckdb_{threads}']['count']}")
        # The physical limit: the bytes of the columns the query reads, `cat` of those files
        # (page cache warm from the runs above), pyarrow decompressing and decoding them.
        table, cols = COLUMNS[crit]
        col_bytes = sum(c["compressed_bytes"] for c in i["tables"][table]["columns"]
                        if c["name"] in cols)
        files = files_of(path, table)
        t0 = time.perf_counter()
        subprocess.run(["cat"] + files, stdout=subprocess.DEVNULL, check=True)
        cat_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        for f in files:
            pq.read_table(f, columns=cols, use_threads=True)
        arrow_s = time.perf_counter() - t0
        r.update(name=name, criterion=crit, selected=r["raymap_2"]["count"], table=table,
                 columns=cols, column_bytes=col_bytes,
                 file_bytes=sum(os.path.getsize(f) for f in files), cat_s=cat_s,
                 arrow_s=arrow_s)
        rows.append(r)
        print(f"  {crit}: raymap {r['raymap_2']['seconds']:.2f} s, DuckDB "
              f"{r['duckdb_2']['seconds']:.2f} s", file=sys.stderr)
    limits = []
    for crit in ["crossed(lens3.edge)", "refraction(lens1) >= 2 and not tir(lens2)"]:
        limits.append(dict(criterion=crit, **median_of(
            lambda: raymap_select(raymap, path, crit, 2, ("--limit", "1000")), a.repeat)))
    results["selection"] = rows
    results["limit"] = limits


def svg_bars(path, groups, title):
    """A grouped bar chart of speed-ups (2 threads over 1) as plain SVG."""
    w, h, left, bottom, top = 760, 360, 60, 110, 40
    bar = (w - left - 20) / max(1, len(groups))
    ymax = 2.2
    y = lambda v: top + (h - top - bottom) * (1 - v / ymax)  # noqa: E731
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w / 2}" y="20" text-anchor="middle" font-size="14">{title}</text>']
    for v in (0.0, 0.5, 1.0, 1.5, 2.0):
        out.append(f'<line x1="{left}" x2="{w - 20}" y1="{y(v):.1f}" y2="{y(v):.1f}" '
                   f'stroke="#ccc"/><text x="{left - 6}" y="{y(v) + 4:.1f}" '
                   f'text-anchor="end">{v:.1f}x</text>')
    out.append(f'<line x1="{left}" x2="{w - 20}" y1="{y(2.0):.1f}" y2="{y(2.0):.1f}" '
               f'stroke="#888" stroke-dasharray="4 3"/>')
    for k, (label, raymap, duck) in enumerate(groups):
        x0 = left + k * bar + bar * 0.15
        bw = bar * 0.33
        for j, (v, colour) in enumerate([(raymap, "#3060c0"), (duck, "#d08030")]):
            if v is None:
                continue
            x = x0 + j * bw
            out.append(f'<rect x="{x:.1f}" y="{y(v):.1f}" width="{bw:.1f}" '
                       f'height="{y(0) - y(v):.1f}" fill="{colour}"/>'
                       f'<text x="{x + bw / 2:.1f}" y="{y(v) - 3:.1f}" '
                       f'text-anchor="middle">{v:.2f}</text>')
        cx = left + k * bar + bar / 2
        out.append(f'<text transform="translate({cx:.1f},{h - bottom + 14}) rotate(30)">'
                   f'{label}</text>')
    out.append(f'<rect x="{w - 220}" y="34" width="12" height="12" fill="#3060c0"/>'
               f'<text x="{w - 204}" y="44">raymap</text>'
               f'<rect x="{w - 140}" y="34" width="12" height="12" fill="#d08030"/>'
               f'<text x="{w - 124}" y="44">DuckDB</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out))


def report(a, results):
    m = results["machine"]
    L = []
    p = L.append
    p(f"Generated by `python3 benches/suite.py{' --quick' if a.quick else ''}` on "
      f"{results['date']}: {m['threads']} threads, \"{m['cpu']}\", {m['platform']}; raymap "
      f"release build, DuckDB {m['duckdb']} (same files, same run). Times are medians of "
      f"{a.repeat} runs (1-thread selection: one run); the machine is shared and moves by "
      f"±15–30 % between runs, so compare ratios within this run.")
    p("")
    tr = {(r["example"], r["threads"]): r for r in results["trace"]}
    lens2 = tr[("lens", 2)]
    sel = results["selection"]
    st = {r["colour"]: r for r in results["storage"]}
    sm = results["scale_map"]
    p("### Summary: figure, paper, DuckDB, raymap")
    p("")
    p("| figure | paper (i7-4770, 4C/8T) | DuckDB (2 threads) | raymap (2 threads) | raymap vs "
      "paper / DuckDB | target |")
    p("|---|---|---|---|---|---|")
    p(f"| trace and save, lens, rays/s | {PAPER['trace_save']:,} | | "
      f"{lens2['on']['rays_per_s']:,.0f} | {lens2['on']['rays_per_s'] / PAPER['trace_save']:.2f}x "
      f"paper | >= 400,000 |")
    p(f"| trace without saving, lens, rays/s | {PAPER['trace_nosave']:,} | | "
      f"{lens2['off']['rays_per_s']:,.0f} | "
      f"{lens2['off']['rays_per_s'] / PAPER['trace_nosave']:.2f}x paper | |")
    cost = lens2["on"]["seconds"] / lens2["off"]["seconds"] - 1
    p(f"| saving's cost over tracing, lens | +200 % (3x) | | +{cost * 100:.0f} % | | <= 25 % |")
    p(f"| bytes per segment, spectral, f32 | ~13 | | {st['spectral']['total']:.2f} | "
      f"{st['spectral']['total'] / 13:.2f}x paper | <= 8 |")
    paper_rate = PAPER["scan_segments"] / PAPER["scan_s"]
    for r in sel:
        ra, du = r["raymap_2"]["seconds"], r["duckdb_2"]["seconds"]
        p(f"| full scan: {r['name']} `{r['criterion']}`, M segments/s | "
          f"{paper_rate / 1e6:.0f} (8 threads) | {sm['segments'] / du / 1e6:.0f} | "
          f"{sm['segments'] / ra / 1e6:.0f} | {du / ra:.2f}x DuckDB's speed | >= 1x DuckDB |")
    for r in results["limit"]:
        p(f"| `--limit 1000` of `{r['criterion']}`, s | | | {r['seconds']:.3f} | | < 0.5 |")
    peak = max(r["raymap_2"]["peak_mb"] for r in sel)
    p(f"| peak memory of a full scan, MB | | | {peak:.0f} (map {sm['bytes'] / 1e9:.2f} GB) | "
      f"| bounded |")
    p("")
    p("### Tracing (saving every ray and saving none)")
    p("")
    p("| example | threads | rays | rows/ray | saving on: rays/s | M rows/s | saving off: "
      "rays/s | saving costs | peak MB (on) |")
    p("|---|---|---|---|---|---|---|---|---|")
    for r in results["trace"]:
        on, off = r["on"], r["off"]
        p(f"| {r['example']} | {r['threads']} | {r['rays']:,} | {r['rows_per_ray']:.1f} | "
          f"{on['rays_per_s']:,.0f} | {on['rows'] / on['seconds'] / 1e6:.2f} | "
          f"{off['rays_per_s']:,.0f} | {on['seconds'] / off['seconds']:.2f}x time | "
          f"{on['peak_mb']:.0f} |")
    p("")
    p("### Storage (lens example, bytes per segment row)")
    p("")
    tables = list(results["storage"][0]["tables"])
    p("| colour | total | " + " | ".join(tables) + " |")
    p("|---|---|" + "---|" * len(tables))
    for r in results["storage"]:
        p(f"| {r['colour']} | {r['total']:.2f} | "
          + " | ".join(f"{r['tables'][t]:.2f}" for t in tables) + " |")
    p("")
    p(f"### Selection at scale: {sm['rays']:,} rays, {sm['segments']:,} segment rows, "
      f"{sm['bytes'] / 1e9:.2f} GB")
    p("")
    if "scale_trace" in results:
        t = results["scale_trace"]
        p(f"Traced in {t['seconds']:.1f} s ({t['rays_per_s']:,.0f} rays/s with saving, "
          f"peak {t['peak_mb']:.0f} MB).")
        p("")
    p("raymap runs each criterion with its default plan (`auto`: the per-ray evaluator; "
      "joins for the detector region, which `hits` decides alone) and, in the `--plan joins` "
      "column, as DataFusion aggregates and merge joins.")
    p("")
    p("| criterion | selected | raymap 1 thread s | raymap 2 threads s | M seg/s | "
      "`--plan joins` 2 threads s | DuckDB 1 thread s | DuckDB 2 threads s | "
      "raymap / DuckDB speed (2 threads) | raymap peak MB |")
    p("|---|---|---|---|---|---|---|---|---|---|")
    for r in sel:
        r1, r2 = r["raymap_1"]["seconds"], r["raymap_2"]["seconds"]
        d1, d2 = r["duckdb_1"]["seconds"], r["duckdb_2"]["seconds"]
        j2 = r["joins_2"]["seconds"] if "joins_2" in r else float("nan")
        p(f"| {r['name']}: `{r['criterion']}` | {r['selected']:,} | {r1:.2f} | {r2:.2f} | "
          f"{sm['segments'] / r2 / 1e6:.0f} | {j2:.2f} | {d1:.2f} | {d2:.2f} | "
          f"{d2 / r2:.2f}x | {r['raymap_2']['peak_mb']:.0f} |")
    for r in results["limit"]:
        p(f"| `--limit 1000`: `{r['criterion']}` | {r['count']:,} | | {r['seconds']:.3f} | | "
          f"| | | | {r['peak_mb']:.0f} |")
    p("")
    p("### Against the physical limit")
    p("")
    p("What each scan must read: the compressed bytes of the columns it uses; `cat` of the "
      "table's files (page cache warm, so this is memory bandwidth, not disk); pyarrow "
      "(Arrow C++) decompressing and decoding the same columns into Arrow arrays.")
    p("")
    p("| criterion | columns | column MB | cat of the files, s | pyarrow decode, s | raymap "
      "2 threads, s | raymap / decode |")
    p("|---|---|---|---|---|---|---|")
    for r in sel:
        p(f"| `{r['criterion']}` | {r['table']}: {', '.join(r['columns'])} | "
          f"{r['column_bytes'] / 1e6:.0f} | {r['cat_s']:.2f} | {r['arrow_s']:.2f} | "
          f"{r['raymap_2']['seconds']:.2f} | {r['raymap_2']['seconds'] / r['arrow_s']:.2f}x |")
    p("")
    p("### Thread scaling (2 threads over 1)")
    p("")
    p("![Speed-up from 1 to 2 threads](images/thread-scaling.svg)")
    p("")
    groups = []
    for ex in ("lens", "keypad"):
        on1, on2 = tr[(ex, 1)]["on"], tr[(ex, 2)]["on"]
        groups.append((f"trace {ex}", on1["seconds"] / on2["seconds"], None))
    for r in sel:
        groups.append((r["criterion"][:28],
                       r["raymap_1"]["seconds"] / r["raymap_2"]["seconds"],
                       r["duckdb_1"]["seconds"] / r["duckdb_2"]["seconds"]))
    p("| work | raymap | DuckDB |")
    p("|---|---|---|")
    for label, ra, du in groups:
        p(f"| {label} | {ra:.2f}x | {'' if du is None else f'{du:.2f}x'} |")
    svg_bars(os.path.join(ROOT, "docs/images/thread-scaling.svg"), groups,
             "Speed-up from 1 to 2 threads (2 cores)")
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="3 M-ray map, one repeat")
    ap.add_argument("--repeat", type=int)
    ap.add_argument("--work", default="/tmp/raymap-bench")
    ap.add_argument("--map", help="use this ray map for the selection section")
    ap.add_argument("--json", default="/tmp/raymap-bench/suite.json")
    ap.add_argument("--no-docs", action="store_true", help="do not rewrite docs/")
    a = ap.parse_args()
    a.repeat = a.repeat or (1 if a.quick else 3)
    a.scale_rays = 3_000_000 if a.quick else 50_000_000
    a.trace_rays = 1_000_000
    os.makedirs(a.work, exist_ok=True)
    raymap = selection.RAYMAP
    if "RAYMAP" not in os.environ:
        sh(["cargo", "build", "--release", "-p", "raymap-cli"], cwd=ROOT)
    try:
        import duckdb  # noqa: F401
    except ImportError:
        sh([sys.executable, "-m", "pip", "install", "duckdb"])
    import duckdb

    results = dict(date=time.strftime("%Y-%m-%d"),
                   machine=dict(threads=os.cpu_count(), cpu=cpu_model(),
                                platform=platform.platform(), duckdb=duckdb.__version__))
    t0 = time.perf_counter()
    for name, f in [("trace", section_trace), ("storage", section_storage),
                    ("selection", section_selection)]:
        print(f"{name} ...", file=sys.stderr)
        f(a, raymap, results)
    results["seconds"] = time.perf_counter() - t0
    json.dump(results, open(a.json, "w"), indent=1)
    text = report(a, results) + f"\n\n(The suite took {results['seconds'] / 60:.0f} minutes.)"
    print(text)
    if not a.no_docs:
        doc = os.path.join(ROOT, "docs/performance.md")
        s = open(doc).read()
        begin, end = "<!-- suite:begin -->", "<!-- suite:end -->"
        block = f"{begin}\n{text}\n{end}"
        if begin in s and end in s:
            s = s[:s.index(begin)] + block + s[s.index(end) + len(end):]
        else:
            s = s.rstrip() + "\n\n## The end-to-end suite\n\n" + block + "\n"
        open(doc, "w").write(s)


if __name__ == "__main__":
    main()
