"""Small readers of Triax Studio outputs with h5py and numpy (see app/formats/README-results.md).

    run = read_run("out/quick")            # dict: curve columns (SI), summary, snapshots
    runs = read_series("out/series")       # list of runs by sigma3, + envelope.json
    rows = read_sweep("out/sweep")         # sweep.csv as a dict of numpy columns
"""
import csv
import json
import os

import h5py
import numpy as np


def read_run(path):
    """A run directory (or its results.h5): the /curve table, /summary and snapshot names."""
    h5 = path if path.endswith(".h5") else os.path.join(path, "results.h5")
    with h5py.File(h5, "r") as f:
        table = f["/curve"][()]
        curve = {name: np.asarray(table[name]) for name in table.dtype.names}
        summary = dict(f["/summary"].attrs) if "summary" in f else {}
        snapshots = sorted(f["/snapshots"].keys()) if "snapshots" in f else []
    return {"path": h5, "curve": curve, "summary": summary, "snapshots": snapshots}


def read_snapshot(path, index):
    """One snapshot: positions, radii, displacement since the start of shear, contacts."""
    h5 = path if path.endswith(".h5") else os.path.join(path, "results.h5")
    with h5py.File(h5, "r") as f:
        g = f["/snapshots/%06d" % index]
        out = {k: g[k][()] for k in ("positions", "radii", "velocities") if k in g}
        for k in ("displacement", "rotation_rad", "rolling_mobilisation"):
            if k in g:
                out[k] = g[k][()]
        out["contact_fn"] = g["contacts/fn"][()]
        out["contact_a"], out["contact_b"] = g["contacts/a"][()], g["contacts/b"][()]
        out["attrs"] = dict(g.attrs)
    return out


def read_series(path):
    """A series directory: its runs (sigma3_<P>kPa/) by rising sigma3 and envelope.json."""
    runs = []
    for name in os.listdir(path):
        d = os.path.join(path, name)
        if name.startswith("sigma3_") and os.path.exists(os.path.join(d, "results.h5")):
            runs.append(read_run(d))
    runs.sort(key=lambda r: r["summary"].get("sigma3_kpa", 0))
    env = {}
    if os.path.exists(os.path.join(path, "envelope.json")):
        with open(os.path.join(path, "envelope.json")) as f:
            env = json.load(f)
    return runs, env


def read_sweep(path):
    """DIR/sweep.csv: one row per test (its keys, status, E, nu, phi, psi, q_peak ...)."""
    csv_path = path if path.endswith(".csv") else os.path.join(path, "sweep.csv")
    with open(csv_path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in body]
        try:
            cols[name] = np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            cols[name] = np.array(values)
    return cols
