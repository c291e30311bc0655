#!/usr/bin/python3
"""Which terms of the full variant's surge, heave and pitch equations set its surge in long
head waves (docs/validation.md sec. 5.6): the equations rebuilt from a run's results.nc, then
solved again with one group of the full variant's terms replaced by the classical variant's.

Usage: /usr/bin/python3 validation/seakeeping/surge_equation_parts.py RESULTS_DIR OMEGA_ND
  RESULTS_DIR: `seakeep run` output of a case with the variants full and classical, head
  seas (for example validation/seakeeping/cases/s175_surge_correction.yaml with
  `variants: [full, classical]`); OMEGA_ND: one of its omega sqrt(L/g).

The equations are those of docs/netcdf.md, (-omega_e^2 (M + A) + i omega_e B + K) u = F_exc,
about the centre of gravity, plus the surge correction's damping R' - (1-t)(1-w) T' from
summary.json; its two wave terms are left out, so the rebuilt motions differ a little from
the run's (both are printed).
"""
import json
import math
import os
import sys

import numpy as np
import xarray as xr

SURGE, HEAVE, PITCH = 0, 2, 4
LONGITUDINAL = [SURGE, HEAVE, PITCH]


def complex_of(da):
    return da.sel(complex="re").values + 1j * da.sel(complex="im").values


def equations(ds, variant, w, damping):
    """(Z, F, rao) of one variant at the wave frequency index w: Z u = F over the six modes."""
    omega_e = float(ds.encounter_omega.isel(wave_direction=0, omega=w))
    # added_mass[..., radiating j, influenced k]: the force on k per unit motion of j.
    a = ds.added_mass.sel(variant=variant).isel(wave_direction=0, omega=w).values.T
    b = ds.radiation_damping.sel(variant=variant).isel(wave_direction=0, omega=w).values.T
    m = ds.inertia_matrix.sel(variant=variant).values
    k = ds.hydrostatic_stiffness.sel(variant=variant).values  # force = -K u
    z = -omega_e**2 * (m + a) + 1j * omega_e * b + k
    z[SURGE, SURGE] += 1j * omega_e * damping
    f = complex_of(ds.excitation_force.sel(variant=variant).isel(wave_direction=0, omega=w))
    rao = complex_of(ds.RAO.sel(variant=variant).isel(wave_direction=0, omega=w))
    return z, f, rao


def longitudinal(z, f, wavenumber):
    """surge/A, heave/A, pitch/(kA) of the surge-heave-pitch block."""
    u = np.linalg.solve(z[np.ix_(LONGITUDINAL, LONGITUDINAL)], f[LONGITUDINAL])
    return abs(u[0]), abs(u[1]), abs(u[2]) / wavenumber


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    folder, omega_nd = sys.argv[1], float(sys.argv[2])
    ds = xr.open_dataset(os.path.join(folder, "results.nc"))
    with open(os.path.join(folder, "summary.json")) as fh:
        summary = json.load(fh)
    sc = summary["surge_correction"]
    damping = sc["resistance_slope_N_s_m"] - sc["thrust_slope_N_s_m"] if sc["enabled"] else 0.0
    length, g = float(ds.ship_length), float(ds.g)
    omegas = ds.omega.values * math.sqrt(length / g)
    w = int(np.argmin(abs(omegas - omega_nd)))
    if abs(omegas[w] - omega_nd) > 1e-3:
        sys.exit(f"{folder}: omega sqrt(L/g) {omega_nd} not among {np.round(omegas, 3)}")
    wavenumber = float(ds.omega.values[w]) ** 2 / g
    full = equations(ds, "full", w, damping)
    classical = equations(ds, "classical", w, damping)

    print(f"omega sqrt(L/g) {omegas[w]:.3f}, surge damping {damping:.4g} N s/m (the correction's wave terms left out)")
    for name, (z, f, rao) in (("full", full), ("classical", classical)):
        run = (abs(rao[SURGE]), abs(rao[HEAVE]), abs(rao[PITCH]) / wavenumber)
        s, h, p = longitudinal(z, f, wavenumber)
        print(f"{name:9s}: rebuilt surge/A {s:.3f}, heave/A {h:.3f}, pitch/(kA) {p:.3f}; "
              f"the run's {run[0]:.3f}, {run[1]:.3f}, {run[2]:.3f}")
    swaps = [
        ("the surge exciting force", [], True),
        ("Z11 (surge inertia, damping, stiffness)", [(SURGE, SURGE)], False),
        ("the surge force per unit heave and pitch, Z13 and Z15", [(SURGE, HEAVE), (SURGE, PITCH)], False),
        ("the heave force and pitch moment per unit surge, Z31 and Z51", [(HEAVE, SURGE), (PITCH, SURGE)], False),
        ("the heave-pitch block", [(HEAVE, HEAVE), (HEAVE, PITCH), (PITCH, HEAVE), (PITCH, PITCH)], False),
    ]
    print("the full variant with one group of terms the classical variant's:")
    for label, entries, surge_force in swaps:
        z, f = full[0].copy(), full[1].copy()
        for a, b in entries:
            z[a, b] = classical[0][a, b]
        if surge_force:
            f[SURGE] = classical[1][SURGE]
        s, h, p = longitudinal(z, f, wavenumber)
        print(f"  {label}: surge/A {s:.3f}, heave/A {h:.3f}, pitch/(kA) {p:.3f}")
    for label, (a, b) in (("Z13", (SURGE, HEAVE)), ("Z15", (SURGE, PITCH))):
        print(f"  {label}: full {full[0][a, b]:.4g}, classical {classical[0][a, b]:.4g}")


if __name__ == "__main__":
    main()
