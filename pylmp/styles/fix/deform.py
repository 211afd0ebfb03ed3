"""fix ID group deform N dim style args ... [remap x|v|none] [flip yes|no] [units box|lattice]
(src/fix_deform.cpp, 22 Jul 2025), for orthogonal boxes.

Every N steps, at the end of the step, each deformed dimension gets its target size for the
current step (final, delta, scale, vel and erate move linearly from the start to the stop
values over the run; trate, wiggle and variable are evaluated at the current time; volume
keeps the volume the other dimensions change) and the group's atoms are remapped affinely
with the box (remap x), left where they are (remap none), or get the box's rate added to
their velocity when they (or their ghosts) cross a periodic boundary (remap v). The box rate
(Domain::h_rate, h_ratelo) is what compute temp/deform subtracts. Tilt factors need a
triclinic box, which pylmp does not model; the pressure styles belong to fix deform/pressure,
which it does not model either.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ... import domain
from ...arguments import Words
from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...lattice import current_lattice
from ...registry import style
from ..base import Fix

MY_2PI = 2.0 * math.pi
_STYLES = {"final": 2, "delta": 2, "scale": 1, "vel": 1, "erate": 1, "trate": 1,
           "volume": 0, "wiggle": 2, "variable": 2}
_LENGTH_STYLES = ("final", "delta", "vel", "wiggle")   # values in distance units


@dataclass
class Setting:
    """One dimension's deformation (LAMMPS's FixDeform::Set)."""

    style: str = ""
    values: tuple = ()
    substyle: str = ""          # volume: one_from_one, one_from_two, two_from_one
    fixed: int = -1
    dynamic1: int = -1
    dynamic2: int = -1
    lo_initial: float = 0.0
    hi_initial: float = 0.0
    vol_initial: float = 0.0
    lo_start: float = 0.0
    hi_start: float = 0.0
    vol_start: float = 0.0
    lo_stop: float = 0.0
    hi_stop: float = 0.0
    lo_target: float = 0.0
    hi_target: float = 0.0


@style("fix", "deform")
class FixDeform(Fix):
    hooks = (END_OF_STEP,)
    box_change = True

    def settings(self, args):
        words = Words(args, "fix deform")
        self.nevery = words.int()
        if self.nevery <= 0:
            raise LammpsError("Fix deform Nevery must be > 0")
        self.set = [Setting() for _ in range(3)]
        while words and words.peek() in ("x", "y", "z", "xy", "xz", "yz"):
            key = words.word()
            if key in ("xy", "xz", "yz"):
                raise LammpsError("Fix deform tilt factors require triclinic box")
            words.need(1)
            kind = words.word()
            if kind not in _STYLES:
                raise LammpsError(f"Illegal fix deform command argument: {kind}")
            values = tuple(words.take(_STYLES[kind], f"fix deform {kind}"))
            setting = self.set["xyz".index(key)]
            setting.style = kind
            if kind == "variable":
                for name in values:
                    if not name.startswith("v_"):
                        raise LammpsError(f"Illegal fix deform variable name {name}")
                setting.values = tuple(name[2:] for name in values)
            else:
                setting.values = tuple(Words(list(values), "fix deform").floats(len(values)))
            if kind == "wiggle" and setting.values[1] <= 0.0:
                raise LammpsError("Illegal fix deform wiggle period, must be positive")
        self.remap = "x"
        lattice_units = True
        while words:
            key = words.word()
            if key == "remap":
                self.remap = words.word("fix deform remap")
                if self.remap not in ("x", "v", "none"):
                    raise LammpsError(f"Illegal fix deform remap command: {self.remap}")
            elif key == "units":
                value = words.word("fix deform units")
                if value not in ("box", "lattice"):
                    raise LammpsError(f"Illegal fix deform units command: {value}")
                lattice_units = value == "lattice"
            elif key == "flip":
                words.logical("fix deform flip")   # flips happen to tilted boxes only
            else:
                raise LammpsError(f"Unknown fix deform keyword: {key}")
        box = self.system.box
        for d, setting in enumerate(self.set):
            if setting.style and any(side in ("s", "m") for side in box.boundary[d]):
                raise LammpsError("Cannot use fix deform on a shrink-wrapped boundary")
        if lattice_units and any(s.style in _LENGTH_STYLES for s in self.set):
            spacing = current_lattice(self.system).spacings
            for d, setting in enumerate(self.set):
                if setting.style in ("final", "delta"):
                    setting.values = tuple(v * spacing[d] for v in setting.values)
                elif setting.style in ("vel", "wiggle"):
                    setting.values = (setting.values[0] * spacing[d],) + setting.values[1:]
        self._link_volumes()
        self.varflag = any(s.style == "variable" for s in self.set)
        prd = box.prd
        for d, setting in enumerate(self.set):
            setting.lo_initial = float(box.lo[d])
            setting.hi_initial = float(box.hi[d])
            setting.vol_initial = float(prd[0] * prd[1] * prd[2])

    def _link_volumes(self) -> None:
        """For each 'volume' dimension: which dimensions it follows, as LAMMPS links them."""
        for i, setting in enumerate(self.set):
            if setting.style != "volume":
                continue
            other1, other2 = (i + 1) % 3, (i + 2) % 3
            s1, s2 = self.set[other1].style, self.set[other2].style
            if s1 in ("", "volume") and s2 in ("", "volume"):
                raise LammpsError("Fix deform volume setting is invalid")
            if s1 == "":
                setting.substyle, setting.fixed, setting.dynamic1 = "one_from_one", other1, other2
            elif s2 == "":
                setting.substyle, setting.fixed, setting.dynamic1 = "one_from_one", other2, other1
            elif s1 == "volume":
                setting.substyle, setting.fixed, setting.dynamic1 = "two_from_one", other1, other2
            elif s2 == "volume":
                setting.substyle, setting.fixed, setting.dynamic1 = "two_from_one", other2, other1
            else:
                setting.substyle, setting.dynamic1, setting.dynamic2 = \
                    "one_from_two", other1, other2

    # -- run setup ----------------------------------------------------------------------------
    def init(self) -> None:
        system = self.system
        if sum(1 for f in system.fixes if f.style_name == "deform") > 1:
            raise LammpsError("More than one fix deform")
        run = system.run_state
        delt = (run.end - run.begin) * system.dt
        for setting in self.set:
            if setting.style != "variable":
                continue
            for name in setting.values:
                if not self.lmp.variables.exists(name):
                    raise LammpsError(f"Variable name {name} for fix deform does not exist")
                if not self.lmp.variables.is_equal_style(name):
                    raise LammpsError(f"Variable {name} for fix deform is invalid style")
        box = system.box
        prd = box.prd
        for d, s in enumerate(self.set):
            if run.first == run.begin:
                s.lo_start, s.hi_start = float(box.lo[d]), float(box.hi[d])
                s.vol_start = float(prd[0] * prd[1] * prd[2])
            else:
                s.lo_start, s.hi_start, s.vol_start = s.lo_initial, s.hi_initial, s.vol_initial
            self._stop(s, delt)
        box.h_rate[:] = 0.0
        box.h_ratelo[:] = 0.0
        # Domain::init: remap v makes periodic crossings carry the box's velocity
        box.deform_vremap = self.remap == "v"
        box.deform_groupbit = self.groupbit if self.remap == "v" else 0
        for d, s in enumerate(self.set):
            if s.style in ("final", "delta", "scale", "vel", "erate"):
                if delt != 0.0:
                    dlo_dt = (s.lo_stop - s.lo_start) / delt
                    dhi_dt = (s.hi_stop - s.hi_start) / delt
                else:
                    dlo_dt = dhi_dt = 0.0
                box.h_rate[d] = dhi_dt - dlo_dt
                box.h_ratelo[d] = dlo_dt

    @staticmethod
    def _stop(s: Setting, delt: float) -> None:
        """The box bounds at the end of the run for the styles that move linearly to them."""
        if s.style == "final":
            s.lo_stop, s.hi_stop = s.values
        elif s.style == "delta":
            s.lo_stop = s.lo_start + s.values[0]
            s.hi_stop = s.hi_start + s.values[1]
        elif s.style == "scale":
            shift = 0.5 * s.values[0] * (s.hi_start - s.lo_start)
            s.lo_stop = 0.5 * (s.lo_start + s.hi_start) - shift
            s.hi_stop = 0.5 * (s.lo_start + s.hi_start) + shift
        elif s.style == "vel":
            s.lo_stop = s.lo_start - 0.5 * delt * s.values[0]
            s.hi_stop = s.hi_start + 0.5 * delt * s.values[0]
        elif s.style == "erate":
            shift = 0.5 * delt * s.values[0] * (s.hi_start - s.lo_start)
            s.lo_stop = s.lo_start - shift
            s.hi_stop = s.hi_start + shift
            if s.hi_stop <= s.lo_stop:
                raise LammpsError("Final box dimension due to fix deform is < 0.0")
        elif s.style == "trate":
            shift = 0.5 * ((s.hi_start - s.lo_start) * math.exp(s.values[0] * delt))
            s.lo_stop = 0.5 * (s.lo_start + s.hi_start) - shift
            s.hi_stop = 0.5 * (s.lo_start + s.hi_start) + shift
        elif s.style == "wiggle":
            shift = 0.5 * s.values[0] * math.sin(MY_2PI * delt / s.values[1])
            s.lo_stop = s.lo_start - shift
            s.hi_stop = s.hi_start + shift

    # -- each N steps -------------------------------------------------------------------------
    def end_of_step(self) -> None:
        system = self.system
        if system.ntimestep % self.nevery:
            return
        self._set_strain()
        self._set_volume()
        box = system.box
        atoms = system.atoms
        rows = (atoms.mask & self.groupbit) != 0 if self.remap == "x" else None
        if rows is not None:
            lamda = domain.x2lamda(atoms.x[rows], box.lo, box.prd)
        for d, s in enumerate(self.set):
            if s.style:
                box.lo[d] = s.lo_target
                box.hi[d] = s.hi_target
        if rows is not None:
            atoms.x[rows] = domain.lamda2x(lamda, box.lo, box.prd)

    def _set_strain(self) -> None:
        system = self.system
        run = system.run_state
        box = system.box
        delta = float(system.ntimestep - run.begin)
        if delta != 0.0:
            delta /= run.end - run.begin
        for d, s in enumerate(self.set):
            if s.style == "":
                s.lo_target, s.hi_target = float(box.lo[d]), float(box.hi[d])
            elif s.style == "trate":
                delt = (system.ntimestep - run.begin) * system.dt
                shift = 0.5 * ((s.hi_start - s.lo_start) * math.exp(s.values[0] * delt))
                s.lo_target = 0.5 * (s.lo_start + s.hi_start) - shift
                s.hi_target = 0.5 * (s.lo_start + s.hi_start) + shift
                box.h_rate[d] = s.values[0] * (box.hi[d] - box.lo[d])
                box.h_ratelo[d] = -0.5 * box.h_rate[d]
            elif s.style == "wiggle":
                amplitude, period = s.values
                delt = (system.ntimestep - run.begin) * system.dt
                shift = 0.5 * amplitude * math.sin(MY_2PI * delt / period)
                s.lo_target = s.lo_start - shift
                s.hi_target = s.hi_start + shift
                box.h_rate[d] = MY_2PI / period * amplitude * math.cos(MY_2PI * delt / period)
                box.h_ratelo[d] = -0.5 * box.h_rate[d]
            elif s.style == "variable":
                change = self.lmp.variables.evaluate(s.values[0])
                s.lo_target = s.lo_start - 0.5 * change
                s.hi_target = s.hi_start + 0.5 * change
                box.h_rate[d] = self.lmp.variables.evaluate(s.values[1])
                box.h_ratelo[d] = -0.5 * box.h_rate[d]
            elif s.style != "volume":
                s.lo_target = s.lo_start + delta * (s.lo_stop - s.lo_start)
                s.hi_target = s.hi_start + delta * (s.hi_stop - s.hi_start)

    def _set_volume(self) -> None:
        box = self.system.box
        dt = self.system.dt
        for i, s in enumerate(self.set):
            if s.style != "volume":
                continue
            d1 = self.set[s.dynamic1]
            v0 = s.vol_start
            if s.substyle == "one_from_one":
                fixed = self.set[s.fixed]
                shift = 0.5 * (v0 / (d1.hi_target - d1.lo_target)
                               / (fixed.hi_start - fixed.lo_start))
            elif s.substyle == "one_from_two":
                d2 = self.set[s.dynamic2]
                shift = 0.5 * (v0 / (d1.hi_target - d1.lo_target)
                               / (d2.hi_target - d2.lo_target))
            else:
                fixed = self.set[s.fixed]
                shift = 0.5 * math.sqrt(v0 * (s.hi_start - s.lo_start)
                                        / (d1.hi_target - d1.lo_target)
                                        / (fixed.hi_start - fixed.lo_start))
            box.h_rate[i] = (2.0 * shift / (box.hi[i] - box.lo[i]) - 1.0) / dt
            box.h_ratelo[i] = -0.5 * box.h_rate[i]
            s.lo_target = 0.5 * (s.lo_start + s.hi_start) - shift
            s.hi_target = 0.5 * (s.lo_start + s.hi_start) + shift

    def unfix(self) -> None:
        # LAMMPS's destructor: the box stops deforming
        box = self.system.box
        box.h_rate[:] = 0.0
        box.h_ratelo[:] = 0.0
        box.deform_vremap = False
        box.deform_groupbit = 0

