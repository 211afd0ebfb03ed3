"""Run timing by section, as LAMMPS's Timer keeps it for the loop summary: each ``stamp``
charges the wall time since the previous stamp to a section (``None``: to nobody, "Other")."""

from __future__ import annotations

import time

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify")


class Timer:
    def __init__(self):
        self.sections = dict.fromkeys(SECTIONS, 0.0)
        self.t_start = time.perf_counter()
        self.cpu_start = time.process_time()
        self.last = self.t_start
        self.wall = 0.0
        self.cpu = 0.0

    def start(self) -> None:
        """Timer::init + barrier_start: the loop begins; sections restart from zero."""
        self.sections = dict.fromkeys(SECTIONS, 0.0)
        self.t_start = self.last = time.perf_counter()
        self.cpu_start = time.process_time()

    def stamp(self, section: str | None = None) -> None:
        now = time.perf_counter()
        if section is not None:
            self.sections[section] += now - self.last
        self.last = now

    def stop(self) -> None:
        """barrier_stop: the loop's wall and CPU time."""
        self.wall = time.perf_counter() - self.t_start
        self.cpu = time.process_time() - self.cpu_start

    def elapsed(self) -> float:
        """Wall seconds since the loop began (thermo keyword cpu)."""
        return time.perf_counter() - self.t_start

    def cpu_use(self) -> float:
        """Percent of the wall time since the loop began spent on the CPU (keyword cpuuse)."""
        wall = self.elapsed()
        return (time.process_time() - self.cpu_start) / wall * 100.0 if wall > 0.0 else 0.0
