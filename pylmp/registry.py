"""Registries: command name -> handler, (kind, style) -> class.

Modules under pylmp.commands and pylmp.styles register themselves on import; ``load_all``
imports them all, so adding a command or style touches one new file. Lookups that fail say
whether LAMMPS has the name (pylmp does not model it) or nobody does (closest known names).
"""

from __future__ import annotations

import difflib
import importlib
import pkgutil
from typing import Callable

from .errors import LammpsError

COMMANDS: dict[str, Callable] = {}
STYLES: dict[str, dict[str, type]] = {}

# Accelerator suffixes LAMMPS appends to style names; one engine here, so they map to the base.
SUFFIXES = ("/omp", "/opt", "/intel", "/gpu", "/kk")


def command(*names: str):
    """Register a handler ``handler(lmp, args: list[str])`` under one or more command names."""

    def register(handler):
        for name in names:
            COMMANDS[name] = handler
        return handler

    return register


def style(kind: str, *names: str):
    """Register a style class for ``kind`` (pair, fix, compute, region, dump, ...)."""

    def register(cls):
        table = STYLES.setdefault(kind, {})
        for name in names:
            table[name] = cls
        cls.style_name = names[0]
        return cls

    return register


_loaded = False


def load_all() -> None:
    """Import every command and style module once."""
    global _loaded
    if _loaded:
        return
    _loaded = True
    for pkg_name in ("pylmp.commands", "pylmp.styles", "pylmp.restart"):
        pkg = importlib.import_module(pkg_name)
        for info in pkgutil.walk_packages(pkg.__path__, pkg_name + "."):
            importlib.import_module(info.name)


def _suggest(name: str, known) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=3, cutoff=0.6)
    return f" (did you mean: {', '.join(close)}?)" if close else ""


def lookup_command(name: str, words: list[str] | None = None) -> Callable:
    """The handler of command ``name``; ``words`` (the whole command) makes the "Unknown
    command" message show the line, as LAMMPS's does."""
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
    def register(fn):
        for name in names:
            KEYWORDS[name] = fn
        return fn

    return register
