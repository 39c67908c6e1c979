"""Recompute raymap's thin-film cases with the `tmm` package (S. Byrnes, PyPI) and compare.

Usage: tmm_compare.py CASES.json TOLERANCE
Each case: n_in (real), layers [[n_re, n_im, thickness_nm], ...], n_out [re, im], deg, nm,
and raymap's rs, rp, ts, tp ([re, im]) and R_s, R_p, T_s, T_p. Exits 1 naming the worst case.
"""
import json
import math
import sys

try:
    import numpy as np
    import tmm
except ImportError as e:  # the README's test command installs it (.ci/deps)
    sys.exit(f"the thin-film comparison needs numpy and tmm from PyPI ({e}); run .ci/deps")

cases = json.load(open(sys.argv[1]))
tol = float(sys.argv[2])
worst = (0.0, None, None)
for i, c in enumerate(cases):
    n_list = [c["n_in"]] + [complex(l[0], l[1]) for l in c["layers"]] + [complex(*c["n_out"])]
    d_list = [np.inf] + [l[2] for l in c["layers"]] + [np.inf]
    th = math.radians(c["deg"])
    for pol in "sp":
        got = tmm.coh_tmm(pol, n_list, d_list, th, c["nm"])
        pairs = {
            f"R_{pol}": (got["R"], c[f"R_{pol}"]),
            f"T_{pol}": (got["T"], c[f"T_{pol}"]),
            f"r{pol}": (got["r"], complex(*c[f"r{pol}"])),
            f"t{pol}": (got["t"], complex(*c[f"t{pol}"])),
        }
        for name, (theirs, ours) in pairs.items():
            err = abs(theirs - ours)
            if err > worst[0]:
                worst = (err, i, f"{name}: tmm {theirs}, raymap {ours}")
print(f"{len(cases)} stacks, s and p: largest difference {worst[0]:.3e} (case {worst[1]}, {worst[2]})")
if worst[0] > tol:
    sys.exit(f"raymap and tmm differ by more than {tol}")
