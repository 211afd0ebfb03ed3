"""On which steps the per-atom virial is tallied: LAMMPS's invocation schedule of the computes
that need it (src/integrate.cpp ev_setup/ev_set, src/modify.cpp clearstep_compute,
addstep_compute, addstep_compute_all, src/compute.cpp addstep/matchstep).

A compute with ``timeflag`` keeps the steps it will be needed on (``StepList``). Run init adds
the current step to every such compute (the first thermo may use any of them); each output
(thermo, dumps, fix ave/time, fix print) clears the computes' invoked flags before it
evaluates (a compute computes once per output, as LAMMPS's callers check the flag) and adds
its next step to the computes it invoked. Before the forces of a step, the step is the
per-atom-virial step (``system.vflag_atom``) if any compute with ``pressatomflag`` holds it;
only then does the pair kernel tally per-atom virials.

LAMMPS's clearstep_compute clears every compute's flag, so an output re-invokes a chain such as
reduce -> stress/atom that an earlier output of the step already ran; pylmp's other computes
keep their value for the step instead. So a compute counts as invoked by an output if it was
invoked on this step at all: it may be tallied on a step more than LAMMPS tallies it (the
values are the same), never on one less."""

from __future__ import annotations


class StepList:
    """Compute::addstep / matchstep: the steps a compute will be invoked on, latest first;
    ``invoked_flag``: computed since the last clearstep_compute."""

    timeflag = True
    pressatomflag = False

    def __init__(self):
        self.tlist: list[int] = []
        self.invoked_flag = False

    def addstep(self, step: int) -> None:
        tlist = self.tlist
        i = len(tlist) - 1
        while i >= 0:
            if step == tlist[i]:
                return
            if step < tlist[i]:
                break
            i -= 1
        tlist.insert(i + 1, step)

    def matchstep(self, step: int) -> bool:
        """Whether ``step`` is listed; steps already past are dropped."""
        tlist = self.tlist
        while tlist:
            last = tlist[-1]
            if step < last:
                return False
            if step == last:
                return True
            tlist.pop()
        return False


def _timeflag_computes(system):
    return [c for c in system.computes.values() if getattr(c, "timeflag", False)]


def clearstep_compute(system) -> None:
    for compute in _timeflag_computes(system):
        compute.invoked_flag = False


def addstep_compute(system, step: int) -> None:
    """The next step of an output, to the computes invoked on this step."""
    now = system.ntimestep
    for compute in _timeflag_computes(system):
        if compute.invoked_peratom == now:
            compute.addstep(step)


def addstep_compute_all(system, step: int) -> None:
    for compute in _timeflag_computes(system):
        compute.addstep(step)


def ev_setup(system) -> None:
    """Integrate::ev_setup at run init: the computes whose steps decide vflag_atom."""
    system.vlist_atom = [c for c in system.computes.values()
                         if getattr(c, "pressatomflag", False)]


def ev_set(system) -> None:
    """Integrate::ev_set, per-atom virial part: this step tallies per-atom virials if any
    compute of the list is due now (each compute drops its past steps)."""
    step = system.ntimestep
    due = False
    for compute in system.vlist_atom:
        if compute.matchstep(step):
            due = True
    if due:
        system.vflag_atom = step
