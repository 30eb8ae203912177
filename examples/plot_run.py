#!/usr/bin/python3
"""Redraws a run's q-eps1 and epsv-eps1 curves with matplotlib.

    /usr/bin/python3 examples/plot_run.py out/quick run.png
"""
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

from triax_results import read_run

run = read_run(sys.argv[1])
out = sys.argv[2] if len(sys.argv) > 2 else "run.png"
c, s = run["curve"], run["summary"]
fig, (aq, av) = plt.subplots(1, 2, figsize=(12, 5))
label = "sigma3 = %.0f kPa" % s.get("sigma3_kpa", c["sigma3_pa"][0] / 1e3)
aq.plot(100 * c["eps1"], c["q_pa"] / 1e3, label=label)
av.plot(100 * c["eps1"], 100 * c["epsv"], label=label)
aq.set(xlabel="axial strain eps1 [%]", ylabel="q [kPa]", title="deviator stress")
av.set(xlabel="axial strain eps1 [%]", ylabel="eps_v [%] (contraction +)", title="volumetric strain")
for a in (aq, av):
    a.grid(True, alpha=0.3)
    a.legend()
if s:
    aq.set_title("deviator stress: E = %.1f MPa, phi = %.1f deg" % (s["young_modulus_mpa"], s["peak_friction_angle_deg"]))
fig.tight_layout()
fig.savefig(out, dpi=100)
print("plot_run: %d curve points, %d snapshots -> %s" % (len(c["eps1"]), len(run["snapshots"]), out))
