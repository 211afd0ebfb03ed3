"""Per-command time of the setup commands at scale, LAMMPS (serial, its library) against
pylmp, each engine in its own process, on benchmarks/in.bed_setup (an n^3-grain bed):

    python benchmarks/setup_commands.py [--n 100] [--out benchmarks/setup_commands.md]

Each deck line is one command() call; the table shows its CPU time (the process's, which a
machine shared with other jobs leaves nearly unchanged) and its wall time, and the load
average before and after. The outputs the deck writes (data file, dumps) are compared byte
for byte between the engines."""

from __future__ import annotations

import argparse
import filecmp
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))   # this checkout's pylmp, installed or not

from pylmp.compare.engines import pylmp_env  # noqa: E402

DECK = HERE / "in.bed_setup"
OUTPUTS = ("bed_setup.data", "bed_setup.atom", "bed_setup.custom")


def commands(deck: Path) -> list[str]:
    lines = [line.split("#", 1)[0].strip() for line in deck.read_text().splitlines()]
    return [line for line in lines if line]


def run_engine(engine: str, n: int, workdir: Path) -> list[tuple[str, float, float]]:
    """The engine's per-command (command, CPU s, wall s), measured in a child process."""
    proc = subprocess.run([sys.executable, __file__, "--child", engine, "--n", str(n)],
                          cwd=workdir, capture_output=True, text=True, env=pylmp_env())
    if proc.returncode != 0:
        sys.exit(f"{engine} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return json.loads(proc.stdout.splitlines()[-1])


def child(engine: str, n: int) -> None:
    if engine == "lammps":
        from pylmp.compare.library import lammps_class
        lmp = lammps_class()(cmdargs=["-log", "none", "-screen", "none", "-nocite",
                                      "-var", "n", str(n)])
    else:
        from pylmp.api import lammps
        lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "n", str(n)])
    times = []
    for line in commands(DECK):
        c0, t0 = time.process_time(), time.perf_counter()
        lmp.command(line)
        times.append((line, time.process_time() - c0, time.perf_counter() - t0))
    print(json.dumps(times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100, help="grains per side (n^3 grains)")
    ap.add_argument("--out", type=Path, default=None, help="also write the table here")
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args.child, args.n)
        return
    root = Path(tempfile.mkdtemp(prefix="pylmp-setup-"))
    load_before = os.getloadavg()[0]
    results = {}
    for engine in ("lammps", "pylmp"):
        (root / engine).mkdir()
        results[engine] = run_engine(engine, args.n, root / engine)
    load_after = os.getloadavg()[0]
    same = {name: filecmp.cmp(root / "lammps" / name, root / "pylmp" / name, shallow=False)
            for name in OUTPUTS}
    rows = [f"Setup commands on a {args.n}^3 = {args.n ** 3:,}-grain bed (time per command, "
            f"s; 1-minute load average {load_before:.1f} before, {load_after:.1f} after, "
            f"on {os.cpu_count()} cores)", "",
            "| command | LAMMPS CPU | pylmp CPU | CPU ratio | LAMMPS wall | pylmp wall |",
            "|---|---|---|---|---|---|"]
    for (line, c_lmp, t_lmp), (_, c_py, t_py) in zip(results["lammps"], results["pylmp"]):
        if max(c_lmp, c_py, t_lmp, t_py) < 0.05:
            continue
        ratio = c_py / c_lmp if c_lmp > 0 else float("inf")
        rows.append(f"| `{line}` | {c_lmp:.2f} | {c_py:.2f} | {ratio:.1f} | {t_lmp:.2f} | "
                    f"{t_py:.2f} |")
    total = {e: [sum(r[k] for r in results[e]) for k in (1, 2)] for e in results}
    rows.append(f"| all commands | {total['lammps'][0]:.2f} | {total['pylmp'][0]:.2f} | "
                f"{total['pylmp'][0] / total['lammps'][0]:.1f} | {total['lammps'][1]:.2f} | "
                f"{total['pylmp'][1]:.2f} |")
    rows += ["", "outputs byte-identical: " + ", ".join(
        f"{name} {'yes' if ok else 'NO'}" for name, ok in same.items())]
    text = "\n".join(rows) + "\n"
    print(text)
    if args.out:
        args.out.write_text(text)


if __name__ == "__main__":
    main()
