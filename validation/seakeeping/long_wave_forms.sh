#!/usr/bin/env bash
# Long head waves against the limit of a ship that moves with the water (docs/validation.md
# sec. 5.4): heave/A and pitch/(kA) tend to 1 and surge/A to (omega/omega_e)^2 times the
# length factor of the wave force as lambda/L grows. The full variant in each of the three
# forms of seakeeping.radiation_steady_flow (moved_translations, the default; hull_hessian;
# moved_all_modes) beside the classical variant, down to the longest waves the radiation
# condition allows (tau just above 0.25):
#   - S-175, Fn 0.275: validation/seakeeping/cases/s175_surge_correction.yaml at
#     omega sqrt(L/g) 0.8, 0.9, 1.0 (lambda/L 9.8-6.3, tau 0.27-0.35);
#   - Journee's Wigley III, Fn 0.3: examples/wigley3_journee.yaml at 0.75, 0.8, 0.9, 1.0
#     (lambda/L 11.2-6.3, tau 0.28-0.39).
# Each run takes a temporary copy of the case file (next to it, for its relative paths) with
# the variants, the form and the frequencies changed. Prints the table and writes
# validation/results/seakeeping/long_wave_forms.csv. Needs ./build/seakeep
# (`bash scripts/test.sh` builds it). Running time: about 2 min.
#
# Usage: validation/seakeeping/long_wave_forms.sh
set -euo pipefail
cd "$(dirname "$0")/../.."

source scripts/script-checks.sh
no_arguments "$@"
need_built_seakeep

runs=$(mktemp -d)
copies=()
trap 'rm -rf "$runs"; rm -f "${copies[@]}"' EXIT

# Writes $4, a copy of $1 with the variants [full, classical], the form $2 and the
# frequencies $3 (a YAML list of omega sqrt(L/g)).
case_copy() {
  local source=$1 form=$2 omegas=$3 copy=$4
  /usr/bin/python3 - "$source" "$form" "$omegas" "$copy" <<'EOF'
import re
import sys

source, form, omegas, copy = sys.argv[1:]
text = open(source).read()
text, n_variants = re.subn(r"^  variants: \[[^\]]*\]$", "  variants: [full, classical]\n  radiation_steady_flow: " + form,
                           text, flags=re.M)
# The waves' frequency list: the one `omega_nd:` or `lambda_over_L:` entry (one line or a
# bracketed list over several lines).
text, n_waves = re.subn(r"^  (omega_nd|lambda_over_L): (\{[^}]*\}|\[[^\]]*\])$", "  omega_nd: " + omegas, text,
                        flags=re.M | re.S)
if n_variants != 1 or n_waves != 1:
    sys.exit(f"{source}: expected one 'variants:' and one wave list under 'waves:', found {n_variants} and {n_waves}")
open(copy, "w").write(text)
EOF
}

for hull in s175 wigley3; do
  if [[ $hull == s175 ]]; then
    source=validation/seakeeping/cases/s175_surge_correction.yaml omegas="[0.8, 0.9, 1.0]"
  else
    source=examples/wigley3_journee.yaml omegas="[0.75, 0.8, 0.9, 1.0]"
  fi
  for form in moved_translations hull_hessian moved_all_modes; do
    # Next to the original, for its relative paths; removed on exit.
    copy=$(mktemp "$(dirname "$source")/.long_waves.XXXXXX.yaml")
    copies+=("$copy")
    case_copy "$source" "$form" "$omegas" "$copy"
    echo "$hull, $form ..." >&2
    if ! ./build/seakeep run "$copy" -o "$runs/${hull}_$form" 2>"$runs/${hull}_$form.log" >/dev/null; then
      cat "$runs/${hull}_$form.log" >&2
      echo "$0: the $form run of $source failed" >&2
      exit 1
    fi
  done
done

/usr/bin/python3 - "$runs" <<'EOF'
import csv
import os
import sys

runs = sys.argv[1]
forms = ["moved_translations", "hull_hessian", "moved_all_modes"]
names = {"s175": "S-175, Fn 0.275", "wigley3": "Wigley III, Fn 0.3"}
modes = ["surge", "heave", "pitch"]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return rows


lines = ["# Long head waves: the full variant in the three forms of seakeeping.radiation_steady_flow beside the",
         "# classical variant (docs/validation.md sec. 5.4), written by validation/seakeeping/long_wave_forms.sh;",
         "# amplitude_nd: surge/A, heave/A, pitch/(kA) at the centre of gravity.",
         "hull,omega_nd,lambda_over_L,tau,variant,mode,amplitude_nd"]
table = {}
for hull in names:
    for form in forms:
        for r in read(os.path.join(runs, f"{hull}_{form}", "raos.csv")):
            if r["mode"] not in modes:
                continue
            variant = f"full ({form})" if r["variant"] == "full" else "classical"
            key = (hull, float(r["omega_nd"]))
            table.setdefault(key, {"lambda": float(r["lambda_over_L"]), "tau": float(r["tau"])})
            table[key][(variant, r["mode"])] = float(r["amplitude_nd"])
columns = [f"full ({f})" for f in forms] + ["classical"]
print("| hull | omega sqrt(L/g) | lambda/L | tau | " + " | ".join(f"{c}: surge, heave, pitch" for c in columns) + " |")
print("|---|---|---|---|" + "---|" * len(columns))
for (hull, omega), row in sorted(table.items(), key=lambda kv: (kv[0][0], kv[0][1])):
    cells = []
    for c in columns:
        cells.append(", ".join(f"{row[(c, m)]:.3f}" for m in modes))
        for m in modes:
            lines.append(f"{hull},{omega:g},{row['lambda']:.4g},{row['tau']:.4g},{c},{m},{row[(c, m)]:.6g}")
    print(f"| {names[hull]} | {omega:g} | {row['lambda']:.1f} | {row['tau']:.3f} | " + " | ".join(cells) + " |")
out = "validation/results/seakeeping/long_wave_forms.csv"
with open(out + ".tmp", "w") as f:
    f.write("\n".join(lines) + "\n")
os.replace(out + ".tmp", out)
print(f"wrote {out}", file=sys.stderr)
EOF
