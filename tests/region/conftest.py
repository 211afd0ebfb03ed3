"""The region tests reuse the setup commands' LAMMPS batch harness (tests/setup)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "setup"))
