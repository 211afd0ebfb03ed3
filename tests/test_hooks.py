"""The run's hooks (pylmp.hooks): every registered style declares the hooks it implements, the
plan calls each hook's fixes in input order and only those that declare it, the loop calls the
hooks in LAMMPS's order (src/verlet.cpp), and run_style is a registry kind. No LAMMPS needed."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

from pylmp import accurate, guards
from pylmp.api import lammps
from pylmp.errors import LammpsError
from pylmp.hooks import (
    END_OF_STEP,
    FINAL_INTEGRATE,
    HOOKS,
    INITIAL_INTEGRATE,
    POST_FORCE,
    POST_RUN,
    PRE_EXCHANGE,
    RUN_HOOKS,
    SETUP,
    SETUP_PRE_EXCHANGE,
    SETUP_PRE_FORCE,
    SETUP_PRE_NEIGHBOR,
    STEP_HOOKS,
    Plan,
    RunExtra,
    mismatches,
)
from pylmp.registry import STYLES, load_all
from pylmp.styles.base import Fix, Pair, RunStyle
from pylmp.styles.run_style.accurate import Accurate
from pylmp.styles.run_style.verlet import Verlet

load_all()

BOX = ("atom_style sphere\nregion b block 0 10 0 10 0 10\ncreate_box 1 b\n"
       "create_atoms 1 single 5 5 5\nset atom 1 diameter 1 density 1\n")


@pytest.mark.parametrize("name", sorted(STYLES["fix"]))
def test_every_fix_declares_exactly_the_hooks_it_implements(name):
    assert mismatches(STYLES["fix"][name]) == []


@pytest.mark.parametrize("cls", [guards.RunGuard, accurate.AccurateStepper])
def test_run_extras_declare_exactly_the_hooks_they_implement(cls):
    assert mismatches(cls) == []


def test_lammps_order():
    assert STEP_HOOKS == ("initial_integrate", "post_integrate", "pre_exchange", "pre_neighbor",
                          "pre_force", "post_force", "final_integrate", "end_of_step")
    assert RUN_HOOKS == ("setup_pre_exchange", "setup_pre_neighbor", "setup_pre_force", "setup",
                         "post_run")


def test_mismatches_are_caught():
    class Undeclared(Fix):
        hooks = (POST_FORCE,)

        def post_force(self): ...
        def end_of_step(self): ...

    class Unimplemented(Fix):
        hooks = (INITIAL_INTEGRATE, FINAL_INTEGRATE)

        def initial_integrate(self): ...

    class NotAHook(Fix):
        hooks = ("pre_reverse",)

    class SetupWithoutStep(Fix):
        def setup_pre_exchange(self): ...

    class ExtraUndeclared(RunExtra):
        after = (END_OF_STEP,)

        def after_end_of_step(self): ...
        def before_pre_force(self): ...

    class ExtraMissing(RunExtra):
        before = (INITIAL_INTEGRATE,)

    assert mismatches(Undeclared) == ["end_of_step is overridden but not declared in hooks"]
    assert mismatches(Unimplemented) == ["final_integrate is declared in hooks but not "
                                         "implemented"]
    assert mismatches(NotAHook) == ["pre_reverse: not a step hook"]
    assert mismatches(SetupWithoutStep) == ["setup_pre_exchange is overridden but pre_exchange "
                                            "is not declared in hooks"]
    assert mismatches(ExtraUndeclared) == ["before_pre_force is not declared in before"]
    assert mismatches(ExtraMissing) == ["before initial_integrate is declared, "
                                        "before_initial_integrate is missing"]


class Calls:
    """A stand-in fix or extra that records its calls."""

    def __init__(self, log, name, hooks=(), before=(), after=()):
        self.log, self.name = log, name
        self.hooks, self.before, self.after = hooks, before, after

    def __getattr__(self, method):
        return lambda: self.log.append((self.name, method))


def test_plan_calls_only_the_declaring_fixes_in_input_order():
    log = []
    fixes = [Calls(log, "a", (POST_FORCE,)), Calls(log, "b", (INITIAL_INTEGRATE, PRE_EXCHANGE)),
             Calls(log, "c", (POST_FORCE, INITIAL_INTEGRATE))]
    extras = [Calls(log, "x", before=(POST_FORCE,), after=(POST_FORCE, SETUP)),
              Calls(log, "y", before=(POST_FORCE,))]
    plan = Plan(fixes, extras)
    for hook in HOOKS:
        plan.call(hook)
    assert log == [
        ("b", "initial_integrate"), ("c", "initial_integrate"),
        ("b", "pre_exchange"),
        ("x", "before_post_force"), ("y", "before_post_force"), ("a", "post_force"),
        ("c", "post_force"), ("x", "after_post_force"),
        ("b", "setup_pre_exchange"),   # Modify: only the fixes with pre_exchange
        ("a", "setup"), ("b", "setup"), ("c", "setup"), ("x", "after_setup"),
        ("a", "post_run"), ("b", "post_run"), ("c", "post_run"),
    ]


def recorder_classes(log):
    """A fix declaring every step hook and an extra joining every hook before and after."""
    def record(who, method):
        return lambda self: log.append((who, method))

    fix_methods = {hook: record("fix", hook) for hook in HOOKS}
    recording_fix = type("RecordingFix", (Fix,), dict(fix_methods, hooks=STEP_HOOKS))
    extra_methods = {f"{where}_{hook}": record("extra", f"{where}_{hook}")
                     for where in ("before", "after") for hook in HOOKS}
    recording_extra = type("RecordingExtra", (RunExtra,),
                           dict(extra_methods, before=HOOKS, after=HOOKS))
    return recording_fix, recording_extra


def test_the_loop_calls_the_hooks_in_lammps_order():
    log = []
    recording_fix, recording_extra = recorder_classes(log)
    assert mismatches(recording_fix) == [] and mismatches(recording_extra) == []

    class RecordingStyle(RunStyle):
        def extras(self, lmp):
            return [recording_extra()]

    instance = lammps(cmdargs=["-log", "none", "-screen", "none"])
    instance.commands_string(BOX + "neigh_modify every 1 delay 0 check no\n")
    system = instance.lmp.system
    system.fixes.append(recording_fix(instance.lmp, "rec", "all", []))
    system.run_style = RecordingStyle()
    instance.command("run 2")
    instance.close()

    def around(hook):
        return [("extra", f"before_{hook}"), ("fix", hook), ("extra", f"after_{hook}")]

    setup = [call for hook in (SETUP_PRE_EXCHANGE, SETUP_PRE_NEIGHBOR, SETUP_PRE_FORCE, SETUP)
             for call in around(hook)]
    step = [call for hook in STEP_HOOKS for call in around(hook)]
    assert log == setup + step + step + around(POST_RUN)


def test_run_style_is_a_registry_kind_and_always_set():
    assert STYLES["run_style"] == {"verlet": Verlet, "pylmp/accurate": Accurate}
    instance = lammps(cmdargs=["-log", "none", "-screen", "none"])
    assert isinstance(instance.lmp.system.run_style, Verlet)
    instance.commands_string(BOX + "run_style pylmp/accurate reintegrate events corrections 2\n")
    style = instance.lmp.system.run_style
    assert (type(style), style.corrections, style.reintegrate) == (Accurate, 2, "events")
    assert [type(e) for e in style.extras(instance.lmp)] == [accurate.AccurateStepper]
    assert Verlet().extras(instance.lmp) == []
    instance.command("clear")
    assert isinstance(instance.lmp.system.run_style, Verlet)
    instance.close()


@pytest.mark.parametrize("name, message", [
    ("verlet/omp", "Unknown integrate style verlet/omp"),   # no suffix: LAMMPS has none
    ("respa/omp", "Run style respa/omp exists in LAMMPS but is not modelled by pylmp"),
    ("verlet/split", "Run style verlet/split exists in LAMMPS but is not modelled by pylmp"),
])
def test_run_style_lookup_messages(name, message):
    instance = lammps(cmdargs=["-log", "none", "-screen", "none"])
    with pytest.raises(LammpsError) as caught:
        instance.commands_string(BOX + f"run_style {name}\n")
    instance.close()
    assert f"ERROR: {message} (string:6)" in caught.value.format()


@pytest.mark.parametrize("name", sorted(STYLES["pair"]))
def test_pair_compute_takes_the_call_the_loop_makes(name):
    for cls in (Pair, STYLES["pair"][name]):
        inspect.signature(cls.compute).bind(None, object(), setup=True)


WALL_DECK = ("atom_style sphere\nboundary p p fm\nregion b block 0 10 0 10 0 10\n"
             "create_box 1 b\ncreate_atoms 1 single 5 5 0.4\n"
             "set atom 1 diameter 1 density 1\n")


@pytest.mark.parametrize("fixes, fused", [
    (["fix g all gravity 1.0 chute 26.0",
      "fix w all wall/gran hooke 2000 NULL 50 NULL 0.5 0 zplane 0.0 NULL"], True),
    (["fix w all wall/gran hooke 2000 NULL 50 NULL 0.5 0 zplane 0.0 NULL",
      "fix g all gravity 1.0 chute 26.0"], False),   # the wall's forces first: no sweep
    (["fix g all gravity 1.0 chute 26.0",
      "fix w all wall/gran hooke 2000 NULL 50 NULL 0.5 0 zplane 0.0 NULL contacts"], False),
    (["variable m equal 1.0", "fix g all gravity v_m chute 26.0",
      "fix w all wall/gran hooke 2000 NULL 50 NULL 0.5 0 zplane 0.0 NULL"], False),
])
def test_gravity_joins_the_sweep_of_the_plane_wall_after_it(fixes, fused):
    """fix gravity then fix wall/gran on a plane share one pass over the atoms (one call at
    post_force); in the other order, with the contacts array or a variable gravity the plan
    calls each fix (the bits of either are checked against LAMMPS in tests/fix and
    tests/inputs)."""
    instance = lammps(cmdargs=["-log", "none", "-screen", "none"])
    instance.commands_string(WALL_DECK + "\n".join(fixes) + "\n")
    system = instance.lmp.system
    plan = Plan(system.fixes)
    calls = plan.calls[POST_FORCE]
    assert len(calls) == (1 if fused else 2)
    gravity = next(fix for fix in system.fixes if fix.style_name == "gravity")
    wall = next(fix for fix in system.fixes if fix.style_name == "wall/gran")
    for fix in system.fixes:
        fix.init()
    system.atoms.v[:] = [[0.3, -0.2, -0.5]]   # damping and friction at work
    start = system.atoms.f.copy()
    gravity.post_force()
    wall.post_force()
    expected = system.atoms.f.copy()
    system.atoms.f[:] = start
    for call in calls:
        call()
    assert np.array_equal(system.atoms.f, expected) and np.any(expected != 0.0)
    instance.close()
