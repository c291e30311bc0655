# The S-175 at Fn 0.275 on the finest level of the steady grid-convergence study
# (docs/validation.md sec. 4.7: 20 cells per Kelvin wavelength, 84 x 28 hull panels), as a
# case file, for the one-key experiments docs/free-surface.md quotes:
#   steady.outflow_fade_wavelengths: 0              (the fade off)
#   steady.free_surface.max_cell_width_spacings: 2  (or 1.5: outer cells capped)
# Run:  ./build/seakeep steady validation/steady/cases/s175_fn0275_fine.yaml -o build/s175_fn0275_fine
#       (about 30 s; converges in 8 steps)
name: S-175 containership, Fn 0.275, fine steady grid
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
numerics:
  hull_panels:
    length: 84
    girth: 28
steady:
  free_surface:
    points_per_wavelength: 20
    cells_along_hull: 2                # the wavelength, not this floor, sets the spacing
outputs:
  directory: ../../../build/s175_fn0275_fine
