"""Running a study's variants: separate processes, several at once up to `jobs` cores.

Each variant lives in OUTPUT_DIR/variants/NAME/: ``run/`` (the run directory), ``stdout.txt``,
``stderr.txt`` and, once the process has ended, ``result.json``::

    {"name", "status": "done" | "failed" | "unstable", "exit_status", "message",
     "overrides", "ranks", "command", "process_seconds", "cost": {...} | null}

A variant with a result.json of the same overrides and ranks is not run again (resume); one
without (interrupted: its process was killed with the study) is started afresh, its old run
directory removed.  Exit status 3 (a numerical failure: the state check, a time step collapse)
is 'unstable', any other non-zero status 'failed'; the message is the run's last 'error:' line.
"""
from __future__ import annotations

import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from ..errors import EXIT_NUMERICAL
from ..io.run_summary import NAME as SUMMARY_NAME
from .spec import Study, Variant, leading_number, override_args


def variant_dir(study: Study, variant: Variant) -> Path:
    return study.output_dir / "variants" / variant.name


def command(study: Study, variant: Variant, repeat: int = 0) -> list[str]:
    run_dir = variant_dir(study, variant) / ("run" if repeat == 0 else f"repeat_{repeat}")
    cmd = [sys.executable, "-m", "sphinx_py", str(study.base), "-P", f"run.output_dir={run_dir}",
           "-P", f"run.name={variant.name}", "-P", "run.progress=off"]
    cmd += override_args(variant)
    if variant.ranks > 1:
        mpiexec = shlex.split(os.environ.get("MPIEXEC", "mpiexec"))
        cmd = mpiexec + ["-n", str(variant.ranks)] + cmd
    return cmd


def read_result(study: Study, variant: Variant) -> dict | None:
    """The recorded result of a variant, None if it has none for its present settings."""
    path = variant_dir(study, variant) / "result.json"
    try:
        result = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if (result.get("overrides") != _jsonable(variant.overrides)
            or result.get("ranks") != variant.ranks or result.get("repeat", 1) != study.repeat):
        return None   # the study file changed this variant: run it again
    return result


def _jsonable(overrides):
    return json.loads(json.dumps(overrides))


def cost_of(run_dir: Path) -> dict | None:
    """The run's own cost figures (run_summary.json), peak memory as the largest rank's too."""
    try:
        cost = json.loads((run_dir / SUMMARY_NAME).read_text())
    except (OSError, ValueError):
        return None
    peaks = cost.get("peak_rss_mib") or []
    cost["peak_rss_mib_per_rank"] = peaks
    cost["peak_rss_mib"] = max(peaks) if peaks else None
    return cost


def fastest(first: dict, others: list) -> dict | None:
    """The cost of a repeated variant: the first run's, with the smallest wall (and core)
    seconds of all its runs (the other figures are the same run to run); every run's wall
    seconds in 'wall_seconds_runs'."""
    runs = [first] + others
    if any(c is None for c in runs):
        return None
    best = min(runs, key=lambda c: c["wall_seconds"])
    return {**first, "wall_seconds": best["wall_seconds"], "core_seconds": best["core_seconds"],
            "wall_seconds_runs": [c["wall_seconds"] for c in runs]}


def _message(stderr_path: Path, exit_status: int) -> str:
    try:
        lines = [x.strip() for x in stderr_path.read_text(errors="replace").splitlines() if x.strip()]
    except OSError:
        lines = []
    errors = [x for x in lines if x.startswith("error:")]
    if errors:
        return errors[-1]
    if lines:
        return lines[-1][:300]
    if exit_status < 0:
        return f"killed by signal {-exit_status}"
    return f"exit status {exit_status}"


class Runner:
    """Starts the pending variants, at most `jobs` cores busy (a variant takes its rank count;
    one asking for more ranks than `jobs` runs alone)."""

    def __init__(self, study: Study, jobs: int = 1, retry_failed: bool = False, log=print,
                 env: dict | None = None, warmup: bool = True):
        self.warmup = warmup
        self.study, self.jobs, self.retry_failed, self.log = study, max(1, jobs), retry_failed, log
        self.env = dict(os.environ if env is None else env)
        self.running: dict = {}   # name -> (Popen, variant, started, files)
        self.first_started: dict = {}
        self.repeats_done: dict = {}
        self.ran: list[str] = []
        self._starting = False        # inside _start: a stop signal waits until the child is known
        self._deferred_signal = None

    def pending(self) -> list[Variant]:
        todo = []
        for v in self.study.variants:
            result = read_result(self.study, v)
            if result is None or (self.retry_failed and result["status"] != "done"):
                todo.append(v)
        return todo

    def run(self) -> list[str]:
        """Runs what is pending; returns the names run.  SIGTERM/SIGINT end the running variants
        (their results are not recorded, so a resumed study runs them again) and re-raise."""
        todo = self.pending()
        skipped = len(self.study.variants) - len(todo)
        if skipped:
            self.log(f"study: {skipped} variant(s) already recorded, {len(todo)} to run")
        previous = {sig: signal.signal(sig, self._on_stop_signal)
                    for sig in (signal.SIGTERM, signal.SIGINT)}
        try:
            if self.warmup:
                self._warm(todo)
            while todo or self.running:
                started_one = False
                while todo and self._fits(todo[0]):
                    self._start(todo.pop(0))
                    started_one = True
                if not started_one or not todo:
                    self._reap(wait=True)
        except KeyboardInterrupt:
            self._stop_all()
            raise
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
        return self.ran

    def _on_stop_signal(self, signum, frame):
        """SIGTERM/SIGINT: stop the study, but not between a child's start and its entry in
        `running`: a child started there would outlive the study and write into the run
        directory that the resumed study gives the same variant afresh."""
        if self._starting:
            self._deferred_signal = signum
            return
        raise KeyboardInterrupt(f"signal {signum}")

    def _warm(self, todo) -> None:
        """Compile the Numba kernels before anything is timed, one process at a time (parallel
        cache writes race): a 2-step run of one variant per code path -- variants differing
        only in numbers share their machine code -- whose outputs are thrown away."""
        seen = set()
        for v in todo:
            signature = tuple(sorted((k, type(x).__name__ if leading_number(x) is not None
                                      else str(x)) for k, x in v.overrides.items()))
            if signature in seen:
                continue
            seen.add(signature)
            wdir = self.study.output_dir / "warmup"
            shutil.rmtree(wdir, ignore_errors=True)
            warm = Variant(v.name, v.overrides, 1)
            cmd = command(self.study, warm)
            cmd[cmd.index(f"run.output_dir={variant_dir(self.study, warm) / 'run'}")] = \
                f"run.output_dir={wdir}"
            cmd += ["-P", "run.max_steps=2", "-P", "output.snapshots=false",
                    "-P", "output.diagnostics=false"]
            self.log(f"study: warm-up (compile) like {v.name}")
            subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           stdin=subprocess.DEVNULL, env=self.env, check=False)
            shutil.rmtree(wdir, ignore_errors=True)

    def _busy(self) -> int:
        return sum(v.ranks for _, v, _, _ in self.running.values())

    def _fits(self, variant) -> bool:
        if not self.running:
            return True
        return self._busy() + variant.ranks <= self.jobs

    def _start(self, variant: Variant, repeat: int = 0) -> None:
        vdir = variant_dir(self.study, variant)
        if repeat == 0:
            if vdir.exists():
                shutil.rmtree(vdir)   # an interrupted or re-run variant starts afresh
            vdir.mkdir(parents=True)
            self.log(f"study: start {variant.name} "
                     f"({variant.ranks} rank{'s' * (variant.ranks > 1)})")
        cmd = command(self.study, variant, repeat)
        suffix = "" if repeat == 0 else f"_{repeat}"
        out = open(vdir / f"stdout{suffix}.txt", "w")
        err = open(vdir / f"stderr{suffix}.txt", "w")
        self._starting = True
        try:
            proc = subprocess.Popen(cmd, stdout=out, stderr=err, stdin=subprocess.DEVNULL,
                                    env=self.env, start_new_session=True)
            started = self.first_started.get(variant.name) if repeat else None
            self.running[variant.name] = (proc, variant, started or time.perf_counter(),
                                          (out, err, cmd))
        finally:
            self._starting = False
        self.first_started[variant.name] = self.running[variant.name][2]
        self.repeats_done[variant.name] = repeat
        if self._deferred_signal is not None:
            signum, self._deferred_signal = self._deferred_signal, None
            raise KeyboardInterrupt(f"signal {signum}")

    def _reap(self, wait: bool) -> None:
        while self.running:
            for name, (proc, variant, started, (out, err, cmd)) in list(self.running.items()):
                status = proc.poll()
                if status is None:
                    continue
                out.close()
                err.close()
                del self.running[name]
                repeat = self.repeats_done[name]
                if status == 0 and repeat + 1 < self.study.repeat:
                    self._start(variant, repeat + 1)   # the same slot: timing repeats
                    return
                self._record(variant, status, time.perf_counter() - started, cmd)
                return
            if not wait:
                return
            time.sleep(0.05)

    def _record(self, variant, status, seconds, cmd) -> None:
        vdir = variant_dir(self.study, variant)
        cost = cost_of(vdir / "run") if status == 0 else None
        if cost is not None and self.study.repeat > 1:
            cost = fastest(cost, [cost_of(vdir / f"repeat_{k}")
                                  for k in range(1, self.study.repeat)])
        if status == 0 and cost is None:
            state, message = "failed", f"no {SUMMARY_NAME} in the run directory"
        elif status == 0:
            state, message = "done", ""
        else:
            state = "unstable" if status == EXIT_NUMERICAL else "failed"
            repeat = self.repeats_done.get(variant.name, 0)
            message = _message(vdir / ("stderr.txt" if repeat == 0 else f"stderr_{repeat}.txt"),
                               status)
        result = {"name": variant.name, "status": state, "exit_status": status,
                  "message": message, "overrides": _jsonable(variant.overrides),
                  "ranks": variant.ranks, "repeat": self.study.repeat, "command": cmd,
                  "process_seconds": seconds,
                  "cost": cost}
        tmp = vdir / "result.json.tmp"
        tmp.write_text(json.dumps(result, indent=1) + "\n")
        tmp.replace(vdir / "result.json")
        self.ran.append(variant.name)
        shown = f"{seconds:.1f} s" if state == "done" else f"{state}: {message}"
        self.log(f"study: {state:8s} {variant.name} ({shown})")

    def _stop_all(self) -> None:
        for proc, _, _, (out, err, _) in self.running.values():
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for proc, _, _, (out, err, _) in self.running.values():
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            out.close()
            err.close()
        self.running.clear()
