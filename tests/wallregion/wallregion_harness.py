"""Grains in a region wall, run by LAMMPS (one batch process for every deck) and by pylmp
in-process; per-atom dumps at full precision compared frame by frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from fix_harness import Scene
from setup_harness import lammps_runs
from shared_harness import run_deck

from pylmp.compare.diff import read_dump

DUMP_COLUMNS = "id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz"


def grains_inside(inside, n: int, seed: int, lo=(-5, -5, 0), hi=(5, 5, 10), dt=0.002,
                  speed=3.0) -> Scene:
    """n grains (diameter 0.7-1.0) at random points where ``inside(point, radius)`` holds,
    none overlapping another, moving fast in random directions and spinning."""
    rng = np.random.default_rng(seed)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    points, diameters = [], []
    while len(points) < n:
        d = rng.uniform(0.7, 1.0)
        p = rng.uniform(lo + d / 2, hi - d / 2)
        if not inside(p, d / 2):
            continue
        if all(np.linalg.norm(p - q) > (d + e) / 2 + 0.02 for q, e in zip(points, diameters)):
            points.append(p)
            diameters.append(d)
    v = rng.uniform(-speed, speed, (n, 3))
    omega = rng.uniform(-5.0, 5.0, (n, 3))
    return Scene(np.array(points), v, omega, np.array(diameters), rng.uniform(1.0, 2.5, n),
                 lo=lo, hi=hi, dt=dt)


def deck_text(scene: Scene, body: str) -> str:
    return "\n".join(scene.head()) + "\n" + body


def run_pair(decks: dict[str, tuple[Scene, str]], root: Path):
    """Per name: (LAMMPS result, pylmp DeckRun) of the deck ``scene.head() + body``; the
    body's ``{dir}`` is the run's directory."""
    texts = {}
    for name, (scene, body) in decks.items():
        texts[name] = (scene.data_file(), deck_text(scene, body))
    entries = {}
    for name, (data, text) in texts.items():
        folder = root / "lammps" / name
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "scene.data").write_text(data)
        entries[name] = text
    lammps = lammps_runs(entries, root)
    ours = {}
    for name, (data, text) in texts.items():
        folder = root / "pylmp" / name
        ours[name] = run_deck(text.replace("{dir}", str(folder)), folder,
                              files={"scene.data": data})
    return lammps, ours


def dump_error(ref_dump: Path, our_dump: Path) -> tuple[float, int]:
    """Worst |ours - LAMMPS| / (the column's largest |LAMMPS| value, 1 if all zero) over every
    frame, atom and column, with the frame count."""
    ref, ours = read_dump(ref_dump), read_dump(our_dump)
    assert [f.step for f in ref] == [f.step for f in ours]
    a = np.stack([f.data for f in ref])
    b = np.stack([f.data for f in ours])
    scale = np.abs(a).max(axis=(0, 1))
    scale[scale == 0.0] = 1.0
    return float((np.abs(b - a) / scale).max()), len(ref)
