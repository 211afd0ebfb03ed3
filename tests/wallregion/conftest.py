"""The wall/gran/region tests reuse the setup commands' LAMMPS batch harness (tests/setup) and
the fix tests' scene (tests/fix)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
for folder in ("setup", "fix"):
    sys.path.insert(0, str(HERE.parent / folder))
