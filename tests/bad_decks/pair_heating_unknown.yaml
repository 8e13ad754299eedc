# physics.solid.pair_heating takes half or by_mass
# expect: physics.solid.pair_heating
run:
  end_time: 0.2 us
  progress: 'off'
domain:
  ndim: 2
  walls:
  - axis: y
    side: low
    position: -0.5 cm
materials:
  gas:
    eos:
      type: ideal_gas
      gamma: 1.4
bodies:
- name: slab
  material: gas
  region:
    shape: box
    lower:
    - -0.5 cm
    - -0.5 cm
    upper:
    - 0.5 cm
    - 0.0 cm
  lattice:
    spacing: 0.05 cm
  density: 1.0 g/cm^3
  pressure: 1.0 Mbar
- name: ball
  material: gas
  region:
    shape: sphere
    centre:
    - 0 cm
    - 0.3 cm
    radius: 0.2 cm
  lattice:
    spacing: 0.05 cm
  density: 2.0 g/cm^3
  velocity:
  - 0 km/s
  - -1 km/s
  pressure: 0.1 Mbar
physics:
  solid: {pair_heating: halves}
