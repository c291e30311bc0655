#!/usr/bin/python3
"""Figures of the steady-flow validation from the CSV files steady_validation writes.

Usage (Debian's python, which has matplotlib; the python3 on PATH may not):
    /usr/bin/python3 validation/steady/plot_steady.py [CSV_FOLDER [FIGURE_FOLDER]]
Defaults: validation/results/steady and docs/figures, relative to the repository.
Writes steady_thin_ship_convergence.png, steady_wigley_cw.png,
steady_wigley_profile_fn025.png and steady_grid_convergence.png.
"""
import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
LINEAR, NONLINEAR = "tab:blue", "tab:red"


def read_csv(path):
    """Rows of a CSV with a '#' comment header, as dicts of strings."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def number(text):
    return float(text) if text not in ("", None) else math.nan


def is_quick(path):
    """The program marks quick runs in the first header line; say so on the figure too."""
    with open(path) as f:
        return "QUICK RUN" in f.readline()


def finish(fig, folder, name, quick):
    if quick:
        fig.text(0.5, 0.5, "QUICK RUN - not validation results", ha="center", va="center",
                 fontsize=22, color="0.6", alpha=0.5, rotation=20)
    fig.tight_layout()
    out = folder / name
    fig.savefig(out, dpi=130)
    plt.close(fig)
    print(f"wrote {out}")


def thin_ship(csv_folder, fig_folder):
    path = csv_folder / "thin_ship.csv"
    rows = read_csv(path)
    sheet_path = csv_folder / "discrete_michell.csv"
    sheet_rows = read_csv(sheet_path) if sheet_path.exists() else []
    continued_path = csv_folder / "thin_ship_sheet.csv"
    continued_rows = read_csv(continued_path) if continued_path.exists() else []
    fig, ax = plt.subplots(figsize=(10, 5))
    froudes = sorted({r["froude"] for r in rows}, key=float)
    for colour, fn in zip(["tab:blue", "tab:orange", "tab:green", "tab:purple"], froudes):
        computed = [r for r in rows if r["froude"] == fn and r["kind"] == "computed"]
        computed.sort(key=lambda r: number(r["points_per_wavelength"]))
        x = [1 / number(r["points_per_wavelength"]) for r in computed]
        y = [number(r["Cw"]) / number(r["Cw_michell"]) for r in computed]
        ax.plot(x, y, "o-", color=colour, label=f"Fn {float(fn):.2f}, computed")
        for xi, yi, r in zip(x, y, computed):
            ax.annotate(f"{float(r['points_per_wavelength']):g}", (xi, yi), textcoords="offset points",
                        xytext=(4, -11), fontsize=7, color=colour)
        for r in rows:
            if r["froude"] == fn and r["kind"].startswith("richardson"):
                ye = number(r["Cw"]) / number(r["Cw_michell"])
                ax.plot([x[-1], 0], [y[-1], ye], ":", color=colour)
                ax.plot([0], [ye], "D", mfc="white", color=colour,
                        label=f"Fn {float(fn):.2f}, first-order extrapolation")
        sheet = [r for r in sheet_rows if r["grid"] == "thin_ship" and float(r["froude"]) == float(fn)]
        sheet.sort(key=lambda r: number(r["points_per_wavelength"]))
        if sheet:
            ax.plot([1 / number(r["points_per_wavelength"]) for r in sheet],
                    [1 + number(r["relative_difference"]) for r in sheet], "s--", mfc="white", color=colour,
                    label=f"Fn {float(fn):.2f}, Michell's sheet alone on the grid")
        continued = [r for r in continued_rows
                     if float(r["froude"]) == float(fn) and number(r["sheet_above_waterline_spacings"]) == 2]
        continued.sort(key=lambda r: number(r["points_per_wavelength"]))
        if continued:
            ax.plot([1 / number(r["points_per_wavelength"]) for r in continued],
                    [1 + number(r["relative_difference"]) for r in continued], "^-.", color=colour,
                    label=f"Fn {float(fn):.2f}, hull sheet continued 2 dx above the waterline")
    ax.axhline(1.0, color="k", lw=1)
    ax.text(0.001, 1.005, "Michell thin-ship integral", fontsize=8, va="bottom")
    ax.set_xlim(left=-0.002)
    ax.set_xlabel("grid spacing / Kelvin wavelength 2πU²/g  (= 1 / points per wavelength; labels: points)")
    ax.set_ylabel("Cw / Cw,Michell  (–)")
    ax.set_title("Thin Wigley hull (L/B 40, B/T 1.6, 40 × 8 panels), linear mode:\nwave resistance against "
                 "Michell, Fn " + ", ".join(f"{float(fn):.2f}" for fn in froudes), fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    finish(fig, fig_folder, "steady_thin_ship_convergence.png", is_quick(path))


def wigley_cw(csv_folder, fig_folder):
    path = csv_folder / "wigley_cw.csv"
    rows = read_csv(path)
    fig, ax = plt.subplots(figsize=(7.5, 5))
    curve = csv_folder / "wigley_cw_michell_curve.csv"
    if curve.exists():
        c = read_csv(curve)
        ax.plot([number(r["froude"]) for r in c], [1e3 * number(r["Cw_michell_ours"]) for r in c], "k-",
                lw=1.2, label="Michell (our quadrature)")
    table = {}
    for r in rows:
        if r["Cw_michell_hookprobe"]:
            table[number(r["froude"])] = number(r["Cw_michell_hookprobe"])
    ax.plot(list(table), [1e3 * v for v in table.values()], "kx", ms=7,
            label="Michell (hookprobe/naval-ai table)")
    grids = sorted({r["points_per_wavelength"] for r in rows}, key=float)
    styles = {g: ("--", "white") if i == 0 and len(grids) > 1 else ("-", None) for i, g in enumerate(grids)}
    # Lines through converged solutions only: a diverged iteration's Cw is meaningless (it can
    # be -3e4) and would swamp the axis; those Fn get a marker on the axis instead.
    unconverged = []
    for mode, colour in (("linear", LINEAR), ("nonlinear", NONLINEAR)):
        for g in grids:
            sel = sorted((r for r in rows if r["mode"] == mode and r["points_per_wavelength"] == g),
                         key=lambda r: number(r["froude"]))
            good = [r for r in sel if r["converged"] == "true"]
            line, face = styles[g]
            ax.plot([number(r["froude"]) for r in good], [1e3 * number(r["Cw"]) for r in good], "o" + line,
                    color=colour, mfc=face or colour, ms=5,
                    label=f"ours, {mode}{', free sinkage and trim' if mode == 'nonlinear' else ''}, "
                          f"{float(g):g} points/wavelength")
            unconverged += [(r, colour, face) for r in sel if r["converged"] != "true"]
    for i, (r, colour, face) in enumerate(unconverged):
        ax.plot([number(r["froude"])], [0.08], "v", color=colour, mfc=face or colour, ms=8, clip_on=False,
                label=f"{r['mode']} iteration diverged ({float(r['points_per_wavelength']):g} points/wavelength; "
                      "value not shown)" if i == 0 else None)
    floored = sorted({number(r["froude"]) for r in rows
                      if number(r["actual_points_per_wavelength"]) > 1.05 * number(r["points_per_wavelength"])})
    if floored:
        ax.text(0.99, 0.06, f"At Fn >= {floored[0]:g} the grids are finer than the points/wavelength say: at\n"
                "least 30 (15 points) or 50 (25 points) cells along the hull; the actual\n"
                "points per wavelength are in wigley_cw.csv", transform=ax.transAxes, ha="right",
                va="bottom", fontsize=7, color="0.3")
    ax.set_xlabel("Froude number Fn = U / √(gL)  (–)")
    ax.set_ylabel("Cw × 10³  (Cw = R_w / (½ρU²S), S wetted surface at rest)")
    ax.set_title("Classic Wigley hull (L/B 10, B/T 1.6), hull 40 × 8 panels:\nwave resistance, "
                 "ours against Michell's thin-ship theory", fontsize=11)
    ax.grid(alpha=0.3)
    ax.set_ylim(0, 1.1e3 * max([number(r["Cw_michell_ours"]) for r in rows]
                               + [number(r["Cw"]) for r in rows if r["converged"] == "true"]))
    ax.legend(fontsize=7.5, loc="upper left")
    finish(fig, fig_folder, "steady_wigley_cw.png", is_quick(path))


def wigley_profile(csv_folder, fig_folder):
    path = csv_folder / "wigley_profile_fn025.csv"
    rows = read_csv(path)
    summary = {r["source"]: r for r in read_csv(csv_folder / "wigley_profile_summary.csv")}
    ihi = read_csv(REPO / "validation/reference/wigley/ittc1984_IHI_wave_profile_fn025.csv")
    fig, ax = plt.subplots(figsize=(8, 5))
    for mode, colour in (("linear", LINEAR), ("nonlinear", NONLINEAR)):
        sel = [r for r in rows if r["mode"] == mode]
        s = summary.get("ours_" + mode, {})
        label = f"ours, {mode}" + (", free sinkage and trim" if mode == "nonlinear" else "")
        if s:
            label += f" ({float(s['points_per_wavelength']):g} points/wavelength; RMS vs IHI " \
                     f"{float(s['rms_difference']):.3f})"
        ax.plot([number(r["x_over_L_from_FP"]) for r in sel], [number(r["g_zeta_over_U2"]) for r in sel], "-",
                color=colour, lw=1.6, label=label)
    ax.plot([number(r["x_over_L_script"]) for r in ihi], [number(r["eta_g_over_U2"]) for r in ihi], "ko",
            mfc="white", ms=6, label="IHI experiment as tabulated (ITTC 1984), x_IHI = -1 taken as the FP")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlim(-0.02, 1.02)
    ax.set_xlabel("x / L from the forward perpendicular  (0 = bow, 1 = stern)")
    ax.set_ylabel("g ζ / U²  (–)")
    ax.set_title("Classic Wigley hull (L/B 10, B/T 1.6), Fn 0.25: wave profile along the hull", fontsize=11)
    ax.text(0.99, 0.02, "IHI values plotted as tabulated; the file's header says g·η/U²\n"
            "but calls its convention uncertain (not rescaled here)", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=7.5, color="0.3")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper right")
    finish(fig, fig_folder, "steady_wigley_profile_fn025.png", is_quick(path))


def grid_convergence(csv_folder, fig_folder):
    path = csv_folder / "grid_convergence.csv"
    rows = read_csv(path)
    cases = [("wigley_fn030", "Classic Wigley, Fn 0.30"), ("s175_fn0275", "S-175, Fn 0.275")]
    quantities = [("Cw", "wave resistance", "Cw × 10³", 1e3),
                  ("sinkage_over_L", "dynamic sinkage", "sinkage / L × 10³  (+ deeper)", 1e3),
                  ("trim_rad", "dynamic trim", "trim × 10³ rad  (+ bow down)", 1e3)]
    # The paper's S-175 sinkage and trim (method.md sec. 3), as the program wrote them.
    paper = {}
    if (csv_folder / "s175_paper.csv").exists():
        values = {r["quantity"]: r["paper"] for r in read_csv(csv_folder / "s175_paper.csv")}
        paper = {"sinkage_over_L": number(values["sinkage_over_Lpp"]), "trim_rad": number(values["trim"])}
    fig, axes = plt.subplots(len(cases), len(quantities), figsize=(11, 6.5))
    for row_axes, (case, title) in zip(axes, cases):
        sel = sorted((r for r in rows if r["case"] == case), key=lambda r: int(r["level"]))
        x = [number(r["points_per_wavelength"]) for r in sel]
        # The same hull wall-sided above the waterline (docs/geometry.md), where computed.
        wall = sorted((r for r in rows if r["case"] == case + "_wall_sided" and r["converged"] == "true"),
                      key=lambda r: int(r["level"]))
        for ax, (key, name, label, scale) in zip(row_axes, quantities):
            y = [scale * number(r[key]) for r in sel]
            ax.plot(x, y, "o-", color="tab:red", label="hull as the offsets give it" if wall else None)
            if wall:
                ax.plot([number(r["points_per_wavelength"]) for r in wall], [scale * number(r[key]) for r in wall],
                        "s--", color="tab:blue", label="wall-sided above the waterline")
                ax.legend(fontsize=6.5, loc="lower right")
            for xi, yi, r in zip(x, y, sel):
                ax.annotate(f"hull {r['hull_panels']}\n{r['free_surface_cells']} cells"
                            + ("" if r["converged"] == "true" else "\nNOT CONVERGED"),
                            (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=6.5)
            if case.startswith("s175") and paper.get(key) is not None:
                ax.axhline(scale * paper[key], color="k", ls="--", lw=1)
                ax.text(0.02, scale * paper[key], "Bertram & Thiart (1998), 1430 cells", fontsize=7,
                        va="bottom", transform=ax.get_yaxis_transform())
            if min(y) < 0 < max(y):
                ax.axhline(0, color="0.5", lw=0.8)
            ax.set_xlabel("points per Kelvin wavelength  (–)")
            ax.set_ylabel(label)
            ax.set_title(f"{title}: {name}", fontsize=9)
            ax.grid(alpha=0.3)
            ax.margins(x=0.3, y=0.3)
    fig.suptitle("Grid convergence of the nonlinear steady solution (free sinkage and trim)", fontsize=11)
    finish(fig, fig_folder, "steady_grid_convergence.png", is_quick(path))


def main():
    csv_folder = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "validation/results/steady"
    fig_folder = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else REPO / "docs/figures"
    fig_folder.mkdir(parents=True, exist_ok=True)
    for plot in (thin_ship, wigley_cw, wigley_profile, grid_convergence):
        plot(csv_folder, fig_folder)


if __name__ == "__main__":
    main()
