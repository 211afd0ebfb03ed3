"""Chute-flow benchmark: a settled 3000-grain pack tilted into flow for 10000 steps, in pylmp
(at each thread count asked for) and LAMMPS (serial, and ``mpirun -np 2`` with --mpi),
alternating runs; whole-process wall and CPU time, Matom-step/s, the ratios, each engine's
loop timing table (LAMMPS's sections, medians over the runs) and the load average.

    python benchmarks/chute.py [--repeats 3] [--steps 10000] [--threads 1 [2 ...]] [--mpi]
                               [--compare OTHER_CHECKOUT]

On a shared machine the wall times of all engines stretch with the load; CPU times (user +
system of the process) stretch much less, so the CPU ratio is the better estimate of the
idle-machine wall ratio there. ``--compare`` runs a second pylmp checkout (for example the
main branch) in the same alternation, for before/after ratios measured side by side.

The first pylmp run after a source change includes numba's compile (reported apart)."""

from __future__ import annotations

import argparse
import os
import re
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

from pylmp.compare.engines import pylmp_env  # noqa: E402

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
SECTION_LINE = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|\s*([^|]*)\|\s*([^|]*)")


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def loop_table(stdout: str) -> dict[str, float]:
    """The avg-time column of the run's MPI task timing breakdown."""
    table = {}
    for line in stdout.splitlines():
        match = SECTION_LINE.match(line)
        if match:
            table[match.group(1)] = float(match.group(3).split()[0])
    return table


def timed(argv, cwd, env):
    """(wall s, CPU s, loop timing table) of one run."""
    cpu0 = children_cpu()
    t0 = time.perf_counter()
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, env=env)
    elapsed = time.perf_counter() - t0
    cpu = children_cpu() - cpu0
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return elapsed, cpu, loop_table(proc.stdout)


def checkout_env(checkout: Path) -> dict:
    env = pylmp_env()
    env["PYTHONPATH"] = str(checkout) + os.pathsep + env["PYTHONPATH"]
    return env


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, default=10000)
    ap.add_argument("--threads", type=int, nargs="+", default=[1],
                    help="pylmp's --threads (one run per count)")
    ap.add_argument("--mpi", action="store_true", help="also LAMMPS on 2 MPI ranks")
    ap.add_argument("--compare", type=Path, default=None,
                    help="another pylmp checkout to run alongside (e.g. /work/main)")
    args = ap.parse_args()
    lmp = shutil.which("lmp")
    work = Path(tempfile.mkdtemp(prefix="pylmp-bench-"))
    for name in ("in.settle", "in.chute"):
        shutil.copy(HERE / name, work / name)
    print("settling the pack in LAMMPS ...", flush=True)
    timed([lmp, "-in", "in.settle", "-log", "none", "-screen", "none"], work, pylmp_env())
    steps = ["-var", "steps", str(args.steps), "-log", "none"]
    serial = dict(pylmp_env(), OMP_NUM_THREADS="1")
    engines = {"lammps": ([lmp, "-in", "in.chute", *steps], serial)}
    if args.mpi:
        mpirun = shutil.which("mpirun") or str(Path(sys.executable).with_name("mpirun"))
        engines["lammps-np2"] = ([mpirun, "-np", "2", lmp, "-in", "in.chute", *steps], serial)
    for nthreads in args.threads:
        py_cmd = [sys.executable, "-m", "pylmp", "-in", "in.chute", *steps,
                  "--threads", str(nthreads)]
        engines[f"pylmp-t{nthreads}"] = (py_cmd, checkout_env(HERE.parent))
        if args.compare is not None:
            engines[f"compare-t{nthreads}"] = (py_cmd, checkout_env(args.compare.resolve()))
    firsts = {name: timed(cmd, work, env)[0] for name, (cmd, env) in engines.items()
              if not name.startswith("lammps")}   # compile (if the cache is cold) + run
    runs = {name: [] for name in engines}
    for _ in range(args.repeats):
        for name, (cmd, env) in engines.items():
            runs[name].append(timed(cmd, work, env))
    natoms = 3000
    print(f"load average (1, 5, 15 min): {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"{'engine':<11}{'wall s':>8}{'CPU s':>8}{'Matom-step/s':>14}   loop sections (s): "
          + " ".join(f"{s:>7}" for s in SECTIONS))
    medians = {}
    for name, results in runs.items():
        wall = statistics.median(r[0] for r in results)
        cpu = statistics.median(r[1] for r in results)
        medians[name] = (wall, cpu)
        sections = " ".join(
            f"{statistics.median(r[2].get(s, 0.0) for r in results):>7.3f}" for s in SECTIONS)
        print(f"{name:<11}{wall:>8.2f}{cpu:>8.2f}{natoms * args.steps / wall / 1e6:>14.2f}"
              f"   {'':18}{sections}")
    for name, first in firsts.items():
        print(f"first {name} run (incl. any compile): {first:.2f} s")
    for name in runs:
        if name != "lammps":
            wall_ratio = medians[name][0] / medians["lammps"][0]
            cpu_ratio = medians[name][1] / medians["lammps"][1]
            print(f"{name}/LAMMPS: wall {wall_ratio:.2f}, CPU {cpu_ratio:.2f}")
    if "lammps-np2" in medians:
        for name in runs:
            if not name.startswith("lammps"):
                print(f"{name}/LAMMPS-np2: wall "
                      f"{medians[name][0] / medians['lammps-np2'][0]:.2f}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
