# The classic Wigley at Fn 0.20 on a fine free-surface grid (25 cells per Kelvin wavelength,
# 50 along the hull): the case on which the nonlinear iteration diverges
# (docs/free-surface.md, known limitations). The progress line's "min a_z" shows the
# divergent waves steepening toward breaking (a_z = -g/2) before the jump.
# Run:  ./build/seakeep steady validation/steady/cases/wigley_fn020_fine.yaml --fixed-attitude -o build/wigley_fn020_fine
#       (about 45 s; exit code 3, not converged)
name: Classic Wigley hull, Fn 0.2, fine grid
hull:
  length_m: 4.0
  beam_m: 0.4
  draft_m: 0.25
  wigley:
    family: classic
    freeboard_m: 0.15
environment:
  water_density_kg_m3: 1000.0
  gravity_m_s2: 9.81
loading:
  mass_from_displacement: true
  centre_of_gravity:
    x_m: 0.0
    z_m: 0.0
  radii_of_gyration_m: [0.16, 1.0, 1.0]
speed:
  froude: 0.2
numerics:
  hull_panels:
    length: 50
    girth: 8
steady:
  mode: nonlinear
  attitude: free
  free_surface:
    points_per_wavelength: 25
    cells_along_hull: 50
outputs:
  directory: ../../../build/wigley_fn020_fine
