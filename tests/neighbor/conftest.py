"""The neighbor tests share the pair tests' harness (scenes, both engines)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "pair"))
