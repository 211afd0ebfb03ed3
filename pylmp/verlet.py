"""The Verlet loop in LAMMPS's order (src/verlet.cpp, src/run.cpp).

At setup each style checks itself against the scene (``init``); the run's plan (pylmp.hooks)
keeps, per hook, only the fixes that declare it, in input order, and the work the run adds
around them (the guards of pylmp.guards, the run style's extras), so the loop does exactly the
work the scene needs.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import contact_time, domain, guards, virial_steps
from .errors import LammpsError
from .hooks import (
    END_OF_STEP,
    FINAL_INTEGRATE,
    INITIAL_INTEGRATE,
    POST_FORCE,
    POST_INTEGRATE,
    POST_RUN,
    PRE_EXCHANGE,
    PRE_FORCE,
    PRE_NEIGHBOR,
    SETUP,
    SETUP_PRE_EXCHANGE,
    SETUP_PRE_FORCE,
    SETUP_PRE_NEIGHBOR,
    Plan,
)
from .output.progress import Progress
from .restart import fixstate


@dataclass
class RunState:
    """What a run knows about itself; thermo, fixes and variables read it."""

    nsteps: int
    first: int          # first step of this run
    last: int           # last step of this run
    begin: int          # start keyword (for time-dependent fixes), default = first
    end: int            # stop keyword, default = last
    post: bool = True   # the full loop summary (run ... post yes), else the loop time only


def init(lmp) -> None:
    """lmp->init(): every style checks itself against the current scene, in LAMMPS's order
    (regions, pair, fixes, computes, neighbor, output)."""
    system = lmp.system
    output = lmp.schedule   # built now if need be: it owns the thermo computes initialized below
    for region in list(system.regions.values()):    # Domain::init
        region.init()
    if system.pair is not None:
        system.pair.init()
    domain.check_first_group(system)   # Atom::init
    fixstate.init_done(lmp)   # Modify::init: restart file fix info not taken is reported
    for fix in system.fixes:
        if not fix.dynamic_group_allow and fix.group in system.groups.dynamic:
            raise LammpsError(f"Fix {fix.style_name} does not allow use with a dynamic group")
        fix.init()
    for compute in system.computes.values():
        compute.init()
        compute.initialized = True
    # Modify::init: the first thermo may invoke any compute; Verlet::init's ev_setup
    virial_steps.addstep_compute_all(system, system.ntimestep)
    virial_steps.ev_setup(system)
    lmp.neighbor.init()
    output.init()


def setup(lmp, run: RunState, plan: Plan) -> None:
    """Verlet::setup: wrap, exchange, build neighbors, compute forces, fix setup, first output."""
    system = lmp.system
    lmp.schedule.setup_banner(run)
    # stand-in neighbor engines (tests without a pair style) have no cutoff: no sorting
    cutneighmax = getattr(lmp.neighbor, "cutneighmax", 0.0)
    domain.setup_sort(lmp, cutneighmax)
    plan.call(SETUP_PRE_EXCHANGE)
    triclinic = system.box.triclinic
    if triclinic:
        domain.to_lamda(system)
    domain.pbc(system)
    domain.reset_box(system)
    lmp.neighbor.setup_bins()
    domain.exchange(system)
    if system.atoms.sortfreq > 0:
        domain.sort_atoms(system, cutneighmax)
    if triclinic:
        domain.from_lamda(system)
    plan.call(SETUP_PRE_NEIGHBOR)
    lmp.neighbor.build()
    lmp.neighbor.ncalls = 0
    if system.vlist_atom:
        virial_steps.ev_set(system)
    force_clear(system)
    plan.call(SETUP_PRE_FORCE)
    if system.pair is not None:
        system.pair.compute(lmp.neighbor.list, setup=True)
    # Modify::setup: computes before fixes (fixes may read a temperature's dof)
    for compute in system.computes.values():
        compute.setup()
    plan.call(SETUP)
    lmp.schedule.setup(run)


def force_clear(system) -> None:
    system.atoms.f[:] = 0.0
    system.atoms.torque[:] = 0.0


def integrate(lmp, run: RunState, plan: Plan) -> None:
    """Verlet::run for run.nsteps steps."""
    box_change = domain.box_changes(lmp.system)
    stamp = lmp.schedule.timer.stamp   # charges the time since the last stamp to a loop section
    progress = Progress(lmp, run.nsteps)
    try:
        for _ in range(run.nsteps):
            step(lmp, plan, stamp, box_change)
            if progress.active:
                progress.step()
    finally:
        progress.close()


def step(lmp, plan: Plan, stamp, box_change: bool) -> None:
    """One Verlet step."""
    system = lmp.system
    neighbor = lmp.neighbor
    output = lmp.schedule
    atoms = system.atoms
    pair = system.pair
    system.ntimestep += 1
    if system.vlist_atom:
        virial_steps.ev_set(system)
    stamp()
    plan.call(INITIAL_INTEGRATE)
    plan.call(POST_INTEGRATE)
    stamp("Modify")
    if neighbor.decide():
        plan.call(PRE_EXCHANGE)
        triclinic = system.box.triclinic
        if triclinic:
            domain.to_lamda(system)
        domain.pbc(system)
        if box_change:
            domain.reset_box(system)
            neighbor.setup_bins()
        domain.exchange(system)
        if atoms.sortfreq > 0 and system.ntimestep >= atoms.nextsort:
            domain.sort_atoms(system, neighbor.cutneighmax)
        if triclinic:
            domain.from_lamda(system)
        stamp("Comm")
        plan.call(PRE_NEIGHBOR)
        neighbor.build()
        stamp("Neigh")
    force_clear(system)
    stamp()
    plan.call(PRE_FORCE)
    stamp("Modify")
    if pair is not None:
        pair.compute(neighbor.list, setup=False)
        stamp("Pair")
    plan.call(POST_FORCE)
    plan.call(FINAL_INTEGRATE)
    plan.call(END_OF_STEP)
    stamp("Modify")
    if system.ntimestep == output.next:
        output.write(system.ntimestep)
        stamp("Output")
    lmp.check_interrupt()


def run(lmp, nsteps: int, begin: int | None = None, end: int | None = None,
        pre: bool = True, post: bool = True) -> None:
    """One ``run`` command: init, setup, loop, summary. With ``pre`` false (and not the first
    run) only the output is set up; with ``post`` false the summary is the loop time only."""
    system = lmp.system
    system.require_box("Run")
    first = system.ntimestep
    last = first + nsteps
    run_state = RunState(nsteps, first, last,
                         first if begin is None else begin, last if end is None else end,
                         post=post)
    system.run_state = run_state
    try:
        full_setup = pre or system.first_run
        if full_setup:
            # Verlet::init, first in a run's init (write_data's init has no integrator)
            if not any(fix.time_integrate for fix in system.fixes):
                lmp.out.warning("No fixes with time integration, atoms won't move")
            init(lmp)
            contact_time.report(lmp)
        # the run style's extras, then the guards (which check what the step did)
        plan = Plan(system.fixes, system.run_style.extras(lmp) + guards.extras(lmp))
        if full_setup:
            setup(lmp, run_state, plan)
        else:
            lmp.schedule.setup(run_state, memflag=False)
        lmp.schedule.timer.start()
        integrate(lmp, run_state, plan)
        lmp.schedule.timer.stop()
        plan.call(POST_RUN)
        # Verlet::cleanup banks the elapsed time (Update::update_time): later times add to it
        system.atime = system.time
        system.atimestep = system.ntimestep
        lmp.schedule.finish(run_state)
    except ArithmeticError as exc:   # a numba kernel divided by zero
        raise guards.arithmetic_error(lmp, exc) from None
    finally:
        guards.flush_outputs(lmp)
        system.run_state = None
        system.first_run = False
