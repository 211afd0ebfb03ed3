"""Scaling study: pylmp at 1 and 2 threads against LAMMPS (serial, OpenMP 2 threads, MPI 2
ranks) on three scenes of growing size, measured in the same run on the same machine:

* chute: the settled 3000-grain pack of benchmarks/chute.py tilted into chute flow
* chute.scaled: LAMMPS's bench/in.chute.scaled (32000 grains, frozen base, 100 steps)
* bed: benchmarks/in.bed, n^3 grains on a lattice settling onto a wall (n = 100: 1,000,000)

    python benchmarks/scaling.py [--reduced] [--scenes chute,bed] [--out benchmarks/scaling]

For each run: whole-process wall and CPU time (GNU time's %e and %U+%S), the loop time LAMMPS
and pylmp print ("Loop time of"), start-up (wall - loop: reading, setup, kernel loading,
output), Matom-step/s of the loop, the peak resident memory of the largest process (GNU
time's %M; for MPI, one rank) and the 1-minute load average at the start and end of the run
(the machine may be shared). pylmp's compile time is measured once, as a cold-cache run
(empty NUMBA_CACHE_DIR) of the first scene less a warm one; then each pylmp engine runs each
scene once, untimed and reduced, to fill the cache. A ratio table per scene sets pylmp on 1
thread against LAMMPS serial and pylmp on 2 threads against LAMMPS's 2-rank MPI run, beside
the targets of issue 10. Writes OUT.md (markdown, to paste as is) and OUT.png
(the plot). Runs on demand, never in the tests; --reduced shortens everything (the chute to
1000 steps, the bed to 40^3 = 64000 grains and 50 steps) for a quick check."""

from __future__ import annotations

import argparse
import gzip
import os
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
SCENES = ("chute", "chute.scaled", "bed")
# Issue 10's targets: (pylmp engine, LAMMPS engine it is set against, most time ratio per scene)
TARGETS = (("pylmp x1", "LAMMPS serial", {"chute": 0.7, "chute.scaled": 1.0, "bed": 1.0}),
           ("pylmp x2", "LAMMPS mpi x2", {"chute": 1.0, "chute.scaled": 1.0, "bed": 1.0}))


@dataclass
class Case:
    name: str
    deck: str                  # file name in the case's work directory
    variables: dict[str, str]
    grains: int


@dataclass
class Measured:
    wall: float
    cpu: float                 # user + system, the process and the children it waited for
    peak_mb: float
    load_start: float
    load_end: float
    stdout: str


@dataclass
class Result:
    case: str
    engine: str
    grains: int
    steps: int
    loop: float
    run: Measured

    @property
    def matom_steps(self) -> float:
        return self.grains * self.steps / self.loop / 1e6

    @property
    def startup(self) -> float:
        return self.run.wall - self.loop


def engines() -> dict[str, tuple[list[str], dict[str, str]]]:
    """Each engine's command prefix (before -in) and its extra environment."""
    lmp = shutil.which("lmp")
    mpirun = shutil.which("mpirun") or str(Path(sys.executable).with_name("mpirun"))
    pylmp = [sys.executable, "-m", "pylmp"]
    return {
        "LAMMPS serial": ([lmp], {"OMP_NUM_THREADS": "1"}),
        "LAMMPS omp x2": ([lmp, "-sf", "omp", "-pk", "omp", "2"], {"OMP_NUM_THREADS": "2"}),
        "LAMMPS mpi x2": ([mpirun, "-np", "2", lmp], {"OMP_NUM_THREADS": "1"}),
        "pylmp x1": (pylmp + ["--threads", "1"], {"OMP_NUM_THREADS": "1"}),
        "pylmp x2": (pylmp + ["--threads", "2"], {"OMP_NUM_THREADS": "2"}),
    }


def measure(argv: list[str], cwd: Path, env: dict[str, str]) -> Measured:
    """Run under GNU time, noting the load average before and after."""
    stats = cwd / "time.txt"
    load_start = os.getloadavg()[0]
    proc = subprocess.run([TIME, "-f", "%e %U %S %M", "-o", str(stats)] + argv, cwd=cwd,
                          capture_output=True, text=True, env=env)
    load_end = os.getloadavg()[0]
    if proc.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    wall, user, system, peak_kb = stats.read_text().split()[-4:]
    return Measured(float(wall), float(user) + float(system), float(peak_kb) / 1024.0,
                    load_start, load_end, proc.stdout)


def deck_argv(case: Case, engine: str) -> tuple[list[str], dict[str, str]]:
    prefix, extra = engines()[engine]
    argv = prefix + ["-in", case.deck, "-log", "none"]
    for name, value in case.variables.items():
        argv += ["-var", name, value]
    return argv, dict(pylmp_env(), **extra)


def run(case: Case, engine: str, work: Path) -> Result:
    argv, env = deck_argv(case, engine)
    measured = measure(argv, work, env)
    loop = LOOP.findall(measured.stdout)
    if not loop:
        sys.exit(f"{engine} on {case.name}: no 'Loop time' line")
    seconds = sum(float(m[0]) for m in loop)
    steps = sum(int(m[2]) for m in loop)
    grains = int(loop[-1][3])
    return Result(case.name, engine, grains, steps, seconds, measured)


def prepare(work: Path, scenes: list[str], reduced: bool) -> list[Case]:
    """The chosen scenes' decks and files, each in its own directory under ``work``."""
    for scene in scenes:
        (work / scene).mkdir()
    cases = []
    if "chute" in scenes:
        for name in ("in.settle", "in.chute"):
            shutil.copy(HERE / name, work / "chute" / name)
        print("settling the 3000-grain pack in LAMMPS ...", flush=True)
        measure([shutil.which("lmp"), "-in", "in.settle", "-log", "none", "-screen", "none"],
                work / "chute", pylmp_env())
        cases.append(Case("chute", "in.chute", chute_variables(reduced), 3000))
    if "chute.scaled" in scenes:
        shutil.copy(CHUTE_SCALED / "in.chute.scaled", work / "chute.scaled")
        with gzip.open(CHUTE_SCALED / "data.chute.gz", "rb") as src, \
                open(work / "chute.scaled" / "data.chute", "wb") as dst:
            shutil.copyfileobj(src, dst)
        cases.append(Case("chute.scaled", "in.chute.scaled", {"x": "1", "y": "1"}, 32000))
    if "bed" in scenes:
        shutil.copy(HERE / "in.bed", work / "bed")
        variables = bed_variables(reduced)
        cases.append(Case("bed", "in.bed", variables, int(variables["n"]) ** 3))
    return cases


def chute_variables(reduced: bool) -> dict[str, str]:
    return {"steps": "1000" if reduced else "10000"}


def bed_variables(reduced: bool) -> dict[str, str]:
    return {"n": "40" if reduced else "100", "steps": "50" if reduced else "100"}


def warm_up(cases: list[Case], work: Path) -> None:
    """Fill numba's cache for every pylmp engine, untimed, at the reduced sizes, so that no
    timed run pays for compiling (compile_time measures that on its own)."""
    reduced = {"chute": chute_variables(True), "bed": bed_variables(True)}
    for case in cases:
        small = Case(case.name, case.deck, reduced.get(case.name, case.variables), 0)
        for engine in ("pylmp x1", "pylmp x2"):
            argv, env = deck_argv(small, engine)
            measure(argv, work / case.name, env)


def compile_time(case: Case, work: Path) -> float:
    """pylmp's kernel compile time: a run with an empty numba cache less a warm run."""
    argv, env = deck_argv(case, "pylmp x1")
    cold_cache = Path(tempfile.mkdtemp(prefix="pylmp-numba-"))
    try:
        env["NUMBA_CACHE_DIR"] = str(cold_cache)
        cold = measure(argv, work, env).wall
        warm = measure(argv, work, env).wall
    finally:
        shutil.rmtree(cold_cache, ignore_errors=True)
    return cold - warm


def ratio_rows(results: list[Result]) -> list[str]:
    """pylmp's time over LAMMPS's, per scene and target, loop, wall and CPU."""
    by_case: dict[str, dict[str, Result]] = {}
    for r in results:
        by_case.setdefault(r.case, {})[r.engine] = r
    rows = []
    for case, rs in by_case.items():
        for ours, theirs, most in TARGETS:
            py, lmp = rs[ours], rs[theirs]
            loop = py.loop / lmp.loop
            rows.append(f"| {case} | {ours} / {theirs} | {loop:.2f} | "
                        f"{py.run.wall / lmp.run.wall:.2f} | {py.run.cpu / lmp.run.cpu:.2f} | "
                        f"<= {most[case]:.1f} | {'yes' if loop <= most[case] else 'no'} | "
                        f"{py.run.peak_mb / lmp.run.peak_mb:.2f} |")
    return rows


def table(results: list[Result], compile_s: float, compile_case: str, command: str) -> str:
    lines = ["# Scaling: pylmp and LAMMPS", "",
             f"Measured in one run of `{command}` ({os.cpu_count()}-core machine). "
             "Matom-step/s from the loop time; start-up = wall - loop; CPU = user + system "
             "of the whole process (all threads and ranks); load = the 1-minute load average at "
             "the start and the end of the run; peak = largest process's resident memory; "
             "bytes/grain is peak / grains, so it includes each engine's fixed footprint "
             "(LAMMPS about 34 MB, pylmp about 160 MB: Python, numpy, numba and the kernels).",
             "", "| scene | grains | steps | engine | wall s | CPU s | loop s | start-up s | "
             "Matom-step/s | peak MB | bytes/grain | load |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| {r.case} | {r.grains:,} | {r.steps} | {r.engine} | {r.run.wall:.2f} | "
                     f"{r.run.cpu:.2f} | {r.loop:.2f} | {r.startup:.2f} | "
                     f"{r.matom_steps:.2f} | {r.run.peak_mb:.0f} | "
                     f"{r.run.peak_mb * 2**20 / r.grains:.0f} | "
                     f"{r.run.load_start:.1f}-{r.run.load_end:.1f} |")
    lines += ["", f"pylmp kernel compile time (cold numba cache, {compile_case}): "
              f"{compile_s:.1f} s", "",
              "pylmp's time over LAMMPS's (lower is better); the target of issue 10 is on the "
              "loop time.", "",
              "| scene | ratio | loop | wall | CPU | target | met | peak memory |",
              "|---|---|---|---|---|---|---|---|"]
    lines += ratio_rows(results)
    return "\n".join(lines) + "\n"


def plot(results: list[Result], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(engines())
    cases = list(dict.fromkeys(r.case for r in results))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    width = 0.8 / len(names)
    for k, engine in enumerate(names):
        rs = [next(r for r in results if r.case == c and r.engine == engine) for c in cases]
        xs = [i + (k - (len(names) - 1) / 2) * width for i in range(len(cases))]
        axes[0].bar(xs, [r.matom_steps for r in rs], width, label=engine)
        axes[1].bar(xs, [r.run.peak_mb * 2**20 / r.grains for r in rs], width, label=engine)
    labels = [f"{c}\n{next(r.grains for r in results if r.case == c):,} grains" for c in cases]
    for ax, title in zip(axes, ("loop speed (Matom-step/s, higher is better)",
                                "peak memory per grain (bytes)")):
        ax.set_xticks(range(len(cases)), labels)
        ax.set_title(title)
    axes[1].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def scene_list(text: str) -> list[str]:
    scenes = [s.strip() for s in text.split(",") if s.strip()]
    unknown = set(scenes) - set(SCENES)
    if unknown or not scenes:
        raise argparse.ArgumentTypeError(f"scenes are a comma list of {', '.join(SCENES)}")
    return [s for s in SCENES if s in scenes]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reduced", action="store_true", help="short runs, a 64000-grain bed")
    ap.add_argument("--scenes", type=scene_list, default=list(SCENES),
                    help=f"comma list of {', '.join(SCENES)} (default: all)")
    ap.add_argument("--out", type=Path, default=HERE / "scaling",
                    help="writes OUT.md and OUT.png")
    args = ap.parse_args()
    command = "python benchmarks/scaling.py" + (" --reduced" if args.reduced else "")
    if args.scenes != list(SCENES):
        command += " --scenes " + ",".join(args.scenes)
    work = Path(tempfile.mkdtemp(prefix="pylmp-scaling-"))
    try:
        cases = prepare(work, args.scenes, args.reduced)
        print(f"pylmp compile time (cold cache, {cases[0].name}) ...", flush=True)
        compile_s = compile_time(cases[0], work / cases[0].name)
        print("warming numba's cache for pylmp (untimed) ...", flush=True)
        warm_up(cases, work)
        results = []
        for case in cases:
            for engine in engines():
                print(f"{case.name}: {engine} ...", flush=True)
                results.append(run(case, engine, work / case.name))
        text = table(results, compile_s, cases[0].name, command)
        args.out.with_suffix(".md").write_text(text)
        plot(results, args.out.with_suffix(".png"))
        print(text)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
