"""fix ID group dt/reset N Tmin Tmax Xmax [units lattice|box] [emax Emax]: every N steps (and
at setup) the step size that moves no atom of the group further than Xmax, and changes its
kinetic energy by no more than Emax, bounded by Tmin and Tmax (src/fix_dt_reset.cpp).

Each atom's estimate is LAMMPS's: the smaller of Xmax/|v| and sqrt(2 Xmax m/|f|) (and of
Emax/(|f||v|)), shrunk by Xmax/|dx| where the Verlet displacement dx of that step is still
longer. A changed dt banks the elapsed time first (thermo ``time`` stays continuous), then the
pair style and the fixes re-read it (pylmp.timekeeping.change_dt). The scalar is the last
step dt changed on."""

from __future__ import annotations

import numpy as np

from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...numeric import inumeric, numeric
from ...registry import style
from ...timekeeping import change_dt
from ..base import Fix
from .nve import FTM2V

BIG = 1.0e20
ILLEGAL = "Illegal fix dt/reset command"


@style("fix", "dt/reset")
class FixDtReset(Fix):
    dynamic_group_allow = True
    hooks = (END_OF_STEP,)
    scalar_flag = True
    time_depend = True

    def settings(self, args):
        if len(args) < 4:
            raise LammpsError(ILLEGAL)
        self.nevery = inumeric(args[0])
        if self.nevery <= 0:
            raise LammpsError(ILLEGAL)
        self.tmin = None if args[1] == "NULL" else numeric(args[1])
        self.tmax = None if args[2] == "NULL" else numeric(args[2])
        self.xmax = numeric(args[3])
        if self.tmin is not None and self.tmin < 0.0:
            raise LammpsError(ILLEGAL)
        if self.tmax is not None and self.tmax < 0.0:
            raise LammpsError(ILLEGAL)
        if self.tmin is not None and self.tmax is not None and self.tmin >= self.tmax:
            raise LammpsError(ILLEGAL)
        if self.xmax <= 0.0:
            raise LammpsError(ILLEGAL)
        lattice_units = True
        self.emax = -1.0
        i = 4
        while i < len(args):
            if i + 2 > len(args) or args[i] not in ("units", "emax"):
                raise LammpsError(ILLEGAL)
            if args[i] == "units":
                if args[i + 1] not in ("box", "lattice"):
                    raise LammpsError(ILLEGAL)
                lattice_units = args[i + 1] == "lattice"
            else:
                self.emax = numeric(args[i + 1])
                if self.emax <= 0.0:
                    raise LammpsError(ILLEGAL)
            i += 2
        lattice = self.system.lattice
        if lattice_units and lattice is not None:
            self.xmax *= lattice.xlattice
        self.laststep = self.system.ntimestep

    def init(self) -> None:
        self.mvv2e = self.system.units.mvv2e

    def setup(self) -> None:
        # a fix that keeps dt from its init but cannot re-read it would run on the old one
        for part in [self.system.pair, *self.system.fixes]:
            if part is None or hasattr(part, "reset_dt"):
                continue
            if any(hasattr(part, name) for name in ("dt", "dtv", "dtf")):
                kind = "pair_style" if part is self.system.pair else "fix"
                raise LammpsError(f"Fix dt/reset with {kind} {part.style_name} exists in "
                                  "LAMMPS but is not modelled by pylmp")
        self._reset()

    def end_of_step(self) -> None:
        if self.system.ntimestep % self.nevery == 0:
            self._reset()

    def _reset(self) -> None:
        system = self.system
        dt = self.estimate()
        if self.tmin is not None:
            dt = max(dt, self.tmin)
        if self.tmax is not None:
            dt = min(dt, self.tmax)
        if dt == system.dt:
            return
        self.laststep = system.ntimestep
        change_dt(system, dt)

    def estimate(self) -> float:
        """The smallest per-atom step over the group (BIG if it is empty), in LAMMPS's order
        of operations."""
        a = self.system.atoms
        n = a.n
        selected = (a.mask[:n] & self.groupbit) != 0
        v, f = a.v[:n][selected], a.f[:n][selected]
        if not len(v):
            return BIG
        xmax = self.xmax
        massinv = 1.0 / a.rmass[:n][selected]
        vsq = v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2]
        fsq = f[:, 0] * f[:, 0] + f[:, 1] * f[:, 1] + f[:, 2] * f[:, 2]
        moving, pushed = vsq > 0.0, fsq > 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            dtv = np.where(moving, xmax / np.sqrt(vsq), BIG)
            dtf = np.where(pushed, np.sqrt(2.0 * xmax / (FTM2V * np.sqrt(fsq) * massinv)), BIG)
            dt = np.where(dtf < dtv, dtf, dtv)
            if self.emax > 0.0:
                dte = self.emax / np.sqrt(fsq * vsq) / np.sqrt(FTM2V * self.mvv2e)
                dt = np.where(moving & pushed & (dte < dt), dte, dt)
        dtsq = dt * dt
        half = (0.5 * dtsq * massinv)[:, None] * f * FTM2V
        dx = dt[:, None] * v + half
        delr = np.sqrt(dx[:, 0] * dx[:, 0] + dx[:, 1] * dx[:, 1] + dx[:, 2] * dx[:, 2])
        with np.errstate(divide="ignore", invalid="ignore"):
            dt = np.where(delr > xmax, dt * (xmax / delr), dt)
        return float(dt.min())

    def compute_scalar(self) -> float:
        return float(self.laststep)
