# S-175, Fn 0.275, head seas: level medium of the seakeeping grid study with square unsteady
# cells next to the hull and the unsteady sources 2 spacings high (docs/validation.md
# sec. 5.7). The case is s175_band_medium.yaml with seakeeping.free_surface.source_height_spacings
# 2 instead of the steady grid's 1.5: the unsteady grid's divergent waves then keep their
# wavenumber within 1 % (docs/free-surface.md). The steady flow and its grid are unchanged.
# Run:  ./build/seakeep run validation/seakeeping/cases/s175_band_h2_medium.yaml -o DIR
name: S-175 containership, Fn 0.275, grid level medium, square unsteady band, sources 2 spacings high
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
  omega_nd: {from: 2.0, to: 2.45, step: 0.05}
steady:
  free_surface:
    points_per_wavelength: 15
    cells_along_hull: 30
seakeeping:
  variants: [full, classical]
  free_surface:
    square_band_lengths: 0.3
    source_height_spacings: 2
  surge_correction:
    resistance_slope_N_s_m: 500000
    thrust_slope_N_s_m: -150000
    propeller_x_m: -87.5
numerics:
  hull_panels:
    length: 35
    girth: 18
