#!/usr/bin/env bash
# The calibrated presets reproduce their documented verification tables (docs/calibration.md,
# "Presets"): `triax series` of each at 100/200/300 kPa, every E, nu, phi, psi within 2 % of
# the table. Outside ctest (about 5 minutes a preset on 2 cores): bash tests/presets_reproduce.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
triax="${TRIAX:-$root/build/bin/triax}"
work="${1:-$root/out/presets_reproduce}"
mkdir -p "$work"
declare -A table=(
  [labenne_calibrated]="100:49.53:0.376:36.31:11.87 200:89.22:0.278:35.85:11.41 300:101.22:0.235:35.52:11.18"
  [labenne_hertz_calibrated]="100:50.1:0.354:36.35:11.40 200:91.4:0.289:36.23:11.49 300:125.1:0.254:36.28:11.59"
)
status=0
for p in labenne_calibrated labenne_hertz_calibrated; do
  "$triax" series --config "$root/assets/configs/$p.toml" --pressures 100,200,300 \
    --out "$work/$p" -q >/dev/null
  python3 - "$work/$p/envelope.json" "$p" "${table[$p]}" <<'PY' || status=1
import json, sys
tests = {round(t["sigma3_kpa"]): t for t in json.load(open(sys.argv[1]))["tests"]}
ok = True
for row in sys.argv[3].split():
    p, *doc = row.split(":")
    t = tests[int(p)]
    got = [t["young_modulus_mpa"], t["poisson_ratio"], t["peak_friction_angle_deg"],
           t["dilatancy_angle_deg"]]
    for name, g, d in zip(("E", "nu", "phi", "psi"), got, map(float, doc)):
        rel = abs(g / d - 1)
        flag = "ok" if rel <= 0.02 else "OFF"
        ok &= rel <= 0.02
        print(f"{sys.argv[2]} {p} kPa {name}: {g:.4g} (documented {d:g}, {100 * rel:.2f} %) {flag}")
sys.exit(0 if ok else 1)
PY
done
[ $status -eq 0 ] && echo "presets reproduce their documented tables within 2 %" || echo "FAIL"
exit $status
