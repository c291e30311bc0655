#!/usr/bin/env bash
# One-at-a-time sensitivity runs behind docs/validation.md sec. 5.5 and 5.7: copies of the
# validation cases with one key changed, each run and its figure printed.
#   - Journee's Wigley III, Fn 0.3: heave RAO at lambda/L 1.25 and 1.384, and the mean error
#     of the restrained heave force, on the case's grid, with 21 cells per Kelvin
#     wavelength, and with 60 x 18 hull panels; the restrained
#     model's heave force and pitch moment of the fixed_attitude variant (sinkage and trim
#     held at rest) beside the full variant's;
#   - S-175, full variant, from the medium grid level (validation/seakeeping/cases/): the
#     largest pitch RAO sample with the fine level's hull panels, with its free surface,
#     and B55 with 1.5 and 2 Lpp of free surface behind the stern; the largest heave and
#     pitch samples (omega sqrt(L/g) 2.0-2.4) of the classical and full variants against the
#     free-surface spacing alone (10.6-21 cells per Kelvin wavelength, the medium hull),
#     with the default graded cells and with square cells across the whole width.
# Running time: about 15 min once built. Copies go next to their originals (their paths are
# relative to their folder) and are removed at the end.
#
# Usage: scripts/validate-seakeeping-sensitivity.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -gt 0 ]]; then
  echo "usage: $0" >&2
  exit 2
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target seakeep_cli >/dev/null
runs=build/validation-seakeeping/sensitivity
mkdir -p "$runs"
copies=()
trap 'rm -f "${copies[@]}"' EXIT

# Runs a copy of $1 with the sed script $2, named $3, run into $runs/$3.
run_copy() {
  local source=$1 edit=$2 name=$3
  local copy
  copy=$(mktemp "$(dirname "$source")/.${name}.XXXXXX.yaml")
  copies+=("$copy")
  sed -e "$edit" "$source" >"$copy"
  if cmp -s "$source" "$copy"; then
    echo "$0: the edit for $name changed nothing in $source" >&2
    exit 1
  fi
  ./build/seakeep run "$copy" -o "$runs/$name" >/dev/null 2>"$runs/$name.log"
}

# The amplitude_nd of `variant,mode` rows of raos.csv at the lambda/L values given.
heave_at() {
  awk -F, -v want="$2" 'BEGIN { n = split(want, w, " ") }
    $1 == "full" && $8 == "heave" { for (i = 1; i <= n; ++i) if ($6 + 0 == w[i] + 0) printf "lambda/L %s: %.3f  ", $6, $9 }
    END { print "" }' "$1/raos.csv"
}
largest_pitch() {
  awk -F, '$1 == "full" && $8 == "pitch" && $9 > best { best = $9; at = $5 } END { printf "largest pitch/(kA) sample %.3f at omega_nd %s\n", best, at }' "$1/raos.csv"
}

wigley=examples/wigley3_journee.yaml
only_full='s/^  variants: \[full, classical\]$/  variants: [full]/'
run_copy "$wigley" "$only_full" wigley3_case_grid
run_copy "$wigley" "$only_full; s/^  attitude: free$/  attitude: free\n  free_surface:\n    points_per_wavelength: 21\n    cells_along_hull: 42/" wigley3_fs21
run_copy "$wigley" "$only_full; s/^    length: 40$/    length: 60/; s/^    girth: 12$/    girth: 18/" wigley3_hull60x18
for name in wigley3_case_grid wigley3_fs21 wigley3_hull60x18; do
  echo "Wigley III Fn 0.3, $name: heave/A $(heave_at "$runs/$name" "1.25 1.384")"
  # The restrained heave force's mean |error| on the same grids: is its miss the grid's?
  /usr/bin/python3 validation/seakeeping/compare_wigley3.py "$runs/$name" --tables "$runs/${name}_tables" --no-plots |
    awk '/^Summary/ { s = 1 } s && $1 == "heave_force" { print "  mean |error| (%), ours and PDStrip: " $0 }'
done

run_copy "$wigley" 's/^  variants: \[full, classical\]$/  variants: [full, fixed_attitude]/' wigley3_fixed_attitude
echo "Wigley III Fn 0.3, restrained model, mean |error| against the experiment (%):"
/usr/bin/python3 validation/seakeeping/compare_wigley3.py "$runs/wigley3_fixed_attitude" \
  --tables "$runs/wigley3_fixed_attitude_tables" --no-plots |
  awk '/^Summary/ { s = 1 } s && ($1 == "heave_force" || $1 == "pitch_moment") { print "  " $0 }'
medium=validation/seakeeping/cases/s175_grid_medium.yaml
run_copy "$medium" "$only_full" s175_medium
run_copy "$medium" "$only_full; s/length: 35/length: 49/; s/girth: 18/girth: 25/" s175_medium_hull_of_fine
run_copy "$medium" "$only_full; s/points_per_wavelength: 15/points_per_wavelength: 21/; s/cells_along_hull: 30/cells_along_hull: 42/" s175_medium_surface_of_fine
for name in s175_medium s175_medium_hull_of_fine s175_medium_surface_of_fine; do
  echo "S-175 $name: $(largest_pitch "$runs/$name")"
done
for behind in 1.5 2.0; do
  run_copy "$medium" "$only_full; s/^    cells_along_hull: 30$/    cells_along_hull: 30\n    behind_lengths: $behind/" "s175_medium_behind_$behind"
done
/usr/bin/python3 - "$runs" <<'PY'
import csv, sys
def b55(name):
    with open(f"{sys.argv[1]}/{name}/coefficients.csv") as f:
        rows = csv.DictReader(l for l in f if not l.startswith("#"))
        return [float(r["damping"]) for r in rows if r["variant"] == "full" and r["radiating_mode"] == "pitch" and r["influenced_mode"] == "pitch"]
base = b55("s175_medium")
for behind in ("1.5", "2.0"):
    other = b55(f"s175_medium_behind_{behind}")
    print(f"S-175 medium, {behind} Lpp behind against 1 Lpp: largest B55 change "
          f"{100 * max(abs(b / a - 1) for a, b in zip(base, other)):.2f} %")
PY

# The RAO peaks against the free-surface spacing alone (hull 35 x 18 kept), omega sqrt(L/g)
# 2.0-2.4: does the peak move smoothly with the cells per Kelvin wavelength?
largest() {
  awk -F, -v mode="$2" '$8 == mode && $9 > best { best = $9 } END { printf "%.3f", best }' "$1/raos.csv"
}
narrow='s/^  omega_nd: {from: 1.8, to: 2.7, step: 0.05}$/  omega_nd: {from: 2.0, to: 2.4, step: 0.05}/; s/^    cells_along_hull: 30$/    cells_along_hull: 2/'
# Then the same with square cells across the whole width (transverse_growth 1), with half
# the default grading (1.04, classical only) and with square cells out to 0.3 Lpp only
# (square_band_lengths, classical only).
square='s/^    cells_along_hull: 2$/    cells_along_hull: 2\n    transverse_growth: 1.0/'
half='s/^    cells_along_hull: 2$/    cells_along_hull: 2\n    transverse_growth: 1.04/'
band='s/^    cells_along_hull: 2$/    cells_along_hull: 2\n    square_band_lengths: 0.3/'
for cells in graded square half-graded square-band; do
  for variant in classical full; do
    for ppw in 10.6 12 13 14 15 16 17 18 19 21; do
      [[ $variant == full && ! " 12 14 15 17 19 " == *" $ppw "* ]] && continue
      [[ $cells != graded && $variant == classical && ! " 13 15 17 19 21 " == *" $ppw "* ]] && continue
      [[ ( $cells == half-graded || $cells == square-band ) && $variant == full ]] && continue
      edit="s/^  variants: \[full, classical\]$/  variants: [$variant]/; $narrow; s/^    points_per_wavelength: 15$/    points_per_wavelength: $ppw/"
      [[ $cells == square ]] && edit="$edit; $square"
      [[ $cells == half-graded ]] && edit="$edit; $half"
      [[ $cells == square-band ]] && edit="$edit; $band"
      name="s175_medium_${variant}_${cells}_ppw$ppw"
      run_copy "$medium" "$edit" "$name"
      echo "S-175 medium hull, $variant, $cells cells, $ppw per Kelvin wavelength: largest heave/A $(largest "$runs/$name" heave), pitch/(kA) $(largest "$runs/$name" pitch)"
    done
  done
done
