#!/usr/bin/env bash
# The seakeeping speed check (docs/performance.md): the S-175 example at the paper's
# resolution, one heading (180 deg), 16 frequencies (omega sqrt(L/g) 1.5-4.5 in steps of
# 0.2), all four variants, end to end, timed; then the mean per-frequency split from
# summary.json. Builds seakeep first (Release, ./build). Needs /usr/bin/python3 (no
# packages beyond the standard library).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target seakeep_cli >/dev/null

work=$(mktemp -d "${TMPDIR:-/tmp}/seakeep-timing.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp examples/s175_offsets_seaway.csv "$work/"
sed -e 's/^  headings_deg: \[180, 150\]$/  headings_deg: [180]/' \
    -e 's/^  omega_nd: {from: 1.5, to: 4.5, step: 0.25}$/  omega_nd: {from: 1.5, to: 4.5, step: 0.2}/' \
    examples/s175.yaml >"$work/s175.yaml"
if ! grep -q 'headings_deg: \[180\]$' "$work/s175.yaml" || ! grep -q 'step: 0.2}$' "$work/s175.yaml"; then
  echo "$0: examples/s175.yaml no longer has the waves lines this script edits" >&2
  exit 1
fi

start=$(date +%s.%N)
./build/seakeep run "$work/s175.yaml" -o "$work/out" 2>"$work/log"
end=$(date +%s.%N)
/usr/bin/python3 - "$work/out/summary.json" "$start" "$end" <<'PY'
import json, sys
from collections import defaultdict
j = json.load(open(sys.argv[1]))
print(f"wall time, end to end: {float(sys.argv[3]) - float(sys.argv[2]):.1f} s")
t = j["timings_s"]
print(f"steady {t['steady']:.1f} s, assembly {t['assembly']:.1f} s, frequency solves {t['frequencies']:.1f} s")
for v in j["variants"]:
    print(f"{v['variant']}: {v['hull_panels_half']} hull panels, {v['free_surface_points_half']} free-surface points (half)")
split = defaultdict(list)
for r in j["timings_per_frequency_s"]:
    split[r["variant"]].append(r)
for variant, rows in split.items():
    mean = {k: sum(r[k] for r in rows) / len(rows) for k in ("combine", "factor", "solve", "forces")}
    print(f"{variant}: per frequency " + ", ".join(f"{k} {x:.3f} s" for k, x in mean.items()) + f" ({len(rows)} frequencies)")
PY
