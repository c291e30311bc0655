#!/usr/bin/env bash
# Regenerates the validation report: every validation run behind docs/validation.md, its
# figures (docs/figures/), its tables (validation/results/), and the tables of the document
# that are generated from them (validation/report/render_tables.py; the blocks between
# `<!-- begin generated: ... -->` and `<!-- end generated: ... -->`). The prose around them
# is written by hand: read it against the new numbers.
#   1. scripts/validate-steady.sh           steady flow, sec. 4.3-4.8   (about 29 min)
#   2. scripts/validate-seakeeping.sh       Wigley III 5.5, zero freq. 5.3b (about 11 min)
#   3. seakeep run examples/s175.yaml       the paper's variants, 5.6   (about 1 min)
#   4. validation/seakeeping/long_wave_forms.sh  long waves, 5.4        (30 s)
#   5. scripts/validate-seakeeping-grids.sh grid convergence, 5.7       (about 30 min)
#      validation/seakeeping/s175_wall_sided.sh  the same, wall-sided   (about 12 min)
#   6. every unit-test executable, keeping what it prints (validation/report/unit_test_figures.py;
#      the figures sec. 1-5 quote, into validation/results/unit_test_figures.txt)
#   7. render the generated tables and the test printout, then check them against the results.
#
# Usage: scripts/validation-report.sh
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ $# -gt 0 ]]; then
  echo "usage: $0" >&2
  exit 2
fi
bash scripts/install-deps.sh
bash scripts/validate-steady.sh
bash scripts/validate-seakeeping.sh
runs=build/validation-seakeeping
./build/seakeep run examples/s175.yaml -o "$runs/s175_example"
/usr/bin/python3 validation/seakeeping/s175_variants.py "$runs/s175_example"
bash validation/seakeeping/long_wave_forms.sh
bash scripts/validate-seakeeping-grids.sh
bash validation/seakeeping/s175_wall_sided.sh
cmake --build build -j"$(nproc)"   # the test executables
/usr/bin/python3 validation/report/unit_test_figures.py build
/usr/bin/python3 validation/report/render_tables.py
/usr/bin/python3 validation/report/render_tables.py --check
