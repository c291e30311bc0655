#!/usr/bin/python3
"""Grid convergence of the S-175's heave and pitch RAO peaks (Fn 0.275, head seas).

Usage: /usr/bin/python3 validation/seakeeping/s175_grid_convergence.py COARSE MEDIUM FINE FINER
       /usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --band MEDIUM FINE FINER
       /usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --band-h2 MEDIUM FINE FINER
       /usr/bin/python3 validation/seakeeping/s175_grid_convergence.py --wall-sided COARSE MEDIUM FINE FINER
  each a results folder of `./build/seakeep run validation/seakeeping/cases/s175_grid_<level>.yaml`,
  with --band of `.../s175_band_<level>.yaml` (the same levels with square unsteady cells
  out to 0.3 Lpp), with --band-h2 of `.../s175_band_h2_<level>.yaml` (those with the
  unsteady sources 2 spacings high); scripts/validate-seakeeping-grids.sh runs them all and
  then this. With --wall-sided, the graded levels with the hull wall-sided above the
  waterline (validation/seakeeping/s175_wall_sided.sh runs them).
The peak of a curve: the vertex of the parabola through its largest sample and the two
neighbours (the frequencies are 0.05 apart in omega sqrt(L/g)); the largest sample is also
printed. Prints, per variant and mode, the peak height and frequency on each level and
the change between levels; writes validation/results/seakeeping/s175_grid_convergence.csv
and, with matplotlib, docs/figures/seakeeping_s175_grid_convergence.png (with --band:
s175_band_convergence.csv and seakeeping_s175_band_convergence.png; with --band-h2:
s175_band_h2_convergence.csv and seakeeping_s175_band_h2_convergence.png; with --wall-sided:
s175_wall_sided_grid_convergence.csv and seakeeping_s175_wall_sided_grid_convergence.png).
"""
import csv
import json
import os
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GRADED = {"levels": ["coarse", "medium", "fine", "finer"], "name": "grid", "cases": "s175_grid_{coarse,medium,fine,finer}.yaml",
          "grids": "four grids"}
BAND = {"levels": ["medium", "fine", "finer"], "name": "band", "cases": "s175_band_{medium,fine,finer}.yaml",
        "grids": "three grids, square unsteady cells out to 0.3 Lpp"}
BAND_H2 = {"levels": ["medium", "fine", "finer"], "name": "band_h2", "cases": "s175_band_h2_{medium,fine,finer}.yaml",
           "grids": "three grids, square unsteady cells out to 0.3 Lpp, unsteady sources 2 spacings high"}
WALL_SIDED = {"levels": ["coarse", "medium", "fine", "finer"], "name": "wall_sided_grid",
              "cases": "s175_grid_{coarse,medium,fine,finer}.yaml with hull.offsets.above_waterline: wall_sided",
              "grids": "four grids, hull wall-sided above the waterline"}
STUDIES = {"--band": BAND, "--band-h2": BAND_H2, "--wall-sided": WALL_SIDED}
MODES = ["heave", "pitch"]


def read_curves(folder):
    """variant -> mode -> sorted [(omega_nd, amplitude_nd)], head seas."""
    with open(os.path.join(folder, "raos.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    curves = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if float(r["heading_deg"]) == 180 and r["mode"] in MODES:
            curves[r["variant"]][r["mode"]].append((float(r["omega_nd"]), float(r["amplitude_nd"])))
    for v in curves.values():
        for m in v:
            v[m].sort()
    return curves


def grid_size(folder):
    """variant -> (hull panels, free-surface points), both on the y >= 0 half."""
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return {v["variant"]: (v["hull_panels_half"], v["free_surface_points_half"]) for v in summary["variants"]}


def peak(curve):
    """(omega at the vertex, height at the vertex, largest sample); the vertex of the
    parabola through the largest sample and its neighbours, or the sample at an end."""
    k = max(range(len(curve)), key=lambda i: curve[i][1])
    w, a = curve[k]
    if k == 0 or k == len(curve) - 1:
        return w, a, a
    (w0, a0), (w1, a1), (w2, a2) = curve[k - 1], curve[k], curve[k + 1]
    h = w1 - w0
    denominator = a0 - 2 * a1 + a2
    if abs(w2 - w1 - h) > 1e-9 or denominator >= 0:
        return w, a, a
    s = 0.5 * (a0 - a2) / denominator  # vertex offset in steps
    return w1 + s * h, a1 - 0.25 * (a0 - a2) * s, a


def main():
    arguments = sys.argv[1:]
    study = STUDIES.get(arguments[0], GRADED) if arguments else GRADED
    if study is not GRADED:
        arguments = arguments[1:]
    LEVELS = study["levels"]
    if len(arguments) != len(LEVELS):
        sys.exit(__doc__)
    folders = arguments
    curves = [read_curves(f) for f in folders]
    sizes = [grid_size(f) for f in folders]
    variants = [v for v in ("full", "classical", "fixed_attitude", "no_surge_correction") if v in curves[0]]
    rows = []
    print("variant    mode   level    hull  surface  peak omega_nd  peak amplitude  largest sample  change")
    for v in variants:
        for m in MODES:
            previous = None
            for level, c, size in zip(LEVELS, curves, sizes):
                w, a, sample = peak(c[v][m])
                hull, surface = size.get(v, (None, None))
                change = "" if previous is None else f"{100 * (a / previous - 1):+.1f} %"
                print(f"{v:10s} {m:6s} {level:7s} {hull or '':>5} {surface or '':>8}  {w:13.3f}  {a:14.3f}  {sample:14.3f}  {change}")
                rows.append([v, m, level, hull or "", surface or "", f"{w:.4f}", f"{a:.4f}", f"{sample:.4f}",
                             "" if previous is None else f"{100 * (a / previous - 1):.2f}"])
                previous = a

    out = os.path.join(ROOT, "validation", "results", "seakeeping", f"s175_{study['name']}_convergence.csv")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# S-175, Fn 0.275, head seas: heave/A and pitch/(kA) RAO peaks on {study['grids']}\n")
        f.write("# written by validation/seakeeping/s175_grid_convergence.py from the runs of "
                f"validation/seakeeping/cases/{study['cases']}\n")
        f.write("# peak: vertex of the parabola through the largest sample (omega sqrt(L/g) steps of 0.05) "
                "and its neighbours; change_pct against the next coarser level\n")
        w = csv.writer(f)
        w.writerow(["variant", "mode", "level", "hull_panels", "surface_points", "peak_omega_nd", "peak_amplitude_nd",
                    "largest_sample_nd", "change_pct"])
        w.writerows(rows)
    print(f"wrote {os.path.relpath(out, ROOT)}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available: no figure")
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    styles = {"coarse": ":", "medium": "--", "fine": "-.", "finer": "-"}
    colours = {"full": "C0", "classical": "C3", "fixed_attitude": "C2", "no_surge_correction": "C1"}
    for ax, m in zip(axes, MODES):
        for v in variants:
            for level, c in zip(LEVELS, curves):
                xs, ys = zip(*c[v][m])
                ax.plot(xs, ys, styles[level], color=colours.get(v, "k"), label=f"{v}, {level}")
        ax.set_xlabel(r"$\omega\sqrt{L_{pp}/g}$ (wave frequency)")
        ax.set_ylabel("heave / A" if m == "heave" else "pitch / (kA)")
        ax.set_title(f"{m}")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"S-175, Fn 0.275, head seas: RAOs on {study['grids']}")
    fig.tight_layout()
    figure = os.path.join(ROOT, "docs", "figures", f"seakeeping_s175_{study['name']}_convergence.png")
    fig.savefig(figure, dpi=110)
    print(f"wrote {os.path.relpath(figure, ROOT)}")


if __name__ == "__main__":
    main()
