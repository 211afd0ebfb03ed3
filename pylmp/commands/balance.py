"""balance: static load balancing across MPI ranks (src/balance.cpp), on one rank: it
validates, re-initializes, measures the imbalance (always 1) and prints LAMMPS's lines; the
machinery it shares with fix balance is pylmp.balance."""

from __future__ import annotations

import time

from .. import domain
from ..balance import Balance, check_shift_string, shift_iterations
from ..comm import warn_zero_comm_cutoff
from ..errors import LammpsError, more_info
from ..formatting import fmt, fmt8
from ..numeric import inumeric, numeric
from ..registry import command


@command("balance")
def balance(lmp, args: list[str]) -> None:
    system = lmp.system
    if not system.box.defined:
        raise LammpsError("Balance command before simulation box is defined" + more_info(33))
    lmp.out.message("Balancing ...")
    start = time.perf_counter()
    if len(args) < 2:
        raise LammpsError("Illegal balance command: missing argument(s)")
    thresh = numeric(args[0])
    style = None
    dims_set = set()
    shift_dims = ""
    stopthresh = 1.0
    i = 1
    while i < len(args):
        key = args[i]
        if key in ("x", "y", "z"):
            if style not in (None, "xyz"):
                raise LammpsError("Must not combine multiple balancing styles")
            style = "xyz"
            if i + 2 > len(args):
                raise LammpsError(f"Illegal balance {key} command: missing argument(s)")
            dims_set.add(key)
            # with one rank there are no user cut positions to read after the dimension
            i += 2 if args[i + 1] == "uniform" else 1
        elif key == "shift":
            if style is not None:
                raise LammpsError("Must not combine multiple balancing styles")
            if i + 4 > len(args):
                raise LammpsError("Illegal balance shift command: missing argument(s)")
            style = "shift"
            shift_dims = args[i + 1]
            if len(shift_dims) > 3:
                raise LammpsError("Illegal balance shift command")
            nitermax = inumeric(args[i + 2])
            if nitermax <= 0:
                raise LammpsError(f"Illegal balance shift value {nitermax}")
            stopthresh = numeric(args[i + 3])
            if stopthresh < 1.0:
                raise LammpsError(f"Illegal balance stop threshold value {fmt(stopthresh)}")
            i += 4
        elif key == "rcb":
            if style is not None:
                raise LammpsError("Must not combine multiple balancing styles")
            style = "rcb"
            i += 1
        else:
            break
    worker = Balance(lmp)
    worker.options(args, i, True)
    if style == "xyz" and "z" in dims_set and system.dimension == 2:
        raise LammpsError("Cannot balance in z dimension for 2d simulation")
    if style == "shift":
        check_shift_string(shift_dims, system.dimension,
                           f"Balance shift string {shift_dims} is invalid")
    tiled = getattr(system, "comm_style", "brick") == "tiled"
    if style == "rcb" and not tiled:
        raise LammpsError("Balance rcb cannot be used with comm_style brick")

    worker.init_imbalance()
    from ..verlet import init
    init(lmp)
    with domain.lamda_frame(system):
        domain.pbc(system)
        domain.reset_box(system)
        warn_zero_comm_cutoff(lmp)
        domain.exchange(system)
    worker.set_weights()
    imbinit, maxinit = worker.imbalance_factor()
    if imbinit < thresh:
        worker.close()
        return
    niter = shift_iterations(shift_dims, stopthresh) if style == "shift" else 0
    worker.dumpout(system.ntimestep)
    worker.close()
    imbfinal, maxfinal = worker.imbalance_factor()
    lines = [f" rebalancing time: {time.perf_counter() - start:.3f} seconds",
             f"  iteration count = {niter}"]
    text = "\n".join(lines) + "\n" + worker.info()
    text += (f"  initial/final maximal load/proc = {fmt8(maxinit)} {fmt8(maxfinal)}\n"
             f"  initial/final imbalance factor  = {fmt8(imbinit)} {fmt8(imbfinal)}\n")
    if style != "rcb":
        text += "  x cuts: 0 1\n  y cuts: 0 1\n  z cuts: 0 1\n"
    lmp.out.message(text.rstrip("\n"))
