"""Start-up benchmark: ``run 0`` of inputs/in.pour (both runs with 0 steps) in pylmp and LAMMPS,
whole process (interpreter start, imports, the deck, exit), runs alternating; warm (numba's
cache filled) and cold (an empty cache: every kernel the deck calls is compiled), and the
first-ever compile of a short in.pour that reaches every kernel of the deck (grains poured,
neighbor rebuilds, atom sorting). Wall and CPU (user + system) seconds; the ratios.

    python benchmarks/startup.py [--repeats 5] [--cold-repeats 1]

Cold runs point NUMBA_CACHE_DIR at a fresh directory, so the warm cache is left alone. Python
byte code is written and used (PYTHONDONTWRITEBYTECODE unset), as in an installed package."""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))   # this checkout's pylmp, installed or not

from pylmp.compare.engines import lmp_executable, pylmp_env  # noqa: E402

RUN0 = ["-var", "steps", "0"]
# long enough for fix pour's insertions, neighbor rebuilds and atom sorting (every 1000 steps)
SHORT = ["-var", "steps", "1000", "-var", "every", "500"]


def timed(argv: list[str], cwd: Path, env: dict) -> tuple[float, float]:
    """(wall, cpu) seconds of one whole process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, env=env,
                          stdin=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cold-repeats", type=int, default=1)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="pylmp-startup-"))
    shutil.copy(ROOT / "inputs" / "in.pour", work / "in.pour")
    env = pylmp_env()
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env.pop("NUMBA_CACHE_DIR", None)
    quiet = ["-in", "in.pour", "-log", "none", "-screen", "none"]
    lmp = [lmp_executable(), *quiet]
    pylmp = [sys.executable, "-m", "pylmp", *quiet]

    timed(pylmp + SHORT, work, env)   # fill the cache and the byte code
    warm = {"lammps": [], "pylmp": []}
    for _ in range(args.repeats):
        warm["lammps"].append(timed(lmp + RUN0, work, env))
        warm["pylmp"].append(timed(pylmp + RUN0, work, env))
    cold_run0, cold_short, warm_short = [], [], []
    for _ in range(args.cold_repeats):
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
            cold_run0.append(timed(pylmp + RUN0, work, dict(env, NUMBA_CACHE_DIR=cache)))
        with tempfile.TemporaryDirectory(prefix="numba-cold-") as cache:
            cold_short.append(timed(pylmp + SHORT, work, dict(env, NUMBA_CACHE_DIR=cache)))
        warm_short.append(timed(pylmp + SHORT, work, env))
    lammps_short = [timed(lmp + SHORT, work, env) for _ in range(args.cold_repeats)]

    def median(runs, k):
        return statistics.median(r[k] for r in runs)

    rows = [("LAMMPS, run 0", warm["lammps"]), ("pylmp, run 0, warm cache", warm["pylmp"]),
            ("pylmp, run 0, cold cache", cold_run0),
            ("LAMMPS, in.pour 2 x 1000 steps", lammps_short),
            ("pylmp, in.pour 2 x 1000 steps, warm cache", warm_short),
            ("pylmp, in.pour 2 x 1000 steps, cold cache", cold_short)]
    print(f"{'run (whole process)':<44}{'wall s':>8}{'cpu s':>8}")
    for name, runs in rows:
        print(f"{name:<44}{median(runs, 0):>8.2f}{median(runs, 1):>8.2f}")
    for k, what in ((0, "wall"), (1, "cpu")):
        ratio = median(warm["pylmp"], k) / median(warm["lammps"], k)
        compile_s = median(cold_short, k) - median(warm_short, k)
        print(f"run 0 {what} ratio pylmp/LAMMPS (warm): {ratio:.2f};  in.pour first-ever "
              f"compile ({what}, cold - warm): {compile_s:.1f} s")
    print(f"(repeats {args.repeats} warm, {args.cold_repeats} cold; {os.cpu_count()} cores; "
          f"load average {os.getloadavg()[0]:.1f})")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
