"""Differential harness for the pair and neighbor tests: overlapping polydisperse packs written
as LAMMPS data files with numpy, run by real LAMMPS (per-atom dump at full precision) and by
pylmp in-process (a System built from the numbers LAMMPS derived from the data file, the real
pair/neighbor/fix commands, pylmp.verlet's Verlet loop, the real neighbor engine). The machinery is
tests/shared_harness.py; this module adds the pair styles' settings."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from shared_harness import (
    InProcess,
    error_message,
    in_process,
    lammps_frames,
    overlapping_pack,
    run_scene_in_lammps,
    scaled_errors,
)
from shared_harness import Pack as Scene

from pylmp.errors import LammpsError

__all__ = ["STYLE_ARGS", "InProcess", "Scene", "error_message", "in_process", "lammps_error",
           "lammps_frames", "overlapping_pack", "pair_commands", "pylmp_error", "pylmp_frames",
           "scaled_errors"]

STYLE_ARGS = {
    "gran/hooke": "2000.0 NULL 50.0 NULL 0.5",
    "gran/hooke/history": "2000.0 NULL 50.0 NULL 0.5",
    "gran/hertz/history": "8000.0 NULL 200.0 NULL 0.5",
}


def pair_commands(style: str, dampflag: int = 1, extra: str = "", frozen: bool = False,
                  dimension: int = 3, integrate: bool = True) -> list[str]:
    lines = [f"pair_style {style} {STYLE_ARGS[style]} {dampflag} {extra}".rstrip(),
             "pair_coeff * *"]
    if integrate:
        lines.append("fix 1 all nve/sphere")
    if frozen:
        lines.append("fix 2 frozen freeze")
    if dimension == 2 and integrate:
        lines.append("fix 3 all enforce2d")
    return lines


def pylmp_frames(scene: Scene, frame0, commands: list[str], nsteps: int, every=1):
    lmp = in_process(scene, frame0, every)
    for line in commands:
        lmp.command(line)
    return lmp.run(nsteps)


def lammps_error(tmp_path: Path, scene: Scene, commands: list[str]) -> str:
    """The ERROR message LAMMPS prints for the scene's deck ending in ``commands``."""
    result = run_scene_in_lammps(scene, commands, tmp_path / "lammps_error")
    return error_message(result.stdout + result.stderr)


def pylmp_error(scene: Scene, commands: list[str]) -> str:
    lmp = InProcess(scene, np.ones(scene.n), scene.radius)
    try:
        for line in commands:
            if line.startswith("run "):
                lmp.run(int(line.split()[1]))
            else:
                lmp.command(line)
    except LammpsError as err:
        return err.message.rstrip("\n")
    raise AssertionError("pylmp accepted: " + "; ".join(commands))
