#!/usr/bin/env bash
# Seakeeping validation on Journée's (1992) Wigley III model in head waves: builds seakeep
# (Release, in ./build), runs `seakeep run` on examples/wigley3_journee.yaml at Fn 0.3 and
# at Fn 0.2 (a temporary copy of the case file with the speed changed), then compares with
# the experiments and PDStrip (validation/seakeeping/compare_wigley3.py):
#   - heave RAO (Fn 0.2, 0.3), A33 and B33 (Fn 0.3), restrained heave force and pitch
#     moment (Fn 0.3), pitch damping B55 (Fn 0.2, 0.3);
#   - the runs' outputs into build/validation-seakeeping/wigley3_journee_fn0{20,30}/,
#     tables into validation/results/seakeeping/wigley3_*.csv, figures into
#     docs/figures/seakeeping_wigley3_*.png (matplotlib from Debian's /usr/bin/python3).
# Then the zero-frequency limit of the full variant against the steady solver's derivative
# on three grids of the Wigley III and four of the S-175 (validation/seakeeping/stiffness_validation.cpp,
# docs/validation.md sec. 5.3b): its table printed, validation/results/seakeeping/quasi_steady_stiffness.csv.
# Running time: about 10.5 min once built (Fn 0.3 run 21 s, Fn 0.2 run 38 s, the zero-frequency
# limit about 9 min).
#
# Usage: scripts/validate-seakeeping.sh
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ $# -gt 0 ]]; then
  echo "usage: $0" >&2
  exit 2
fi

case_file=examples/wigley3_journee.yaml
runs=build/validation-seakeeping

# The comparison needs Debian's numpy, the figures its matplotlib (the python3 first on
# PATH may be another one).
if ! /usr/bin/python3 -c 'import numpy, matplotlib' 2>/dev/null; then
  apt-get update -qq && apt-get install -y -qq python3-numpy python3-matplotlib
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target seakeep_cli   # the program ./build/seakeep

# The Fn 0.2 case: the same file with the speed (and the title) changed, next to the
# original, because its paths (outputs.plot_references) are relative to its folder.
fn020=$(mktemp "examples/.wigley3_journee_fn020.XXXXXX.yaml")
trap 'rm -f "$fn020"' EXIT
# At Fn 0.2 the Kelvin wave of this 3 m model is 0.75 m: the default 15 cells per
# wavelength would give about 4000 free-surface points, beyond the dense solver's budget
# here; 10 cells (1800 points) still resolve the incident waves (lambda/L >= 0.8) with 30+.
sed -e 's/^\(  froude: \)0\.3\([^0-9]\|$\)/\10.2\2/' -e 's/^\(name: .*\)Fn 0\.3/\1Fn 0.2/' \
  -e 's/^  attitude: free$/  attitude: free\n  free_surface:\n    points_per_wavelength: 10/' "$case_file" >"$fn020"
if ! grep -q '^    points_per_wavelength: 10$' "$fn020"; then
  echo "$0: could not set the Fn 0.2 grid in a copy of $case_file (is 'steady: attitude: free' still there?)" >&2
  exit 1
fi
if [[ $(grep -c '^  froude: 0\.2\([^0-9]\|$\)' "$fn020") -ne 1 ]]; then
  echo "$0: could not set 'froude: 0.2' in a copy of $case_file (is its speed still 'froude: 0.3'?)" >&2
  exit 1
fi

mkdir -p "$runs"
./build/seakeep run "$case_file" -o "$runs/wigley3_journee_fn030"
./build/seakeep run "$fn020" -o "$runs/wigley3_journee_fn020"

/usr/bin/python3 validation/seakeeping/compare_wigley3.py \
  "$runs/wigley3_journee_fn020" "$runs/wigley3_journee_fn030"

cmake --build build -j"$(nproc)" --target stiffness_validation
./build/validation/stiffness_validation validation/results/seakeeping
