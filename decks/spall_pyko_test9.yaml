# pyKO's spall test 9 (github.com/ImpactsWiki/pyko, example-inputs/test9/test9-spall-mgr.yml),
# 1D planar: an Al flyer (1.5 mm) at 1000 m/s onto Cu (3 mm); 0.1 mm gap; an Al target (3 mm)
# whose back face is free.  Mie-Grueneisen and elastic-perfectly plastic constants of the pyKO
# inputs (pyKO starts the flyer 0.2 mm off the Cu: its clock runs 0.2 us ahead of ours).
# Fracture here: the Al fails at pfrac = 276 MPa or below 0.9 rho0 (`either`), the Cu at
# 1.9 GPa.  That is not pyKO's rule: pyKO fails a cell only when -P > pfrac AND rho < 0.9 rho0,
# with no tension limit before, which needs ~6-7 GPa of tension (docs/fracture.md, "Against
# pyKO's own run": pyKO opens the target 1.37 mm under its back face and its free surface loses
# nearly all its velocity first).  The rule here gives the classic pull-back instead,
# 0.5 rho0 c0 dU = pfrac (tests/test_fracture_pyko.py, python -m sphinx_py.analysis.spall RUN
# --reference tests/data/pyko_test9_free_surface.csv --reference-delay 0.2).  pyKO's rule:
#   -P "materials.al.fracture={model: void_fraction, max_void_fraction: 0.1}"
#   -P "materials.cu.fracture=null"        (pyKO's Cu reaches 0.901 rho0 and never fails)
# 100 + 200 + 200 particles (pyKO's cell counts).
# EOS in tension: pyKO's MGR form, the linear p = rho0 c0^2 mu + Gamma0 rho0 e below rho0
# (`expansion: {alpha: 0, beta: 0}`; the default damps the cold tension, peak ~4.5 GPa, which
# pyKO's own rule above, needing 6-7 GPa, could never reach).
run:
  end_time: 4 us
  snapshot_every: 0.5 us
domain:
  ndim: 1
materials:
  al:
    eos: {type: mie_gruneisen, rho0: 2700 kg/m^3, c0: 5200 m/s, s: 1.5, gamma0: 2.0,
          expansion: {alpha: 0, beta: 0}}
    strength: {type: elastic_plastic, shear_modulus: 26 GPa, yield_stress: 207 MPa}
    fracture: {model: void_fraction, max_void_fraction: 0.1, spall_strength: 276 MPa, combine: either}
  cu:
    eos: {type: mie_gruneisen, rho0: 8930 kg/m^3, c0: 3900 m/s, s: 1.49, gamma0: 1.99,
          expansion: {alpha: 0, beta: 0}}
    strength: {type: elastic_plastic, shear_modulus: 46 GPa, yield_stress: 95.6 MPa}
    fracture: {model: spall, spall_strength: 1.9 GPa, mode: fail}
bodies:
  - name: flyer
    material: al
    region: {shape: plate, normal: x, position: -0.15 cm, thickness: 0.15 cm}
    lattice: {spacing: 0.0015 cm}
    density: 2700 kg/m^3
    velocity: [1000 m/s]
    specific_energy: 0 J/kg
  - name: copper
    material: cu
    region: {shape: plate, normal: x, position: 0 cm, thickness: 0.3 cm}
    lattice: {spacing: 0.0015 cm}
    density: 8930 kg/m^3
    specific_energy: 0 J/kg
  - name: target
    material: al
    region: {shape: plate, normal: x, position: 0.31 cm, thickness: 0.3 cm}
    lattice: {spacing: 0.0015 cm}
    density: 2700 kg/m^3
    specific_energy: 0 J/kg
physics:
  smoothing: {eta: 1.5}
integrator:
  cfl: 0.3
output:
  diagnostics: true
