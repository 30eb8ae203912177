#!/usr/bin/env bash
# Which Poisson ratios can the numerical sand reach at all? (not in ctest: ~10-20 minutes on
# 2 cores). A Latin hypercube of SETS parameter sets over the calibration's default bounds
# (linear: kn, alpha, mu, beta, eta; hertz_mindlin: the grains' E and nu, mu, beta, eta;
# and the sample's porosity 0.38..0.46), each tested at 100, 200 and 300 kPa to 1 % axial
# strain (E and nu, as the calibration's elastic levels) on a 2,129-sphere sample grown
# from labenne.toml with that porosity (the calibration's screen sample), through
# `triax sweep --jobs 2`. Prints how nu changes with sigma3 over the whole space and how
# close any set comes to the Labenne table's nu (0.28, 0.27, 0.38), overall and among the
# sets whose E is near the lab's.
#   tests/nu_reachability.sh [linear|hertz_mindlin] [SETS (default 300)] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
law="${1:-linear}"
sets="${2:-300}"
out="${3:-$here/out/nu_reachability_$law}"
triax="$here/build/bin/triax"
[ -x "$triax" ] || { echo "nu_reachability: build first (make build)" >&2; exit 2; }
case "$law" in linear | hertz_mindlin) ;; *) echo "nu_reachability: law linear or hertz_mindlin" >&2; exit 2 ;; esac
mkdir -p "$out"
python3 - "$law" "$sets" "$out/table.csv" <<'PY'
import math, random, sys
law, n, path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
random.seed(12)
cols = []
for _ in range(6):  # one stratified permutation per dimension
    perm = list(range(n)); random.shuffle(perm)
    cols.append([(perm[i] + random.random()) / n for i in range(n)])
logu = lambda u, lo, hi: math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo)))
with open(path, "w") as f:
    if law == "linear":
        f.write("material.kn_pa,material.alpha,")
    else:
        f.write("material.young_pa,material.poisson,")
    f.write("material.mu_deg,material.beta,material.eta,sample.porosity,test.sigma3_kpa\n")
    for i in range(n):
        u = [c[i] for c in cols]
        a = (logu(u[0], 4.8e7, 1.92e10), logu(u[1], 0.005, 1.0)) if law == "linear" else \
            (logu(u[0], 1.4534e9, 1.4534e11), 0.05 + 0.40 * u[1])
        for s in (100, 200, 300):
            f.write(f"{a[0]:.6g},{a[1]:.6g},{5 + 55 * u[2]:.6g},{u[3]:.6g},{3 * u[4]:.6g},"
                    f"{0.38 + 0.08 * u[5]:.5f},{s}\n")
PY
t0=$(date +%s)
# Failed rows (a sample that jams below porosity ~0.383) are part of the answer: exit 1 is fine.
"$triax" sweep --config "$here/assets/configs/labenne.toml" --set material.contact_law="$law" \
  --set sample.count=2129 --set 'sample.size_m=[1.16963,2.33926,1.16963]' \
  --set test.axial_strain_max=0.01 --set test.snapshot_interval=0 -j 1 \
  --table "$out/table.csv" --out "$out/sweep" --jobs 2 --checkpoint-every off -q || [ $? -eq 1 ]
echo "nu_reachability ($law): $sets sets x 3 pressures in $(( $(date +%s) - t0 )) s"
python3 - "$out/sweep/sweep.csv" <<'PY'
import csv, sys
lab_nu = {100: 0.28, 200: 0.27, 300: 0.38}
lab_e = {100: 63.9, 200: 95.6, 300: 120.3}
rows = list(csv.DictReader(open(sys.argv[1])))
sets = []
for i in range(0, len(rows), 3):
    g = rows[i:i + 3]
    if any(r["status"] != "done" or not r["poisson_ratio"] for r in g):
        continue
    nu = {round(float(r["sigma3_kpa"])): float(r["poisson_ratio"]) for r in g}
    e = {round(float(r["sigma3_kpa"])): float(r["young_modulus_mpa"]) for r in g}
    sets.append((nu, e, g[0]))
print(f"{len(sets)} of {len(rows) // 3} sets completed at all three pressures")
def summary(label, sub):
    if not sub:
        print(f"{label}: none"); return
    r32 = max(s[0][300] / s[0][200] for s in sub)
    r31 = max(s[0][300] / s[0][100] for s in sub)
    worst = lambda s: max(abs(s[0][p] / lab_nu[p] - 1) for p in lab_nu)
    best = min(sub, key=worst)
    ok = sum(1 for s in sub if worst(s) <= 0.10)
    print(f"{label}: {len(sub)} sets; largest nu(300)/nu(200) {r32:.3f} (both within 10 % of "
          f"the lab needs >= {0.9 * 0.38 / (1.1 * 0.27):.3f}), largest nu(300)/nu(100) {r31:.3f} "
          f"(lab {0.38 / 0.28:.3f}); within 10 % at every pressure: {ok}; closest: worst "
          f"{100 * worst(best):.1f} % with nu " +
          "/".join(f"{best[0][p]:.3f}" for p in (100, 200, 300)) + " and E " +
          "/".join(f"{best[1][p]:.1f}" for p in (100, 200, 300)) + " MPa")
summary("all sets", sets)
summary("E within 30 % of the lab's at 200 kPa", [s for s in sets if abs(s[1][200] / lab_e[200] - 1) <= 0.3])
summary("E within 10 % of the lab's at 200 kPa", [s for s in sets if abs(s[1][200] / lab_e[200] - 1) <= 0.1])
PY
