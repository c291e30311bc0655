#!/usr/bin/env bash
# The S-175's seakeeping with the hull wall-sided above the waterline
# (hull.offsets.above_waterline: wall_sided; docs/geometry.md, docs/validation.md sec. 5.7),
# beside the hull as the offsets give it:
#   1. the RAO peaks on the four graded levels of sec. 5.7
#      (validation/seakeeping/cases/s175_grid_{coarse,medium,fine,finer}.yaml with the key
#      added), put through s175_grid_convergence.py --wall-sided, which writes
#      validation/results/seakeeping/s175_wall_sided_grid_convergence.csv and its figure;
#      then the full variant's peaks on the level between fine and finer
#      (s175_grid_between.yaml);
#   2. the long-wave point of sec. 5.4 (omega sqrt(L/g) 1.0, full and classical) on the
#      coarse, medium and fine levels, in both forms; printed as a table;
#   3. examples/s175.yaml in both forms, head seas, with the paper's differences that
#      s175_variants.py prints (its files are not rewritten).
# Each run takes a temporary copy of its case file (next to it, for its relative paths).
# Needs ./build/seakeep (`bash scripts/test.sh` builds it). Running time: about 12 min,
# most of it the finer level (9 min).
#
# Usage: validation/seakeeping/s175_wall_sided.sh
set -euo pipefail
cd "$(dirname "$0")/../.."

source scripts/script-checks.sh
no_arguments "$@"
need_built_seakeep

runs=build/validation-seakeeping/wall_sided
mkdir -p "$runs"
copies=()
trap 'rm -f "${copies[@]}"' EXIT

# Writes $copy, a copy of $1 next to it with the hull in form $2 (offsets or wall_sided)
# and, if $3 is given, head seas at the frequencies $3 (a YAML list of omega sqrt(L/g)).
case_copy() {
  local source=$1 form=$2 omegas=${3:-}
  copy=$(mktemp "$(dirname "$source")/.wall_sided.XXXXXX.yaml")
  copies+=("$copy")
  /usr/bin/python3 - "$source" "$form" "$omegas" "$copy" <<'EOF'
import re
import sys

source, form, omegas, copy = sys.argv[1:]
text = open(source).read()
text, n_hull = re.subn(r"^(  offsets:\n    file: [^\n]*)$", r"\1\n    above_waterline: " + form, text, flags=re.M)
n_waves = 1
if omegas:
    text, n_waves = re.subn(r"^  omega_nd: (\{[^}]*\}|\[[^\]]*\])$", "  omega_nd: " + omegas, text, flags=re.M)
    text = re.sub(r"^  headings_deg: \[[^\]]*\]$", "  headings_deg: [180]", text, flags=re.M)
if n_hull != 1 or n_waves != 1:
    sys.exit(f"{source}: expected one 'offsets: file:' and one 'omega_nd:', found {n_hull} and {n_waves}")
open(copy, "w").write(text)
EOF
}

run() {  # case file, output folder
  echo "$2 ..." >&2
  if ! ./build/seakeep run "$1" -o "$2" 2>"$2.log" >/dev/null; then
    cat "$2.log" >&2
    echo "$0: the run of $1 ($2) failed" >&2
    exit 1
  fi
}

# 1. RAO peaks on the graded levels.
for level in coarse medium fine finer; do
  case_copy "validation/seakeeping/cases/s175_grid_$level.yaml" wall_sided
  run "$copy" "$runs/grid_$level"
done
/usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --wall-sided \
  "$runs/grid_coarse" "$runs/grid_medium" "$runs/grid_fine" "$runs/grid_finer"

# 1b. The level between fine and finer (full variant), which showed the hull as given to
# swing between the two finest levels.
case_copy validation/seakeeping/cases/s175_grid_between.yaml wall_sided
run "$copy" "$runs/grid_between"
/usr/bin/python3 - "$runs/grid_between" <<'EOF'
import os
import sys

sys.path.insert(0, os.path.join("validation", "seakeeping"))
from s175_grid_convergence import peak, read_curves

curves = read_curves(sys.argv[1])
for mode in ("heave", "pitch"):
    w, a, sample = peak(curves["full"][mode])
    print(f"level between fine and finer, wall-sided, full {mode}: peak {a:.3f} at omega_nd {w:.3f} "
          f"(largest sample {sample:.3f})")
EOF

# 2. The long-wave point.
for level in coarse medium fine; do
  for form in offsets wall_sided; do
    case_copy "validation/seakeeping/cases/s175_grid_$level.yaml" $form "[1.0]"
    run "$copy" "$runs/long_${level}_$form"
  done
done
/usr/bin/python3 - "$runs" <<'EOF'
import csv
import os
import sys

runs = sys.argv[1]
print("\nS-175, head seas, omega sqrt(L/g) 1.0: pitch/(kA), heave/A, surge/A")
print("| level | full, as given | full, wall-sided | classical, as given | classical, wall-sided |")
print("|---|---|---|---|---|")
for level in ("coarse", "medium", "fine"):
    cells = {}
    for form in ("offsets", "wall_sided"):
        with open(os.path.join(runs, f"long_{level}_{form}", "raos.csv")) as f:
            for r in csv.DictReader(line for line in f if not line.startswith("#")):
                cells[(r["variant"], form, r["mode"])] = float(r["amplitude_nd"])
    row = [", ".join(f"{cells[(v, form, m)]:.3f}" for m in ("pitch", "heave", "surge"))
           for v in ("full", "classical") for form in ("offsets", "wall_sided")]
    print(f"| {level} | " + " | ".join(row) + " |")
EOF

# 3. The example's variants.
for form in offsets wall_sided; do
  case_copy examples/s175.yaml $form
  run "$copy" "$runs/example_$form"
  echo -e "\nexamples/s175.yaml, hull.offsets.above_waterline: $form"
  /usr/bin/python3 validation/seakeeping/s175_variants.py --print-only "$runs/example_$form"
done
