#!/usr/bin/python3
"""The S-175 at Fn 0.275 in head seas: the paper's four variants side by side.

Usage: /usr/bin/python3 validation/seakeeping/s175_variants.py [--print-only] RESULTS_DIR
  RESULTS_DIR holds raos.csv of `./build/seakeep run examples/s175.yaml -o RESULTS_DIR`
  (or of a copy of it); --print-only prints and writes nothing.
Prints the table of docs/validation.md sec. 5.6 (heave/A, pitch/(kA), surge/A per variant),
the differences the paper discusses (method.md sec. 6), and the largest sway, roll and yaw
at 150 deg; writes validation/results/seakeeping/s175_variants.csv and, with matplotlib,
docs/figures/seakeeping_s175_variants.png.
"""
import csv
import os
import sys
from collections import defaultdict

VARIANTS = ["full", "classical", "fixed_attitude", "no_surge_correction"]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def read_raos(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    table = defaultdict(dict)  # (heading, omega_nd, mode) -> variant -> amplitude_nd
    for r in rows:
        key = (float(r["heading_deg"]), round(float(r["omega_nd"]), 6), r["mode"])
        table[key][r["variant"]] = float(r["amplitude_nd"])
    return table


def main():
    arguments = sys.argv[1:]
    print_only = arguments[:1] == ["--print-only"]
    if print_only:
        arguments = arguments[1:]
    if len(arguments) != 1:
        sys.exit(__doc__)
    folder = arguments[0]
    table = read_raos(os.path.join(folder, "raos.csv"))
    omegas = sorted({k[1] for k in table if k[0] == 180})
    out_rows = []
    print("omega_nd  mode   " + " ".join(f"{v:>20s}" for v in VARIANTS))
    for w in omegas:
        for mode in ("heave", "pitch", "surge"):
            values = table.get((180.0, w, mode), {})
            print(f"{w:8.3f}  {mode:5s}  " + " ".join(f"{values.get(v, float('nan')):20.3f}" for v in VARIANTS))
            out_rows.append([w, mode] + [values.get(v, "") for v in VARIANTS])

    def ratio(mode, a, b):
        best = None
        for w in omegas:
            v = table.get((180.0, w, mode), {})
            # Where the motion matters (short waves give tiny amplitudes, large ratios).
            if a in v and b in v and v[b] >= 0.3:
                r = 100 * (v[a] / v[b] - 1)
                if best is None or abs(r) > abs(best[1]):
                    best = (w, r)
        return best

    for mode in ("heave", "pitch"):
        for other in ("classical", "fixed_attitude"):
            b = ratio(mode, other, "full")
            if b:
                print(f"largest {mode} difference {other} vs full (where full >= 0.3): {b[1]:+.1f} % at omega_nd {b[0]:.3f}")
    longest = omegas[0] if omegas else None
    if longest is not None:
        v = table.get((180.0, longest, "surge"), {})
        if "full" in v and "no_surge_correction" in v:
            print(f"surge at the longest wave (omega_nd {longest:.3f}): full {v['full']:.3f}, without the "
                  f"correction {v['no_surge_correction']:.3f} ({100 * (v['full'] / v['no_surge_correction'] - 1):+.1f} %)")
    for mode in ("sway", "roll", "yaw"):
        values = [(k[1], d["full"]) for k, d in table.items() if k[0] == 150 and k[2] == mode and "full" in d]
        if values:
            w, a = max(values, key=lambda x: x[1])
            print(f"150 deg, full: largest {mode} {a:.3f} at omega_nd {w:.3f}")

    if print_only:
        return
    results = os.path.join(ROOT, "validation", "results", "seakeeping")
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(results, "s175_variants.csv"), "w", newline="") as f:
        f.write("# S-175, Fn 0.275, head seas: amplitude_nd per variant (heave/A, pitch/(kA), surge/A)\n")
        f.write(f"# written by validation/seakeeping/s175_variants.py from {folder}/raos.csv\n")
        w = csv.writer(f)
        w.writerow(["omega_nd", "mode"] + VARIANTS)
        w.writerows(out_rows)
    print("wrote", os.path.join(results, "s175_variants.csv"))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no figure")
        return
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    labels = {"heave": "heave / A", "pitch": "pitch / (kA)", "surge": "surge / A"}
    for ax, mode in zip(axes, ("heave", "pitch", "surge")):
        for v, style in zip(VARIANTS, ("-", "--", "-.", ":")):
            pts = [(w, table[(180.0, w, mode)][v]) for w in omegas if v in table.get((180.0, w, mode), {})]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker="o", ms=3, label=v)
        ax.set_xlabel("omega sqrt(Lpp/g)  (wave frequency, -)")
        ax.set_ylabel(labels[mode] + "  (-)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("S-175, Fn 0.275, head seas (180 deg): motions at the centre of gravity, the paper's variants")
    fig.tight_layout()
    png = os.path.join(ROOT, "docs", "figures", "seakeeping_s175_variants.png")
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
