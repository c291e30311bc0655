#!/usr/bin/env bash
# Steady-flow validation (docs/validation.md): builds the steady_validation program (Release,
# in ./build), runs it and draws its figures.
#   - the thin-ship limit against Michell's integral (finer grids, thinner hulls, and
#     Michell's sheet alone on the same free-surface grids), Wigley Cw
#     against Fn (linear and nonlinear), the Wigley wave profile at Fn 0.25 against the IHI
#     experiment, grid convergence on the Wigley and the S-175, the Wigley's trim with the
#     hull and the free surface refined one at a time, and the S-175 at the paper's
#     resolution;
#   - CSV files into validation/results/steady/, figures into docs/figures/steady_*.png
#     (matplotlib from Debian's /usr/bin/python3).
# Takes about 29 minutes on a 2-core machine (the thin-ship parts and the Wigley Cw sweep are
# most of it; the parts' times are in validation/results/steady/run_times.csv).
#
# Usage: scripts/validate-steady.sh [--quick]
#   --quick: coarse grids and few cases (about a minute), to try the program out.
#   Its CSVs and figures go to build/validation-steady-quick/ instead, so a quick run never
#   overwrites the results of a full one.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=()
results=validation/results/steady
figures=docs/figures
if [[ "${1:-}" == "--quick" ]]; then
  quick=(--quick)
  results=build/validation-steady-quick
  figures=$results
elif [[ $# -gt 0 ]]; then
  echo "usage: $0 [--quick]" >&2
  exit 2
fi

# The figures need Debian's matplotlib (the python3 first on PATH may be another one).
if ! /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  apt-get update -qq && apt-get install -y -qq python3-matplotlib
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target steady_validation
./build/validation/steady_validation "$results" "${quick[@]}"
/usr/bin/python3 validation/steady/plot_steady.py "$results" "$figures"
