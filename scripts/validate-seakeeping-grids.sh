#!/usr/bin/env bash
# Grid convergence of the S-175's heave and pitch RAO peaks (Fn 0.275, head seas, variants
# full and classical): builds seakeep (Release, in ./build), runs the three levels of
# validation/seakeeping/cases/s175_grid_{coarse,medium,fine,finer}.yaml (hull and free-surface
# spacing refined together by about sqrt(2); 19 frequencies 0.05 apart across the peaks),
# then validation/seakeeping/s175_grid_convergence.py prints the peaks and their changes and
# writes validation/results/seakeeping/s175_grid_convergence.csv and
# docs/figures/seakeeping_s175_grid_convergence.png (docs/validation.md sec. 5.7).
# Then the medium, fine and finer levels again with square unsteady cells out to 0.3 Lpp
# (validation/seakeeping/cases/s175_band_*.yaml; the steady flow and its grid unchanged; 10
# frequencies across the peaks), into validation/results/seakeeping/s175_band_convergence.csv
# and docs/figures/seakeeping_s175_band_convergence.png. Then the same three with the unsteady
# sources 2 spacings high (s175_band_h2_*.yaml) into s175_band_h2_convergence.csv and
# docs/figures/seakeeping_s175_band_h2_convergence.png.
# Running time: about 30 min once built: 11 min for the graded grids (coarse and medium
# seconds, fine 1 min, finer 9 min), and 9 min for each square-band study (finer 7-8 min).
#
# Usage: scripts/validate-seakeeping-grids.sh
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ $# -gt 0 ]]; then
  echo "usage: $0" >&2
  exit 2
fi

if ! /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  apt-get update -qq && apt-get install -y -qq python3-matplotlib
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target seakeep_cli   # the program ./build/seakeep

runs=build/validation-seakeeping
mkdir -p "$runs"
for level in coarse medium fine finer; do
  ./build/seakeep run "validation/seakeeping/cases/s175_grid_$level.yaml" -o "$runs/s175_grid_$level"
done
/usr/bin/python3 validation/seakeeping/s175_grid_convergence.py \
  "$runs/s175_grid_coarse" "$runs/s175_grid_medium" "$runs/s175_grid_fine" "$runs/s175_grid_finer"
for level in medium fine finer; do
  ./build/seakeep run "validation/seakeeping/cases/s175_band_$level.yaml" -o "$runs/s175_band_$level"
done
/usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --band \
  "$runs/s175_band_medium" "$runs/s175_band_fine" "$runs/s175_band_finer"
for level in medium fine finer; do
  ./build/seakeep run "validation/seakeeping/cases/s175_band_h2_$level.yaml" -o "$runs/s175_band_h2_$level"
done
/usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --band-h2 \
  "$runs/s175_band_h2_medium" "$runs/s175_band_h2_fine" "$runs/s175_band_h2_finer"
