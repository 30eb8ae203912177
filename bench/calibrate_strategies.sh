#!/usr/bin/env bash
# The two search strategies of `triax calibrate` on one small real problem, one after the
# other on the same machine: quick.toml at COUNT spheres (default 1,000, porosity 0.41, the
# box scaled to it), the shear to 5 %, kn, alpha and mu free from quick.toml's values, a
# screening level of SCREEN spheres when SCREEN is set (default: none); the target is what
# `triax series` gives with kn = 2e9, alpha = 0.1, mu = 25 (a known set). Prints DEM tests by
# level, wall time, the objective on the calibration's sample and of the verification series,
# the calibrated values, and draws the best objective against wall time of both on one
# figure (OUT_DIR/progress.png).
#   [COUNT=1500 SCREEN=300] bench/calibrate_strategies.sh [OUT_DIR] [BUDGET_MINUTES]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
triax=${TRIAX:-$here/build/bin/triax}
out=${1:-out/strategies}
budget=${2:-10}
mkdir -p "$out"
count=${COUNT:-1000}
# The box for COUNT spheres as quick.toml sizes it (mean sphere volume 9.37e-4 m^3, n = 0.40).
d=$(python3 -c "print(f'{($count * 9.37e-4 / 0.6 / 2) ** (1 / 3):.3f}')")
h=$(python3 -c "print(2 * $d)")
small=(--config "$here/assets/configs/quick.toml" --set sample.count=$count
       --set "sample.size_m=[$d,$h,$d]" --set sample.porosity=0.41
       --set test.axial_strain_max=0.05 --set test.snapshot_interval=0)
if [ ! -s "$out/target.csv" ]; then
  "$triax" series "${small[@]}" --set material.kn_pa=2e9 --set material.alpha=0.1 \
    --set material.mu_deg=25 -q -j 2 --out "$out/known" >/dev/null
  python3 - "$out/known/envelope.json" >"$out/target.csv" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["tests"]
print("sigma3_kPa,young_modulus_MPa,poisson_ratio,peak_friction_angle_deg,dilatancy_angle_deg")
for r in t:
    print(f"{r['sigma3_kpa']:g},{r['young_modulus_mpa']:.6g},{r['poisson_ratio']:.6g},"
          f"{r['peak_friction_angle_deg']:.6g},{r['dilatancy_angle_deg']:.6g}")
PY
fi
for s in staged surrogate; do
  rm -rf "$out/$s"
  /usr/bin/time -f "%e %U %S" -o "$out/$s.wall" "$triax" calibrate "${small[@]}" --target "$out/target.csv" \
    ${SCREEN:+--screen-count $SCREEN} --free kn,alpha,mu --jobs 2 --budget-minutes "$budget" --no-sensitivity --strategy "$s" \
    --out "$out/$s" >"$out/$s.out" 2>"$out/$s.err" || echo "$s: exit $?"
done
python3 - "$out" <<'PY'
import json, math, sys, os
out = sys.argv[1]
def vobj(v):  # the objective of the verification series (mean square of normalised terms)
    t = []
    for r in v.get("per_target", []):
        if r.get("error_E_rel") is not None: t.append(math.log1p(r["error_E_rel"]) / 0.1)
        if r.get("error_nu_rel") is not None: t.append(r["error_nu_rel"] / 0.1)
        for k in ("error_phi_deg", "error_psi_deg"):
            if r.get(k) is not None: t.append(r[k])
    return sum(x * x for x in t) / len(t) if t else float("nan")
known = {"material.kn_pa": 2e9, "material.alpha": 0.1, "material.mu_deg": 25}
rows = {}
for s in ("staged", "surrogate"):
    r = json.load(open(os.path.join(out, s, "report.json")))
    wall, user, system = map(float, open(os.path.join(out, s + ".wall")).read().split()[-3:])
    v = r.get("verification", {})
    cal = {f["key"]: f["calibrated"] for f in r["free"]}
    rows[s] = (wall, r["runs"]["total"], user + system)
    print(f"{s:9s} wall {wall:6.0f} s  CPU {user + system:6.0f} s  DEM tests {r['runs']['total']:3d} by level {r['runs']['by_level']}"
          f"  objective {r['calibration_sample']['objective']:.4g}  verification {vobj(v):.4g}")
    print("          " + "  ".join(f"{k.split('.')[1]} {cal[k]:.4g} (known {known[k]:.4g})" for k in known))
(ws, ts, cs), (wu, tu, cu) = rows["staged"], rows["surrogate"]
print(f"surrogate / staged: wall {wu / ws:.2f}, CPU {cu / cs:.2f}, DEM tests {tu / ts:.2f}")
PY
"$triax" plot "$out/staged" --what progress --with "$out/surrogate" --out "$out/progress.png" \
  --size 1200x800
