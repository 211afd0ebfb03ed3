"""The wheel ships every subpackage and the grammars (an installed pylmp must find them)."""

import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_every_subpackage_is_listed_in_pyproject():
    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(config["packages"])
    on_disk = {".".join(p.parent.relative_to(REPO).parts)
               for p in (REPO / "pylmp").rglob("__init__.py")}
    assert on_disk - listed == set(), "add these to [tool.setuptools] packages"
    assert config["package-dir"]["pylmp.grammar"] == "grammar"
    assert {p.name for p in (REPO / "grammar").glob("*.lark")} >= {"script.lark",
                                                                   "expression.lark"}
