# Shield/hull collision WS-11 (NASA-11), flat disc, at 10.5 km/s (seed, Stellingwerf & Wingate,
# "SHIELD / HULL COLLISIONS AT 10 KM/S"; Chhabildas et al. 1991): as decks/ws12.yaml but the
# 6061-T6 disc has radius 0.60 cm, thickness 0.0953 cm and moves at 10.5 km/s (about half
# WS-12's mass).  The shot did not perforate the hull; the seed's flat-disc SPH run ruptured it
# (the record to compare with: sphinx-py debris prints "hull perforated").  Spacing 0.0119 cm
# (8 layers across the disc) in the disc and shield, 0.02 cm in the hull; about 7,000 particles.
# To 16 us (snapshots every 4 us); -P run.end_time=28us for the later hull.  Uses spall fracture
# and the fragment catalogue; no particle division.  The cupped variant: decks/ws11_cupped.yaml.
run:
  end_time: 16 us
  snapshot_every: 4 us
output:
  # The fragment catalogue of an impact (docs/impacts.md "Fragments"): a piece ends where it has
  # separated, a gap wider than one smoothing length (b = 1), not where it has failed.  Spall
  # 'fail' sets damage 1 on every particle whose tension passed the spall strength, which is
  # nearly all the shocked projectile; a failed particle still pressed against its neighbours
  # belongs to their piece, so damage makes no dust here (max_damage above 1), and dust is the
  # vapour and spray below 0.1 rho0.
  fragments: {link_factor: 1.0, max_damage: 1.5, min_density_ratio: 0.1}
domain:
  ndim: 2
  geometry: axisymmetric
# EOS: the library's Mie-Grueneisen with its expanded branch (condensed below the boiling plateau,
# a fading gas above it; physics/eos/mie_gruneisen.py).  Density floors at 1e-4 rho0
# (= integrator.vacuum_density_ratio): a guard against near-vacuum spray, reported when it acts.
materials:
  al6061:
    library: al_6061_t6
    strength: {type: elastic_plastic}
    fracture: {model: spall, mode: fail}
    floors: {density: 2.703e-4 g/cm^3}
  al2219:
    library: al_2219_t87
    strength: {type: elastic_plastic}
    fracture: {model: spall, mode: fail}
    floors: {density: 2.84e-4 g/cm^3}
bodies:
  - name: projectile
    material: al6061
    region: {shape: plate, normal: y, position: -0.1013 cm, thickness: 0.0953 cm, radius: 0.60 cm}
    lattice: {type: cubic, spacing: 0.0119 cm}
    density: 2.703 g/cm^3
    velocity: [0 m/s, 10.5 km/s]
    specific_energy: 0 J/kg
  - name: shield
    material: al6061
    region: {shape: plate, normal: y, position: 0 cm, thickness: 0.127 cm, radius: 4 cm}
    lattice: {type: cubic, spacing: 0.0119 cm}
    density: 2.703 g/cm^3
    specific_energy: 0 J/kg
  - name: hull
    material: al2219
    region: {shape: plate, normal: y, position: 11.557 cm, thickness: 0.32 cm, radius: 5 cm}
    lattice: {type: cubic, spacing: 0.02 cm}
    density: 2.84 g/cm^3
    specific_energy: 0 J/kg
physics:
  density: continuity
  smoothing: {eta: 1.3}
  # The debris front's axis rings, spread along the hull face, have 1/40-1/100 of the hull's
  # planar mass; by_mass heats each pair alike per unit mass, so they are not heated to
  # 10 times the impact's energy by their half of the viscous work (the step fell 10-fold
  # from 10.3 us with the default half; docs/impacts.md 'The step at the hull contact').
  solid: {pair_heating: by_mass}
integrator:
  cfl: 0.3
# A checkpoint every 1,000 steps (a full run takes 10,000-30,000): a run stopped by the dt-collapse
# guard can be examined, and continued, from the last one.
checkpoint:
  every_steps: 1000
  keep: 2
