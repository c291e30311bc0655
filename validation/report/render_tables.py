#!/usr/bin/python3
"""Rewrites the generated tables of docs/validation.md from the validation results.

Usage: /usr/bin/python3 validation/report/render_tables.py [--check]
  Reads validation/results/**.csv (written by the scripts scripts/validation-report.sh runs)
  and replaces every block
      <!-- begin generated: NAME -->
      ...
      <!-- end generated: NAME -->
  in docs/validation.md with the table NAME renders. --check: change nothing, exit 1 if a
  block differs from what the results give (the document is stale).
The prose around the blocks is written by hand; the numbers in the blocks are not.
"""
import csv
import os
import re
import sys

import grid_verification

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(ROOT, "docs", "validation.md")
RESULTS = os.path.join(ROOT, "validation", "results")


def rows(relative):
    with open(os.path.join(RESULTS, relative)) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def number(text, digits):
    return "" if text in ("", None) else f"{float(text):.{digits}f}"


def thin_ship():
    """Sec. 4.3: Cw against Michell's integral on the thin Wigley, per resolution."""
    by_fn = {}
    for r in rows("steady/thin_ship.csv"):
        by_fn.setdefault(float(r["froude"]), []).append(r)
    levels = ["30", "60", "90", "130"]
    lines = ["| Fn | Michell Cw | 30 cells per λ | 60 | 90 | 130 | first-order extrapolation |",
             "|---|---|---|---|---|---|---|"]
    for fn in sorted(by_fn):
        cells = {r["points_per_wavelength"]: r for r in by_fn[fn] if r["kind"] == "computed"}
        extrapolated = [r for r in by_fn[fn] if r["kind"].startswith("richardson")]
        michell = float(by_fn[fn][0]["Cw_michell"])
        text = [f"{100 * float(cells[l]['relative_difference']):+.1f} %" if l in cells else "-" for l in levels]
        extra = f"{100 * float(extrapolated[0]['relative_difference']):+.1f} %" if extrapolated else "-"
        lines.append(f"| {fn:.2f} | {michell:.2e} | ".replace("e-0", "e-") + " | ".join(text) + f" | {extra} |")
    return lines


def thin_ship_beam():
    """Sec. 4.3: Cw against Michell's integral as the thin Wigley gets thinner, draft kept, on two
    grids, and Michell's sheet alone (B -> 0) on the same grids."""
    table, cells = {}, {}
    for r in rows("steady/thin_ship_beam.csv"):
        ppw = round(float(r["points_per_wavelength"]))
        table[(round(float(r["length_over_beam"])), ppw)] = float(r["relative_difference"])
        cells[ppw] = r["free_surface_cells"]
    sheet = {round(float(r["points_per_wavelength"])): float(r["relative_difference"])
             for r in rows("steady/discrete_michell.csv") if r["grid"] == "sources_2_spacings_widths_capped_2"}
    grids = sorted(cells)
    lines = ["    | L/B | " + " | ".join(f"{g} cells per λ ({cells[g]} cells)" for g in grids) + " |",
             "    |---|" + "---|" * len(grids)]
    for lb in sorted({k[0] for k in table}):
        lines.append(f"    | {lb} | " + " | ".join(f"{100 * table[(lb, g)]:+.1f} %" if (lb, g) in table else ""
                                                   for g in grids) + " |")
    lines.append("    | sheet alone (B → 0) | " + " | ".join(f"{100 * sheet[g]:+.1f} %" if g in sheet else ""
                                                            for g in grids) + " |")
    return lines


def discrete_michell():
    """Sec. 4.3: Michell's sheet under the discrete surface, beside the thin hull of thin_ship.csv."""
    sheet, sheet_on_waterline, hull, grids = {}, {}, {}, set()
    for r in rows("steady/discrete_michell.csv"):
        key = (float(r["froude"]), round(float(r["points_per_wavelength"])))
        if r["grid"] == "thin_ship":
            sheet[key] = float(r["relative_difference"])
            grids.add(key[1])
        elif r["grid"] == "thin_ship_inner_edge_on_waterline":
            sheet_on_waterline[key] = float(r["relative_difference"])
    for r in rows("steady/thin_ship.csv"):
        if r["kind"] == "computed":
            hull[(float(r["froude"]), round(float(r["points_per_wavelength"])))] = float(r["relative_difference"])
    continued = {(float(r["froude"]), round(float(r["points_per_wavelength"]))): float(r["relative_difference"])
                 for r in rows("steady/thin_ship_sheet.csv") if float(r["sheet_above_waterline_spacings"]) == 2}
    grids = sorted(grids)
    lines = ["| Fn | against Michell | " + " | ".join(f"{g} cells per λ" for g in grids) + " |",
             "|---|---|" + "---|" * len(grids)]
    for fn in sorted({k[0] for k in sheet}):
        for label, values in (("sheet alone", sheet),
                              ("sheet alone, the grid's inner edge on the hull's waterline", sheet_on_waterline),
                              ("hull, L/B 40", hull),
                              ("hull, its sheet continued 2 dx above the waterline", continued)):
            if not any((fn, g) in values for g in grids):
                continue
            lines.append(f"| {fn:.2f} | {label} | " + " | ".join(
                f"{100 * values[(fn, g)]:+.1f} %" if (fn, g) in values else "" for g in grids) + " |")
    return lines


def thin_ship_sheet_height():
    """Sec. 4.3: the thin hull at one grid with its sheet continued by different heights."""
    def key(r):
        return float(r["froude"]), round(float(r["points_per_wavelength"]))

    heights = {}
    for r in rows("steady/thin_ship_sheet.csv"):
        heights.setdefault(key(r), {})[float(r["sheet_above_waterline_spacings"])] = float(r["relative_difference"])
    # The grids the height study ran on (more than the sweeps' one height), with the
    # sheet ending at the waterline (height 0) from thin_ship.csv beside them.
    heights = {k: v for k, v in heights.items() if len(v) > 1}
    for r in rows("steady/thin_ship.csv"):
        if r["kind"] == "computed" and key(r) in heights:
            heights[key(r)][0.0] = float(r["relative_difference"])
    lines = []
    for (fn, ppw), by_height in sorted(heights.items()):
        lines += [f"    | Fn {fn:.2f}, {ppw} cells per λ: sheet continued (dx) | "
                  + " | ".join(f"{h:g}" for h in sorted(by_height)) + " |",
                  "    |---|" + "---|" * len(by_height),
                  "    | Cw / Michell - 1 | " + " | ".join(f"{100 * by_height[h]:+.1f} %" for h in sorted(by_height))
                  + " |"]
    return lines


def wigley_cw():
    """Sec. 4.4: classic Wigley Cw against Fn on the default grids, with Michell's."""
    table = {}
    for r in rows("steady/wigley_cw.csv"):
        if r["points_per_wavelength"] == "15":
            table[(float(r["froude"]), r["mode"])] = r
    lines = ["| Fn | Michell | linear, default grid | nonlinear, default grid | nonlinear sinkage/L | "
             "nonlinear trim (rad, + bow down) | steps |", "|---|---|---|---|---|---|---|"]
    for fn in sorted({k[0] for k in table}):
        lin, non = table[(fn, "linear")], table[(fn, "nonlinear")]
        if lin["Cw_michell_hookprobe"] == "":
            continue  # the published Michell values: these speeds only
        lines.append(f"| {fn:.2f} | {1e3 * float(lin['Cw_michell_hookprobe']):.3f}e-3 | {1e3 * float(lin['Cw']):.3f}e-3 | "
                     f"{1e3 * float(non['Cw']):.3f}e-3 | {1e3 * float(non['sinkage_over_L']):.2f}e-3 | "
                     f"{1e3 * float(non['trim_rad']):.2f}e-3 | {non['iterations']} |")
    return lines


def wigley_profile():
    """Sec. 4.5: the wave profile at Fn 0.25 against the IHI experiment."""
    table = {r["source"]: r for r in rows("steady/wigley_profile_summary.csv")}
    lines = ["| | RMS difference (g ζ/U²) | RMS if the data were 2 g ζ/U² | bow crest g ζ/U² | at x/L from the FP |",
             "|---|---|---|---|---|"]
    for source, label in (("ours_linear", "linear"), ("ours_nonlinear", "nonlinear")):
        r = table[source]
        lines.append(f"| {label} | {float(r['rms_difference']):.3f} | {float(r['rms_if_IHI_were_2g_zeta_over_U2']):.3f} | "
                     f"{float(r['bow_crest_g_zeta_over_U2']):.3f} | {float(r['bow_crest_x_over_L_from_FP']):.3f} |")
    r = table["IHI_experiment"]
    lines.append(f"| IHI as tabulated | | | {float(r['bow_crest_g_zeta_over_U2']):.3f} | "
                 f"{float(r['bow_crest_x_over_L_from_FP']):.3f} |")
    return lines


GRID_STUDY_CASES = {"wigley_fn030": "Wigley Fn 0.30", "s175_fn0275": "S-175 Fn 0.275",
                    "s175_fn0275_wall_sided": "S-175 Fn 0.275, wall-sided above the waterline"}


def steady_grid_convergence():
    """Sec. 4.7: Cw (pressure and wave cut), sinkage and trim on three grids, Wigley Fn 0.3
    and S-175 Fn 0.275."""
    lines = ["| case | cells per λ / hull panels | Cw | Cw, wave cut | sinkage/L | trim (rad) |",
             "|---|---|---|---|---|---|"]
    by_case = {}
    for r in rows("steady/grid_convergence.csv"):
        by_case.setdefault(r["case"], []).append(r)

    def marked(change):
        return f"**{change:+.1f} %**" if abs(change) >= 5 else f"{change:+.1f} %"

    for case, levels in by_case.items():
        converged = [r for r in levels if r["converged"] == "true"]
        for i, r in enumerate(levels):
            label = GRID_STUDY_CASES.get(case, case) if i == 0 else " "
            grid = f"{round(float(r['points_per_wavelength']))} / {r['hull_panels'].replace('x', ' × ')}"
            if r["converged"] != "true":
                lines.append(f"| {label} | {grid} | diverged at step {r['iterations']} | | | |")
                continue
            lines.append(f"| {label} | {grid} | {float(r['Cw']):.3e} | {float(r['Cw_wave_cut']):.3e} | "
                         f"{float(r['sinkage_over_L']):.3e} | {float(r['trim_rad']):.2e} |")
        if len(converged) >= 2 and converged[-1] is levels[-1]:
            # The CSV's own change columns (their definition is in its header); the wave
            # cut's the same way, (finest - previous) / finest.
            finest, previous = converged[-1], converged[-2]
            cut = 100 * (1 - float(previous["Cw_wave_cut"]) / float(finest["Cw_wave_cut"]))
            def cell(key):
                return marked(100 * float(finest[f"{key}_change_vs_previous_level"]))
            lines.append(f"| change between the two finest | | {cell('Cw')} | {marked(cut)} | {cell('sinkage')} | "
                         f"{cell('trim')} |")
    return lines


def wigley_trim_split():
    """Sec. 4.7: the Wigley's trim, sinkage and Cw with the hull panels along, the hull panels
    around and the free-surface cells refined one at a time."""
    lines = ["| refined | cells per λ / hull panels | trim (rad) | change | sinkage/L | change | Cw | change |",
             "|---|---|---|---|---|---|---|---|"]
    names = {"hull_length": "panels along the hull", "hull_girth": "panels around the hull",
             "free_surface": "free-surface cells"}
    previous_case = None
    for r in rows("steady/wigley_trim_split.csv"):
        label = names.get(r["case"], r["case"]) if r["case"] != previous_case else " "
        first = r["case"] != previous_case
        previous_case = r["case"]
        grid = f"{round(float(r['points_per_wavelength']))} / {r['hull_panels'].replace('x', ' × ')}"
        if r["converged"] != "true":
            lines.append(f"| {label} | {grid} | diverged at step {r['iterations']} | | | | | |")
            continue

        def change(key):
            return "" if first else f"{100 * float(r[f'{key}_change_vs_previous_level']):+.1f} %"

        lines.append(f"| {label} | {grid} | {float(r['trim_rad']):.3e} | {change('trim')} | "
                     f"{float(r['sinkage_over_L']):.4e} | {change('sinkage')} | {float(r['Cw']):.4e} | {change('Cw')} |")
    return lines


def s175_paper():
    """Sec. 4.8: the S-175 at the paper's resolution against the paper's computation."""
    t = {r["quantity"]: r for r in rows("steady/s175_paper.csv")}

    def both(key, form):
        return " | ".join(f"{float(t[key][c]):{form}}".replace("e-0", "e-") for c in ("ours", "ours_wall_sided"))
    return ["| | Seakeep | Seakeep, wall-sided above the waterline | paper (computed) |", "|---|---|---|---|",
            f"| sinkage / Lpp | {both('sinkage_over_Lpp', '.5f')} | {float(t['sinkage_over_Lpp']['paper']):.4f} |",
            f"| trim (rad, + bow down) | {both('trim', '+.5f')} | {float(t['trim']['paper']):+.5f} "
            f"(0.00045 by the stern) |",
            f"| steps | {t['iterations']['ours']} | {t['iterations']['ours_wall_sided']} | {t['iterations']['paper']} |",
            f"| Cw | {both('Cw', '.1e')} | - |",
            f"| Cw from the wave cut | {both('Cw_wave_cut', '.1e')} | - |"]


def wigley3_means():
    """Sec. 5.5: mean |error| against Journee's experiment, full / classical / PDStrip."""
    table = {}
    for r in rows("seakeeping/wigley3_summary.csv"):
        table[(r["quantity"], r["Fn"], r["variant"])] = r
    lines = ["| quantity | points | full | classical | PDStrip |", "|---|---|---|---|---|"]
    items = [("heave RAO, Fn 0.3", "heave_rao", "0.30"), ("heave RAO, Fn 0.2", "heave_rao", "0.20"),
             ("heave RAO, both", "heave_rao", "all"), ("A33", "A33", "0.30"), ("B33", "B33", "0.30"),
             ("heave force (restrained)", "heave_force", "0.30"), ("pitch moment (restrained)", "pitch_moment", "0.30"),
             ("B55 at Fn 0.3 (one frequency, grade B/C)", "B55", "0.30"),
             ("B55 at Fn 0.2 (one frequency, grade B/C)", "B55", "0.20")]
    for label, quantity, fn in items:
        full, classical = table[(quantity, fn, "full")], table[(quantity, fn, "classical")]
        ours, strip = float(full["ours_mean_abs_error_pct"]), full["pdstrip_mean_abs_error_pct"]
        # Bold where the full variant does worse than strip theory.
        worse = strip != "" and ours > float(strip)
        cell = f"**{ours:.1f}**" if worse else f"{ours:.1f}"
        lines.append(f"| {label} | {full['points']} | {cell} | {float(classical['ours_mean_abs_error_pct']):.1f} | "
                     f"{number(strip, 1) or '—'} |")
    return lines


def s175_variants():
    """Sec. 5.6: the S-175's amplitudes per variant at omega sqrt(L/g) 1.5-2.75."""
    table = {}
    for r in rows("seakeeping/s175_variants.csv"):
        table[(float(r["omega_nd"]), r["mode"])] = r
    lines = ["| omega sqrt(L/g) | heave full | heave classical | heave fixed att. | pitch full | pitch classical | "
             "pitch fixed att. | surge full | surge no corr. |", "|---|---|---|---|---|---|---|---|---|"]
    for w in sorted({k[0] for k in table}):
        if w > 2.76:
            continue
        h, p, s = table[(w, "heave")], table[(w, "pitch")], table[(w, "surge")]
        cells = [h["full"], h["classical"], h["fixed_attitude"], p["full"], p["classical"], p["fixed_attitude"],
                 s["full"], s["no_surge_correction"]]
        lines.append(f"| {w:.2f} | " + " | ".join(number(c, 3) for c in cells) + " |")
    return lines


def rao_peaks(relative, levels):
    """The peak rows of an RAO grid study (s175_grid_convergence.py) by (variant, mode,
    level), and each level's size as 'hull + free-surface points' of the full variant."""
    table = {}
    for r in rows(relative):
        table[(r["variant"], r["mode"], r["level"])] = r
    sizes = {level: f"{table[('full', 'heave', level)]['hull_panels']} + {table[('full', 'heave', level)]['surface_points']}"
             for level in levels}
    return table, sizes


def graded_rao_peaks(csv_name):
    """Sec. 5.7: the RAO peaks on the four graded grids; the change between the two finest."""
    levels = ("coarse", "medium", "fine", "finer")
    table, sizes = rao_peaks(csv_name, levels)
    lines = ["| variant | mode | " + " | ".join(f"{l} ({sizes[l]})" for l in levels) + " | fine to finer |",
             "|---|---|---|---|---|---|---|"]
    for variant in ("full", "classical"):
        for mode in ("heave", "pitch"):
            cells = [f"{float(table[(variant, mode, l)]['peak_amplitude_nd']):.3f} at "
                     f"{float(table[(variant, mode, l)]['peak_omega_nd']):.2f}" for l in levels]
            change = float(table[(variant, mode, "finer")]["change_pct"])
            text = f"{change:+.1f} %"
            lines.append(f"| {variant} | {mode} | " + " | ".join(cells) + f" | {'**' + text + '**' if abs(change) >= 5 else text} |")
    return lines


def s175_grid_convergence():
    return graded_rao_peaks("seakeeping/s175_grid_convergence.csv")


def s175_wall_sided_grid_convergence():
    """Sec. 5.7: the same with the hull wall-sided above the waterline."""
    return graded_rao_peaks("seakeeping/s175_wall_sided_grid_convergence.csv")


def verification_cells(values, spacings, form):
    """The grid verification (grid_verification.py) of three values as table cells:
    ratio R, convergence class, observed order, extrapolated value, uncertainty."""
    r = grid_verification.verify(values, spacings)
    ratio = "" if r["R"] is None else f"{r['R']:+.2f}"
    order = extrapolated = estimate = ""
    if r["kind"] == "monotone" and r.get("p") is not None:
        order, extrapolated = f"{r['p']:.2f}", f"{r['extrapolated']:{form}}"
        estimate = f"GCI {100 * r['gci']:.1f} %"
    elif r["kind"] == "oscillatory":
        estimate = f"± {100 * r['uncertainty']:.1f} % (half the range)"
    return ratio, r["kind"], order, extrapolated, estimate


def verification_row(label, quantity, values, spacings, form):
    """One row of a grid-verification table: the three finest values, then their cells."""
    shown = ", ".join(f"{v:{form}}" for v in values)
    return f"| {label} | {quantity} | {shown} | " + " | ".join(verification_cells(values, spacings, form)) + " |"


VERIFICATION_HEADER = ["| case | quantity | three finest grids | R | convergence | observed order | "
                       "extrapolated | uncertainty of the finest |",
                       "|---|---|---|---|---|---|---|---|"]


def steady_grid_verification():
    """Sec. 4.7: grid verification (grid_verification.py) of the three finest converged
    levels of each hull; h = N^(-1/2), N the hull panels and free-surface cells."""
    lines = list(VERIFICATION_HEADER)
    quantities = (("Cw", "Cw"), ("Cw_wave_cut", "Cw, wave cut"), ("sinkage_over_L", "sinkage/L"),
                  ("trim_rad", "trim (rad)"))
    by_case = {}
    for r in rows("steady/grid_convergence.csv"):
        if r["converged"] == "true":
            by_case.setdefault(r["case"], []).append(r)
    for case, levels in by_case.items():
        finest = levels[-3:]
        spacings = [grid_verification.representative_spacing(int(r["hull_panels_wetted"]) + int(r["free_surface_cells"]))
                    for r in finest]
        for i, (key, quantity) in enumerate(quantities):
            label = GRID_STUDY_CASES.get(case, case) if i == 0 else " "
            lines.append(verification_row(label, quantity, [float(r[key]) for r in finest], spacings, ".3e"))
    return lines


def band_convergence(csv_name):
    """Sec. 5.7: the RAO peaks on three grids with square unsteady cells out to 0.3 Lpp,
    and their grid verification (grid_verification.py)."""
    levels = ("medium", "fine", "finer")
    table, sizes = rao_peaks(csv_name, levels)
    lines = ["| variant | mode | " + " | ".join(f"{l} ({sizes[l]})" for l in levels) + " | fine to finer | R | convergence | uncertainty of the finest |",
             "|---|---|---|---|---|---|---|---|---|"]
    for variant in ("full", "classical"):
        for mode in ("heave", "pitch"):
            finest = [table[(variant, mode, l)] for l in levels]
            cells = [f"{float(r['peak_amplitude_nd']):.3f} at {float(r['peak_omega_nd']):.2f}" for r in finest]
            change = float(finest[-1]["change_pct"])
            text = f"{change:+.1f} %"
            spacings = [grid_verification.representative_spacing(int(r["hull_panels"]) + int(r["surface_points"]))
                        for r in finest]
            ratio, kind, order, extrapolated, estimate = verification_cells(
                [float(r["peak_amplitude_nd"]) for r in finest], spacings, ".3f")
            if kind == "monotone" and order:
                estimate += f" (order {order}, extrapolated {extrapolated})"
            lines.append(f"| {variant} | {mode} | " + " | ".join(cells) +
                         f" | {'**' + text + '**' if abs(change) >= 5 else text} | {ratio} | {kind} | {estimate} |")
    return lines


def s175_band_convergence():
    """The square-band study with the unsteady sources as high as the steady ones (1.5 spacings)."""
    return band_convergence("seakeeping/s175_band_convergence.csv")


def s175_band_h2_convergence():
    """The same levels with the unsteady sources 2 spacings high."""
    return band_convergence("seakeeping/s175_band_h2_convergence.csv")


def graded_rao_verification(csv_name):
    """Sec. 5.7: grid verification of the RAO peaks on the three finest of the four
    grids; h = N^(-1/2), N the hull panels and free-surface points."""
    lines = list(VERIFICATION_HEADER)
    lines[0] = lines[0].replace("| case |", "| variant |").replace("| quantity |", "| peak |")
    table, _ = rao_peaks(csv_name, ("medium", "fine", "finer"))
    for variant in ("full", "classical"):
        for i, mode in enumerate(("heave", "pitch")):
            finest = [table[(variant, mode, level)] for level in ("medium", "fine", "finer")]
            spacings = [grid_verification.representative_spacing(int(r["hull_panels"]) + int(r["surface_points"]))
                        for r in finest]
            lines.append(verification_row(variant if i == 0 else " ", mode,
                                          [float(r["peak_amplitude_nd"]) for r in finest], spacings, ".3f"))
    return lines


def s175_grid_verification():
    return graded_rao_verification("seakeeping/s175_grid_convergence.csv")


def s175_wall_sided_grid_verification():
    return graded_rao_verification("seakeeping/s175_wall_sided_grid_convergence.csv")


def unit_test_figures():
    """Appendix: what every unit test printed in the last report run."""
    with open(os.path.join(RESULTS, "unit_test_figures.txt")) as f:
        lines = [l.rstrip("\n") for l in f if not l.startswith("#")]
    return ["```"] + lines + ["```"]


TABLES = {"unit_test_figures": unit_test_figures, "thin_ship": thin_ship, "thin_ship_beam": thin_ship_beam,
          "discrete_michell": discrete_michell, "thin_ship_sheet_height": thin_ship_sheet_height,
          "wigley_cw": wigley_cw, "wigley_profile": wigley_profile,
          "steady_grid_convergence": steady_grid_convergence, "wigley_trim_split": wigley_trim_split,
          "s175_paper": s175_paper,
          "wigley3_means": wigley3_means, "s175_variants": s175_variants,
          "s175_grid_convergence": s175_grid_convergence, "steady_grid_verification": steady_grid_verification,
          "s175_grid_verification": s175_grid_verification, "s175_band_convergence": s175_band_convergence,
          "s175_band_h2_convergence": s175_band_h2_convergence,
          "s175_wall_sided_grid_convergence": s175_wall_sided_grid_convergence,
          "s175_wall_sided_grid_verification": s175_wall_sided_grid_verification}
BLOCK = re.compile(r"(<!-- begin generated: (\w+) -->\n)(.*?)(<!-- end generated: \2 -->)", re.S)


def main():
    check = sys.argv[1:] == ["--check"]
    if sys.argv[1:] not in ([], ["--check"]):
        sys.exit(__doc__)
    with open(DOC) as f:
        text = f.read()
    seen = []

    def replace(match):
        name = match.group(2)
        if name not in TABLES:
            sys.exit(f"{DOC}: unknown generated block '{name}' (known: {', '.join(TABLES)})")
        seen.append(name)
        return match.group(1) + "\n".join(TABLES[name]()) + "\n" + match.group(4)

    new = BLOCK.sub(replace, text)
    missing = sorted(set(TABLES) - set(seen))
    if missing:
        sys.exit(f"{DOC}: no block for {', '.join(missing)}")
    if check:
        if new != text:
            print(f"{DOC}: generated tables differ from validation/results (run scripts/validation-report.sh)")
            return 1
        print(f"{DOC}: the {len(seen)} generated tables match validation/results")
        return 0
    if new != text:
        with open(DOC + ".tmp", "w") as f:
            f.write(new)
        os.replace(DOC + ".tmp", DOC)
    print(f"rendered {len(seen)} tables into {os.path.relpath(DOC, ROOT)}: {', '.join(seen)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
