"""Registries: command name -> handler, (kind, style) -> class.

Modules under pylmp.commands, pylmp.styles and pylmp.restart register themselves on import,
so adding a command or style touches one new file. They are imported on first use by name: a
text index of their ``@command(...)`` and ``@style(...)`` decorators (a regular expression
over the source files, built once per process in a few milliseconds, so a file added later
is found with no list to edit) says which module registers a name, and a deck imports only
the modules of the commands and styles it uses. ``load_all`` imports every module (``pylmp
-h``, and before any "unknown name" message, so a registration the index cannot read is
still found). Lookups that fail say whether LAMMPS has the name (pylmp does not model it) or
nobody does (closest known names).
"""

from __future__ import annotations

import difflib
import importlib
import re
from pathlib import Path
from typing import Callable

from .errors import LammpsError

COMMANDS: dict[str, Callable] = {}
STYLES: dict[str, dict[str, type]] = {}

# Accelerator suffixes LAMMPS appends to style names; one engine here, so they map to the base.
SUFFIXES = ("/omp", "/opt", "/intel", "/gpu", "/kk")


def _under(table: dict, names: tuple[str, ...]):
    """A decorator entering what it decorates in ``table`` under each of ``names``."""

    def register(entry):
        for name in names:
            table[name] = entry
        return entry

    return register


def command(*names: str):
    """Register a handler ``handler(lmp, args: list[str])`` under one or more command names."""
    return _under(COMMANDS, names)


def style(kind: str, *names: str):
    """Register a style class for ``kind`` (pair, fix, compute, region, dump, ...)."""

    def register(cls):
        table = STYLES.setdefault(kind, {})
        for name in names:
            table[name] = cls
        cls.style_name = names[0]
        return cls

    return register


_PACKAGES = ("commands", "styles", "restart")
_ROOT = Path(__file__).resolve().parent
# a registering decorator, @command("a", "b") or @style("fix", "x"), and its arguments
_DECORATOR = re.compile(r"@(command|style)\(([^)]*)\)")
_STRING = re.compile(r"\s*(?:\"([^\"\\]*)\"|'([^'\\]*)')\s*$")
_CONSTANT = r"^{}\s*=\s*(?:\"([^\"\\\n]*)\"|'([^'\\\n]*)')\s*$"

_loaded = False
_index: dict[tuple[str, str], list[str]] | None = None


def _module_names() -> list[tuple[str, Path]]:
    """(module name, source file) of every module of the registering packages, in the
    order pkgutil.walk_packages imports them (sorted, a package before its modules)."""
    found = []

    def walk(directory: Path, prefix: str) -> None:
        for path in sorted(directory.iterdir()):
            if path.is_dir() and (path / "__init__.py").is_file():
                found.append((prefix + path.name, path / "__init__.py"))
                walk(path, prefix + path.name + ".")
            elif path.suffix == ".py" and path.name != "__init__.py":
                found.append((prefix + path.stem, path))

    for package in _PACKAGES:
        walk(_ROOT / package, f"pylmp.{package}.")
    return found


def _literal(text: str, source: str) -> str | None:
    """A decorator argument's value: a string literal, or a module-level constant assigned
    one (NAME = "..."); None if it is anything else."""
    string = _STRING.match(text)
    if string is None and text.strip().isidentifier():
        string = re.search(_CONSTANT.format(re.escape(text.strip())), source, re.MULTILINE)
    return None if string is None else string.group(1) if string.group(1) is not None \
        else string.group(2)


def _build_index() -> dict[tuple[str, str], list[str]]:
    """("command", name) or (kind, name) -> the modules whose decorators register it. A
    decorator whose names are not literal is left out: its names are found by load_all."""
    index: dict[tuple[str, str], list[str]] = {}
    for module, path in _module_names():
        source = path.read_text(encoding="utf-8")
        if "@command(" not in source and "@style(" not in source:
            continue
        for which, arguments in _DECORATOR.findall(source):
            values = [_literal(a, source) for a in arguments.split(",") if a.strip()]
            if not values or None in values:
                continue
            keys = ([("command", v) for v in values] if which == "command"
                    else [(values[0], v) for v in values[1:]])
            for key in keys:
                index.setdefault(key, []).append(module)
    return index


def _indexed() -> dict[tuple[str, str], list[str]]:
    global _index
    if _index is None:
        _index = _build_index()
    return _index


def _import_for(key: tuple[str, str]) -> None:
    """Import the modules the index names for ``key`` (none: nothing happens)."""
    for module in _indexed().get(key, ()):
        importlib.import_module(module)


def load_all() -> None:
    """Import every command and style module once."""
    global _loaded
    if _loaded:
        return
    _loaded = True
    for module, _ in _module_names():
        importlib.import_module(module)


def style_names(kind: str) -> set[str]:
    """The names of ``kind`` pylmp has, from the index and the registry (no import)."""
    return {name for k, name in _indexed() if k == kind} | set(STYLES.get(kind, {}))


def find_style(kind: str, name: str) -> type | None:
    """The class registered as ``kind`` ``name`` (its module imported on first use), or None."""
    table = STYLES.get(kind, {})
    if name not in table:
        _import_for((kind, name))
        table = STYLES.get(kind, {})
        if name not in table:
            load_all()
            table = STYLES.get(kind, {})
    return table.get(name)


def _suggest(name: str, known) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=3, cutoff=0.6)
    return f" (did you mean: {', '.join(close)}?)" if close else ""


def lookup_command(name: str, words: list[str] | None = None) -> Callable:
    """The handler of command ``name``; ``words`` (the whole command) makes the "Unknown
    command" message show the line, as LAMMPS's does."""
    handler = COMMANDS.get(name)
    if handler is None:
        _import_for(("command", name))
        handler = COMMANDS.get(name)
    if handler is not None:
        return handler
    load_all()
    handler = COMMANDS.get(name)
    if handler is not None:
        return handler
    from .lammps_names import LAMMPS_COMMANDS

    if name in LAMMPS_COMMANDS:
        raise LammpsError(f"Command {name} exists in LAMMPS but is not modelled by pylmp")
    shown = " ".join(words) if words else name
    raise LammpsError(f"Unknown command: {shown}{_suggest(name, COMMANDS)}")


def strip_suffix(name: str) -> str:
    for suffix in SUFFIXES:
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def lookup_style(kind: str, name: str) -> type:
    for candidate in (name, strip_suffix(name)):
        if candidate not in STYLES.get(kind, {}):
            _import_for((kind, candidate))
        cls = STYLES.get(kind, {}).get(candidate)
        if cls is not None:
            return cls
    load_all()
    table = STYLES.get(kind, {})
    cls = table.get(name) or table.get(strip_suffix(name))
    if cls is not None:
        return cls
    from .lammps_names import LAMMPS_STYLES

    if name in LAMMPS_STYLES.get(kind, ()) or strip_suffix(name) in LAMMPS_STYLES.get(kind, ()):
        raise LammpsError(
            f"{kind.capitalize()} style {name} exists in LAMMPS but is not modelled by pylmp")
    raise LammpsError(f"Unrecognized {kind} style '{name}'{_suggest(name, table)}")


# Thermo keywords (step, atoms, ke, vol, ...): name -> fn(lmp) -> float. Thermo output and
# equal-style formulas read the same table, so a keyword means the same in both.
KEYWORDS: dict[str, Callable] = {}


def keyword(*names: str):
    """Register a thermo keyword ``fn(lmp) -> float`` under one or more names."""
    return _under(KEYWORDS, names)
