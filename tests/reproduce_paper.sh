#!/usr/bin/env bash
# Paper-scale reproduction (not in ctest: minutes of CPU). Runs `triax series` with
# assets/configs/labenne.toml (10,648 spheres, Table 2, sigma3 = 100/200/300 kPa, 15 %
# axial strain, I = 1e-3) and prints its E, nu, phi, psi beside the paper's DEM results
# (Table 3) and the Labenne laboratory tests (Table 1).
#   tests/reproduce_paper.sh [OUT_DIR] [extra triax options, e.g. --set material.stiffness_reading=full]
# READING=both runs the paper reading of eq. 6 and then the "full" one.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$here/out/paper}"
shift || true
extra=("$@")
triax="$here/build/bin/triax"
ref="$here/../shared/reference"
[ -x "$triax" ] || { echo "reproduce_paper: build first (make build)" >&2; exit 2; }
[ -d "$ref" ] || ref="$here/assets/reference"

run_series() {  # $1 = reading, $2 = dir
  local t0 t1
  t0=$(date +%s)
  "$triax" series --config "$here/assets/configs/labenne.toml" --pressures 100,200,300 \
    --set material.stiffness_reading="$1" --out "$2" "${extra[@]}" >"$2.log" 2>&1 || {
    echo "reproduce_paper: the series failed, see $2.log" >&2; tail -5 "$2.log" >&2; exit 1; }
  t1=$(date +%s)
  python3 - "$2" "$ref" "$1" "$((t1 - t0))" <<'PY'
import csv, json, sys
out, ref, reading, wall = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
env = json.load(open(f"{out}/envelope.json"))
def table(path):
    rows = [r for r in open(path) if not r.startswith("#")]
    return {int(float(r["sigma3_kPa"])): r for r in csv.DictReader(rows)}
paper = table(f"{ref}/paper_dem_results.csv")
lab = table(f"{ref}/labenne_sand_experiment.csv")
print(f"\nreading of eq. 6: {reading}   (series wall time {wall:.1f} s)")
print(f"{'sigma3':>7} | {'E MPa (paper, lab)':>24} | {'nu (paper, lab)':>22} | "
      f"{'phi deg (paper, lab)':>24} | {'psi deg (paper, lab)':>24}")
for t in env["tests"]:
    s = int(round(t["sigma3_kpa"]))
    p, l = paper.get(s, {}), lab.get(s, {})
    def cell(v, key, fmt):
        a = "-" if v is None else format(v, fmt)
        return f"{a:>7} ({float(p.get(key, 'nan')):{fmt}}, {float(l.get(key, 'nan')):{fmt}})"
    print(f"{s:>7} | {cell(t['young_modulus_mpa'], 'young_modulus_MPa', '6.1f'):>24} | "
          f"{cell(t['poisson_ratio'], 'poisson_ratio', '5.3f'):>22} | "
          f"{cell(t['peak_friction_angle_deg'], 'peak_friction_angle_deg', '6.2f'):>24} | "
          f"{cell(t['dilatancy_angle_deg'], 'dilatancy_angle_deg', '6.2f'):>24}")
print(f"envelope through the origin: {env['friction_angle_deg']:.2f} deg (paper 35.7, lab 36.5)")
PY
}

mkdir -p "$out"
case "${READING:-paper}" in
  both) run_series paper "$out/paper"; run_series full "$out/full" ;;
  *) run_series "${READING:-paper}" "$out/${READING:-paper}" ;;
esac
