"""The motion tests reuse the fix tests' differential harness (tests/fix/fix_harness.py)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "fix"))
