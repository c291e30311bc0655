# The classic Wigley (L/B 10, B/T 1.6) at Fn 0.30 one level finer than the steady
# grid-convergence study (docs/validation.md sec. 4.7): 48 cells per Kelvin wavelength,
# 112 x 22 hull panels. The nonlinear iteration diverges at step 4: min a_z passes -g/2
# (a steady wave breaks) at step 3, in the wake 0.4-0.8 L behind the stern.
# Run:  ./build/seakeep steady validation/steady/cases/wigley_fn030_finer.yaml -o build/wigley_fn030_finer
#       (about 65 s, 4 GB; exit code 3, not converged)
name: Classic Wigley, Fn 0.3, one level finer than the steady grid study
hull:
  length_m: 1.0
  beam_m: 0.1
  draft_m: 0.0625
  wigley:
    family: classic
    freeboard_m: 0.05
environment:
  water_density_kg_m3: 1000.0
  gravity_m_s2: 9.81
loading:
  mass_from_displacement: true
  centre_of_gravity:
    x_m: 0.0
    z_m: -0.025
  radii_of_gyration_m: [0.04, 0.25, 0.25]
speed:
  froude: 0.3
numerics:
  hull_panels:
    length: 112
    girth: 22
steady:
  free_surface:
    points_per_wavelength: 48
    cells_along_hull: 2
outputs:
  directory: ../../../build/wigley_fn030_finer
