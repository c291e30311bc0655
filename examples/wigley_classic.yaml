# The classic (ITTC) Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), L/B = 10, B/T = 1.6,
# a 4 m model in fresh water, free to sink and trim about its centre of buoyancy.
# Run:  ./build/seakeep steady examples/wigley_classic.yaml -o results/wigley_classic
#       ./build/seakeep steady examples/wigley_classic.yaml --mode linear -o results/wigley_linear
name: Classic Wigley hull, Fn 0.3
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
    x_m: 0.0                 # at the centre of buoyancy (the hull is fore-aft symmetric)
    z_m: 0.0
  radii_of_gyration_m: [0.16, 1.0, 1.0]
speed:
  froude: 0.3
numerics:
  hull_panels:
    length: 40
    girth: 8
steady:
  mode: nonlinear
  attitude: free
  free_surface:
    points_per_wavelength: 15
outputs:
  directory: ../results/wigley_classic
