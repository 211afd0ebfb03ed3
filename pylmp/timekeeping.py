"""The elapsed simulation time across step-size changes (src/update.cpp Update::update_time,
and the reset_dt calls of FixDtReset::end_of_step and Input::timestep): the time is banked at
the old step size before a new one takes over, so thermo ``time`` stays continuous."""

from __future__ import annotations


def fold_time(system) -> None:
    """Update::update_time: bank the time elapsed since atimestep."""
    system.atime = system.time
    system.atimestep = system.ntimestep


def change_dt(system, dt: float) -> None:
    """A new step size mid-run, as fix dt/reset sets it: bank the elapsed time at the old one,
    then let the pair style and every fix re-read dt (Pair::reset_dt, Fix::reset_dt)."""
    fold_time(system)
    system.dt = dt
    system.dt_set = True
    for part in [system.pair, *system.fixes]:
        reset_dt = getattr(part, "reset_dt", None)
        if reset_dt is not None:
            reset_dt()
