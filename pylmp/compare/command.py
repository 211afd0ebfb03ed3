"""``pylmp compare DECK``: run a deck in LAMMPS and in pylmp, each in its own scratch
directory with the deck's input files, and report where and how much they differ.

Exit status: 0 within tolerance, 1 not, 2 when a run failed (naming the engine and its ERROR).
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
import tempfile
from pathlib import Path

from .diff import compare_dump, compare_lines, compare_thermo
from .engines import EngineRun, run_lammps, run_pylmp

DUMP_MAGIC = "ITEM: TIMESTEP"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="pylmp compare",
        description="Run DECK in LAMMPS and in pylmp and compare thermo, dumps and printed lines.")
    p.add_argument("deck")
    p.add_argument("-var", "-v", nargs="+", action="append", default=[], metavar="NAME VALUE",
                   help="index-style variable for both engines, as lmp -var")
    p.add_argument("--report", metavar="R.json", help="write the JSON report here")
    p.add_argument("--plot", metavar="P.png", help="plot both engines' thermo curves")
    p.add_argument("--rtol", type=float, default=1e-10,
                   help="tolerance on thermo relative and dump scaled errors (default 1e-10)")
    p.add_argument("--lines", action="store_true",
                   help="count differing printed lines as disagreement too")
    p.add_argument("--keep", metavar="DIR", help="run in DIR/lammps and DIR/pylmp and keep them")
    p.add_argument("--pylmp-var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a variable given to pylmp only (test hook: inject a difference)")
    p.add_argument("--timeout", type=float, default=3600.0)
    return p


def deck_inputs(deck: Path) -> list[Path]:
    """The deck's input files: everything small beside it (data files, includes)."""
    return [f for f in deck.parent.iterdir()
            if f.is_file() and f != deck and f.stat().st_size < 64 * 2**20]


def dump_files(workdir: Path) -> dict[str, Path]:
    out = {}
    for f in sorted(workdir.rglob("*")):
        if f.is_file() and f.suffix not in (".gz", ".png", ".json"):
            try:
                with open(f, errors="replace") as fh:
                    head = fh.readline()
            except OSError:
                continue
            if head.startswith(DUMP_MAGIC):
                out[str(f.relative_to(workdir))] = f
    return out


def first_error(run: EngineRun) -> str:
    for text in (run.stdout, run.stderr, run.log):
        for line in text.splitlines():
            if line.startswith("ERROR"):
                return line
    tail = (run.stderr or run.stdout).strip().splitlines()
    return tail[-1] if tail else f"exit status {run.returncode}"


def compare_runs(ref: EngineRun, cand: EngineRun, rtol: float, lines: bool) -> dict:
    thermo = compare_thermo(ref.log or ref.stdout, cand.log or cand.stdout)
    dumps = {}
    ref_dumps, cand_dumps = dump_files(ref.workdir), dump_files(cand.workdir)
    for name, path in ref_dumps.items():
        if name in cand_dumps:
            dumps[name] = [vars(fd) for fd in compare_dump(path, cand_dumps[name])]
        else:
            dumps[name] = [{"step": None, "worst_scaled_error": math.inf, "column": None,
                            "atom_id": None, "note": "pylmp wrote no such dump"}]
    printed = compare_lines(ref.stdout, cand.stdout)
    worst_thermo = max(thermo.worst.values(), default=0.0)
    worst_dump = max((fd["worst_scaled_error"] for frames in dumps.values() for fd in frames),
                     default=0.0)
    worst = max(worst_thermo, worst_dump)
    agree = worst <= rtol and thermo.rows_missing == 0 and (not lines or not printed)
    return {
        "agree": bool(agree),
        "worst_scaled_error": float(worst),
        "rtol": rtol,
        "thermo": {
            "rows_compared": thermo.rows_compared,
            "rows_missing": thermo.rows_missing,
            "first_differing_step": thermo.first_step,
            "first_differing_columns": thermo.first_columns,
            "worst_relative_difference": thermo.worst,
            "worst_step": thermo.worst_step,
        },
        "dumps": dumps,
        "printed_lines": {"differing": len(printed),
                          "first": [{"index": k, "lammps": a, "pylmp": b}
                                    for k, a, b in printed[:20]]},
    }


def render(report: dict) -> str:
    t = report["thermo"]
    out = [f"thermo: {t['rows_compared']} rows compared"
           + (f", {t['rows_missing']} missing" if t["rows_missing"] else "")]
    if t["first_differing_step"] is None:
        out.append("  every printed value identical")
    else:
        out.append(f"  first differing step {t['first_differing_step']} "
                   f"({', '.join(t['first_differing_columns'])})")
    out.append(f"  {'column':<14}{'worst rel. diff':>18}{'at step':>10}")
    for col, val in t["worst_relative_difference"].items():
        out.append(f"  {col:<14}{val:>18.3e}{t['worst_step'].get(col, ''):>10}")
    for name, frames in report["dumps"].items():
        out.append(f"dump {name}: {len(frames)} frames")
        out.append(f"  {'step':>10}{'worst scaled':>16}  {'column':<10}{'atom':>8}")
        for fd in frames:
            note = f"  {fd['note']}" if fd.get("note") else ""
            out.append(f"  {str(fd['step']):>10}{fd['worst_scaled_error']:>16.3e}  "
                       f"{str(fd['column']):<10}{str(fd['atom_id']):>8}{note}")
    p = report["printed_lines"]
    out.append(f"printed lines: {p['differing']} differ")
    for d in p["first"][:5]:
        out.append(f"  lammps: {d['lammps']}")
        out.append(f"  pylmp:  {d['pylmp']}")
    verdict = "AGREE" if report["agree"] else "DIFFER"
    out.append(f"{verdict}: worst scaled error {report['worst_scaled_error']:.3e} "
               f"(tolerance {report['rtol']:.1e})")
    return "\n".join(out)


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    deck = Path(args.deck).resolve()
    if not deck.is_file():
        print(f"ERROR: Cannot open input script {args.deck}: No such file or directory")
        return 2
    variables = {v[0]: v[1:] for v in args.var}
    base = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="pylmp-compare-"))
    try:
        inputs = deck_inputs(deck)
        ref = run_lammps(deck, base / "lammps", variables, inputs, timeout=args.timeout)
        cand = run_pylmp(deck, base / "pylmp", {**variables, **dict(args.pylmp_var)}, inputs,
                         timeout=args.timeout)
        failed = [(r.engine, first_error(r)) for r in (ref, cand) if r.returncode != 0]
        if failed:
            for engine, err in failed:
                print(f"{engine} failed: {err}")
            if args.report:
                Path(args.report).write_text(json.dumps(
                    {"agree": False, "worst_scaled_error": math.inf,
                     "failed": {e: m for e, m in failed}}, indent=2))
            return 2
        report = compare_runs(ref, cand, args.rtol, args.lines)
        print(render(report))
        if args.report:
            Path(args.report).write_text(json.dumps(report, indent=2, default=str))
        if args.plot:
            from .plot import plot_thermo

            plot_thermo(ref, cand, Path(args.plot), deck.name)
        return 0 if report["agree"] else 1
    finally:
        if not args.keep:
            shutil.rmtree(base, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
