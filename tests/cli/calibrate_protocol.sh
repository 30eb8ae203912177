# What the search optimises is what the verification reports: one preparation protocol.
# kn and mu free from a base kn of 9.6e8 on 400 generated spheres: the search's samples are
# grown with the base material, and growth depends on kn (its time step), so a sample grown
# with the calibrated kn is another packing (before: E 25 %, phi 0.9 deg, psi 5.5 deg away
# on this sample). The verification now runs on the search's own full-level packing, which
# calibrated.toml names (relative to itself): its numbers are the search's best's, exactly,
# and `triax series` of calibrated.toml, run from another folder, gives them too. The
# sensitivity runs then say what E and phi identify (report.json, stdout, the figure).
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
g=(--config "$src/assets/configs/quick.toml" --set sample.count=400 --set "sample.size_m=[0.6777,1.3554,0.6777]"
   --set sample.porosity=0.42 --set test.snapshot_interval=0 --set test.axial_strain_max=0.03 -j 1)
printf 'sigma3_kPa,young_modulus_MPa,peak_friction_angle_deg\n100,47.5,41.5\n' >"$work/target.csv"
"$triax" calibrate "${g[@]}" --target "$work/target.csv" --out "$work/cal" --free kn,mu \
  --refine-evaluations 2 2>"$work/err.txt" >"$work/out.txt" \
  || fail "calibrate exit $?: $(tail -5 "$work/err.txt")"
grep -q '^packing_file = "samples/full.txt"' "$work/cal/calibrated.toml" \
  || fail "calibrated.toml does not name the search's sample: $(grep packing_file "$work/cal/calibrated.toml")"
grep -q "^# .*its generation keys: count = 400, porosity = 0.42, seed = 1" "$work/cal/calibrated.toml" \
  || fail "calibrated.toml lacks the generation keys' comment"
t=$(realpath "$triax")
(cd "$work" && mkdir -p elsewhere && cd elsewhere && "$t" series --config ../cal/calibrated.toml \
  --pressures 100 -q -j 1 --out ../series >/dev/null) || fail "series of calibrated.toml from another folder"
$py - "$work/cal/report.json" "$work/series/envelope.json" <<'PY' || fail "the verification differs from the search"
import json, sys
r = json.load(open(sys.argv[1]))
kn = r["free"][0]["calibrated"]
assert abs(kn / 9.6e8 - 1) > 0.1, f"kn {kn} stayed at the base's: the test tells nothing"
d = r["verification_vs_search"]
print("verification - search:", d["worst_abs"], "; protocol:", r["sample_protocol"][:60], "...")
assert d["per_target"] and set(d["worst_abs"]) >= {"delta_E_rel", "delta_phi_deg", "delta_psi_deg"}, d
for k, v in d["worst_abs"].items():
    assert v == 0, (k, v)
v = r["verification"]["per_target"][0]
s = json.load(open(sys.argv[2]))["tests"][0]
for a, b in (("young_modulus_MPa", "young_modulus_mpa"), ("peak_friction_angle_deg", "peak_friction_angle_deg"),
             ("dilatancy_angle_deg", "dilatancy_angle_deg")):
    assert s[b] == v[a], (a, s[b], v[a])
PY
# What the targets identify: report.json, the printed summary and its figure.
grep -q "^identifiability (linearised at the result" "$work/out.txt" || fail "no identifiability summary: $(cat "$work/out.txt")"
$py - "$work/cal/report.json" <<'PY' || fail "identifiability: $(cat "$work/cal/report.json")"
import json, sys
i = json.load(open(sys.argv[1]))["identifiability"]
assert i["valid"] and len(i["directions"]) == 2 and i["terms"] == 2, i
assert sorted(i["pinned"] + i["free"]) == ["kn", "mu"], i
for p in i["parameters"]:
    lo, hi = p["alone"]
    assert lo <= p["value"] <= hi, p
PY
"$triax" plot "$work/cal" --what identifiability --out "$work/ident.svg" 2>"$work/plot.err" \
  || fail "triax plot identifiability exit $?: $(cat "$work/plot.err")"
grep -q "singular values of the normalised Jacobian" "$work/ident.svg" || fail "the figure lacks the singular values"
grep -q "direction 2: " "$work/ident.svg" || fail "the figure lacks the second direction's loadings"
echo "cli calibrate protocol: ok"
