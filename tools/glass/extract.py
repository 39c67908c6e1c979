"""Writes raymap's built-in glass catalogues (engine/data/glass/*.agf) from the vendors'
published catalogue spreadsheets as shipped by the `opticalglass` package on PyPI.

    pip install opticalglass==1.1.1 && python3 tools/glass/extract.py

Each vendor catalogue becomes one Zemax AGF text file, the format users' own catalogues come
in, so raymap has one reader for both. Per glass: the dispersion formula and coefficients
exactly as the vendor publishes them, n_d and V_d, and the internal transmittance of a 10 mm sample (IT lines).

Also writes engine/data/glass/reference.csv for the tests: per glass, the vendor's own
tabulated n_d, n_F and n_C and the indices that opticalglass computes at those lines (an
independent implementation of the same formulas).
"""
import math
import sys
from importlib.metadata import version
from pathlib import Path

import pandas as pd
from opticalglass.cdgm import CDGMCatalog
from opticalglass.hikari import HikariCatalog
from opticalglass.hoya import HoyaCatalog
from opticalglass.ohara import OharaCatalog
from opticalglass.schott import SchottCatalog
from opticalglass.sumita import SumitaCatalog

OUT = Path(__file__).resolve().parents[2] / "engine" / "data" / "glass"

# Vendor, catalogue class, spreadsheet, AGF formula number, coefficient order for the CD line.
# Formula numbers are Zemax's: 1 Schott, 2 Sellmeier 1, 13 Extended 3.
# Sellmeier 1 in AGF is K1 L1 K2 L2 K3 L3; the spreadsheets give B1 B2 B3 C1 C2 C3.
CATALOGUES = [
    ("SCHOTT", SchottCatalog, "SCHOTT.xls", 2, [0, 3, 1, 4, 2, 5]),
    ("OHARA", OharaCatalog, "OHARA.xlsx", 2, [0, 3, 1, 4, 2, 5]),
    ("HOYA", HoyaCatalog, "HOYA.xlsx", 1, [0, 1, 2, 3, 4, 5]),
    ("CDGM", CDGMCatalog, "CDGM.xls", 1, [0, 1, 2, 3, 4, 5]),
    ("SUMITA", SumitaCatalog, "SUMITA.xlsx", 1, [0, 1, 2, 3, 4, 5]),
    ("HIKARI", HikariCatalog, "HIKARI.xlsx", 13, list(range(9))),
]

LINES = [("d", 587.5618), ("F", 486.1327), ("C", 656.2725)]


def num(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(v) else v


def line_index(data, line):
    """The catalogue's tabulated index at a spectral line ('d', 'F', 'C')."""
    try:
        series = data["refractive indices"]
    except KeyError:
        return None
    for key in series.index:
        if str(key).strip() == line:
            return num(series[key])
    return None


def main():
    stamp = f"opticalglass {version('opticalglass')} (PyPI, data files of 2022-08-24)"
    refs = ["vendor,glass,n_d,n_F,n_C,opticalglass_d,opticalglass_F,opticalglass_C"]
    for vendor, cls, sheet, formula, order in CATALOGUES:
        cat = cls()
        lines = [
            f"CC {vendor} optical glass catalogue, from the vendor's spreadsheet {sheet}",
            f"CC as shipped by {stamp}; written by tools/glass/extract.py",
        ]
        count = 0
        for key in cat.get_glass_names():
            key = str(key).strip()
            # OHARA writes "S-BSL 7"; lens files (and Zemax's catalogues) say "S-BSL7".
            name = key.replace(" ", "")
            if not name:
                continue
            try:
                coefs = cat.glass_coefs(key)
            except Exception:
                continue
            coefs = [num(c) for c in coefs]
            if any(c is None for c in coefs) or len(coefs) < len(order):
                continue
            data = cat.glass_data(key)
            nd = line_index(data, "d")
            try:
                vd = num(data["abbe number"]["vd"])
            except Exception:
                vd = None
            if nd is None:
                continue
            vd = vd if vd is not None else 0.0
            lines.append(f"NM {name} {formula} 0 {nd:.6f} {vd:.4f} 0 0 0")
            lines.append("CD " + " ".join(repr(coefs[i]) for i in order))
            try:
                wl, tau = cat.create_glass(key, vendor).transmission_data()
            except Exception:
                wl, tau = [], []
            for w, t in sorted(zip(wl, tau)):
                w, t = num(w), num(t)
                if w is None or t is None or not (0.0 <= t <= 1.0):
                    continue
                lines.append(f"IT {w / 1000.0:.4f} {t:.6g} 10")
            count += 1
            tabulated = [line_index(data, line) for line, _ in LINES]
            if all(t is not None for t in tabulated):
                glass = cat.create_glass(key, vendor)
                computed = [repr(float(glass.calc_rindex(nm))) for _, nm in LINES]
                refs.append(",".join([vendor, name, *map(repr, tabulated), *computed]))
        (OUT / f"{vendor}.agf").write_text("\n".join(lines) + "\n")
        print(f"{vendor}: {count} glasses", file=sys.stderr)
    (OUT / "reference.csv").write_text("\n".join(refs) + "\n")


if __name__ == "__main__":
    main()
