"""The parallel kernels give the same bits at any thread count: inputs/in.pour (shortened; the
grains reach the floor and each other in the second run) at 1 and 2 threads, thermo at full
precision and the final per-atom state identical to each other and to serial LAMMPS."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pylmp.compare.engines import run_lammps, run_pylmp, thermo_tables

pytestmark = pytest.mark.lammps

DECK = Path(__file__).resolve().parents[2] / "inputs" / "in.pour"
SHORT = {"steps": 3000, "every": 500}
FINAL = ("write_dump all custom final.dump id radius x y z vx vy vz fx fy fz omegax omegay "
         "omegaz modify sort id format float %.17g\n")


def _deck() -> str:
    text = DECK.read_text()
    # thermo to the last bit, and the state after the second run
    text = text.replace("thermo_modify\tlost ignore norm no",
                        "thermo_modify\tlost ignore norm no format float %.17g")
    assert "%.17g" in text
    return text + FINAL


def test_pour_is_the_same_at_one_and_two_threads_and_in_lammps(tmp_path):
    deck = _deck()
    ref = run_lammps(deck, tmp_path / "lammps", SHORT)
    runs = {n: run_pylmp(deck, tmp_path / f"pylmp{n}", SHORT, extra=("--threads", str(n)))
            for n in (1, 2)}
    expected = thermo_tables(ref.stdout)
    assert len(expected) == 2 * (SHORT["steps"] // SHORT["every"] + 1)
    final = (tmp_path / "lammps" / "final.dump").read_text()
    assert int(final.splitlines()[3]) > 0   # grains in the box
    for n, ours in runs.items():
        assert ours.returncode == 0, ours.stdout[-2000:]
        assert f"x {n} OpenMP threads" in ours.stdout
        assert thermo_tables(ours.stdout) == expected
        assert (tmp_path / f"pylmp{n}" / "final.dump").read_text() == final
    # grains touch each other at the end (so the pair kernel's threads had work)
    atoms = np.loadtxt(final.splitlines()[9:])
    radius, x = atoms[:, 1], atoms[:, 2:5]
    gap = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2) - radius[:, None] - radius
    assert np.count_nonzero(np.triu(gap < 0.0, 1)) > 10
