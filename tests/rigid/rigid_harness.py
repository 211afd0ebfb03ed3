"""Clump scenes for the fix rigid/small tests: the same deck run by real LAMMPS (lmp, per-atom
dump every N steps at full precision) and by pylmp's interpreter in this process, compared
frame by frame, column by column."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from shared_harness import run_deck

from pylmp.compare.engines import run_lammps

HEAD = """units si
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region reg block 0 10 0 10 0 10 units box
create_box 1 reg
fix prop all property/atom mol ghost yes
"""

# x y z diameter molecule: three overlapping-sphere clumps, one straddling the periodic x
# boundary, and a free sphere (molecule 0, outside the rigid group)
CLUMPS = [
    (0.2, 2.0, 0.9, 1.0, 1), (0.8, 2.1, 1.1, 0.8, 1), (0.3, 2.7, 0.8, 1.2, 1),
    (4.0, 5.0, 1.0, 0.9, 2), (4.7, 5.2, 1.1, 0.9, 2), (4.3, 5.8, 1.4, 0.7, 2),
    (3.8, 5.5, 1.7, 1.0, 2),
    (6.2, 5.3, 1.2, 1.0, 3), (7.0, 5.1, 1.3, 1.0, 3),
    (8.0, 2.0, 1.5, 1.0, 0),
]

DUMP_COLUMNS = "id x y z vx vy vz omegax omegay omegaz fx fy fz"


def clump_deck(body: str, nsteps: int, every: int = 100, atoms=CLUMPS) -> str:
    """HEAD, the atoms (density 2500), clumps 1..3 in group ``clumps`` and the rest in
    ``free``, pair gran/hooke/history, then ``body`` (the fixes), a per-atom dump and the run.
    The clumps fly towards the floor, the x boundary and each other."""
    lines = [HEAD]
    for x, y, z, _, _ in atoms:
        lines.append(f"create_atoms 1 single {x} {y} {z} units box")
    for i, (_, _, _, d, mol) in enumerate(atoms, 1):
        lines += [f"set atom {i} diameter {d}", f"set atom {i} density 2500",
                  f"set atom {i} mol {mol}"]
    clumps = [str(i) for i, atom in enumerate(atoms, 1) if atom[4] > 0]
    free = [str(i) for i, atom in enumerate(atoms, 1) if atom[4] == 0]
    lines += [
        f"group clumps id {' '.join(clumps)}",
        f"group free id {' '.join(free)}",
        "pair_style gran/hooke/history 2e5 NULL 50 NULL 0.5 1",
        "pair_coeff * *",
        "timestep 5e-4",
        "velocity all set -1.5 0.0 -1.0 units box",
        "group fast id 8 9",
        "velocity fast set -4.0 0.2 -0.5 units box",
        body.strip(),
        f"dump d all custom {every} dump.atoms {DUMP_COLUMNS}",
        "dump_modify d format float %.17g",
        f"run {nsteps}",
    ]
    return "\n".join(lines) + "\n"


def dump_frames(path: Path) -> dict[int, np.ndarray]:
    """step -> rows sorted by atom ID of a dump custom file."""
    out = {}
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        step = int(lines[i + 1])
        n = int(lines[i + 3])
        rows = np.array([[float(v) for v in line.split()] for line in lines[i + 9:i + 9 + n]])
        out[step] = rows[np.argsort(rows[:, 0])] if n else rows
        i += 9 + n
    return out


def worst_error(ref: dict, ours: dict) -> tuple[float, int, int]:
    """Largest |ours - ref| / max|ref column| over the frames (steps must match): the error,
    its step and its column."""
    assert sorted(ref) == sorted(ours), (sorted(ref), sorted(ours))
    scale = np.max([np.abs(frame).max(axis=0) for frame in ref.values()], axis=0)
    scale[scale == 0.0] = 1.0
    worst = (0.0, -1, -1)
    for step, frame in ref.items():
        assert frame.shape == ours[step].shape
        err = (np.abs(ours[step] - frame) / scale).max(axis=0)
        if err.max() > worst[0]:
            worst = (float(err.max()), step, int(np.argmax(err)))
    return worst


def run_both(deck: str, root: Path, files: dict[str, str] | None = None,
             lammps_only: tuple[str, ...] = ()):
    """(LAMMPS EngineRun, pylmp DeckRun) of one deck, each in its own directory under root;
    the lines starting with a ``lammps_only`` prefix are left out of pylmp's deck."""
    files = files or {}
    lammps = run_lammps(deck, root / "lammps", files=list(_written(root / "files", files)))
    assert lammps.returncode == 0, lammps.stdout[-3000:]
    ours_deck = "".join(line for line in deck.splitlines(keepends=True)
                        if not line.startswith(lammps_only) or not lammps_only)
    ours = run_deck(ours_deck, root / "pylmp", files)
    assert ours.error is None, ours.error
    return lammps, ours


def _written(directory: Path, files: dict[str, str]):
    directory.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        path = directory / name
        path.write_text(text)
        yield path


def compare_dumps(lammps, ours, name: str = "dump.atoms") -> tuple[float, int, int]:
    return worst_error(dump_frames(lammps.workdir / name), dump_frames(ours.workdir / name))
