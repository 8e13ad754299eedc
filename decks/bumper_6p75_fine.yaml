# The thin bumper at 6.75 km/s (decks/bumper_6p75.yaml: the seed's Fig. 3 shot after Piekutowski
# 1992) at a finer spacing, 0.009525 cm: four layers across the 0.0381 cm sheet, 3,908 particles
# in the sphere, 630 in the sheet (4,538 in all), ~6,000 steps to 10 us (about 25 min on 2 ranks
# of this loaded 2-core machine).  Same physics: the library's 6061-T6 (Steinberg 1991 Mie-
# Grueneisen, the seed's G 265 kbar, Y 2.75 kbar, spall 6 kbar), phases, elastic-perfectly
# plastic, spall 'fail', the fragment catalogue on; no particle division.  The convergence of the
# debris numbers over 0.038 / 0.01905 / 0.0127 / 0.009525 cm is in docs/impacts.md: from this
# deck to bumper_6p75.yaml the cloud's speeds, extent and mass change by 2-3% at 10 us (the
# leading edge 7.58 against 7.82 km/s), the vapour mass and the sheet's hole by 20-30%.
run:
  end_time: 10 us
  snapshot_every: 5 us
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
materials:
  al6061:
    library: al_6061_t6
    strength: {type: elastic_plastic}
    fracture: {model: spall, mode: fail}
bodies:
  - name: projectile
    material: al6061
    region: {shape: sphere, centre: [0 cm, -0.4814 cm], radius: 0.475 cm}
    lattice: {type: cubic, spacing: 0.009525 cm}
    density: 2.703 g/cm^3
    velocity: [0 m/s, 6.75 km/s]
    specific_energy: 0 J/kg
  - name: bumper
    material: al6061
    region: {shape: plate, normal: y, position: 0 cm, thickness: 0.0381 cm, radius: 1.5 cm}
    lattice: {type: cubic, spacing: 0.009525 cm}
    density: 2.703 g/cm^3
    specific_energy: 0 J/kg
physics:
  density: continuity
  smoothing: {eta: 1.3}
integrator:
  cfl: 0.3
