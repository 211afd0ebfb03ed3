"""The collision scenes and their closed forms live with the tradeoff benchmark."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks" / "tradeoff"))
