"""Pouring 2000 rigid clumps (fix pour mol ... rigid with fix rigid/small, in.pour_clumps):
LAMMPS (serial) and pylmp alternating in one session; whole-process wall time and CPU time
(user + system of the child: on a shared machine the fairer of the two), their ratios, and
whether the two printed the same thermo.

    python benchmarks/pour_clumps.py [--repeats 2] [--steps 2000]

The first pylmp run after a source change includes numba's compile (reported apart)."""

from __future__ import annotations

import argparse
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))   # this checkout's pylmp, installed or not

from pylmp.compare.engines import pylmp_env, thermo_tables  # noqa: E402


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(argv, cwd) -> tuple[float, float, str]:
    """(wall seconds, CPU seconds, printed text) of one run."""
    t0, c0 = time.perf_counter(), _child_cpu()
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, env=pylmp_env())
    elapsed, cpu = time.perf_counter() - t0, _child_cpu() - c0
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return elapsed, cpu, proc.stdout


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--steps", type=int, default=2000)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="pylmp-bench-"))
    shutil.copy(HERE / "in.pour_clumps", work / "in.pour_clumps")
    shutil.copy(HERE.parent / "inputs" / "molecule.data", work / "molecule.data")
    common = ["-in", "in.pour_clumps", "-var", "steps", str(args.steps), "-log", "none"]
    lmp_cmd = [shutil.which("lmp"), *common]
    py_cmd = [sys.executable, "-m", "pylmp", *common]
    first, _, _ = timed(py_cmd, work)        # compile (if the cache is cold) + run
    times = {"lammps": [], "pylmp": []}
    cpus = {"lammps": [], "pylmp": []}
    printed = {}
    for _ in range(args.repeats):
        for engine, cmd in (("lammps", lmp_cmd), ("pylmp", py_cmd)):
            elapsed, cpu, printed[engine] = timed(cmd, work)
            times[engine].append(elapsed)
            cpus[engine].append(cpu)
    rows = {engine: thermo_tables(text) for engine, text in printed.items()}
    print(f"{'engine':<8}{'median wall s':>14}{'min wall s':>12}{'median CPU s':>14}")
    for engine, ts in times.items():
        print(f"{engine:<8}{statistics.median(ts):>14.2f}{min(ts):>12.2f}"
              f"{statistics.median(cpus[engine]):>14.2f}")
    ratio = statistics.median(times["pylmp"]) / statistics.median(times["lammps"])
    cpu_ratio = statistics.median(cpus["pylmp"]) / statistics.median(cpus["lammps"])
    print(f"atoms at the end: {rows['lammps'][-1]['Atoms']} (LAMMPS), "
          f"{rows['pylmp'][-1]['Atoms']} (pylmp); same thermo: {rows['lammps'] == rows['pylmp']}")
    print(f"first pylmp run (incl. any compile): {first:.2f} s")
    print(f"wall-time ratio pylmp/LAMMPS: {ratio:.2f}; CPU-time ratio: {cpu_ratio:.2f}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
