"""The analysis tests run their decks through the setup harness (tests/setup/setup_harness.py):
LAMMPS decks in one batch process, pylmp in-process."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "setup"))
