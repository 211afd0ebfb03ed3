"""Granular-region benchmark: LAMMPS's granregion funnel example (2000 grains poured into a
cone-and-cylinder hopper walled by fix wall/gran/region, settled, then let out through the
bottom) in pylmp and LAMMPS (serial), alternating runs; whole-process wall and CPU time, the
ratios, and each engine's loop time per LAMMPS timing section (summed over the deck's runs).
On a shared machine the CPU times are the steadier measure.

    python benchmarks/funnel.py [--repeats 3] [--nfill 20000] [--nsettle 5000] [--nflow 5000]
    python benchmarks/funnel.py --deck mixer      # in.granregion.mixer (npour, nmix = nfill, nflow)

The run lengths are the deck's index variables; the defaults are the short run
`pylmp compare` checks. The first pylmp run after a source change includes numba's compile
(reported apart)."""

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
SECTION_ROW = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|\s*(\S+)?\s*\|\s*(\S+)")


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(argv, cwd) -> tuple[float, float, dict[str, float]]:
    """Whole-process wall and CPU time and the screen's timing sections, summed over the
    runs."""
    t0 = time.perf_counter()
    cpu0 = _children_cpu()
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, env=pylmp_env())
    elapsed = time.perf_counter() - t0
    cpu = _children_cpu() - cpu0
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    sections = dict.fromkeys(SECTIONS, 0.0)
    for line in proc.stdout.splitlines():
        match = SECTION_ROW.match(line)
        if match:
            # the avg column (Other has only that one)
            sections[match.group(1)] += float(match.group(3))
    return elapsed, cpu, sections


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--deck", choices=("funnel", "mixer"), default="funnel")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--nfill", type=int, default=20000, help="funnel nfill / mixer npour")
    ap.add_argument("--nsettle", type=int, default=5000, help="funnel only")
    ap.add_argument("--nflow", type=int, default=5000, help="funnel nflow / mixer nmix")
    args = ap.parse_args()
    lmp = shutil.which("lmp")
    deck = f"in.granregion.{args.deck}"
    work = Path(tempfile.mkdtemp(prefix="pylmp-bench-"))
    shutil.copy(HERE.parent / "inputs" / deck, work / deck)
    if args.deck == "funnel":
        variables = ["-var", "nfill", str(args.nfill), "-var", "nsettle", str(args.nsettle),
                     "-var", "nflow", str(args.nflow)]
    else:
        variables = ["-var", "npour", str(args.nfill), "-var", "nmix", str(args.nflow)]
    common = ["-in", deck, *variables, "-log", "none"]
    lmp_cmd = [lmp, *common]
    py_cmd = [sys.executable, "-m", "pylmp", *common]
    print(f"{' '.join(py_cmd[1:])}", flush=True)
    first, first_cpu, _ = timed(py_cmd, work)   # compile (if the cache is cold) + run
    times = {"lammps": [], "pylmp": []}
    cpus = {"lammps": [], "pylmp": []}
    sections = {"lammps": [], "pylmp": []}
    for _ in range(args.repeats):
        for engine, cmd in (("lammps", lmp_cmd), ("pylmp", py_cmd)):
            elapsed, cpu, parts = timed(cmd, work)
            times[engine].append(elapsed)
            cpus[engine].append(cpu)
            sections[engine].append(parts)
    print(f"load average: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    print(f"{'engine':<8}{'wall s':>8}{'min':>7}{'cpu s':>8}{'min':>7}"
          "   loop seconds per section (median)")
    print(f"{'':<38}" + "".join(f"{name:>8}" for name in SECTIONS))
    for engine, ts in times.items():
        parts = [statistics.median(p[name] for p in sections[engine]) for name in SECTIONS]
        print(f"{engine:<8}{statistics.median(ts):>8.2f}{min(ts):>7.2f}"
              f"{statistics.median(cpus[engine]):>8.2f}{min(cpus[engine]):>7.2f}"
              + "".join(f"{v:>8.2f}" for v in parts))
    ratio = statistics.median(times["pylmp"]) / statistics.median(times["lammps"])
    cpu_ratio = statistics.median(cpus["pylmp"]) / statistics.median(cpus["lammps"])
    print(f"first pylmp run (incl. any compile): {first:.2f} s wall, {first_cpu:.2f} s cpu")
    print(f"wall-time ratio pylmp/LAMMPS: {ratio:.2f}; cpu-time ratio: {cpu_ratio:.2f}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
