"""CPU time of the solid force pass alone and of a whole step, per stored pair, on a bench problem.

    python scripts/force_pass_cost.py taylor3d small [calls]
    python scripts/force_pass_cost.py decks/bench/pysph_impact_3d.yaml 5 [calls]

(a deck file: the second argument is the number of warm-up steps).  After the warm-up steps (benchmark/measure.Scene, the driver's own set-up) the force
pass (Rates._solid_forces) runs `calls` times in each of 3 blocks on the same state; it prints
the CPU ns per stored pair of the fastest and the middle block, then the CPU time of 5 whole
steps.  CPU time, not wall: on a shared machine descheduling does not count (docs/performance.md).
To compare two commits, run it alternately from two worktrees (PYTHONPATH and NUMBA_CACHE_DIR
per tree)."""
import sys, time
from sphinx_py.benchmark.problems import PROBLEMS
from sphinx_py.benchmark.problem import SIZES
from sphinx_py.benchmark.measure import Scene
from sphinx_py.parallel.comm import Communicator

name, size = sys.argv[1], sys.argv[2]
calls = int(sys.argv[3]) if len(sys.argv) > 3 else 20
if name.endswith(".yaml"):
    from sphinx_py.config.loader import load_deck
    scene = Scene(load_deck(name), Communicator())
    scene.run(int(size))
else:
    problem, sz = PROBLEMS[name], SIZES[size]
    scene = Scene(problem.deck(sz), Communicator())
    scene.run(sz.warmup)
r, p = scene.rates, scene.particles
pi, pj = r.pair_i, r.pair_j
r._solid_forces(p, pi, pj)
best = []
for rep in range(3):
    t = time.process_time()
    for _ in range(calls):
        r._solid_forces(p, pi, pj)
    best.append((time.process_time() - t) / calls)
st = time.process_time()
scene.run(5)
step = (time.process_time() - st) / 5
npairs = len(pi)
print(f"{name} {size} n={p.n_owned} pairs={npairs} force_ns/pair min={1e9*min(best)/npairs:.1f} "
      f"med={1e9*sorted(best)[1]/npairs:.1f}  step_cpu_ms={1e3*step:.1f} step_ns/pair={1e9*step/r.pair_count:.1f} "
      f"Mpart-steps/cpu-s={p.n_owned/step/1e6:.3f}")
