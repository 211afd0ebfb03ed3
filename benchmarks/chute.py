"""Chute-flow benchmark: a settled 3000-grain pack tilted into flow for 10000 steps, in pylmp
and LAMMPS (serial), alternating runs; whole-process wall time and Matom-step/s; the ratio.

    python benchmarks/chute.py [--repeats 3] [--steps 10000]

The first pylmp run after a source change includes numba's compile (reported apart)."""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))   # this checkout's pylmp, installed or not

from pylmp.compare.engines import pylmp_env  # noqa: E402


def timed(argv, cwd) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, env=pylmp_env())
    elapsed = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return elapsed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, default=10000)
    args = ap.parse_args()
    lmp = shutil.which("lmp")
    work = Path(tempfile.mkdtemp(prefix="pylmp-bench-"))
    for name in ("in.settle", "in.chute"):
        shutil.copy(HERE / name, work / name)
    print("settling the pack in LAMMPS ...", flush=True)
    timed([lmp, "-in", "in.settle", "-log", "none", "-screen", "none"], work)
    lmp_cmd = [lmp, "-in", "in.chute", "-var", "steps", str(args.steps), "-log", "none"]
    py_cmd = [sys.executable, "-m", "pylmp", "-in", "in.chute", "-var", "steps",
              str(args.steps), "-log", "none"]
    first = timed(py_cmd, work)        # compile (if the cache is cold) + run
    times = {"lammps": [], "pylmp": []}
    for _ in range(args.repeats):
        times["lammps"].append(timed(lmp_cmd, work))
        times["pylmp"].append(timed(py_cmd, work))
    natoms = 3000
    print(f"{'engine':<8}{'median s':>10}{'min s':>9}{'Matom-step/s':>14}")
    for engine, ts in times.items():
        med = statistics.median(ts)
        print(f"{engine:<8}{med:>10.2f}{min(ts):>9.2f}{natoms * args.steps / med / 1e6:>14.2f}")
    ratio = statistics.median(times["pylmp"]) / statistics.median(times["lammps"])
    print(f"first pylmp run (incl. any compile): {first:.2f} s")
    print(f"wall-time ratio pylmp/LAMMPS: {ratio:.2f}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
