"""Many bad decks checked against LAMMPS at once: LAMMPS runs them all in one batch process
(tests/setup/lammps_batch.py, a fresh instance per deck), pylmp in this process; both give the
first line of the ERROR message, without its source location."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from shared_harness import run_deck

BATCH = Path(__file__).parent / "setup" / "lammps_batch.py"


def _message(text: str) -> str:
    text = text.strip().replace("ERROR on proc 0: ", "").replace("ERROR: ", "")
    return re.sub(r" \([^()]*:\d+\)$", "", text)


def lammps_errors(decks: list[str], root: Path) -> list[str | None]:
    """The ERROR message LAMMPS gives for each deck (None if it ran through)."""
    entries = []
    for k, deck in enumerate(decks):
        workdir = root / f"deck{k}"
        workdir.mkdir(parents=True, exist_ok=True)
        entries.append([str(k), str(workdir), deck])
    manifest = root / "manifest.json"
    manifest.write_text(json.dumps(entries))
    subprocess.run([sys.executable, str(BATCH), str(manifest)], capture_output=True,
                   env=dict(os.environ, OMP_NUM_THREADS="1"), check=False)
    out = []
    for _, workdir, _ in entries:
        error = Path(workdir) / "error.txt"
        out.append(_message(error.read_text()) if error.exists() else None)
    return out


def pylmp_error(deck: str, workdir: Path) -> str | None:
    """The message pylmp raises for the deck, run in this process from ``workdir``."""
    run = run_deck(deck, workdir)
    run.lmp.release()
    return None if run.error is None else run.error.splitlines()[0]


def messages_fixture(head: str, tails: list[str], end: str = "\n"):
    """A module-scoped pytest fixture: each tail -> the message LAMMPS gives for the deck
    ``head + tail + end`` (all decks in one batch)."""
    @pytest.fixture(scope="module")
    def messages(tmp_path_factory):
        decks = [head + tail + end for tail in tails]
        return dict(zip(tails, lammps_errors(decks, tmp_path_factory.mktemp("lammps"))))
    return messages


def errors_as_lammps(head: str, tails: list[str], end: str = "\n"):
    """(fixture, test) for a module to bind as ``lammps_messages`` and ``test_..._errors``:
    the test checks that pylmp gives LAMMPS's message for each deck ``head + tail + end``."""
    @pytest.mark.lammps
    @pytest.mark.parametrize("tail", tails)
    def test(tail, lammps_messages, tmp_path):
        assert lammps_messages[tail] is not None
        assert pylmp_error(head + tail + end, tmp_path) == lammps_messages[tail]
    return messages_fixture(head, tails, end), test
