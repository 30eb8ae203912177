# triax sweep --jobs 2: each row's summary and curve are those of the matching `triax run`
# (rows share a prepared sample: the bits must not change); sweep.csv and sweep.h5.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/sweep_common.sh"
"$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/s" --jobs 2 \
  >"$work/stdout" 2>"$work/stderr" || fail "sweep exit $?: $(cat "$work/stderr")"
run_references
for k in 0 1 2 3; do same_as_run "$work/s/row_000$k" "$work/run_$k"; done
grep -q "local, 2 jobs at once" "$work/stderr" || fail "no farm line: $(cat "$work/stderr")"
grep -q "4/4 done" "$work/stderr" || fail "no progress line"
grep -q "ETA" "$work/stderr" || fail "no ETA"
/usr/bin/python3 - "$work/s" <<'PY' || fail "sweep.csv / sweep.h5"
import csv, json, math, sys, h5py
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/sweep.csv")))
assert [r["status"] for r in rows] == ["done"] * 4, rows
for k, r in enumerate(rows):
    s = json.load(open(f"{d}/row_{k:04d}/summary.json"))
    assert abs(float(r["young_modulus_mpa"]) - s["young_modulus_mpa"]) < 1e-6 * s["young_modulus_mpa"]
    assert abs(float(r["peak_deviator_kpa"]) - s["peak_deviator_kpa"]) < 1e-6 * s["peak_deviator_kpa"]
    assert float(r["wall_seconds"]) > 0
# groups differing only in sigma3: rows 0-1 and 2-3, each with an envelope between its peaks
assert [r["series_group"] for r in rows] == ["0", "0", "2", "2"], rows
for a, b in ((0, 1), (2, 3)):
    phis = [float(rows[k]["peak_friction_angle_deg"]) for k in (a, b)]
    env = float(rows[a]["envelope_friction_angle_deg"])
    assert min(phis) - 1e-9 <= env <= max(phis) + 1e-9, (phis, env)
h = h5py.File(d + "/sweep.h5")
assert [s.decode() for s in h["rows/status"][:]] == ["done"] * 4
assert abs(h["rows/young_modulus_mpa"][2] - float(rows[2]["young_modulus_mpa"])) < 1e-6
assert [s.decode() for s in h["rows/material.beta"][:]] == ["0.12", "0.12", "0", "0"]
PY
echo "cli sweep --jobs 2: ok"
