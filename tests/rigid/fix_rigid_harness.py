"""Clumps of spheres as rigid bodies, run by real LAMMPS (lmp in a scratch directory) and by
pylmp's interpreter in this process: the same deck text, a per-atom dump at full precision and
thermo rows at full precision; the tests compare the dumps atom by atom and the thermo columns
(the bodies' f_ID[i][j] values among them)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from shared_harness import first_error_line, run_deck

from pylmp.compare.diff import read_dump
from pylmp.compare.engines import run_lammps, thermo_tables

DUMP_COLUMNS = "id x y z vx vy vz omegax omegay omegaz fx fy fz"


@dataclass
class Clump:
    """Spheres (offset from ``center``, diameter, density) moving as one body at first with
    velocity ``v``; ``spin`` is given to the first sphere (it enters the body's angular
    momentum)."""

    center: tuple[float, float, float]
    spheres: list[tuple[tuple[float, float, float], float, float]]
    v: tuple[float, float, float] = (0.0, 0.0, 0.0)
    spin: tuple[float, float, float] = (0.0, 0.0, 0.0)


# three clumps of 3, 4 and 5 overlapping spheres of mixed sizes and densities
CLUMPS = (
    Clump((2.0, 2.0, 2.2), [((0.0, 0.0, 0.0), 1.0, 1.0), ((0.8, 0.0, 0.0), 1.0, 1.0),
                             ((0.4, 0.7, 0.3), 0.8, 2.0)], v=(0.3, -0.2, -0.4),
          spin=(1.0, 0.0, 0.5)),
    Clump((6.0, 5.0, 3.0), [((0.0, 0.0, 0.0), 1.2, 2.0), ((0.9, 0.1, 0.0), 1.2, 1.0),
                             ((0.5, 0.5, 0.8), 1.0, 1.0), ((-0.5, 0.4, 0.5), 0.8, 1.5)],
          v=(-0.3, 0.1, 0.0), spin=(0.0, 2.0, 0.0)),
    Clump((4.0, 8.0, 5.0), [((0.0, 0.0, 0.0), 0.9, 1.0), ((0.7, 0.0, 0.0), 0.9, 1.0),
                             ((1.4, 0.1, 0.0), 0.9, 1.0), ((0.7, 0.7, 0.0), 0.9, 1.0),
                             ((0.7, 0.3, 0.7), 0.9, 3.0)], v=(0.0, 0.5, -0.2)),
)


@dataclass
class Deck:
    """The deck of a clump scene; ``fix`` is the rigid fix's line after ``fix r all``."""

    fix: str = "rigid group 3 c1 c2 c3"
    clumps: tuple[Clump, ...] = CLUMPS
    nsteps: int = 300
    every: int = 50
    gravity: str | None = "fix g all gravity 1.0 vector 0 0 -1"
    pair: bool = True
    wall: bool = True
    box: tuple[float, float, float] = (10.0, 10.0, 10.0)
    boundary: str = "p p f"
    thermo: tuple[str, ...] = ("c_ts", "ke", "press", "f_r")
    body_thermo: bool = True                          # f_r[i][j] of every body in thermo
    thermo_temp: str | None = "ts"                    # thermo_modify temp (None: LAMMPS's)
    exclude: str | None = None                        # neigh_modify exclude (None: by clump)
    before: list[str] = field(default_factory=list)   # lines before the rigid fix
    after: list[str] = field(default_factory=list)    # lines after it, before the run
    run: list[str] | None = None                      # default: run nsteps

    def body_columns(self) -> tuple[str, ...]:
        if not self.body_thermo:
            return ()
        cols = []
        for b in range(1, len(self.clumps) + 1):
            cols += [f"f_r[{b}][{j}]" for j in range(1, 13)]
        return tuple(cols)

    def text(self) -> str:
        lx, ly, lz = self.box
        lines = ["units lj", "atom_style sphere", "atom_modify map array",
                 f"boundary {self.boundary}",
                 f"region box block 0 {lx} 0 {ly} 0 {lz}", "create_box 1 box",
                 "comm_modify vel yes", "atom_modify sort 0 0"]
        first = 1
        for k, clump in enumerate(self.clumps, start=1):
            for offset, diameter, density in clump.spheres:
                pos = " ".join(repr(c + o) for c, o in zip(clump.center, offset))
                lines.append(f"create_atoms 1 single {pos} units box")
            last = first + len(clump.spheres) - 1
            for i, (_, diameter, density) in enumerate(clump.spheres, start=first):
                lines += [f"set atom {i} diameter {diameter}", f"set atom {i} density {density}"]
            lines.append(f"group c{k} id {first}:{last}")
            lines.append(f"velocity c{k} set {clump.v[0]} {clump.v[1]} {clump.v[2]}")
            if any(clump.spin):
                lines.append(f"set atom {first} omega {clump.spin[0]} {clump.spin[1]} "
                             f"{clump.spin[2]}")
            first = last + 1
        if self.pair:
            lines += ["pair_style gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 1",
                      "pair_coeff * *"]
        if self.gravity:
            lines.append(self.gravity)
        lines += self.before
        if self.pair:
            exclude = self.exclude or " ".join(f"exclude group c{k} c{k}"
                                               for k in range(1, len(self.clumps) + 1))
            lines.append(f"neigh_modify {exclude}")
        lines.append(f"fix r all {self.fix}")
        if self.wall:
            lines.append("fix w all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 1 "
                         "zplane 0.0 NULL")
        lines += self.after
        lines += ["compute ts all temp/sphere",
                  "thermo_style custom step " + " ".join(self.thermo + self.body_columns()),
                  ("thermo_modify norm no format float %.17g"
                   + (f" temp {self.thermo_temp}" if self.thermo_temp else "")),
                  f"thermo {self.every}",
                  f"dump d all custom {self.every} clumps.dump {DUMP_COLUMNS}",
                  "dump_modify d format float %.17g sort id"]
        lines += self.run if self.run is not None else [f"run {self.nsteps}"]
        return "\n".join(lines) + "\n"


@dataclass
class Both:
    """The two runs of one deck: dump frames and thermo rows of each; pylmp's DeckRun."""

    lammps_frames: list
    pylmp_frames: list
    lammps_thermo: list[dict[str, str]]
    pylmp_thermo: list[dict[str, str]]
    lammps_text: str
    pylmp_run: object


def run_both(deck: str, tmp_path: Path, files: dict[str, str] | None = None) -> Both:
    ref = run_lammps(deck, _with_files(tmp_path / "lammps", files))
    if ref.returncode != 0:
        raise AssertionError("LAMMPS failed: " + str(first_error_line(ref.stdout + ref.stderr)))
    ours = run_deck(deck, tmp_path / "pylmp", files)
    if ours.error is not None:
        raise AssertionError("pylmp failed: " + ours.error)
    return Both(read_dump(tmp_path / "lammps" / "clumps.dump"),
                read_dump(tmp_path / "pylmp" / "clumps.dump"),
                thermo_tables(ref.stdout), thermo_tables(ours.screen), ref.stdout, ours)


def _with_files(workdir: Path, files: dict[str, str] | None) -> Path:
    """workdir, created, holding ``files`` (name -> text)."""
    workdir.mkdir(parents=True, exist_ok=True)
    for name, text in (files or {}).items():
        (workdir / name).write_text(text)
    return workdir


def worst_dump_error(both: Both) -> tuple[float, int, str]:
    """Max over frames, atoms and columns of |pylmp - LAMMPS| / (the column's largest
    |LAMMPS value| over the run; 1 where it is all zero), with the step and column."""
    assert [f.step for f in both.lammps_frames] == [f.step for f in both.pylmp_frames]
    for ref, ours in zip(both.lammps_frames, both.pylmp_frames):
        assert ref.data.shape == ours.data.shape, f"step {ref.step}: atom counts differ"
    # frames may hold different numbers of atoms (atoms inserted during the run)
    scale = np.max([np.abs(f.data).max(axis=0) for f in both.lammps_frames], axis=0)
    scale[scale == 0.0] = 1.0
    worst = (0.0, both.lammps_frames[0].step, both.lammps_frames[0].columns[0])
    for ref, ours in zip(both.lammps_frames, both.pylmp_frames):
        err = np.abs(ours.data - ref.data) / scale
        if err.size and err.max() > worst[0]:
            k = np.unravel_index(int(np.argmax(err)), err.shape)
            worst = (float(err.max()), ref.step, ref.columns[k[1]])
    return worst


def worst_thermo_error(both: Both) -> tuple[float, str]:
    """Max over rows of |pylmp - LAMMPS| / (the column's largest |LAMMPS value|) per thermo
    column, worst column named."""
    assert len(both.lammps_thermo) == len(both.pylmp_thermo)
    worst = (0.0, "")
    for col in both.lammps_thermo[0]:
        ref = np.array([float(r[col]) for r in both.lammps_thermo])
        ours = np.array([float(r[col]) for r in both.pylmp_thermo])
        scale = np.abs(ref).max() or 1.0
        err = float(np.abs(ours - ref).max() / scale)
        if err > worst[0] or not worst[1]:
            worst = max(worst, (err, col))
    return worst


def lammps_error(deck: str, tmp_path: Path, files: dict[str, str] | None = None) -> str:
    ref = run_lammps(deck, _with_files(tmp_path / "lammps_error", files))
    message = first_error_line(ref.stdout + ref.stderr)
    assert message is not None, "LAMMPS accepted the deck"
    return message


def pylmp_error(deck: str, tmp_path: Path, files: dict[str, str] | None = None) -> str:
    ours = run_deck(deck, tmp_path / "pylmp_error", files)
    assert ours.error is not None, "pylmp accepted the deck"
    return ours.error


# three clumps thrown at each other just above the wall
COLLIDING = (
    Clump((2.0, 3.0, 1.0), [((0.0, 0.0, 0.0), 1.0, 1.0), ((0.8, 0.0, 0.0), 1.0, 1.0),
                             ((0.4, 0.7, 0.3), 0.8, 2.0)], v=(1.0, 0.1, -0.5),
          spin=(0.0, 0.0, 2.0)),
    Clump((4.6, 3.2, 1.3), [((0.0, 0.0, 0.0), 1.2, 2.0), ((0.9, 0.1, 0.0), 1.2, 1.0),
                             ((0.5, 0.5, 0.8), 1.0, 1.0), ((-0.5, 0.4, 0.5), 0.8, 1.5)],
          v=(-1.0, 0.0, -0.3)),
    Clump((3.2, 2.6, 3.2), [((0.0, 0.0, 0.0), 0.9, 1.0), ((0.7, 0.0, 0.0), 0.9, 1.0),
                             ((1.4, 0.1, 0.0), 0.9, 1.0), ((0.7, 0.7, 0.0), 0.9, 1.0),
                             ((0.7, 0.3, 0.7), 0.9, 3.0)], v=(0.0, 0.2, -1.5)),
)
