#!/usr/bin/env python3
"""A ray map on object storage against the same map on local disk, in one run.

    cargo build --release -p raymap-cli                 # or RAYMAP=path/to/raymap
    .ci/deps                                            # moto[server]
    python3 benches/store.py [--rays 4000000] [--latency-ms 20] [--store moto|s3s-fs]

Starts an S3 server on 127.0.0.1 (on this machine: its cores serve the store too, so the
store's figures are what a store next to the machine costs, not a remote one): moto's
(Python; about 4 ms of this machine's CPU a request), or with `--store s3s-fs` the s3s
project's file-system server (Rust, async; `cargo install s3s-fs@0.14.1 --features binary
--locked`, or S3S_FS=path/to/s3s-fs), whose own cost per request is small beside a real
store's latency. Then it traces
examples/lens.toml (all rays saved) into a local directory and into s3://bench/..., as one
map and as 2 shards merged in the store, and times the suite's selective and whole-tree
criteria on both. Prints a Markdown table of wall seconds.

--latency-ms puts a proxy on 127.0.0.1 between raymap and the server that holds back the
first bytes of each request by that long: a store that far away, where requests one after
another cost what moto's own speed hides.
"""

import argparse
import asyncio
import os
import platform
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selection  # noqa: E402  (the binary)


def timed(*args, env):
    t = time.time()
    out = subprocess.run([selection.RAYMAP, *args], check=True, capture_output=True, text=True, env=env).stdout
    return time.time() - t, out


def latency_proxy(to_port, seconds):
    """A proxy to 127.0.0.1:to_port on a port of its own; the bytes from the client wait
    `seconds` where they begin a request (they follow a quiet spell of over 5 ms)."""
    ready = threading.Event()
    out = {}

    async def pump(reader, writer, delay):
        last = 0.0
        try:
            while data := await reader.read(1 << 16):
                if delay and time.monotonic() - last > 0.005:
                    await asyncio.sleep(delay)
                last = time.monotonic()
                writer.write(data)
                await writer.drain()
        except (ConnectionError, OSError):
            pass
        finally:
            writer.close()

    async def handle(cr, cw):
        sr, sw = await asyncio.open_connection("127.0.0.1", to_port)
        await asyncio.gather(pump(cr, sw, seconds), pump(sr, cw, 0.0))

    async def serve():
        server = await asyncio.start_server(handle, "127.0.0.1", 0)
        out["port"] = server.sockets[0].getsockname()[1]
        ready.set()
        await server.serve_forever()

    threading.Thread(target=lambda: asyncio.run(serve()), daemon=True).start()
    ready.wait(10)
    return out["port"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=4_000_000)
    ap.add_argument("--latency-ms", type=float, default=0.0)
    ap.add_argument("--store", choices=["moto", "s3s-fs"], default="moto")
    a = ap.parse_args()
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    tmp = tempfile.mkdtemp(prefix="raymap-store-bench-")
    if a.store == "moto":
        server = [sys.executable, "-m", "moto.server", "-H", "127.0.0.1", "-p", str(port)]
    else:
        exe = os.environ.get("S3S_FS") or shutil.which("s3s-fs")
        if not exe:
            sys.exit("--store s3s-fs: no s3s-fs on PATH (cargo install s3s-fs@0.14.1 --features binary --locked)")
        root = os.path.join(tmp, "store")
        os.makedirs(os.path.join(root, "bench"))  # a bucket is a directory
        server = [exe, "--host", "127.0.0.1", "--port", str(port),
                  "--access-key", "bench", "--secret-key", "bench", root]
    moto = subprocess.Popen(server, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.1)
        if a.store == "moto":
            import urllib.request
            urllib.request.urlopen(urllib.request.Request(f"http://127.0.0.1:{port}/bench", method="PUT"))
        via = latency_proxy(port, a.latency_ms / 1000) if a.latency_ms else port
        env = dict(os.environ, AWS_ENDPOINT_URL=f"http://127.0.0.1:{via}", AWS_ALLOW_HTTP="true",
                   AWS_ACCESS_KEY_ID="bench", AWS_SECRET_ACCESS_KEY="bench", AWS_REGION="us-east-1")
        scene = os.path.join(selection.ROOT, "examples/lens.toml")
        n = str(a.rays)
        local, url = os.path.join(tmp, "map"), "s3://bench/map"
        rows = []
        t_local, _ = timed("trace", scene, "-o", local, "--rays", n, "--save", n, env=env)
        t_s3, out = timed("trace", scene, "-o", url, "--rays", n, "--save", n, env=env)
        size = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(local) for f in fs)
        rows.append((f"trace {a.rays:,} rays ({size / 1e6:.0f} MB)", t_local, t_s3))
        shards = [f"s3://bench/shard{k}" for k in range(2)]
        t_shards = 0.0
        for k, sh in enumerate(shards):
            t, _ = timed("trace", scene, "-o", sh, "--rays", n, "--save", n, "--shard", f"{k}/2", env=env)
            t_shards += t
        local_shards = [os.path.join(tmp, f"shard{k}") for k in range(2)]
        for k, sh in enumerate(local_shards):
            timed("trace", scene, "-o", sh, "--rays", n, "--save", n, "--shard", f"{k}/2", env=env)
        t_merge_local, _ = timed("merge", *local_shards, "-o", os.path.join(tmp, "merged"), env=env)
        t_merge_s3, _ = timed("merge", *shards, "-o", "s3://bench/merged", env=env)
        rows.append(("merge 2 shards (links here, copies inside the store there)", t_merge_local, t_merge_s3))
        for what, args in [
            ("info", ["info"]),
            ("verify (reads every byte)", ["verify"]),
            ("select --count crossed(lens3.edge)", ["select", "{m}", "crossed(lens3.edge)", "--count"]),
            ("select --count refraction(lens1) >= 2 and not tir(lens2)",
             ["select", "{m}", "refraction(lens1) >= 2 and not tir(lens2)", "--count"]),
            ("sql count(*), sum(flux) of hits", ["sql", "{m}", "SELECT count(*), sum(flux) FROM hits"]),
            ("report of ray 123456", ["report", "{m}", "123456"]),
            ("select --limit 1000 refraction(lens1) >= 2 (the first 1000 ids)",
             ["select", "{m}", "refraction(lens1) >= 2", "--limit", "1000"]),
        ]:
            def run(m):
                argv = [x.replace("{m}", m) for x in args] if "{m}" in " ".join(args) else [*args, m]
                return timed(*argv, env=env)
            (tl, ol), (ts, os3) = run(local), run(url)
            # The manifests hold each trace's wall time, whose digits can change the total
            # of `info`'s "all files" line by a byte: that line is left out of the comparison.
            def same(o, m):
                return "\n".join(l for l in o.replace(m, "MAP").splitlines() if not l.startswith("all files"))
            if same(ol, local) != same(os3, url):
                sys.exit(f"{what}: the answers differ\n{ol}\n{os3}")
            rows.append((what, tl, ts))
        print(f"{os.cpu_count()} cores, {platform.processor() or platform.machine()}; "
              f"{a.store} S3 server on the same machine"
              + (f", {a.latency_ms:g} ms added to each request" if a.latency_ms else "") + "\n")
        print(f"| step | local disk (s) | {a.store} S3 on 127.0.0.1 (s) |")
        print("|---|---|---|")
        for what, tl, ts in rows:
            print(f"| {what} | {tl:.2f} | {ts:.2f} |")
    finally:
        moto.kill()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
