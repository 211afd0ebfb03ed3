"""The wheel ships every module and the grammars (an installed pylmp must find them).

setuptools' build_py collects the files a wheel is made of; the test runs it on the checkout
and compares with what the source tree holds, so a subpackage the packaging configuration does
not find (or a grammar file it drops) fails here rather than in a user's installation."""

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def source_files() -> set[str]:
    """Every module under pylmp/ and every file of grammar/, by its path in the wheel."""
    modules = {p.relative_to(REPO).as_posix() for p in (REPO / "pylmp").rglob("*.py")
               if "__pycache__" not in p.parts}
    grammar = {"pylmp/grammar/" + p.name for p in (REPO / "grammar").iterdir()
               if p.suffix in (".py", ".lark")}
    return modules | grammar


def source_packages() -> set[str]:
    """Every package of the source tree (a directory with an __init__.py) and pylmp.grammar."""
    return {".".join(p.parent.relative_to(REPO).parts)
            for p in (REPO / "pylmp").rglob("__init__.py")} | {"pylmp.grammar"}


BUILD_PY = """import json, sys
from setuptools import setup
build_lib = sys.argv[1]
sys.argv = ["setup.py", "-q", "build_py", "--build-lib", build_lib]
print(json.dumps(setup().packages))
"""


def test_wheel_holds_every_module_and_grammar(tmp_path):
    build = subprocess.run([sys.executable, "-c", BUILD_PY, str(tmp_path)], cwd=REPO,
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr[-3000:]
    # a subpackage setuptools does not know of would at best ship as data, with a warning
    packages = set(json.loads(build.stdout.splitlines()[-1]))
    assert source_packages() - packages == set(), "not packaged: check [tool.setuptools]"
    built = {p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.is_file()}
    expected = source_files()
    assert {"pylmp/grammar/script.lark", "pylmp/grammar/expression.lark"} <= expected
    assert expected - built == set(), "missing from the wheel: check [tool.setuptools]"
