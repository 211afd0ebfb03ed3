"""LAMMPS's own example decks (shared/decks/lammps-examples beside the repository) rerun in
pylmp as in LAMMPS. The examples are not part of the repository: where the folder is absent
the tests skip, saying so."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import pytest

from pylmp.compare.testing import assert_agrees

pytestmark = pytest.mark.lammps

EXAMPLES = Path(__file__).resolve().parents[3] / "shared" / "decks" / "lammps-examples"


def example(tmp_path: Path, folder: str, deck: str) -> tuple[Path, list[Path]]:
    """The example deck and its files, copied (and gunzipped) into tmp_path."""
    source = EXAMPLES / folder
    if not source.is_dir():
        pytest.skip(f"LAMMPS's examples are not beside the repository ({EXAMPLES})")
    tmp_path.mkdir(parents=True, exist_ok=True)
    files = []
    for path in source.iterdir():
        if path.name.startswith("log."):
            continue
        if path.suffix == ".gz":
            target = tmp_path / path.stem
            with gzip.open(path, "rb") as src, open(target, "wb") as dst:
                shutil.copyfileobj(src, dst)
        else:
            target = tmp_path / path.name
            shutil.copy(path, target)
        files.append(target)
    return tmp_path / deck, [f for f in files if f.name != deck]


def test_chute_scaled_replicated(tmp_path):
    """bench/in.chute.scaled: 32000 grains read, replicated 2 x 1, 100 steps of chute flow;
    every printed thermo digit agrees."""
    deck, files = example(tmp_path / "in", "bench_chute_scaled", "in.chute.scaled")
    assert_agrees(deck, tmp_path / "run", variables={"x": 2, "y": 1}, files=files, rtol=0.0)
