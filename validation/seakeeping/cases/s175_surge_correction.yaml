# S-175, Fn 0.275, head seas, long waves: what the surge correction (method.md sec. 5) does
# to surge (docs/validation.md sec. 5.6). examples/s175.yaml, but the full variant beside
# no_surge_correction, at omega sqrt(L/g) 1.0-1.5, longer waves than the example's.
# Run:  ./build/seakeep run validation/seakeeping/cases/s175_surge_correction.yaml -o DIR
#       (about 10 s), then compare the surge rows of DIR/raos.csv.
# One-key variations that docs/validation.md quotes:
#   surge_correction.wave_terms: false           the surge damping R' - (1-t)(1-w)T' alone
#   surge_correction.resistance_slope_N_s_m: 9500000   a 19 times larger R'
name: S-175 containership, Fn 0.275, surge correction in long waves
hull:
  length_m: 175.0
  beam_m: 25.4
  draft_m: 9.5
  offsets:
    file: ../../../examples/s175_offsets_seaway.csv      # copied unchanged from the SEAWAY input (header: source, licence)
environment:
  water_density_kg_m3: 1025.0
  gravity_m_s2: 9.81
loading:
  mass_from_displacement: true         # mass = rho * volume at T = 9.5 m, even keel (the paper)
  centre_of_gravity:
    x_m: -2.48                         # 2.48 m aft of Lpp/2 (the paper's table)
    z_m: 0.02                          # 0.02 m above the waterline: KG 9.52 m
  radii_of_gyration_m: [8.33, 42.0, 42.0]
speed:
  froude: 0.275
waves:
  headings_deg: [180]
  omega_nd: {from: 1.0, to: 1.5, step: 0.25}
seakeeping:
  variants: [full, no_surge_correction]
  surge_correction:                    # the paper's Table 1 (method.md sec. 5)
    resistance_slope_N_s_m: 500000     # R'
    thrust_slope_N_s_m: -150000        # (1-t)(1-w) T'
    propeller_x_m: -87.5               # x_p
numerics:
  hull_panels:
    length: 35                         # 35 x 18 = 630 panels on the half, about the paper's 631
    girth: 18
outputs:
  directory: ../../../build/s175_surge_correction
