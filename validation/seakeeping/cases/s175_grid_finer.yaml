# S-175, Fn 0.275, head seas: the finer (fourth) level of the seakeeping grid-convergence study
# (scripts/validate-seakeeping-grids.sh; docs/validation.md sec. 5.7). The ship, loading and
# surge correction are those of examples/s175.yaml; the four levels refine the hull panels
# and the free-surface cells together by about sqrt(2) in spacing (25 x 13, 35 x 18, 49 x 25, 70 x 35
# hull panels; 10.6, 15, 21, 30 cells per Kelvin wavelength), and the frequencies are stepped
# finely across the heave and pitch resonances.
name: S-175 containership, Fn 0.275, grid level finer
hull:
  length_m: 175.0
  beam_m: 25.4
  draft_m: 9.5
  offsets:
    file: ../../../examples/s175_offsets_seaway.csv
environment:
  water_density_kg_m3: 1025.0
  gravity_m_s2: 9.81
loading:
  mass_from_displacement: true
  centre_of_gravity:
    x_m: -2.48
    z_m: 0.02
  radii_of_gyration_m: [8.33, 42.0, 42.0]
speed:
  froude: 0.275
waves:
  headings_deg: [180]
  omega_nd: {from: 1.8, to: 2.7, step: 0.05}
steady:
  max_iterations: 15                   # converges slowly at this resolution (11 steps)
  free_surface:
    points_per_wavelength: 30
    cells_along_hull: 60
seakeeping:
  variants: [full, classical]
  surge_correction:
    resistance_slope_N_s_m: 500000
    thrust_slope_N_s_m: -150000
    propeller_x_m: -87.5
numerics:
  hull_panels:
    length: 70
    girth: 35
