"""The loop summary LAMMPS prints after a run (src/finish.cpp) and the memory line of its
setup (Output::memory_usage), on one MPI rank; the thread count is that of pylmp's parallel
kernels (pylmp.engine.jit).

Timings are pylmp's own; the memory figure is what pylmp's per-atom and neighbor arrays
occupy, so neither is expected to equal LAMMPS's numbers."""

from __future__ import annotations

import numpy as np

from ..engine import jit
from .timer import SECTIONS

# unit styles for which LAMMPS prints the Performance line
_PERFORMANCE_UNITS = ("lj", "metal", "micro", "nano", "electron", "real")
_FEMTOSECOND = {"lj": 1.0, "real": 1.0, "metal": 0.001, "electron": 0.0241888428,
                "micro": 1.0e-9, "nano": 1.0e-6}


def memory_usage(lmp) -> None:
    system = lmp.system
    atoms = system.atoms
    nbytes = sum(a.nbytes for a in atoms._data.values()) + sum(
        a.nbytes for a in atoms.extra.values())
    nlist = getattr(lmp.neighbor, "list", None)
    if nlist is not None:
        nbytes += sum(v.nbytes for v in vars(nlist).values() if isinstance(v, np.ndarray))
    mbytes = nbytes / 1024.0 / 1024.0
    text = format(mbytes, ".4g")
    lmp.out.message(f"Per MPI rank memory allocation (min/avg/max) = {text} | {text} | {text} "
                    "Mbytes")


def _atom_steps(rate: float) -> str:
    if rate > 1.0e9:
        return f"{rate * 1.0e-9:.3f} Gatom-step/s"
    if rate > 1.0e6:
        return f"{rate * 1.0e-6:.3f} Matom-step/s"
    if rate > 1.0e3:
        return f"{rate * 1.0e-3:.3f} katom-step/s"
    return f"{rate:.3f} atom-step/s"


def _histogram_lines(label: str, value: float) -> list[str]:
    """Finish::stats on one rank: ave = min = max, the single value in the first bin."""
    return [f"{label:<11}{value:11.6g} ave {value:11.6g} max {value:11.6g} min",
            "Histogram: 1 0 0 0 0 0 0 0 0 0"]


def end(lmp, run, full: bool) -> None:
    """Finish::end(flag): the loop time always; with ``full`` the performance, CPU use,
    timing breakdown, per-rank statistics and neighbor counts."""
    out = lmp.out
    system = lmp.system
    timer = lmp.schedule.timer
    natoms = system.atoms.n
    time_loop = timer.wall
    cpu_loop = timer.cpu / time_loop * 100.0 if time_loop > 0.0 else 0.0
    # LAMMPS counts MPI tasks x OpenMP threads as procs
    lines = [f"Loop time of {time_loop:.6g} on {jit.threads()} procs for {run.nsteps} steps with "
             f"{natoms} atoms", ""]
    units = system.units.style
    if full and run.nsteps > 0 and system.dt != 0.0 and units in _PERFORMANCE_UNITS:
        one_fs = _FEMTOSECOND[units]
        t_step = time_loop / run.nsteps
        step_t = 1.0 / t_step if t_step > 0.0 else float("inf")
        if units == "lj":
            tau_day = 24.0 * 3600.0 / t_step * system.dt / one_fs
            head = f"Performance: {tau_day:.3f} tau/day, "
        elif units == "electron":
            fs_day = 24.0 * 3600.0 / t_step * system.dt / one_fs
            hrs_fs = t_step / system.dt * one_fs / 3600.0
            head = f"Performance: {fs_day:.3f} fs/day, {hrs_fs:.3f} hours/fs, "
        else:
            ns_day = 24.0 * 3600.0 / t_step * system.dt / one_fs / 1000000.0
            hrs_ns = t_step / system.dt * 1000000.0 * one_fs / 3600.0
            head = f"Performance: {ns_day:.3f} ns/day, {hrs_ns:.3f} hours/ns, "
        lines.append(head + f"{step_t:.3f} timesteps/s, {_atom_steps(step_t * natoms)}")
    if not full:
        out.message("\n".join(lines))
        return
    lines.append(f"{cpu_loop:.1f}% CPU use with 1 MPI tasks x {jit.threads()} OpenMP threads")
    if time_loop == 0.0:
        time_loop = 1.0
    lines += ["", "MPI task timing breakdown:",
              "Section |  min time  |  avg time  |  max time  |%varavg| %total",
              "---------------------------------------------------------------"]
    for name in SECTIONS:
        t = timer.sections[name]
        lines.append(f"{name:<8}| {t:<10.5g} | {t:<10.5g} | {t:<10.5g} |{0.0:6.1f} |"
                     f"{t / time_loop * 100.0:6.2f}")
    other = timer.wall - sum(timer.sections.values())
    lines.append(f"Other   |            | {other:<10.4g} |            |       |"
                 f"{other / time_loop * 100.0:6.2f}")
    neighbor = lmp.neighbor
    nlist = getattr(neighbor, "list", None)
    nghost = getattr(nlist, "nghost", 0) if nlist is not None else 0
    total = getattr(neighbor, "total_neighbors", None)
    nneigh = total() if callable(total) else (getattr(nlist, "npairs", 0) if nlist else 0)
    lines.append("")
    lines += _histogram_lines("Nlocal:", float(natoms))
    lines += _histogram_lines("Nghost:", float(nghost))
    lines += _histogram_lines("Neighs:", float(nneigh))
    full = getattr(neighbor, "total_full_neighbors", None)
    nfull = full() if callable(full) else None
    if nfull is not None:   # with a full list built, its pairs are the ones LAMMPS totals
        lines += _histogram_lines("FullNghs:", float(nfull))
        if nfull > 0:
            nneigh = nfull
    lines.append("")
    lines.append(f"Total # of neighbors = {float(nneigh):.8g}")
    if natoms > 0:
        lines.append(f"Ave neighs/atom = {nneigh / natoms:.8g}")
    lines.append(f"Neighbor list builds = {getattr(neighbor, 'ncalls', 0)}")
    if system.neighbor.check:
        lines.append(f"Dangerous builds = {getattr(neighbor, 'ndanger', 0)}")
    else:
        lines.append("Dangerous builds not checked")
    out.message("\n".join(lines))
