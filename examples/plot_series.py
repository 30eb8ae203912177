#!/usr/bin/python3
"""Redraws a series' curves (one line per sigma3) and its peak Mohr circles with matplotlib.

    /usr/bin/python3 examples/plot_series.py out/series series.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from triax_results import read_series

runs, env = read_series(sys.argv[1])
out = sys.argv[2] if len(sys.argv) > 2 else "series.png"
fig, (aq, av, am) = plt.subplots(1, 3, figsize=(16, 5))
smax = 0
for r in runs:
    c, s = r["curve"], r["summary"]
    lab = "sigma3 = %.0f kPa" % s["sigma3_kpa"]
    aq.plot(100 * c["eps1"], c["q_pa"] / 1e3, label=lab)
    av.plot(100 * c["eps1"], 100 * c["epsv"], label=lab)
    k = int(np.argmax(c["q_pa"]))
    s1, s3 = c["sigma1_pa"][k] / 1e3, c["sigma3_pa"][k] / 1e3
    t = np.linspace(0, np.pi, 91)
    am.plot((s1 + s3) / 2 + (s1 - s3) / 2 * np.cos(t), (s1 - s3) / 2 * np.sin(t), label=lab)
    smax = max(smax, s1)
phi = env.get("friction_angle_deg")
if phi is not None:
    x = np.array([0, 1.08 * smax])
    am.plot(x, x * np.tan(np.radians(phi)), "k-", label="envelope phi = %.1f deg" % phi)
aq.set(xlabel="axial strain eps1 [%]", ylabel="q [kPa]")
av.set(xlabel="axial strain eps1 [%]", ylabel="eps_v [%] (contraction +)")
am.set(xlabel="sigma [kPa]", ylabel="tau [kPa]", aspect="equal")
am.set_ylim(bottom=0)
for a in (aq, av, am):
    a.grid(True, alpha=0.3)
    a.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=100)
print("plot_series: %d tests, envelope phi = %s deg -> %s" % (len(runs), phi, out))
