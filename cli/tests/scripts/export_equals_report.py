"""Read a `raymap export` Parquet file with pyarrow and with DuckDB and compare every row,
column for column, with the rows the per-ray report gives (a JSON line per row, written by
the test from `raymap_format::report`). Exact: f32 columns are compared as f32, f64 columns
as they are. Usage: python3 export_equals_report.py EXPORT.parquet EXPECTED.jsonl"""

import json
import math
import struct
import sys

import duckdb
import pyarrow.parquet as pq

export, expected_path = sys.argv[1], sys.argv[2]
expected = [json.loads(line) for line in open(expected_path)]
F32 = {"x", "y", "z", "end_x", "end_y", "end_z", "flux_before", "flux", "wavelength_nm"}
HIT_F32 = {"u", "v", "cos", "flux"}


def f32(v):
    return None if v is None else struct.unpack("f", struct.pack("f", v))[0]


def same(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def want(row):
    out = {}
    for k, v in row.items():
        if k in F32:
            v = f32(v)
        elif k == "colour":
            v = [f32(c) for c in v]
        elif k == "hits":
            v = [{h: (f32(x) if h in HIT_F32 else x) for h, x in hit.items()} for hit in v]
        elif v == "NaN":
            v = float("nan")
        out[k] = v
    return out


def compare(engine, rows):
    if len(rows) != len(expected):
        sys.exit(f"{engine}: {len(rows)} rows, the report gives {len(expected)}")
    columns = list(expected[0].keys()) if expected else []
    for i, (got, exp) in enumerate(zip(rows, expected)):
        exp = want(exp)
        for c in columns:
            g, e = got.get(c), exp[c]
            if c == "hits":
                g = [dict(h) for h in g]
            if isinstance(e, list) and not c == "hits":
                ok = len(g) == len(e) and all(same(x, y) for x, y in zip(g, e))
            else:
                ok = same(g, e)
            if not ok:
                sys.exit(f"{engine}: row {i} (ray {exp['ray_id']} seg {exp['seg']}) column {c}: "
                         f"read {g!r}, the report gives {e!r}")
    print(f"{engine}: {len(rows)} rows, {len(columns)} columns equal")


table = pq.read_table(export)
compare("pyarrow", table.to_pylist())
meta = pq.ParquetFile(export).metadata
indexed = all(meta.row_group(g).column(c).has_offset_index
              for g in range(meta.num_row_groups) for c in range(meta.num_columns))
stats = all(meta.row_group(g).column(c).statistics is not None
            for g in range(meta.num_row_groups) for c in range(meta.num_columns))
print(f"pyarrow: {meta.num_row_groups} row groups, page index {indexed}, statistics {stats}")

con = duckdb.connect()
cur = con.execute(f"SELECT * FROM read_parquet('{export}') ORDER BY ray_id, seg")
names = [d[0] for d in cur.description]
compare("duckdb", [dict(zip(names, r)) for r in cur.fetchall()])
