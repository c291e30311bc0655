#!/usr/bin/python3
"""Journée's (1992) Wigley III in head waves: our `seakeep run` results against his
experiments and against PDStrip (strip theory), as tables and figures.

Usage (Debian's python; matplotlib is needed only for the figures):
    /usr/bin/python3 validation/seakeeping/compare_wigley3.py [--tables DIR] [--figures DIR]
        [--no-plots] [RESULTS_DIR ...]

RESULTS_DIR is the output folder of one `seakeep run` of examples/wigley3_journee.yaml at
one Froude number (raos.csv, coefficients.csv, excitation.csv; give one folder per Fn).
The Fn of a folder is derived from raos.csv itself: in waves of heading mu,
omega_e = omega - k U cos(mu), so U = (omega - omega_e) / (k cos mu) on every row with
|cos mu| > 0.5, Fn = U / sqrt(g L); the rows must agree to 1e-3 in Fn. Folders are
matched to the experiments by Fn rounded to 0.01. Every variant found in the files
(full, classical, fixed_attitude, no_surge_correction) gets its own rows and curve.
Without RESULTS_DIR the script prints PDStrip against the experiments and writes nothing.

Defaults: tables to validation/results/seakeeping/, figures to docs/figures/, relative to the
repository. Tables (columns quantity,Fn,variant,frequency_name,frequency,experiment,ours,
pdstrip,ours_error_pct,pdstrip_error_pct): wigley3_heave_rao.csv, wigley3_heave_coefficients.csv,
wigley3_wave_loads.csv, wigley3_pitch_damping.csv, wigley3_zero_speed.csv (Fn 0; ours only
from a Fn 0 folder), and wigley3_summary.csv (mean absolute errors). Figures:
seakeeping_wigley3_{heave_rao,pitch_rao,heave_coefficients,wave_loads,pitch_damping}.png, and
seakeeping_wigley3_zero_speed.png when a Fn 0 folder is given. Without matplotlib: tables only.

Inputs read (column names as fixed for `seakeep run`; '#' lines before the column line are
comments; further columns are ignored):
  raos.csv         variant,heading_deg,omega_rad_s,omega_e_rad_s,omega_nd,lambda_over_L,tau,
                   mode,amplitude_nd,phase_deg   (|u|/A translations, |u|/(kA) rotations, at the CG)
  coefficients.csv variant,omega_e_rad_s,radiating_mode,influenced_mode,added_mass,damping
                   (SI, about the CG; modes by name, surge..yaw, or number 1..6)
  excitation.csv   variant,heading_deg,omega_rad_s,omega_e_rad_s,mode,amplitude,phase_deg
                   (force per metre of wave amplitude N/m, moment N m/m, about the CG)
Only heading 180 deg (head seas) is used.

Conversions to Journée's normalisations (the headers of the reference files; L = Lpp):
  heave RAO           z_a / zeta_a = amplitude_nd of heave                    vs lambda/L
  pitch RAO           theta_a / (2 pi zeta_a / L) = amplitude_nd of pitch * L / lambda
                      (amplitude_nd = theta_a / (k zeta_a), k = 2 pi / lambda)  vs lambda/L
  A33''               A33 / (rho V)                                            vs omega_e sqrt(L/g)
  B33''               B33 / (rho V) * sqrt(L/g)                                vs omega_e sqrt(L/g)
  B55''               B55 / (rho V L^2) * sqrt(L/g)                            vs omega_e sqrt(L/g)
  heave force X3''    |X3| / (C33 zeta_a) = amplitude / C33                    vs lambda/L
  pitch moment X5''   |X5| / (k C55 zeta_a) = amplitude / (k C55), k = omega^2/g vs lambda/L
with rho V = 1000 kg/m3 x 0.0780 m3 (the tabulated displacement of Wigley III) and the
restoring coefficients C33, C55 COMPUTED FROM THE PARTICULARS, not taken from our run: the
hull formula of journee1992_hull_particulars.csv with that file's row III (L, B, d),
integrated exactly (Gauss-Legendre), C33 = rho g A_wp, C55 = rho g (I_L + V z_B - V z_G)
(about midship, which is also the centre of flotation), rho 1000 kg/m3, g 9.81 m/s2 and
z_G = 0 (on the calm waterline: examples/wigley3_journee.yaml and the PDStrip runs). That
gives C33 = 6121.4 N/m and C55 = 2821.9 N m/rad, the values PDStrip's loads file is
normalised with. The normalising constants are thus the same for the experiment, PDStrip
and us; an error in our own hydrostatics shows up in our loads instead of cancelling. If
RESULTS_DIR/summary.json has a key "restoring_matrix" (6 x 6 list of lists, or a map with
the 6 x 6 under "values"; about the CG, rows and columns surge..yaw, N/m, N, N m), its C33 and C55 are printed beside the analytic
ones as a check; they are not used.

Interpolation: our curve (and PDStrip's, which holds the experiment's points exactly) is
interpolated linearly to the experiment's abscissa: lambda/L (from omega_nd: lambda/L =
2 pi / omega_nd^2) where Journée tabulates against wave length, the non-dimensional
encounter frequency omega_e sqrt(L/g) for A33, B33 and B55. No extrapolation: a point
outside our frequency range is left empty.

Errors: 100 (value / experiment - 1), signed, in the tables; the summary gives the mean of
their absolute values per quantity and Fn (and over all Fn where there are several).
"""
import argparse
import csv
import json
import math
import pathlib
import sys

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
REF = REPO / "validation/reference/wigley"
RHO, G, Z_G = 1000.0, 9.81, 0.0  # fresh water; g as in the case file; CG on the waterline
HEADING = 180.0
MODES = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
VARIANT_ORDER = ["full", "classical", "fixed_attitude", "no_surge_correction"]
TABLE_COLUMNS = ["quantity", "Fn", "variant", "frequency_name", "frequency", "experiment", "ours",
                 "pdstrip", "ours_error_pct", "pdstrip_error_pct"]


# ---------------------------------------------------------------------------------- input
def read_csv(path):
    """Rows of a CSV whose column line may be preceded by '#' comment lines, as dicts."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#") and line.strip()]
    return list(csv.DictReader(lines))


def num(text):
    return float(text) if text not in ("", None) else math.nan


def mode_index(text):
    """0-based mode index from a name (surge..yaw) or a number 1..6."""
    t = text.strip().lower()
    if t in MODES:
        return MODES.index(t)
    if t.isdigit() and 1 <= int(t) <= 6:
        return int(t) - 1
    raise ValueError(f"unknown mode '{text}'")


class Particulars:
    """Wigley III from journee1992_hull_particulars.csv and exact integrals of its formula."""

    def __init__(self, path=REF / "journee1992_hull_particulars.csv", hull="III"):
        row = next(r for r in read_csv(path) if r["hull"] == hull)
        self.source = f"{path.name}, row {hull}"
        self.L, self.B, self.d = num(row["L_m"]), num(row["B_m"]), num(row["d_m"])
        self.alpha = num(row["alpha"])
        self.V_tab = num(row["displacement_m3"])
        # Half-breadth y = B/2 eta(xi, zeta), xi = 2x/L, zeta = z/d, eta from the file's header.
        xi, wx = np.polynomial.legendre.leggauss(40)
        zt, wz = np.polynomial.legendre.leggauss(40)
        zt, wz = 0.5 * (zt + 1), 0.5 * wz  # zeta in [0, 1] (depth below the waterline / d)

        def eta(x, z):
            return (1 - z**2) * (1 - x**2) * (1 + 0.2 * x**2) + self.alpha * z**2 * (1 - z**8) * (1 - x**2)**4

        hx = self.L / 2
        e_wp = eta(xi, 0.0)
        self.Awp = float(np.sum(wx * self.B * e_wp) * hx)                 # int 2 y dx
        self.I_L = float(np.sum(wx * self.B * e_wp * (hx * xi)**2) * hx)   # int 2 y x^2 dx
        X, Z = np.meshgrid(xi, zt, indexing="ij")
        W = np.outer(wx, wz) * self.B * eta(X, Z) * hx * self.d            # section area elements
        self.V = float(np.sum(W))
        self.z_B = float(-np.sum(W * Z * self.d) / self.V)
        self.rhoV = RHO * self.V_tab                                       # Journée's rho Vol
        self.C33 = RHO * G * self.Awp
        self.C55 = RHO * G * (self.I_L + self.V * self.z_B - self.V * Z_G)
        self._eta = eta

    def froude_krylov_heave(self, k):
        """|X3|/(C33 zeta_a) of the undisturbed head wave on the hull at rest: by the
        divergence theorem, rho g [int_wp cos(kx) dA - k int_V e^{kz} cos(kx) dV] / C33
        (the hull is symmetric fore and aft, so the sine parts cancel)."""
        xi, wx = np.polynomial.legendre.leggauss(80)
        zt, wz = np.polynomial.legendre.leggauss(40)
        zt, wz = 0.5 * (zt + 1), 0.5 * wz
        hx = self.L / 2
        x = hx * xi
        waterplane = np.sum(wx * self.B * self._eta(xi, 0.0) * np.cos(k * x)) * hx
        X, Z = np.meshgrid(xi, zt, indexing="ij")
        dV = np.outer(wx, wz) * self.B * self._eta(X, Z) * hx * self.d
        volume = np.sum(dV * np.exp(-k * Z * self.d) * np.cos(k * hx * X))
        return float(RHO * G * (waterplane - k * volume) / self.C33)


# ------------------------------------------------------------------------ reference data
def reference():
    """Experiment points and PDStrip curves, in Journée's normalisations."""
    ref = {"files": []}

    def load(name):
        ref["files"].append(name)
        return read_csv(REF / name)

    exp = {}
    # (quantity, Fn) -> list of (abscissa, value); abscissa name per quantity below.
    for r in load("journee1992_wigley3_heave_rao_head_waves.csv"):
        exp.setdefault(("heave_rao", round(num(r["Fn"]), 2)), []).append(
            (num(r["lambda_over_L"]), num(r["heave_rao_za_over_zetaa"])))
    for r in load("journee1992_wigley3_fn030_forced_heave_coeffs.csv"):  # Fn 0.30 (file header)
        exp.setdefault(("A33", 0.3), []).append((num(r["omega_e_nondim"]), num(r["A33_over_rhoVol"])))
        exp.setdefault(("B33", 0.3), []).append((num(r["omega_e_nondim"]), num(r["B33_over_rhoVol_sqrtLg"])))
    for r in load("journee1992_wigley3_fn030_wave_loads.csv"):  # Fn 0.30, restrained (file header)
        exp.setdefault(("heave_force", 0.3), []).append((num(r["lambda_over_L"]), num(r["X3_over_C33_zeta"])))
        exp.setdefault(("pitch_moment", 0.3), []).append((num(r["lambda_over_L"]), num(r["X5_over_kC55_zeta"])))
    for r in load("journee1992_wigley3_pitch_damping_fn.csv"):
        if r["hull"] == "III":
            exp.setdefault(("B55", round(num(r["Fn"]), 2)), []).append(
                (num(r["omega_e_nondim"]), num(r["B55_nondim"])))
    for r in load("journee1992_zero_speed_heave_pitch.csv"):
        if r["hull"] == "III":
            exp.setdefault(("heave_rao", 0.0), []).append(
                (num(r["lambda_over_L"]), num(r["heave_za_over_zetaa"])))
            exp.setdefault(("pitch_rao", 0.0), []).append(
                (num(r["lambda_over_L"]), num(r["pitch_theta_over_2pi_zeta_over_L"])))
    ref["experiment"] = exp

    pd = {}  # (quantity, Fn) -> (x array, y array), sorted by x
    motions = load("pdstrip_wigley3_journee_headseas.csv")
    loads = load("pdstrip_wigley3_journee_loads_coeffs.csv")

    def curve(rows, key, xcol, ycol):
        pts = sorted((num(r[xcol]), num(r[ycol])) for r in rows)
        pd[key] = (np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))

    for fn in sorted({round(num(r["Fn"]), 2) for r in motions}):
        sel = [r for r in motions if round(num(r["Fn"]), 2) == fn and abs(num(r["heading_deg"]) - HEADING) < 1e-6]
        curve(sel, ("heave_rao", fn), "lambda_over_L", "heave_amp_over_A")
        curve(sel, ("pitch_rao", fn), "lambda_over_L", "pitch_journee_theta_over_2piA_over_L")
    for fn in sorted({round(num(r["Fn"]), 2) for r in loads}):
        sel = [r for r in loads if round(num(r["Fn"]), 2) == fn]
        curve(sel, ("A33", fn), "omega_e_nd", "A33_nd")
        curve(sel, ("B33", fn), "omega_e_nd", "B33_nd")
        curve(sel, ("heave_force", fn), "lambda_over_L", "X3_norm")
        curve(sel, ("pitch_moment", fn), "lambda_over_L", "X5_CoG_norm")
    ref["pdstrip"] = pd
    return ref


QUANTITIES = {
    # name: (abscissa name, label of the normalised quantity, table file stem)
    "heave_rao": ("lambda_over_L", "heave z_a/ζ_a  (–)", "heave_rao"),
    "pitch_rao": ("lambda_over_L", "pitch θ_a/(2π ζ_a/L)  (–)", "zero_speed"),
    "A33": ("omega_e_nd", "A33/(ρV)  (–)", "heave_coefficients"),
    "B33": ("omega_e_nd", "B33/(ρV)·√(L/g)  (–)", "heave_coefficients"),
    "B55": ("omega_e_nd", "B55/(ρVL²)·√(L/g)  (–)", "pitch_damping"),
    "heave_force": ("lambda_over_L", "|X3|/(C33 ζ_a)  (–)", "wave_loads"),
    "pitch_moment": ("lambda_over_L", "|X5|/(k C55 ζ_a)  (–)", "wave_loads"),
}


# ------------------------------------------------------------------------------ our runs
def load_run(folder, hull):
    """One `seakeep run` folder: Fn and, per variant, curves in Journée's normalisations."""
    folder = pathlib.Path(folder)
    sqLg = math.sqrt(hull.L / G)
    raos = read_csv(folder / "raos.csv")
    if not raos:
        raise SystemExit(f"{folder}/raos.csv: no rows")
    # Fn from omega and omega_e, and a check that the run is the 3 m model.
    fns, low_tau = [], 0
    for r in raos:
        w, we, mu = num(r["omega_rad_s"]), num(r["omega_e_rad_s"]), math.radians(num(r["heading_deg"]))
        if abs(num(r["omega_nd"]) / w - sqLg) > 1e-4 * sqLg:
            raise SystemExit(f"{folder}/raos.csv: omega_nd/omega = {num(r['omega_nd']) / w:.6g}, not "
                             f"sqrt(L/g) = {sqLg:.6g} for L = {hull.L} m, g = {G}: not Journée's model?")
        if abs(math.cos(mu)) > 0.5:
            k = w * w / G
            fns.append((w - we) / (k * math.cos(mu)) / math.sqrt(G * hull.L))
        if num(r["tau"]) <= 0.25:
            low_tau += 1
    if not fns:
        raise SystemExit(f"{folder}/raos.csv: no head or following-sea rows to derive Fn from")
    fn = float(np.median(fns))
    if max(fns) - min(fns) > 1e-3:
        raise SystemExit(f"{folder}/raos.csv: rows disagree on Fn ({min(fns):.4f} to {max(fns):.4f}); "
                         "one Fn per folder")
    if abs(fn - round(fn, 2)) > 2e-3:
        print(f"warning: {folder}: Fn {fn:.4f} is not close to a multiple of 0.01", file=sys.stderr)
    if low_tau:
        print(f"warning: {folder}/raos.csv: {low_tau} rows with tau <= 0.25 (outside the radiation "
              "condition's range, method.md sec. 2)", file=sys.stderr)

    run = {"folder": str(folder), "Fn": fn, "variants": {}}

    def slot(variant):
        return run["variants"].setdefault(variant, {})

    def head(r):
        return abs(num(r["heading_deg"]) - HEADING) < 1e-6

    def add(variant, quantity, x, y):
        slot(variant).setdefault(quantity, []).append((x, y))

    for r in raos:
        if not head(r):
            continue
        m = mode_index(r["mode"])
        lam = 2 * math.pi / num(r["omega_nd"])**2
        if m == 2:
            add(r["variant"], "heave_rao", lam, num(r["amplitude_nd"]))
        elif m == 4:
            add(r["variant"], "pitch_rao", lam, num(r["amplitude_nd"]) / lam)
    path = folder / "coefficients.csv"
    if path.exists():
        for r in read_csv(path):
            i, j = mode_index(r["radiating_mode"]), mode_index(r["influenced_mode"])
            x = num(r["omega_e_rad_s"]) * sqLg
            if (i, j) == (2, 2):
                add(r["variant"], "A33", x, num(r["added_mass"]) / hull.rhoV)
                add(r["variant"], "B33", x, num(r["damping"]) / hull.rhoV * sqLg)
            elif (i, j) == (4, 4):
                add(r["variant"], "B55", x, num(r["damping"]) / (hull.rhoV * hull.L**2) * sqLg)
    else:
        print(f"warning: {path} missing", file=sys.stderr)
    path = folder / "excitation.csv"
    if path.exists():
        for r in read_csv(path):
            if not head(r):
                continue
            m = mode_index(r["mode"])
            w = num(r["omega_rad_s"])
            lam = 2 * math.pi * G / (w * w) / hull.L
            if m == 2:
                add(r["variant"], "heave_force", lam, num(r["amplitude"]) / hull.C33)
                if "froude_krylov_amplitude" in r:  # the incident-wave part alone
                    add(r["variant"], "heave_force_froude_krylov", lam,
                        num(r["froude_krylov_amplitude"]) / hull.C33)
            elif m == 4:
                add(r["variant"], "pitch_moment", lam, num(r["amplitude"]) / (w * w / G * hull.C55))
    else:
        print(f"warning: {path} missing", file=sys.stderr)
    for variant, curves in run["variants"].items():
        for q, pts in curves.items():
            pts = sorted(set(pts))
            xs = np.array([p[0] for p in pts])
            if len(xs) > 1 and np.any(np.diff(xs) <= 1e-12 * abs(xs).max()):
                raise SystemExit(f"{folder}: variant {variant}, {q}: two different values at one frequency")
            curves[q] = (xs, np.array([p[1] for p in pts]))
    summary = folder / "summary.json"
    if summary.exists():
        try:
            c = json.loads(summary.read_text()).get("restoring_matrix")
            if isinstance(c, dict):  # {"units": ..., "values": 6 x 6}, as hydrostatics.json has it
                c = c.get("values")
            if c:
                print(f"{folder}: restoring_matrix in summary.json: C33 {c[2][2]:.6g} N/m "
                      f"({100 * (c[2][2] / hull.C33 - 1):+.2f} % from the analytic {hull.C33:.6g}), "
                      f"C55 {c[4][4]:.6g} N m ({100 * (c[4][4] / hull.C55 - 1):+.2f} % from {hull.C55:.6g}); "
                      "not used for the normalisation")
        except (ValueError, TypeError, IndexError, KeyError, AttributeError) as e:
            print(f"warning: {summary}: restoring_matrix unreadable ({e})", file=sys.stderr)
    return run


def at(curve, x):
    """Linear interpolation of a sorted curve at x; nan outside its range (no extrapolation)."""
    if curve is None:
        return math.nan
    xs, ys = curve
    tol = 1e-9 * max(1.0, abs(x))
    if len(xs) == 0 or x < xs[0] - tol or x > xs[-1] + tol:
        return math.nan
    return float(np.interp(x, xs, ys))


def err(value, experiment):
    return 100 * (value / experiment - 1) if not math.isnan(value) else math.nan


# ------------------------------------------------------------------------------- tables
def build_tables(ref, runs):
    """Rows of the comparison tables, with ours from each run's variants."""
    by_fn = {round(r["Fn"], 2): r for r in runs}
    rows = []
    for (q, fn), points in sorted(ref["experiment"].items(), key=lambda kv: (
            kv[0][1] == 0, list(QUANTITIES).index(kv[0][0]), kv[0][1])):
        xname = QUANTITIES[q][0]
        pd_curve = ref["pdstrip"].get((q, fn))
        run = by_fn.get(fn)
        variants = sorted(run["variants"], key=lambda v: (VARIANT_ORDER + [v]).index(v)) if run else [""]
        for variant in variants:
            mine = run["variants"][variant].get(q) if run else None
            for x, e in points:
                o, p = at(mine, x), at(pd_curve, x)
                rows.append({"quantity": q, "Fn": fn, "variant": variant, "frequency_name": xname,
                             "frequency": x, "experiment": e, "ours": o, "pdstrip": p,
                             "ours_error_pct": err(o, e), "pdstrip_error_pct": err(p, e)})
    return rows


def summarise(rows):
    """Mean absolute error per (quantity, Fn, variant), plus over all Fn where there are several."""
    groups = {}
    for r in rows:
        groups.setdefault((r["quantity"], r["Fn"], r["variant"]), []).append(r)
        if r["Fn"] > 0:  # "all": the forward speeds together (zero speed is another experiment)
            groups.setdefault((r["quantity"], "all", r["variant"]), []).append(r)
    out = []
    order = list(QUANTITIES)
    for (q, fn, variant), sel in sorted(groups.items(), key=lambda kv: (
            kv[0][1] == 0, order.index(kv[0][0]), kv[0][1] == "all", 0 if kv[0][1] == "all" else kv[0][1],
            (VARIANT_ORDER + [kv[0][2]]).index(kv[0][2]))):
        if fn == "all" and len({r["Fn"] for r in sel}) < 2:
            continue
        o = [abs(r["ours_error_pct"]) for r in sel if not math.isnan(r["ours_error_pct"])]
        p = [abs(r["pdstrip_error_pct"]) for r in sel if not math.isnan(r["pdstrip_error_pct"])]
        out.append({"quantity": q, "Fn": fn, "variant": variant, "points": len(sel),
                    "ours_points": len(o), "ours_mean_abs_error_pct": float(np.mean(o)) if o else math.nan,
                    "pdstrip_points": len(p),
                    "pdstrip_mean_abs_error_pct": float(np.mean(p)) if p else math.nan})
    return out


def fmt(v, digits=4):
    if isinstance(v, str):
        return v
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    if isinstance(v, int):
        return str(v)
    return f"{v:.{digits}g}" if abs(v) >= 1e-3 or v == 0 else f"{v:.3e}"


def pct(v):
    """A percentage for the printed tables: two decimals, empty when missing."""
    return "" if math.isnan(v) else f"{v:+.2f}" if v < 0 else f"{v:.2f}"


def fmt_fn(fn):
    return fn if isinstance(fn, str) else f"{fn:.2f}"


def print_tables(rows, summary):
    header = f"{'quantity':<13}{'Fn':>5} {'variant':<20}{'abscissa':<15}{'experiment':>11}{'ours':>9}" \
             f"{'pdstrip':>9}{'ours err %':>11}{'pdstrip err %':>14}"
    last = None
    for r in rows:
        key = (r["quantity"], r["Fn"], r["variant"])
        if key != last:
            print("\n" + header)
            last = key
        print(f"{r['quantity']:<13}{fmt_fn(r['Fn']):>5} {r['variant'] or '-':<20}"
              f"{r['frequency_name'] + ' ' + fmt(r['frequency']):<20}{fmt(r['experiment']):>11}"
              f"{fmt(r['ours']):>9}{fmt(r['pdstrip']):>9}{pct(r['ours_error_pct']):>11}"
              f"{pct(r['pdstrip_error_pct']):>14}")
    print("\nSummary: mean |error| against the experiment (%)")
    print(f"{'quantity':<13}{'Fn':>5} {'variant':<20}{'points':>7}{'ours':>9}{'pdstrip':>9}")
    for s in summary:
        print(f"{s['quantity']:<13}{fmt_fn(s['Fn']):>5} {s['variant'] or '-':<20}{s['points']:>7}"
              f"{pct(s['ours_mean_abs_error_pct']):>9}{pct(s['pdstrip_mean_abs_error_pct']):>9}"
              + ("" if s["ours_points"] in (0, s["points"]) else f"   (ours at {s['ours_points']} points)"))


def print_heave_force_split(ref, runs, hull):
    """The restrained heave force at the measured wavelengths against the exact Froude-Krylov
    force of the hull at rest (the undisturbed wave alone): how much of it the rest of the
    problem (diffraction, and at speed the steady-flow terms) takes off, in ours, in the
    experiment and in PDStrip. Our own Froude-Krylov part beside it; the classical variant's
    is the exact one to 0.1 % (tests/froude_krylov_test.cpp)."""
    lines = []
    for run in runs:
        fn = round(run["Fn"], 2)
        points = ref["experiment"].get(("heave_force", fn))
        pd_curve = ref["pdstrip"].get(("heave_force", fn))
        for variant, curves in run["variants"].items():
            fk, total = curves.get("heave_force_froude_krylov"), curves.get("heave_force")
            if not points or fk is None or total is None:
                continue
            for x, e in points:
                exact = hull.froude_krylov_heave(2 * math.pi / (x * hull.L))
                f, t, p = at(fk, x), at(total, x), at(pd_curve, x)
                lines.append(f"{fmt_fn(fn):>5} {variant:<16}{fmt(x):>7}{fmt(exact):>9}{fmt(f):>9}{fmt(t):>9}"
                             f"{fmt(e):>9}{fmt(p):>9}{100 * (1 - t / exact):>9.1f}{100 * (1 - e / exact):>9.1f}"
                             f"{100 * (1 - p / exact):>9.1f}")
    if lines:
        print("\nHeave force |X3|/(C33 zeta_a) against the exact Froude-Krylov force on the hull at rest "
              "(FK exact); 'off': % of it that the whole force is below it")
        print(f"{'Fn':>5} {'variant':<16}{'lam/L':>7}{'FK exact':>9}{'our FK':>9}{'ours':>9}{'exper.':>9}"
              f"{'PDStrip':>9}{'off ours':>9}{'off exp.':>9}{'off PDS':>9}")
        print("\n".join(lines))


def write_tables(folder, rows, summary, ref, runs, hull):
    folder.mkdir(parents=True, exist_ok=True)
    common = [
        "Journée (1992) Wigley III, head seas: ours (seakeep run) against the experiment and PDStrip",
        "written by validation/seakeeping/compare_wigley3.py (its docstring defines every conversion)",
        "runs: " + ("; ".join(f"{r['folder']} (Fn {r['Fn']:.4f} from omega, omega_e)" for r in runs) or "none"),
        "reference files (validation/reference/wigley/): " + ", ".join(ref["files"]),
        f"normalisation constants from {hull.source} (exact integrals of the hull formula): rho V = "
        f"{hull.rhoV:.4g} kg, C33 = rho g Awp = {hull.C33:.6g} N/m, C55 = rho g (I_L + V z_B - V z_G) = "
        f"{hull.C55:.6g} N m/rad (rho {RHO:g}, g {G:g}, z_G {Z_G:g} m), L = {hull.L:g} m",
        "frequency: lambda_over_L (wave length / Lpp) or omega_e_nd = omega_e sqrt(L/g) (encounter), "
        "as the experiment is tabulated; ours and PDStrip interpolated linearly to it, never extrapolated",
        "error_pct = 100 (value / experiment - 1); empty where there is no value",
    ]
    stems = {}
    for r in rows:
        stems.setdefault("zero_speed" if r["Fn"] == 0 else QUANTITIES[r["quantity"]][2], []).append(r)
    notes = {
        "heave_rao": "heave RAO z_a/zeta_a (model free to heave and pitch); Journée Table 8-III",
        "heave_coefficients": "forced heave, Fn 0.3: A33/(rho V), B33/(rho V) sqrt(L/g); Journée Table 2-III",
        "wave_loads": "restrained model, Fn 0.3: |X3|/(C33 zeta_a), |X5|/(k C55 zeta_a), k = 2 pi/lambda, "
                      "X5 about the CG (midship, waterline); Journée Table 6-III",
        "pitch_damping": "forced pitch: B55/(rho V L^2) sqrt(L/g) at omega_e_nd 2.2, about the CG; Journée "
                         "Table 3-III (grade B/C); PDStrip's B55 not available",
        "zero_speed": "Fn 0: heave z_a/zeta_a and pitch theta_a/(2 pi zeta_a/L); Journée Table 10-III",
    }
    written = []
    for stem, sel in stems.items():
        path = folder / f"wigley3_{stem}.csv"
        with open(path, "w", newline="") as f:
            for line in common + [notes[stem]]:
                f.write("# " + line + "\n")
            w = csv.writer(f, lineterminator="\n")
            w.writerow(TABLE_COLUMNS)
            for r in sel:
                w.writerow([fmt_fn(r["Fn"]) if c == "Fn" else fmt(r[c], 6) for c in TABLE_COLUMNS])
        written.append(path)
    path = folder / "wigley3_summary.csv"
    cols = ["quantity", "Fn", "variant", "points", "ours_points", "ours_mean_abs_error_pct",
            "pdstrip_points", "pdstrip_mean_abs_error_pct"]
    with open(path, "w", newline="") as f:
        for line in common + ["mean of |error_pct| over the experiment's points, per quantity, Fn and variant"]:
            f.write("# " + line + "\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for s in summary:
            w.writerow([fmt_fn(s["Fn"]) if c == "Fn" else fmt(s[c], 4) for c in cols])
    written.append(path)
    for p in written:
        print(f"wrote {p}")


# ------------------------------------------------------------------------------ figures
def plot_all(folder, ref, runs):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available: tables only, no figures", file=sys.stderr)
        return
    folder.mkdir(parents=True, exist_ok=True)
    colours = {"full": "tab:red", "classical": "tab:blue", "fixed_attitude": "tab:green",
               "no_surge_correction": "tab:purple"}
    by_fn = {round(r["Fn"], 2): r for r in runs}
    hull_title = "Wigley III (Journée 1992, L 3 m)"
    xlabels = {"lambda_over_L": "λ/L  (wave length / Lpp)", "omega_e_nd": "ω_e √(L/g)  (encounter frequency)"}

    def panel(ax, q, fn, note=None):
        xname, ylabel, _ = QUANTITIES[q]
        run = by_fn.get(fn)
        if run:
            for v in sorted(run["variants"], key=lambda v: (VARIANT_ORDER + [v]).index(v)):
                c = run["variants"][v].get(q)
                if c is not None:
                    ax.plot(c[0], c[1], "-", color=colours.get(v, "tab:orange"), lw=1.6, label=f"ours, {v}")
        else:
            ax.text(0.5, 0.97, f"no run of ours at Fn {fn:.1f}", transform=ax.transAxes, ha="center",
                    va="top", fontsize=8, color="0.4")
        p = ref["pdstrip"].get((q, fn))
        if p is not None:
            keep = (p[0] >= 0.75) if xname == "lambda_over_L" else np.ones(len(p[0]), bool)
            ax.plot(p[0][keep], p[1][keep], "--", color="0.25", lw=1.2, label="PDStrip (strip theory)")
        e = ref["experiment"].get((q, fn))
        if e:
            ax.plot([a for a, _ in e], [b for _, b in e], "o", color="k", mfc="white", ms=7, mew=1.5,
                    label="Journée (1992), experiment", zorder=5)
        if note:
            ax.text(0.98, 0.02, note, transform=ax.transAxes, fontsize=7.5, color="0.3", va="bottom",
                    ha="right")
        ax.set_xlabel(xlabels[xname])
        ax.set_ylabel(ylabel)
        ax.set_title(f"{hull_title}, Fn {fn:.1f}, head seas (180°)", fontsize=9.5)
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7.5)

    def save(fig, name, suptitle):
        fig.suptitle(suptitle, fontsize=11)
        fig.tight_layout()
        out = folder / name
        fig.savefig(out, dpi=130)
        plt.close(fig)
        print(f"wrote {out}")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, fn in zip(axes, (0.2, 0.3)):
        panel(ax, "heave_rao", fn)
    save(fig, "seakeeping_wigley3_heave_rao.png", "Heave RAO at the CG, model free to heave and pitch")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, fn in zip(axes, (0.2, 0.3)):
        panel(ax, "pitch_rao", fn, note="no experiment: Journée's pitch at speed was not transcribed")
    save(fig, "seakeeping_wigley3_pitch_rao.png",
         "Pitch RAO at the CG in Journée's normalisation θ_a/(2πζ_a/L) = θ_a/(kζ_a) · L/λ")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    panel(axes[0], "A33", 0.3)
    panel(axes[1], "B33", 0.3)
    save(fig, "seakeeping_wigley3_heave_coefficients.png",
         "Heave added mass and damping (forced heave), ρV = 78.0 kg, against the encounter frequency")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    panel(axes[0], "heave_force", 0.3)
    panel(axes[1], "pitch_moment", 0.3, note="moment about the CG (midship, calm waterline)")
    save(fig, "seakeeping_wigley3_wave_loads.png",
         f"Wave exciting heave force and pitch moment, restrained model "
         f"(C33, C55 analytic, z_G = {Z_G:g})")

    # Pitch damping: Journée gives one frequency, omega_e sqrt(L/g) = 2.2, at three Fn.
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    e = sorted((fn, pts[0]) for (q, fn), pts in ref["experiment"].items() if q == "B55")
    ax.plot([fn for fn, _ in e], [p[1] for _, p in e], "o", color="k", mfc="white", ms=7, mew=1.5,
            label="Journée (1992), experiment", zorder=5)
    for v in VARIANT_ORDER + sorted({v for r in runs for v in r["variants"]} - set(VARIANT_ORDER)):
        pts = [(fn, at(by_fn[fn]["variants"].get(v, {}).get("B55"), p[0])) for fn, p in e if fn in by_fn]
        pts = [(a, b) for a, b in pts if not math.isnan(b)]
        if pts:
            ax.plot([a for a, _ in pts], [b for _, b in pts], "-", marker="s", color=colours.get(v, "tab:orange"),
                    lw=1.6, label=f"ours, {v}")
    ax.text(0.98, 0.02, "PDStrip's B55 not available", transform=ax.transAxes, fontsize=7.5, color="0.3",
            ha="right")
    ax.set_xlabel("Froude number Fn  (–)")
    ax.set_ylabel(QUANTITIES["B55"][1])
    ax.set_title(f"{hull_title}, head seas (180°):\npitch damping at ω_e √(L/g) = 2.2 against Fn "
                 "(about the CG)", fontsize=10)
    ax.set_xlim(0.15, 0.45)
    ax.set_ylim(0, 1.4 * max(ax.get_ylim()[1], max(p[1] for _, p in e)))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper right")
    fig.tight_layout()
    out = folder / "seakeeping_wigley3_pitch_damping.png"
    fig.savefig(out, dpi=130)
    plt.close(fig)
    print(f"wrote {out}")

    if 0.0 in by_fn:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
        panel(axes[0], "heave_rao", 0.0)
        panel(axes[1], "pitch_rao", 0.0)
        save(fig, "seakeeping_wigley3_zero_speed.png", "Heave and pitch RAO at zero speed")


# --------------------------------------------------------------------------------- main
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="*", help="seakeep run output folders, one per Fn")
    ap.add_argument("--tables", type=pathlib.Path, default=REPO / "validation/results/seakeeping")
    ap.add_argument("--figures", type=pathlib.Path, default=REPO / "docs/figures")
    ap.add_argument("--no-plots", action="store_true", help="tables only")
    args = ap.parse_args()

    hull = Particulars()
    print(f"{hull.source}: V {hull.V:.5f} m3 (tabulated {hull.V_tab:g}), Awp {hull.Awp:.5f} m2, "
          f"I_L {hull.I_L:.5f} m4, z_B {hull.z_B / hull.d:.4f} d; C33 {hull.C33:.1f} N/m, "
          f"C55 {hull.C55:.1f} N m (z_G {Z_G:g} m)")
    ref = reference()
    runs = [load_run(d, hull) for d in args.results]
    fns = [round(r["Fn"], 2) for r in runs]
    if len(set(fns)) != len(fns):
        raise SystemExit(f"two results folders at the same Fn: {fns}")
    for r in runs:
        print(f"{r['folder']}: Fn {r['Fn']:.4f}, variants {', '.join(r['variants']) or 'none'}")
    rows = build_tables(ref, runs)
    summary = summarise(rows)
    print_tables(rows, summary)
    print_heave_force_split(ref, runs, hull)
    if not runs:
        print("\n(no results folders: nothing written)")
        return
    write_tables(args.tables, rows, summary, ref, runs, hull)
    if not args.no_plots:
        plot_all(args.figures, ref, runs)


if __name__ == "__main__":
    main()
