"""The motion tests reuse the fix tests' in-process harness (tests/fix/fix_harness.py) and the
setup tests' batch runner of LAMMPS decks (tests/setup/setup_harness.py)."""

import sys
from pathlib import Path

for area in ("fix", "setup"):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / area))
