"""LAMMPS's two clump examples in inputs/ (in.pour.2d.molecule: V-shaped 5-sphere clumps
poured as rigid bodies in 2d; in.rigid.gravity: composite bodies onto a wall), shortened by
their variables, rerun in LAMMPS on one rank and on two and in pylmp. Each thermo column is
identical to LAMMPS's one-rank run up to the last step where LAMMPS's one- and two-rank runs
still print the same value (beyond that LAMMPS's own round-off differences grow), and within
10% of the column's peak after that."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from pylmp.compare.engines import lmp_executable, run_lammps, run_pylmp, thermo_tables

pytestmark = pytest.mark.lammps

INPUTS = Path(__file__).resolve().parents[2] / "inputs"
MACHINE = ("CPU",)   # the machine's column, never the engine's


def two_ranks(deck: Path, workdir: Path, variables: dict, files: list[Path]) -> list[dict]:
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        pytest.skip("no mpirun for LAMMPS's two-rank run")
    workdir.mkdir(parents=True)
    for f in [deck, *files]:
        shutil.copy(f, workdir / f.name)
    argv = [mpirun, "-np", "2", lmp_executable(), "-in", deck.name, "-log", "two.log"]
    for name, value in variables.items():
        argv += ["-var", name, str(value)]
    subprocess.run(argv, cwd=workdir, capture_output=True, check=True, timeout=600)
    return thermo_tables((workdir / "two.log").read_text())


def agreement_steps(one: list[dict], two: list[dict]) -> dict[str, int]:
    """Per column, the last step up to which LAMMPS's one- and two-rank runs print the same."""
    last = {}
    for column in one[0]:
        if column in MACHINE or column == "Step":
            continue
        agreed = -1
        for a, b in zip(one, two):
            if a[column] != b[column]:
                break
            agreed = int(a["Step"])
        last[column] = agreed
    return last


def check(name: str, variables: dict, files: list[str], tmp_path: Path,
          after: str = "") -> dict[str, int]:
    """The deck (with the commands ``after`` appended) in both engines, its thermo checked;
    the columns' agreement steps."""
    deck = INPUTS / name
    if after:
        deck = tmp_path / name
        deck.write_text((INPUTS / name).read_text() + after)
    paths = [INPUTS / f for f in files]
    ref = run_lammps(deck, tmp_path / "lammps", variables, paths)
    assert ref.returncode == 0, ref.stdout[-2000:]
    ours = run_pylmp(deck, tmp_path / "pylmp", variables, paths)
    assert ours.returncode == 0, ours.stdout[-2000:] + ours.stderr[-2000:]
    one, mine = thermo_tables(ref.log), thermo_tables(ours.log)
    agreed = agreement_steps(one, two_ranks(deck, tmp_path / "two", variables, paths))
    assert len(mine) == len(one)
    for column, last in agreed.items():
        peak = max(abs(float(row[column])) for row in one)
        for a, b in zip(one, mine):
            if int(a["Step"]) <= last:
                assert b[column] == a[column], f"{column} at step {a['Step']}"
            else:
                assert abs(float(b[column]) - float(a[column])) <= 0.1 * peak, (
                    f"{column} at step {a['Step']}: {b[column]} vs {a[column]}")
    return agreed


def test_pour_2d_molecule(tmp_path):
    agreed = check("in.pour.2d.molecule", {"steps": 3200, "every": 100},
                   ["molecule.vshape"], tmp_path)
    # the clump count and kinetic energy agree through both insertions
    assert agreed["Atoms"] == agreed["KinEng"] == 3200


def test_rigid_gravity(tmp_path):
    """Its thermo (atoms, and a kinetic energy LAMMPS prints as -0: the temperature's degrees
    of freedom were counted with no atoms) says little; the bodies' atoms after the run are
    compared too, to the last bit."""
    dump = ("write_dump all custom final.dump id mol x y z vx vy vz "
            "modify format float %.17g sort id\n")
    agreed = check("in.rigid.gravity", {"steps": 3000, "logfreq": 500},
                   ["molecule.data"], tmp_path, after=dump)
    assert agreed["Atoms"] == 3000
    expected = (tmp_path / "lammps" / "final.dump").read_text()
    assert expected.count("\n") == 9 + 25
    assert (tmp_path / "pylmp" / "final.dump").read_text() == expected
