"""The hooks of a run, named and ordered as LAMMPS calls them (src/verlet.cpp Verlet::setup and
Verlet::run, src/modify.cpp), and the plan that calls them.

A fix declares the step hooks it joins, as LAMMPS's ``Fix::setmask`` does, with a class
attribute: ``hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)``; the plan keeps, per hook, only the
fixes that declare it, in input order. The setup hooks follow Modify: ``setup_pre_exchange``,
``setup_pre_neighbor`` and ``setup_pre_force`` go to the fixes that declare ``pre_exchange``,
``pre_neighbor`` and ``pre_force``; ``setup`` and ``post_run`` to every fix.

Work the run adds of its own (the run-time guards of pylmp.guards, a run style's stepper) is a
``RunExtra``: it declares the hooks it joins just before the fixes (``before``) and just after
them (``after``), implemented as methods ``before_<hook>`` and ``after_<hook>``; extras run in
the order the run lists them. ``mismatches`` says what a class gets wrong about its
declaration (tests/test_hooks.py checks every registered style with it).
"""

from __future__ import annotations

from collections.abc import Callable

from .styles.base import Fix

# Verlet::run, in its order
INITIAL_INTEGRATE = "initial_integrate"
POST_INTEGRATE = "post_integrate"
PRE_EXCHANGE = "pre_exchange"
PRE_NEIGHBOR = "pre_neighbor"
PRE_FORCE = "pre_force"
POST_FORCE = "post_force"
FINAL_INTEGRATE = "final_integrate"
END_OF_STEP = "end_of_step"
STEP_HOOKS = (INITIAL_INTEGRATE, POST_INTEGRATE, PRE_EXCHANGE, PRE_NEIGHBOR, PRE_FORCE,
              POST_FORCE, FINAL_INTEGRATE, END_OF_STEP)

# Verlet::setup, in its order, and the end of Run::command
SETUP_PRE_EXCHANGE = "setup_pre_exchange"
SETUP_PRE_NEIGHBOR = "setup_pre_neighbor"
SETUP_PRE_FORCE = "setup_pre_force"
SETUP = "setup"
POST_RUN = "post_run"
RUN_HOOKS = (SETUP_PRE_EXCHANGE, SETUP_PRE_NEIGHBOR, SETUP_PRE_FORCE, SETUP, POST_RUN)

HOOKS = STEP_HOOKS + RUN_HOOKS

# The step hook a fix declares to get each setup hook (Modify's lists); None: every fix.
DECLARED_BY = {SETUP_PRE_EXCHANGE: PRE_EXCHANGE, SETUP_PRE_NEIGHBOR: PRE_NEIGHBOR,
               SETUP_PRE_FORCE: PRE_FORCE, SETUP: None, POST_RUN: None}


def fix_calls(fixes, hook: str) -> list[Callable[[], None]]:
    """The bound ``hook`` methods of the fixes called at it, in input order. At a step hook
    a fix may offer one call for itself and the fix after it (``fused_with(hook,
    following)``: a callable doing the two hooks' work in one pass, or None)."""
    declared = DECLARED_BY.get(hook, hook)
    chosen = [fix for fix in fixes if declared is None or declared in fix.hooks]
    calls = []
    k = 0
    while k < len(chosen):
        fix = chosen[k]
        fuse = getattr(type(fix), "fused_with", None) if hook in STEP_HOOKS else None
        fused = (fuse(fix, hook, chosen[k + 1]) if fuse is not None and k + 1 < len(chosen)
                 else None)
        calls.append(getattr(fix, hook) if fused is None else fused)
        k += 1 if fused is None else 2
    return calls


class RunExtra:
    """Work a run adds around the fixes' hooks: ``before_<hook>`` runs ahead of the fixes of
    each hook in ``before``, ``after_<hook>`` after the fixes of each hook in ``after``."""

    before: tuple[str, ...] = ()
    after: tuple[str, ...] = ()


class Plan:
    """What the loop calls at each hook of one run: the extras declared before it, the fixes
    that declare it (input order), the extras declared after it."""

    def __init__(self, fixes, extras=()):
        self.calls = {
            hook: ([getattr(extra, "before_" + hook) for extra in extras if hook in extra.before]
                   + fix_calls(fixes, hook)
                   + [getattr(extra, "after_" + hook) for extra in extras if hook in extra.after])
            for hook in HOOKS}

    def call(self, hook: str) -> None:
        for method in self.calls[hook]:
            method()


def mismatches(cls) -> list[str]:
    """What a Fix or RunExtra class gets wrong about its hooks: a hook method it overrides but
    does not declare (the plan would never call it), a hook it declares but does not
    implement, a declared name that is no hook. Empty when the declaration is right."""
    return _extra_mismatches(cls) if issubclass(cls, RunExtra) else _fix_mismatches(cls)


def _fix_mismatches(cls) -> list[str]:
    def overridden(name: str) -> bool:
        return getattr(cls, name) is not getattr(Fix, name)

    declared = set(cls.hooks)
    problems = [f"{name}: not a step hook" for name in declared - set(STEP_HOOKS)]
    for hook in STEP_HOOKS:
        if overridden(hook) and hook not in declared:
            problems.append(f"{hook} is overridden but not declared in hooks")
        elif hook in declared and not overridden(hook):
            problems.append(f"{hook} is declared in hooks but not implemented")
    for hook, step in DECLARED_BY.items():
        if step is not None and step not in declared and overridden(hook):
            problems.append(f"{hook} is overridden but {step} is not declared in hooks")
    return problems


def _extra_mismatches(cls) -> list[str]:
    problems = []
    for where in ("before", "after"):
        declared = set(getattr(cls, where))
        problems += [f"{where} {name}: not a hook" for name in declared - set(HOOKS)]
        for hook in HOOKS:
            method = f"{where}_{hook}"
            implemented = hasattr(cls, method)
            if implemented and hook not in declared:
                problems.append(f"{method} is not declared in {where}")
            elif hook in declared and not implemented:
                problems.append(f"{where} {hook} is declared, {method} is missing")
    return problems
