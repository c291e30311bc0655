# The S-175 at Fn 0.275 one level finer than the steady grid-convergence study
# (docs/validation.md sec. 4.7): 28 cells per Kelvin wavelength, 118 x 39 hull panels. The
# nonlinear iteration diverges at step 6: the progress lines show the step limit holding
# back more cells each step, the largest change in the wake behind the stern, and the most
# negative vertical acceleration (min a_z) passing -g/2, where a steady wave breaks.
# Run:  ./build/seakeep steady validation/steady/cases/s175_fn0275_finer.yaml -o build/s175_fn0275_finer
#       (about 80 s, 2.6 GB; exit code 3, not converged)
name: S-175 containership, Fn 0.275, one level finer than the steady grid study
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
    length: 118
    girth: 39
steady:
  free_surface:
    points_per_wavelength: 28
    cells_along_hull: 2                # the wavelength, not this floor, sets the spacing
outputs:
  directory: ../../../build/s175_fn0275_finer
