#!/usr/bin/python3
"""Redraws a sweep's macro results against its swept key (DIR/sweep.csv) with matplotlib.

    /usr/bin/python3 examples/plot_sweep.py out/sweep sweep.png [KEY]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from triax_results import read_sweep

cols = read_sweep(sys.argv[1])
out = sys.argv[2] if len(sys.argv) > 2 else "sweep.png"
keys = [k for k, v in cols.items() if "." in k and v.dtype.kind == "f" and len(np.unique(v[~np.isnan(v)])) > 1]
key = sys.argv[3] if len(sys.argv) > 3 else keys[0]
names = [n for n in cols if n.split("_")[0].lower() in ("e", "nu", "phi", "psi", "q") and n not in keys]
fig, axes = plt.subplots(1, len(names), figsize=(4 * len(names), 4), squeeze=False)
order = np.argsort(cols[key])
for a, n in zip(axes[0], names):
    a.plot(cols[key][order], cols[n][order], "o-")
    a.set(xlabel=key, ylabel=n)
    a.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=100)
print("plot_sweep: %d rows, %s against %s -> %s" % (len(cols[key]), ", ".join(names), key, out))
