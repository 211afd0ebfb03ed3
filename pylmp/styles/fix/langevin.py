"""fix langevin Tstart Tstop damp seed [keywords]: a Langevin thermostat, the drag -m v/damp
plus a uniform random force of the fluctuation-dissipation size on each atom of the group,
added after the other forces (src/fix_langevin.cpp, 22 Jul 2025). Tstart may be an equal- or
atom-style variable (v_name); otherwise the target ramps from Tstart to Tstop over the run.
The random numbers come from LAMMPS's Marsaglia generator seeded with seed + rank (rank 0),
three per atom in atom order, then three per sphere for ``omega yes``, so a run repeats
LAMMPS's forces bit for bit.

Keywords: ``scale type ratio`` (damping of that type divided by ratio), ``omega yes`` (the
spheres' rotation thermostatted too), ``tally yes`` (the scalar is the energy the thermostat
took out, cumulative over the run), ``zero yes`` (the random forces sum to zero),
``angmom`` (ellipsoids: LAMMPS refuses it for spheres, as pylmp does) and ``gjf`` (the
Gronbech-Jensen/Farago integrator, not modelled). ``fix_modify temp ID`` removes that
temperature compute's bias (e.g. temp/deform's streaming) from the velocities first."""

from __future__ import annotations

import math

import numpy as np

from ... import virial_steps
from ...arguments import Words, options
from ...engine.random_mars import RanMars
from ...engine.thermostat import langevin_forces, langevin_torques, power
from ...errors import LammpsError
from ...hooks import END_OF_STEP, POST_FORCE
from ...numeric import inumeric, logical, numeric
from ...registry import style
from ..base import Fix
from .nve import FTM2V
from .nve_sphere import SPHERE_INERTIA


@style("fix", "langevin")
class FixLangevin(Fix):
    dynamic_group_allow = True
    hooks = (POST_FORCE, END_OF_STEP)
    scalar_flag = True
    extscalar = True
    ecouple_flag = True   # its tally is thermo's ecouple

    def settings(self, args):
        if len(args) < 4:
            raise LammpsError("Illegal fix langevin command")
        self.tvar = args[0][2:] if args[0].startswith("v_") else None
        self.t_start = 0.0 if self.tvar else numeric(args[0])
        self.t_target = self.t_start
        self.t_stop = numeric(args[1])
        self.t_period = numeric(args[2])
        seed = inumeric(args[3])
        if self.t_period <= 0.0:
            raise LammpsError("Fix langevin period must be > 0.0")
        if seed <= 0:
            raise LammpsError("Illegal fix langevin command")
        self.random = RanMars(seed)   # seed + comm->me, one rank
        ntypes = self.system.atoms.ntypes
        self.ratio = np.ones(ntypes + 1)
        self.oflag = self.tally = self.zero = False
        self.ascale = 0.0
        options(Words(args, "fix langevin", pos=4),
                {"angmom": self._read_angmom, "gjf": self._read_gjf,
                 "omega": self._flag("oflag"), "scale": self._read_scale,
                 "tally": self._flag("tally"), "zero": self._flag("zero")},
                "Illegal fix langevin command")
        self.tstyle = "constant"
        self.temperature = None
        self.energy = 0.0
        self.energy_onestep = 0.0
        self.flangevin = None

    def _flag(self, name):
        def read(words: Words) -> None:
            if not words:
                raise LammpsError("Illegal fix langevin command")
            setattr(self, name, logical(words.word()))
        return read

    def _read_angmom(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal fix langevin command")
        value = words.word()
        self.ascale = 0.0 if value == "no" else numeric(value)

    def _read_gjf(self, words: Words) -> None:
        if not words:
            raise LammpsError("Illegal fix langevin command")
        value = words.word()
        if value in ("vhalf", "vfull"):
            raise LammpsError(f"Fix langevin gjf {value} exists in LAMMPS but is not "
                              "modelled by pylmp")
        if value != "no":
            raise LammpsError("Illegal fix langevin command")

    def _read_scale(self, words: Words) -> None:
        if len(words) < 2:
            raise LammpsError("Illegal fix langevin command")
        itype = inumeric(words.word())
        scale = numeric(words.word())
        if itype <= 0 or itype >= len(self.ratio):
            raise LammpsError("Illegal fix langevin command")
        self.ratio[itype] = scale

    def modify_param(self, words: list[str]) -> int:
        if words[0] != "temp":
            return 0
        if len(words) < 2:
            raise LammpsError("Illegal fix_modify command")
        temperature = self.system.computes.get(words[1])
        if temperature is None:
            raise LammpsError("Could not find fix_modify temperature ID")
        if not temperature.tempflag:
            raise LammpsError("Fix_modify temperature ID does not compute temperature")
        if temperature.group != self.group:
            self.lmp.out.warning("Group for fix_modify temp != fix group")
        self.temperature = temperature
        return 2

    def init(self) -> None:
        system = self.system
        if self.ascale:
            raise LammpsError("Fix langevin angmom requires atom style ellipsoid")
        if self.tvar is not None:
            self.tstyle = self.variable_style(
                self.tvar, f"Variable name {self.tvar} for fix langevin does not exist",
                f"Variable {self.tvar} for fix langevin is invalid style")
        if self.oflag:
            a = system.atoms
            chosen = (a.mask[:a.n] & self.groupbit) != 0
            if (a.radius[:a.n][chosen] == 0.0).any():
                raise LammpsError("Fix langevin omega requires extended particles")
        self.tbias = self.temperature is not None and bool(self.temperature.tempbias)

    def setup(self) -> None:
        self.post_force()

    def _target(self, selected: np.ndarray) -> np.ndarray:
        """compute_target: sqrt of this step's target temperature for each atom."""
        system = self.system
        n = len(selected)
        if self.tstyle == "constant":
            run = system.run_state
            delta = float(system.ntimestep - run.begin)
            if delta != 0.0:
                delta /= run.end - run.begin
            self.t_target = self.t_start + delta * (self.t_stop - self.t_start)
            return np.full(n, math.sqrt(self.t_target))
        variables = self.lmp.variables
        virial_steps.clearstep_compute(system)
        if self.tstyle == "equal":
            self.t_target = variables.evaluate(self.tvar)
            if self.t_target < 0.0:
                raise LammpsError("Fix langevin variable returned negative temperature")
            tsqrt = np.full(n, math.sqrt(self.t_target))
        else:
            tforce = np.asarray(variables.compute_atom(self.tvar, self.groupbit),
                                dtype=np.float64)[:n]
            if (tforce[selected] < 0.0).any():
                raise LammpsError("Fix langevin variable returned negative temperature")
            tsqrt = np.sqrt(np.where(selected, tforce, 0.0))
        virial_steps.addstep_compute(system, system.ntimestep + 1)
        return tsqrt

    def post_force(self) -> None:
        system = self.system
        units = system.units
        a = system.atoms
        n = a.n
        selected = (a.mask[:n] & self.groupbit) != 0
        tsqrt = self._target(selected)
        count = int(selected.sum())
        if self.zero and count == 0:
            raise LammpsError("Cannot zero Langevin force of 0 atoms")
        if self.flangevin is None or len(self.flangevin) != n:
            self.flangevin = np.zeros((n, 3))
        ratio = self.ratio[a.type[:n]]
        if self.tbias:
            self.temperature.compute_scalar()
            self.temperature.remove_bias_all()
        draws = self.random.uniform_many(3 * count)
        langevin_forces(a.v[:n], a.f[:n], a.rmass[:n], ratio, tsqrt, selected, draws,
                        self.t_period, system.dt, units.boltz, units.mvv2e, FTM2V, 24.0,
                        self.tbias, self.flangevin, self.zero)
        if self.tbias:
            self.temperature.restore_bias_all()
        if self.oflag:
            spheres = int((selected & (a.radius[:n] > 0.0)).sum())
            draws = self.random.uniform_many(3 * spheres)
            langevin_torques(a.omega[:n], a.torque[:n], a.radius[:n], a.rmass[:n], ratio,
                             tsqrt, selected, draws, self.t_period, system.dt, units.boltz,
                             units.mvv2e, FTM2V, SPHERE_INERTIA)

    def end_of_step(self) -> None:
        if not self.tally:
            return
        a = self.system.atoms
        n = a.n
        selected = (a.mask[:n] & self.groupbit) != 0
        self.energy_onestep = power(self.flangevin, a.v[:n], selected)
        self.energy += self.energy_onestep * self.system.dt

    def compute_scalar(self) -> float:
        if not self.tally or self.flangevin is None:
            return 0.0
        system = self.system
        a = system.atoms
        n = a.n
        run = system.run_state
        if run is not None and system.ntimestep == run.begin:
            # the very first transfer, half a step's worth
            selected = (a.mask[:n] & self.groupbit) != 0
            self.energy_onestep = power(self.flangevin, a.v[:n], selected)
            self.energy = 0.5 * self.energy_onestep * system.dt
        return -(self.energy - 0.5 * self.energy_onestep * system.dt)
