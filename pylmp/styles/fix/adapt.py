"""fix ID group adapt N attribute args ... [scale yes/no] [reset yes/no] [mass yes/no]: set an
attribute from an equal-style variable at each run's setup and every N steps (N = 0: at setup
only), before the forces (src/fix_adapt.cpp).

``atom diameter v_name`` (``diameter/disc`` in 2d) sets the radius of the group's grains to
half the value, or with ``scale yes`` multiplies it by the value's ratio to the previous one,
and with ``mass yes`` (the default) scales the mass by the cube (disc: square) of the radius
ratio, keeping the density. ``atom charge v_name`` sets (scales) the charge. ``reset yes``
gives back the radii and charges of the definition, and the masses that go with them, at the
end of each run. ``atom_style sphere 1`` must allow radii to change.

``pair``, ``bond``, ``angle`` and ``kspace`` adapt parameters of styles that offer them: the
granular pair styles offer none (LAMMPS's Pair::extract returns nothing for them), so pylmp
gives LAMMPS's error; pylmp has no bond, angle or kspace styles."""

from __future__ import annotations

import numpy as np

from ... import virial_steps
from ...arguments import Words, missing, options, value
from ...engine.neighbor_kernels import owners
from ...errors import LammpsError
from ...hooks import PRE_FORCE
from ...numeric import bounds, inumeric
from ...registry import style
from ..base import Fix

# what follows each attribute word: the count of its words, the command LAMMPS names
ATTRIBUTE_WORDS = {"pair": 6, "kspace": 2, "atom": 3, "bond": 5, "angle": 5}


class _Adapt:
    def __init__(self, which: str, var: str, param: str = "", pstyle: str = ""):
        self.which, self.var, self.param, self.pstyle = which, var, param, pstyle


def _variable(word: str) -> str:
    if not word.startswith("v_"):
        raise LammpsError(f"Argument must be variable not {word}")
    return word[2:]


@style("fix", "adapt")
class FixAdapt(Fix):
    dynamic_group_allow = True
    hooks = (PRE_FORCE,)

    def settings(self, args):
        Words(args, "fix adapt").need(2)
        self.nevery = inumeric(args[0])
        if self.nevery < 0:
            raise LammpsError(f"Illegal fix adapt every value {self.nevery}")
        i = 1
        while i < len(args) and args[i] in ATTRIBUTE_WORDS:
            if i + ATTRIBUTE_WORDS[args[i]] > len(args):
                raise missing(f"fix adapt {args[i]}")
            i += ATTRIBUTE_WORDS[args[i]]
        if i == 1:
            raise LammpsError("Nothing to adapt in fix adapt command")
        self.adapts: list[_Adapt] = []
        self.discflag = False
        ntypes = self.system.atoms.ntypes
        i = 1
        while i < len(args) and args[i] in ATTRIBUTE_WORDS:
            which = args[i]
            if which == "pair":
                bounds(args[i + 3], 1, ntypes)
                bounds(args[i + 4], 1, ntypes)
                self.adapts.append(_Adapt("pair", _variable(args[i + 5]), args[i + 2],
                                          args[i + 1]))
            elif which in ("bond", "angle"):
                # no bond or angle types exist in the atom styles pylmp models
                bounds(args[i + 3], 1, 0)
            elif which == "kspace":
                self.adapts.append(_Adapt("kspace", _variable(args[i + 1])))
            else:
                attribute = args[i + 1]
                if attribute not in ("diameter", "diameter/disc", "charge"):
                    raise LammpsError(f"Unsupported per-atom property {attribute} for fix "
                                      "adapt")
                if attribute != "charge":
                    self.discflag = attribute == "diameter/disc"
                    attribute = "diameter"
                self.adapts.append(_Adapt("atom", _variable(args[i + 2]), attribute))
            i += ATTRIBUTE_WORDS[which]
        self.flags = {"reset": False, "scale": False, "mass": True}
        options(Words(args, "fix adapt", pos=i),
                {key: value(self.flags, key, Words.logical, f"fix adapt {key}")
                 for key in self.flags}, "Unknown fix adapt keyword {word}")
        params = {a.param for a in self.adapts if a.which == "atom"}
        self.diam_flag, self.chgflag = "diameter" in params, "charge" in params
        self.previous = {"diameter": 1.0, "charge": 1.0}
        self._stored = {}
        if self.flags["reset"]:
            self._store_originals()

    def _store_originals(self) -> None:
        """FixAdapt::post_constructor: the group's radii and charges now (0 elsewhere), kept
        with the atoms."""
        atoms = self.system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        for param, column in (("diameter", "radius"), ("charge", "q")):
            wanted = self.diam_flag if param == "diameter" else self.chgflag
            have = (self.system.atom_style == "sphere" if param == "diameter"
                    else atoms.has("q"))
            if not (wanted and have):
                continue
            name = atoms.extra_name(f"fix adapt {self.id} {param}")
            stored = atoms.add_extra(name, np.float64)
            stored[:] = np.where(chosen, self._column(column), 0.0)
            self._stored[param] = name

    def _column(self, name: str) -> np.ndarray:
        atoms = self.system.atoms
        return atoms.radius[: atoms.n] if name == "radius" else atoms.optional("q")

    def init(self) -> None:
        system = self.system
        if self.diam_flag and system.atom_style == "sphere" and not system.radvary:
            raise LammpsError("Fix adapt changes atom radii but atom_style sphere is not "
                              "dynamic")
        variables = self.lmp.variables
        for adapt in self.adapts:
            if not variables.exists(adapt.var):
                raise LammpsError(f"Variable name {adapt.var} for fix adapt does not exist")
            if not variables.is_equal_style(adapt.var):
                raise LammpsError(f"Variable {adapt.var} for fix adapt is invalid style")
            if adapt.which == "pair":
                self._pair(adapt)
            elif adapt.which == "kspace":
                raise LammpsError("Fix adapt expected a kspace style but none was defined")
            elif adapt.param == "diameter":
                # each run's scale starts over (LAMMPS keeps it only across a restart)
                self.previous["diameter"] = 1.0
                if system.atom_style != "sphere":
                    raise LammpsError("Fix adapt requires atom attribute diameter")
                if self.discflag and system.dimension != 2:
                    raise LammpsError("Fix adapt requires 2d simulation")
            else:
                if not system.atoms.has("q"):
                    raise LammpsError("Fix adapt requires atom attribute charge")
                self.previous["charge"] = 1.0

    def _pair(self, adapt: _Adapt) -> None:
        """Force::pair_match of the style (``style:N`` for the Nth instance in a hybrid);
        the styles pylmp has extract no parameter."""
        name, _, nsub_word = adapt.pstyle.partition(":")
        nsub = inumeric(nsub_word) if nsub_word else 0
        pair = self.system.pair
        styles = [pair] if pair is not None and not hasattr(pair, "styles") else \
            list(getattr(pair, "styles", []))
        matches = [s for s in styles if s.style_name == name]
        found = (matches[nsub - 1] if 0 < nsub <= len(matches) else None) if nsub else \
            (matches[0] if len(matches) == 1 else None)
        if found is None:
            raise LammpsError(f"Fix adapt pair style {name} not found")
        raise LammpsError(f"Fix adapt pair style {adapt.pstyle} param {adapt.param} not "
                          "supported")

    def setup_pre_force(self) -> None:
        self._change()

    def pre_force(self) -> None:
        if self.nevery and self.system.ntimestep % self.nevery == 0:
            self._change()

    def _change(self) -> None:
        """FixAdapt::change_settings for the atom attributes."""
        system = self.system
        virial_steps.clearstep_compute(system)
        atoms = system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        scaled = self.flags["scale"]
        for adapt in self.adapts:
            v = float(self.lmp.variables.evaluate(adapt.var))
            if adapt.param == "diameter":
                radius, rmass = atoms.radius[: atoms.n], atoms.rmass[: atoms.n]
                scale = v / self.previous["diameter"] if scaled else 0.5 * v / radius[chosen]
                if self.flags["mass"]:
                    rmass[chosen] *= self._volume_ratio(scale)
                if scaled:
                    radius[chosen] *= scale
                else:
                    radius[chosen] = 0.5 * v
            else:
                q = atoms.optional("q")
                if scaled:
                    q[chosen] *= v / self.previous["charge"]
                else:
                    q[chosen] = v
            if scaled:
                self.previous[adapt.param] = v
        if self.diam_flag:
            self._forward_radii()
        virial_steps.addstep_compute(system, system.ntimestep + self.nevery)

    def _forward_radii(self) -> None:
        """The ghosts' radii and masses as well (LAMMPS's loop covers them; atom_style
        sphere 1 forwards both every step): the neighbor list's copies, which the pair
        kernel reads, follow their owners."""
        nlist = self.lmp.neighbor.list
        if nlist is None or len(nlist.radius) != nlist.nlocal + nlist.nghost:
            return
        atoms = self.system.atoms
        rows = np.concatenate([np.arange(nlist.nlocal), owners(nlist.src, nlist.nlocal)])
        nlist.radius[:] = atoms.radius[rows]
        nlist.rmass[:] = atoms.rmass[rows]

    def _volume_ratio(self, scale):
        return scale * scale if self.discflag else scale * scale * scale

    def post_run(self) -> None:
        """FixAdapt::restore_settings, with reset yes."""
        if not self.flags["reset"]:
            return
        atoms = self.system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        if self.diam_flag and "diameter" in self._stored:
            stored = atoms.extra[self._stored["diameter"]][: atoms.n]
            radius, rmass = atoms.radius[: atoms.n], atoms.rmass[: atoms.n]
            if self.flags["mass"]:
                scale = (self.previous["diameter"] if self.flags["scale"]
                         else stored[chosen] / radius[chosen])
                rmass[chosen] *= self._volume_ratio(scale)
            radius[chosen] = stored[chosen]
        if self.chgflag and "charge" in self._stored:
            stored = atoms.extra[self._stored["charge"]][: atoms.n]
            atoms.optional("q")[chosen] = stored[chosen]

    def unfix(self) -> None:
        for name in self._stored.values():
            self.system.atoms.extra.pop(name, None)
