# The thin Wigley of the thin-ship test (L/B 40, B/T 1.6) at Fn 0.30 in linear mode, 90
# cells per Kelvin wavelength on the compact domain of tests/support/thin_ship_grid.hpp:
# the case where Cw stays about 15 % below Michell's integral (docs/validation.md sec. 4.3).
# Run:  ./build/seakeep steady validation/steady/cases/thin_wigley_fn030.yaml -o DIR
#       (about 12 s, 2 GB); Michell's Cw is 6.556e-5 (tests/support/michell_integral.hpp).
# One-key variations that docs/validation.md quotes:
#   steady.free_surface.max_cell_width_spacings: 2 (or 3)
#   steady.free_surface side_lengths / behind_lengths / ahead_lengths (with
#     max_cell_width_spacings: 2, and at points_per_wavelength: 60: 0.6 / 0.75 / 0.3,
#     0.8 / 1.0 / 0.5, 1.2 / 1.5 / 0.5; the last about 2.4 min, 14 GiB)
#   steady.free_surface.source_height_spacings: 2
#   steady.free_surface.points_per_wavelength: 130 or 180 (180: about 1 min, 7.4 GiB), alone or with
#     source_height_spacings: 2 and max_cell_width_spacings: 2 or 3 (130 cells, capped at 2:
#     about 1.7 min, 12.1 GiB peak)
#   steady.free_surface.transverse_growth: 1.0 (with points_per_wavelength: 60)
#   numerics.hull_panels length 80 or 160, girth 16
#   hull.beam_m: 0.05 or 0.0125 (draft kept): thicker and thinner
name: Thin Wigley L/B 40, Fn 0.3, linear
hull:
  length_m: 1.0
  beam_m: 0.025
  draft_m: 0.015625
  wigley:
    family: classic
    freeboard_m: 0.0078125
environment:
  water_density_kg_m3: 1000.0
  gravity_m_s2: 9.81
loading:
  mass_from_displacement: true
  centre_of_gravity:
    x_m: 0.0
    z_m: 0.0
  radii_of_gyration_m: [0.01, 0.25, 0.25]
speed:
  froude: 0.3
numerics:
  hull_panels:
    length: 40
    girth: 8
steady:
  mode: linear
  free_surface:
    points_per_wavelength: 90
    transverse_growth: 1.1
    side_lengths: 0.4
    behind_lengths: 0.5
    ahead_lengths: 0.3
outputs:
  directory: ../../../build/thin_wigley_fn030
