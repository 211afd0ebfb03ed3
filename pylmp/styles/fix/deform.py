"""fix ID group deform N dim style args ... [remap x|v|none] [flip yes|no] [units box|lattice]
(src/fix_deform.cpp, 22 Jul 2025).

Every N steps, at the end of the step, each deformed dimension gets its target size for the
current step (final, delta, scale, vel and erate move linearly from the start to the stop
values over the run; trate, wiggle and variable are evaluated at the current time; volume
keeps the volume the other dimensions change) and the group's atoms are remapped affinely
with the box (remap x), left where they are (remap none), or get the box's rate added to
their velocity when they (or their ghosts) cross a periodic boundary (remap v). The box rate
(Domain::h_rate, h_ratelo) is what compute temp/deform subtracts. The tilt factors xy, xz, yz
of a triclinic box take final, delta, vel, erate, trate, wiggle and variable; with flip yes a
tilt beyond half the box length flips the box (FixDeform::end_of_step decides, pre_exchange on
the next step flips the tilts and the image flags and remaps the atoms). The pressure styles
belong to fix deform/pressure, which pylmp does not model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ... import domain
from ...arguments import Words
from ...errors import LammpsError
from ...hooks import END_OF_STEP, PRE_EXCHANGE
from ...lattice import current_lattice
from ...registry import style
from ..base import Fix

MY_2PI = 2.0 * math.pi
_STYLES = {"final": 2, "delta": 2, "scale": 1, "vel": 1, "erate": 1, "trate": 1,
           "volume": 0, "wiggle": 2, "variable": 2}
_LENGTH_STYLES = ("final", "delta", "vel", "wiggle")   # values in distance units
_TILT_STYLES = ("final", "delta", "vel", "erate", "trate", "wiggle", "variable")
# set index of each keyword (FixDeform's set[]: x y z, then yz xz xy)
_INDEX = {"x": 0, "y": 1, "z": 2, "yz": 3, "xz": 4, "xy": 5}
# the tilt each tilt set holds (Box.tilt: xy xz yz)
_TILT = {3: 2, 4: 1, 5: 0}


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
    tilt_initial: float = 0.0
    tilt_start: float = 0.0
    tilt_stop: float = 0.0
    tilt_target: float = 0.0
    tilt_flip: float = 0.0


@style("fix", "deform")
class FixDeform(Fix):
    pre_exchange_migrate = True
    hooks = (PRE_EXCHANGE, END_OF_STEP)
    box_change = True

    def settings(self, args):
        words = Words(args, "fix deform")
        self.nevery = words.int()
        if self.nevery <= 0:
            raise LammpsError("Fix deform Nevery must be > 0")
        self.set = [Setting() for _ in range(6)]
        box = self.system.box
        while words and words.peek() in _INDEX:
            key = words.word()
            tilt = key in ("xy", "xz", "yz")
            if tilt and not box.triclinic:
                raise LammpsError("Fix deform tilt factors require triclinic box")
            words.need(1)
            kind = words.word()
            if kind not in _STYLES or (tilt and kind not in _TILT_STYLES):
                raise LammpsError(f"Illegal fix deform command argument: {kind}")
            values = tuple(words.take(_STYLES[kind] if not tilt or kind in ("wiggle", "variable")
                                      else 1, f"fix deform {kind}"))
            setting = self.set[_INDEX[key]]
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
        self.flipflag = True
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
                self.flipflag = words.logical("fix deform flip")
            else:
                raise LammpsError(f"Unknown fix deform keyword: {key}")
        for d, setting in enumerate(self.set[:3]):
            if setting.style and any(side in ("s", "m") for side in box.boundary[d]):
                raise LammpsError("Cannot use fix deform on a shrink-wrapped boundary")
        # a tilt's second dimension (z for yz and xz, y for xy) may not be shrink-wrapped
        for i, second in ((3, 2), (4, 2), (5, 1)):
            if self.set[i].style and any(side in ("s", "m") for side in box.boundary[second]):
                raise LammpsError("Cannot use fix deform tilt on a shrink-wrapped 2nd dim")
        if lattice_units and any(s.style in _LENGTH_STYLES for s in self.set):
            spacing = current_lattice(self.system).spacings
            # a tilt scales by its first dimension (y for yz, x for xz and xy)
            scales = (spacing[0], spacing[1], spacing[2], spacing[1], spacing[0], spacing[0])
            for d, setting in enumerate(self.set):
                if setting.style in ("final", "delta"):
                    setting.values = tuple(v * scales[d] for v in setting.values)
                elif setting.style in ("vel", "wiggle"):
                    setting.values = (setting.values[0] * scales[d],) + setting.values[1:]
        self._link_volumes()
        self.varflag = any(s.style == "variable" for s in self.set)
        prd = box.prd
        for d, setting in enumerate(self.set[:3]):
            setting.lo_initial = float(box.lo[d])
            setting.hi_initial = float(box.hi[d])
            setting.vol_initial = float(prd[0] * prd[1] * prd[2])
        for i in range(3, 6):
            self.set[i].tilt_initial = float(box.tilt[_TILT[i]])
        # flips force a reneighboring (the step after they are decided)
        self.force_reneighbor = self.flipflag and any(s.style for s in self.set[3:])
        self.next_reneighbor = -1
        self.flip = False
        self.flips = (0, 0, 0)   # flipxy, flipxz, flipyz

    def _link_volumes(self) -> None:
        """For each 'volume' dimension: which dimensions it follows, as LAMMPS links them."""
        for i, setting in enumerate(self.set[:3]):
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
        for d, s in enumerate(self.set[:3]):
            if run.first == run.begin:
                s.lo_start, s.hi_start = float(box.lo[d]), float(box.hi[d])
                s.vol_start = float(prd[0] * prd[1] * prd[2])
            else:
                s.lo_start, s.hi_start, s.vol_start = s.lo_initial, s.hi_initial, s.vol_initial
            self._stop(s, delt)
        for i in range(3, 6):
            s = self.set[i]
            s.tilt_start = float(box.tilt[_TILT[i]]) if run.first == run.begin \
                else s.tilt_initial
            self._tilt_stop(i, delt)
        self._check_tilts()
        box.h_rate[:] = 0.0
        box.h_ratelo[:] = 0.0
        # Domain::init: remap v makes periodic crossings carry the box's velocity
        box.deform_vremap = self.remap == "v"
        box.deform_groupbit = self.groupbit if self.remap == "v" else 0
        for d, s in enumerate(self.set[:3]):
            if s.style in ("final", "delta", "scale", "vel", "erate"):
                if delt != 0.0:
                    dlo_dt = (s.lo_stop - s.lo_start) / delt
                    dhi_dt = (s.hi_stop - s.hi_start) / delt
                else:
                    dlo_dt = dhi_dt = 0.0
                box.h_rate[d] = dhi_dt - dlo_dt
                box.h_ratelo[d] = dlo_dt
        for i in range(3, 6):
            s = self.set[i]
            if s.style in ("final", "delta", "vel", "erate"):
                box.h_rate[i] = (s.tilt_stop - s.tilt_start) / delt if delt != 0.0 else 0.0

    def _tilt_stop(self, i: int, delt: float) -> None:
        """FixDeform::init: the tilt at the end of the run (erate: the rate times the
        length of the tilt's second dimension at the end of the run)."""
        s = self.set[i]
        if s.style == "":
            s.tilt_stop = float(self.system.box.tilt[_TILT[i]])
        elif s.style == "final":
            s.tilt_stop = s.values[0]
        elif s.style == "delta":
            s.tilt_stop = s.tilt_start + s.values[0]
        elif s.style == "vel":
            s.tilt_stop = s.tilt_start + delt * s.values[0]
        elif s.style == "erate":
            second = self.set[2] if i in (3, 4) else self.set[1]
            s.tilt_stop = s.tilt_start + delt * s.values[0] * (second.hi_stop - second.lo_stop)
        elif s.style == "trate":
            s.tilt_stop = s.tilt_start * math.exp(s.values[0] * delt)
        elif s.style == "wiggle":
            s.tilt_stop = s.tilt_start + s.values[0] * math.sin(MY_2PI * delt / s.values[1])

    def _check_tilts(self) -> None:
        """FixDeform::init's tilt checks: trate needs a tilt to scale; with flips, yz may not
        change so much that xy changes with it while xy deforms too."""
        for s in self.set[3:]:
            if s.style == "trate" and s.tilt_start == 0.0:
                raise LammpsError("Cannot use fix deform trate on a box with zero tilt")
        yz, xy, y = self.set[3], self.set[5], self.set[1]
        if yz.style and xy.style and self.flipflag:
            if yz.style == "variable":
                raise LammpsError("Fix deform cannot use yz variable with xy")
            if yz.style == "wiggle":
                amplitude = abs(yz.values[0])
                lo, hi = yz.tilt_start - amplitude, yz.tilt_start + amplitude
            else:
                lo = hi = yz.tilt_stop
            flag = lo / (y.hi_start - y.lo_start) < -0.5 or hi / (y.hi_start - y.lo_start) > 0.5
            if y.style:
                flag = flag or lo / (y.hi_stop - y.lo_stop) < -0.5 \
                    or hi / (y.hi_stop - y.lo_stop) > 0.5
            if flag:
                raise LammpsError("Fix deform is changing yz too much with xy")

    @staticmethod
    def _stop(s: Setting, delt: float) -> None:
        """The box bounds at the end of the run for the styles that move linearly to them
        (a dimension fix deform leaves ends where it starts)."""
        if s.style == "":
            s.lo_stop, s.hi_stop = s.lo_start, s.hi_start
        elif s.style == "final":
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
        if box.triclinic:
            self._set_tilts()
            if self.flipflag:
                self._decide_flip()
        atoms = system.atoms
        rows = (atoms.mask & self.groupbit) != 0 if self.remap == "x" else None
        # rigid bodies' centers are remapped with the atoms (FixRigid::deform)
        rigid = [f for f in system.fixes if getattr(f, "rigid_flag", False)
                 and hasattr(f, "deform")] if rows is not None else []
        if rows is not None:
            lamda = domain.lamda_rows(atoms.x[rows], box)
            for fix in rigid:
                fix.deform(0)
        for d, s in enumerate(self.set[:3]):
            if s.style:
                box.lo[d] = s.lo_target
                box.hi[d] = s.hi_target
        for i in range(3, 6):
            if self.set[i].style:
                box.tilt[_TILT[i]] = self.set[i].tilt_target
        if rows is not None:
            atoms.x[rows] = domain.box_rows(lamda, box)
            for fix in rigid:
                fix.deform(1)

    def _run_fraction(self) -> float:
        """FixDeform's delta: how far through the run (its start to its end) this step is."""
        system = self.system
        run = system.run_state
        delta = float(system.ntimestep - run.begin)
        if delta != 0.0:
            delta /= run.end - run.begin
        return delta

    def _set_tilts(self) -> None:
        """FixDeform::end_of_step: each tilt's target for this step (and its rate for the
        styles evaluated now)."""
        system = self.system
        run = system.run_state
        box = system.box
        delta = self._run_fraction()
        h = box.h
        for i in range(3, 6):
            s = self.set[i]
            delt = (system.ntimestep - run.begin) * system.dt
            if s.style == "":
                s.tilt_target = float(box.tilt[_TILT[i]])
            elif s.style == "trate":
                s.tilt_target = s.tilt_start * math.exp(s.values[0] * delt)
                box.h_rate[i] = s.values[0] * h[i]
            elif s.style == "wiggle":
                amplitude, period = s.values
                s.tilt_target = s.tilt_start + amplitude * math.sin(MY_2PI * delt / period)
                box.h_rate[i] = MY_2PI / period * amplitude * math.cos(MY_2PI * delt / period)
            elif s.style == "variable":
                s.tilt_target = s.tilt_start + self.lmp.variables.evaluate(s.values[0])
                box.h_rate[i] = self.lmp.variables.evaluate(s.values[1])
            else:
                s.tilt_target = s.tilt_start + delta * (s.tilt_stop - s.tilt_start)
            # the target moves by whole box lengths to the image closest to the current
            # tilt (so a flipped box keeps its flip)
            first = 1 if i == 3 else 0
            denom = self.set[first].hi_target - self.set[first].lo_target
            current = h[i] / h[first]
            while s.tilt_target / denom - current > 0.0:
                s.tilt_target -= denom
            while s.tilt_target / denom - current < 0.0:
                s.tilt_target += denom
            if abs(s.tilt_target / denom - 1.0 - current) < abs(s.tilt_target / denom - current):
                s.tilt_target -= denom

    def _decide_flip(self) -> None:
        """FixDeform::end_of_step: a tilt beyond half its box length is flipped on the next
        step (yz first, as it changes xz; not in a non-periodic dimension)."""
        box = self.system.box
        xprd = self.set[0].hi_target - self.set[0].lo_target
        yprd = self.set[1].hi_target - self.set[1].lo_target
        xprdinv = 1.0 / xprd
        yprdinv = 1.0 / yprd
        yz, xz, xy = self.set[3], self.set[4], self.set[5]
        if not (yz.tilt_target * yprdinv < -0.5 or yz.tilt_target * yprdinv > 0.5
                or xz.tilt_target * xprdinv < -0.5 or xz.tilt_target * xprdinv > 0.5
                or xy.tilt_target * xprdinv < -0.5 or xy.tilt_target * xprdinv > 0.5):
            return
        for t in (yz, xz, xy):
            t.tilt_flip = t.tilt_target
        flipxy = flipxz = flipyz = 0
        periodic = box.periodic
        if periodic[1]:
            if yz.tilt_flip * yprdinv < -0.5:
                yz.tilt_flip += yprd
                xz.tilt_flip += xy.tilt_flip
                flipyz = 1
            elif yz.tilt_flip * yprdinv > 0.5:
                yz.tilt_flip -= yprd
                xz.tilt_flip -= xy.tilt_flip
                flipyz = -1
        if periodic[0]:
            flipxz = _flip_by_x(xz, xprd, xprdinv)
            flipxy = _flip_by_x(xy, xprd, xprdinv)
        self.flip = bool(flipxy or flipxz or flipyz)
        self.flips = (flipxy, flipxz, flipyz)
        if self.flip:
            self.next_reneighbor = self.system.ntimestep + 1

    def pre_exchange(self) -> None:
        """FixDeform::pre_exchange: the flip decided last step. The tilts take their flipped
        values, the image flags follow (Domain::image_flip), every atom is remapped into the
        new box, then the atoms go to lamda coordinates and back (Irregular::migrate_atoms'
        round trip)."""
        if not self.flip:
            return
        system = self.system
        box = system.box
        for i in range(3, 6):
            s = self.set[i]
            s.tilt_target = s.tilt_flip
            box.tilt[_TILT[i]] = s.tilt_flip
        flipxy, flipxz, flipyz = self.flips
        atoms = system.atoms
        image = atoms.image
        ybox = image[:, 1] - flipyz * image[:, 2]
        image[:, 0] -= flipxy * ybox + flipxz * image[:, 2]
        image[:, 1] = ybox
        domain.remap_coords(atoms.x, atoms.image, box)
        if atoms.n:
            atoms.x[:] = domain.lamda2x_box(domain.x2lamda_box(atoms.x, box), box)
        self.flip = False

    def _set_strain(self) -> None:
        system = self.system
        run = system.run_state
        box = system.box
        delta = self._run_fraction()
        for d, s in enumerate(self.set[:3]):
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
        for i, s in enumerate(self.set[:3]):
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


def _flip_by_x(tilt, xprd: float, xprdinv: float) -> int:
    """The flip of the xz or xy tilt by one box length (1 up, -1 down, 0 none), its
    tilt_flip moved with it; LAMMPS tests the upper bound after the lower one."""
    flip = 0
    if tilt.tilt_flip * xprdinv < -0.5:
        tilt.tilt_flip += xprd
        flip = 1
    if tilt.tilt_flip * xprdinv > 0.5:
        tilt.tilt_flip -= xprd
        flip = -1
    return flip
