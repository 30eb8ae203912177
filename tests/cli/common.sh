# Shared by the CLI tests: $1 triax binary, $2 source dir, $3 scratch dir.
set -euo pipefail
triax="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# A tiny sample: 300 spheres of the paper's sizes at n = 0.40, sheared to 3 %.
tiny=(--config "$src/assets/configs/quick.toml" --set sample.count=300
      --set "sample.size_m=[0.616,1.232,0.616]" --set sample.porosity=0.45
      --set test.axial_strain_max=0.03
      --set test.snapshot_interval=0.01 -j 1)
