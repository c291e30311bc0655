#!/usr/bin/python3
"""Where along the hull the steady pressure lifts, trims and pushes the ship.

Usage: /usr/bin/python3 validation/steady/hull_loads_by_station.py RUN_DIR [RUN_DIR ...]
           [--edges X0,X1,...]
RUN_DIR: the output folder of `seakeep steady` (its steady_hull.vtk: the wetted half hull at
the steady attitude, per panel its area, role and pressure p0, the earth frame of
docs/conventions.md). Prints, per run and per x bin (edges in m, default from stern to bow
of the S-175), the vertical force F_z = -int p0 n_z dS, the pitch moment about the
origin M_y = -int p0 (z n_x - x n_z) dS (+ bow down) and the surge force F_x = -int p0 n_x dS
(+ forward; its total is minus the pressure wave resistance) of the whole hull (both halves;
n into the fluid), and their totals. At a converged free attitude the totals of F_z and M_y
balance the weight and its moment. Then the same for the flat end faces looking aft
(n_x < -0.999: a transom cap where the wetted hull reaches a blunt aft end of its lines).
With two or more runs it prints each later run's difference from the first, bin by bin.
Only the wetted panels (role 0) count.

It also splits p0 = p_v - rho g z into the part of the flow's speed, p_v = rho/2 (U^2 -
|v|^2) = p0 + rho g z, and the hydrostatic part, and prints F_z and M_y of p_v per bin
and the x where its vertical force acts, -M_y / F_z (the moment of its z n_x part
included). The ship sinks under that force, and trims bow down if it acts forward of the
centre of flotation, by the stern if aft of it. rho and g come from the run's steady.json.
"""
import json
import sys

import numpy as np

S175_EDGES = [-95, -85, -78, -60, -30, 0, 30, 60, 80, 95]


def read_hull(path):
    """Vertices, polygons and the cell scalars area, role and pressure_Pa of steady_hull.vtk."""
    with open(path) as f:
        lines = f.read().split("\n")

    def section(prefix):
        return next(k for k, line in enumerate(lines) if line.startswith(prefix))

    def numbers(start, count):
        values, k = [], start
        while len(values) < count:
            values += [float(v) for v in lines[k].split()]
            k += 1
        return np.array(values[:count])

    i = section("POINTS ")
    n = int(lines[i].split()[1])
    points = numbers(i + 1, 3 * n).reshape(n, 3)
    i = section("POLYGONS ")
    m = int(lines[i].split()[1])
    polygons = [[int(v) for v in lines[k].split()[1:]] for k in range(i + 1, i + 1 + m)]
    # SCALARS name type 1, then LOOKUP_TABLE, then the values.
    scalars = {name: numbers(section(f"SCALARS {name} ") + 2, m) for name in ("area", "role", "pressure_Pa")}
    return points, polygons, scalars


def density_and_gravity(run):
    """rho and g of a steady run, as its steady.json records them."""
    with open(f"{run}/steady.json") as f:
        s = json.load(f)
    return s["water_density_kg_m3"], s["gravity_m_s2"]


def loads_by_station(path, edges, rho_g):
    """F_z, M_y and F_x per x bin over the whole hull, from the half hull's panels; F_z and
    M_y of the speed part p0 + rho g z alone; and F_x, area and mean pressure of the
    aft-facing end faces."""
    points, polygons, s = read_hull(path)
    force, moment, surge = np.zeros(len(edges) - 1), np.zeros(len(edges) - 1), np.zeros(len(edges) - 1)
    speed_force, speed_moment = np.zeros(len(edges) - 1), np.zeros(len(edges) - 1)
    end_faces = {"surge": 0.0, "area": 0.0, "pressure_area": 0.0}
    for polygon, area, role, p in zip(polygons, s["area"], s["role"], s["pressure_Pa"]):
        if role != 0:
            continue
        v = points[polygon]
        # The mesh's normal: (p2 - p0) x (p3 - p1), into the fluid (a triangle repeats p2).
        normal = np.cross(v[2] - v[0], v[3 if len(v) > 3 else 2] - v[1])
        if not np.linalg.norm(normal) > 0:
            continue
        normal /= np.linalg.norm(normal)
        centre = v.mean(axis=0)
        b = np.searchsorted(edges, centre[0]) - 1
        if 0 <= b < len(force):
            # Both halves: the mirror panel adds the same F_z, M_y and F_x.
            force[b] += -2 * p * normal[2] * area
            moment[b] += -2 * p * (centre[2] * normal[0] - centre[0] * normal[2]) * area
            surge[b] += -2 * p * normal[0] * area
            p_speed = p + rho_g * centre[2]
            speed_force[b] += -2 * p_speed * normal[2] * area
            speed_moment[b] += -2 * p_speed * (centre[2] * normal[0] - centre[0] * normal[2]) * area
        if normal[0] < -0.999:
            end_faces["surge"] += -2 * p * normal[0] * area
            end_faces["area"] += 2 * area
            end_faces["pressure_area"] += 2 * p * area
    return force, moment, surge, (speed_force, speed_moment), end_faces


def main(argv):
    edges, runs = S175_EDGES, []
    args = iter(argv)
    for a in args:
        if a == "--edges":
            edges = [float(x) for x in next(args).split(",")]
        else:
            runs.append(a)
    if not runs:
        sys.exit(__doc__)
    labels = " ".join(f"[{edges[i]:g},{edges[i + 1]:g})" for i in range(len(edges) - 1))
    results = []
    for run in runs:
        rho, g = density_and_gravity(run)
        force, moment, surge, (speed_force, speed_moment), end = loads_by_station(
            f"{run}/steady_hull.vtk", np.array(edges, dtype=float), rho * g)
        results.append((run, force, moment, surge))
        print(f"{run}: F_z {force.sum():.4e} N, M_y {moment.sum():.4e} N m (+ bow down), "
              f"F_x {surge.sum():.4e} N (+ forward) over x {edges[0]:g} to {edges[-1]:g} m")
        print(f"  x bins (m)   {labels}")
        print("  F_z (MN)     " + " ".join(f"{v / 1e6:9.2f}" for v in force))
        print("  M_y (MN m)   " + " ".join(f"{v / 1e6:9.1f}" for v in moment))
        print("  F_x (kN)     " + " ".join(f"{v / 1e3:9.1f}" for v in surge))
        print(f"  speed part p0 + rho g z (rho {rho:.6g} kg/m3, g {g:.6g} m/s2): F_z {speed_force.sum():.4e} N, "
              f"M_y {speed_moment.sum():.4e} N m, its vertical force at x {-speed_moment.sum() / speed_force.sum():.2f} m")
        print("    F_z (MN)   " + " ".join(f"{v / 1e6:9.2f}" for v in speed_force))
        print("    M_y (MN m) " + " ".join(f"{v / 1e6:9.1f}" for v in speed_moment))
        if end["area"] > 0:
            print(f"  end faces looking aft: {end['area']:.3g} m2, mean p0 {end['pressure_area'] / end['area']:.4g} Pa, "
                  f"F_x {end['surge']:.4e} N (+ forward)")
    for run, force, moment, surge in results[1:]:
        print(f"{run} minus {results[0][0]}:")
        print("  F_z (MN)     " + " ".join(f"{v / 1e6:9.2f}" for v in force - results[0][1]))
        print("  M_y (MN m)   " + " ".join(f"{v / 1e6:9.1f}" for v in moment - results[0][2]))
        print("  F_x (kN)     " + " ".join(f"{v / 1e3:9.1f}" for v in surge - results[0][3]))


if __name__ == "__main__":
    main(sys.argv[1:])
