"""The layers of pylmp, read from the sources (ast, nothing imported): styles, the engine and the
core modules under them never import the command layer (pylmp.commands), and the formatting
module sits below everything but the error type."""

from __future__ import annotations

import ast
from pathlib import Path

import pylmp

PACKAGE = Path(pylmp.__file__).parent

# modules the commands build on; they must not reach back up into pylmp.commands
BELOW_COMMANDS = ["styles", "engine", "lattice.py", "neighbor.py", "domain.py", "system.py",
                  "comm.py", "fix_energy.py", "formatting.py"]


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imported_modules(path: Path) -> set[str]:
    """Every module a source file imports, anywhere in it, as absolute dotted names (an
    ``from X import name`` counts X and X.name, since name may be a submodule)."""
    here = _module_name(path)
    package = here if path.name == "__init__.py" else here.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.add(target)
            found.update(f"{target}.{alias.name}" for alias in node.names)
    return found


def _sources(entries: list[str]) -> list[Path]:
    files = []
    for entry in entries:
        path = PACKAGE / entry
        files.extend(sorted(path.rglob("*.py")) if path.is_dir() else [path])
    return files


def test_the_resolver_sees_relative_and_absolute_imports():
    # checked on a real module known to import pylmp.commands, so the walk below can fail
    names = imported_modules(PACKAGE / "output" / "schedule.py")
    assert "pylmp.commands.compute" in names and "pylmp.errors" in names


def test_styles_engine_and_core_do_not_import_the_command_layer():
    files = _sources(BELOW_COMMANDS)
    assert len(files) > 40
    offenders = {}
    for path in files:
        bad = sorted(name for name in imported_modules(path)
                     if name == "pylmp.commands" or name.startswith("pylmp.commands."))
        if bad:
            offenders[str(path.relative_to(PACKAGE))] = bad
    assert offenders == {}


def test_formatting_depends_on_nothing_of_pylmp_but_the_error_type():
    names = imported_modules(PACKAGE / "formatting.py")
    ours = {n for n in names if n.startswith("pylmp")}
    assert ours <= {"pylmp.errors", "pylmp.errors.LammpsError"}
