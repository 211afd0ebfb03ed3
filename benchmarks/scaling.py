"""Scaling study: pylmp against LAMMPS (serial, OpenMP 2 threads, MPI 2 ranks) on three scenes
of growing size, measured in the same run on the same machine:

* chute: the settled 3000-grain pack of benchmarks/chute.py tilted into chute flow
* chute.scaled: LAMMPS's bench/in.chute.scaled (32000 grains, frozen base, 100 steps)
* bed: benchmarks/in.bed, n^3 grains on a lattice settling onto a wall (n = 100: 1,000,000)

    python benchmarks/scaling.py [--reduced] [--out benchmarks/scaling]

For each run: whole-process wall time, the loop time LAMMPS and pylmp print ("Loop time of"),
start-up (wall - loop: reading, setup, kernel loading, output), Matom-step/s of the loop and
the peak resident memory of the largest process (GNU time's %M; for MPI, one rank). pylmp's
compile time is measured once, as a cold-cache run (empty NUMBA_CACHE_DIR) of the chute less
a warm one. pylmp has no thread option, so it runs on one thread. Writes OUT.md (the table)
and OUT.png (the plot). Runs on demand, never in the tests; --reduced shortens everything
(the chute to 1000 steps, the bed to 40^3 = 64000 grains and 50 steps) for a quick check."""

from __future__ import annotations

import argparse
import gzip
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))   # this checkout's pylmp, installed or not

from pylmp.compare.engines import pylmp_env  # noqa: E402

CHUTE_SCALED = Path("/work/shared/decks/lammps-examples/bench_chute_scaled")
LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs(?: \(\d+ procs\))? for (\d+) steps with "
                  r"(\d+) atoms")
TIME = shutil.which("time") or "/usr/bin/time"


@dataclass
class Case:
    name: str
    deck: str                  # file name in the case's work directory
    variables: dict[str, str]
    grains: int


@dataclass
class Result:
    case: str
    engine: str
    grains: int
    steps: int
    wall: float
    loop: float
    peak_mb: float

    @property
    def matom_steps(self) -> float:
        return self.grains * self.steps / self.loop / 1e6

    @property
    def startup(self) -> float:
        return self.wall - self.loop


def engines() -> dict[str, tuple[list[str], dict[str, str]]]:
    """Each engine's command prefix (before -in) and its extra environment."""
    lmp = shutil.which("lmp")
    mpirun = shutil.which("mpirun") or str(Path(sys.executable).with_name("mpirun"))
    return {
        "LAMMPS serial": ([lmp], {"OMP_NUM_THREADS": "1"}),
        "LAMMPS omp x2": ([lmp, "-sf", "omp", "-pk", "omp", "2"], {"OMP_NUM_THREADS": "2"}),
        "LAMMPS mpi x2": ([mpirun, "-np", "2", lmp], {"OMP_NUM_THREADS": "1"}),
        "pylmp": ([sys.executable, "-m", "pylmp"], {"OMP_NUM_THREADS": "1"}),
    }


def measure(argv: list[str], cwd: Path, env: dict[str, str]) -> tuple[float, float, str]:
    """Run under GNU time: (wall s, peak RSS MB, stdout)."""
    stats = cwd / "time.txt"
    proc = subprocess.run([TIME, "-f", "%e %M", "-o", str(stats)] + argv, cwd=cwd,
                          capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    wall, peak_kb = stats.read_text().split()[-2:]
    return float(wall), float(peak_kb) / 1024.0, proc.stdout


def run(case: Case, engine: str, work: Path) -> Result:
    prefix, extra = engines()[engine]
    argv = prefix + ["-in", case.deck, "-log", "none"]
    for name, value in case.variables.items():
        argv += ["-var", name, value]
    wall, peak, stdout = measure(argv, work, dict(pylmp_env(), **extra))
    loop = LOOP.findall(stdout)
    if not loop:
        sys.exit(f"{engine} on {case.name}: no 'Loop time' line")
    seconds = sum(float(m[0]) for m in loop)
    steps = sum(int(m[2]) for m in loop)
    grains = int(loop[-1][3])
    return Result(case.name, engine, grains, steps, wall, seconds, peak)


def prepare(work: Path, reduced: bool) -> list[Case]:
    """The decks and their files, each case in its own directory under ``work``."""
    chute = work / "chute"
    chute.mkdir()
    for name in ("in.settle", "in.chute"):
        shutil.copy(HERE / name, chute / name)
    print("settling the 3000-grain pack in LAMMPS ...", flush=True)
    measure([shutil.which("lmp"), "-in", "in.settle", "-log", "none", "-screen", "none"],
            chute, pylmp_env())
    scaled = work / "chute.scaled"
    scaled.mkdir()
    shutil.copy(CHUTE_SCALED / "in.chute.scaled", scaled / "in.chute.scaled")
    with gzip.open(CHUTE_SCALED / "data.chute.gz", "rb") as src, \
            open(scaled / "data.chute", "wb") as dst:
        shutil.copyfileobj(src, dst)
    bed = work / "bed"
    bed.mkdir()
    shutil.copy(HERE / "in.bed", bed / "in.bed")
    n = 40 if reduced else 100
    return [Case("chute", "in.chute", {"steps": "1000" if reduced else "10000"}, 3000),
            Case("chute.scaled", "in.chute.scaled", {"x": "1", "y": "1"}, 32000),
            Case("bed", "in.bed", {"n": str(n), "steps": "50" if reduced else "100"}, n ** 3)]


def compile_time(case: Case, work: Path) -> float:
    """pylmp's kernel compile time: a run with an empty numba cache less a warm run."""
    prefix, extra = engines()["pylmp"]
    argv = prefix + ["-in", case.deck, "-log", "none", "-screen", "none"]
    for name, value in case.variables.items():
        argv += ["-var", name, value]
    cold_cache = Path(tempfile.mkdtemp(prefix="pylmp-numba-"))
    try:
        cold, _, _ = measure(argv, work, dict(pylmp_env(), NUMBA_CACHE_DIR=str(cold_cache),
                                              **extra))
        warm, _, _ = measure(argv, work, dict(pylmp_env(), NUMBA_CACHE_DIR=str(cold_cache),
                                              **extra))
    finally:
        shutil.rmtree(cold_cache, ignore_errors=True)
    return cold - warm


def table(results: list[Result], compile_s: float, reduced: bool) -> str:
    lines = ["# Scaling: pylmp and LAMMPS" + (" (reduced sizes)" if reduced else ""), "",
             "Measured in one run of `python benchmarks/scaling.py"
             + (" --reduced" if reduced else "") + "` (2-core machine). Matom-step/s from the "
             "loop time; start-up = wall - loop; peak = largest process's resident memory; "
             "bytes/grain is peak / grains, so it includes each engine's fixed footprint "
             "(LAMMPS about 34 MB, pylmp about 160 MB: Python, numpy, numba and the kernels).",
             "", "| scene | grains | steps | engine | wall s | loop s | start-up s | "
             "Matom-step/s | peak MB | bytes/grain |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| {r.case} | {r.grains:,} | {r.steps} | {r.engine} | {r.wall:.2f} | "
                     f"{r.loop:.2f} | {r.startup:.2f} | {r.matom_steps:.2f} | "
                     f"{r.peak_mb:.0f} | {r.peak_mb * 2**20 / r.grains:.0f} |")
    lines += ["", f"pylmp kernel compile time (cold numba cache, chute): {compile_s:.1f} s", ""]
    by_case: dict[str, dict[str, Result]] = {}
    for r in results:
        by_case.setdefault(r.case, {})[r.engine] = r
    lines += ["| scene | pylmp / LAMMPS serial, loop | wall | peak memory |", "|---|---|---|---|"]
    for case, rs in by_case.items():
        py, lmp = rs["pylmp"], rs["LAMMPS serial"]
        lines.append(f"| {case} | {py.loop / lmp.loop:.2f} | {py.wall / lmp.wall:.2f} | "
                     f"{py.peak_mb / lmp.peak_mb:.2f} |")
    return "\n".join(lines) + "\n"


def plot(results: list[Result], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(engines())
    cases = list(dict.fromkeys(r.case for r in results))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    width = 0.8 / len(names)
    for k, engine in enumerate(names):
        rs = [next(r for r in results if r.case == c and r.engine == engine) for c in cases]
        xs = [i + (k - (len(names) - 1) / 2) * width for i in range(len(cases))]
        axes[0].bar(xs, [r.matom_steps for r in rs], width, label=engine)
        axes[1].bar(xs, [r.peak_mb * 2**20 / r.grains for r in rs], width, label=engine)
    labels = [f"{c}\n{next(r.grains for r in results if r.case == c):,} grains" for c in cases]
    for ax, title in zip(axes, ("loop speed (Matom-step/s, higher is better)",
                                "peak memory per grain (bytes)")):
        ax.set_xticks(range(len(cases)), labels)
        ax.set_title(title)
    axes[1].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reduced", action="store_true", help="short runs, a 64000-grain bed")
    ap.add_argument("--out", type=Path, default=HERE / "scaling",
                    help="writes OUT.md and OUT.png")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="pylmp-scaling-"))
    try:
        cases = prepare(work, args.reduced)
        print("pylmp compile time (cold cache) ...", flush=True)
        compile_s = compile_time(cases[0], work / cases[0].name)
        results = []
        for case in cases:
            for engine in engines():
                print(f"{case.name}: {engine} ...", flush=True)
                results.append(run(case, engine, work / case.name))
        text = table(results, compile_s, args.reduced)
        args.out.with_suffix(".md").write_text(text)
        plot(results, args.out.with_suffix(".png"))
        print(text)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
