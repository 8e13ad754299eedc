# The thin bumper at 6.75 km/s (decks/bumper_6p75.yaml: the seed's Fig. 3 shot after Piekutowski
# 1992) at the resolution where its debris numbers have converged: spacing 0.00635 cm, six layers
# across the 0.0381 cm sheet, 10,210 particles (about 8,800 in the sphere, 1,400 in the sheet).
# Cost: 8,565 steps to 10 us, 10.3 min on 2 ranks (464 CPU-seconds) of a 2-core machine shared
# with other runs (load ~8).  A "fine" deck: on a loaded machine expect tens of minutes.
# Against 9 layers (0.004233 cm, 22,960 particles, 859 CPU-s) at 10 us: the leading edge, the
# foremost 1% of the mass, the maximum speed, the cloud's extent and mass and the sheet's hole
# agree to 1-4%, the solid and liquid masses to 5%; the vapour mass (1.5% of the cloud) and the
# largest fragment (3.6 against 4.4 mm) have not converged (docs/impacts.md "Convergence of the
# debris numbers at 10 us").  The leading edge here (7.30 km/s = 1.08 V) is still above the
# converged 0.975 V: the front needs more layers than the cloud (docs/impacts.md "The leading
# edge, and its convergence").
# Same physics as bumper_6p75.yaml: the library's 6061-T6 (Steinberg 1991 Mie-Grueneisen, the
# seed's G 265 kbar, Y 2.75 kbar, spall 6 kbar), phases, elastic-perfectly plastic, spall 'fail',
# the fragment catalogue on; no particle division.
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
    lattice: {type: cubic, spacing: 0.00635 cm}
    density: 2.703 g/cm^3
    velocity: [0 m/s, 6.75 km/s]
    specific_energy: 0 J/kg
  - name: bumper
    material: al6061
    region: {shape: plate, normal: y, position: 0 cm, thickness: 0.0381 cm, radius: 1.5 cm}
    lattice: {type: cubic, spacing: 0.00635 cm}
    density: 2.703 g/cm^3
    specific_energy: 0 J/kg
physics:
  density: continuity
  smoothing: {eta: 1.3}
integrator:
  cfl: 0.3
