"""What fix temp/rescale and temp/berendsen share (src/fix_temp_rescale.cpp,
src/fix_temp_berendsen.cpp): a start temperature or v_name, the compute ``ID_temp`` (style temp
on the fix group) they make and delete, ``fix_modify temp``, the target of this step (the ramp
from Tstart to Tstop over the run, or the variable's value), the velocity scaling with the
temperature's bias removed, and the energy tally (scalar, thermo's ecouple, restart data)."""

from __future__ import annotations

import struct

from ... import virial_steps
from ...arguments import missing
from ...errors import LammpsError
from ...hooks import END_OF_STEP
from ...numeric import numeric
from ...registry import lookup_style
from ..base import Fix


class TempControlFix(Fix):
    hooks = (END_OF_STEP,)
    scalar_flag = True
    extscalar = True
    ecouple_flag = True
    missing_temp = "fix_modify temp"   # what a bare fix_modify temp names in its message

    def read_start(self, word: str) -> None:
        """Tstart: a number or v_name."""
        self.tstr = word[2:] if word.startswith("v_") else None
        if self.tstr is None:
            self.t_start = self.t_target = numeric(word)

    def make_temperature(self) -> None:
        self.id_temp = f"{self.id}_temp"
        computes = self.system.computes
        if self.id_temp in computes:   # Modify::add_compute
            raise LammpsError(f"Reuse of compute ID '{self.id_temp}'")
        computes[self.id_temp] = lookup_style("compute", "temp")(self.lmp, self.id_temp,
                                                                 self.group, [])
        self.tflag = True
        self.energy = 0.0

    def modify_param(self, words: list[str]) -> int:
        if words[0] != "temp":
            return 0
        if len(words) < 2:
            raise missing(self.missing_temp)
        self._release()
        self.id_temp = words[1]
        temperature = self.system.computes.get(self.id_temp)
        if temperature is None:
            raise LammpsError(f"Could not find fix_modify temperature compute {words[1]}")
        if not temperature.tempflag:
            raise LammpsError(f"Fix_modify temperature compute {words[1]} does not compute "
                              "temperature")
        if temperature.group != self.group:
            self.lmp.out.warning("Group for fix_modify temp != fix group")
        return 2

    def init(self) -> None:
        name = self.style_name
        if self.tstr is not None:
            self.variable_style(self.tstr, f"Variable name {self.tstr} for fix {name} does "
                                "not exist", f"Variable {self.tstr} for fix {name} is invalid "
                                "style", atom=False)
        self.temperature = self.system.computes.get(self.id_temp)
        if self.temperature is None:
            raise LammpsError(f"Temperature ID for fix {name} does not exist")

    def current(self) -> float | None:
        """This step's temperature, None if it has no degrees of freedom; the target is set
        (t_target) as LAMMPS sets it before scaling."""
        t_current = self.temperature.compute_scalar()
        if self.temperature.dof < 1:
            return None
        if t_current == 0.0:
            raise LammpsError(f"Computed temperature for fix {self.style_name} cannot be 0.0")
        system = self.system
        if self.tstr is None:
            run = system.run_state
            delta = float(system.ntimestep - run.begin)
            if delta != 0.0:
                delta /= run.end - run.begin
            self.t_target = self.t_start + delta * (self.t_stop - self.t_start)
        else:
            virial_steps.clearstep_compute(system)
            self.t_target = float(self.lmp.variables.evaluate(self.tstr))
            if self.t_target < 0.0:
                raise LammpsError(f"Fix {self.style_name} variable returned negative "
                                  "temperature")
            virial_steps.addstep_compute(system, system.ntimestep + self.nevery)
        return t_current

    def scale_velocities(self, factor: float) -> None:
        atoms = self.system.atoms
        chosen = (atoms.mask[: atoms.n] & self.groupbit) != 0
        biased = bool(getattr(self.temperature, "tempbias", 0))
        if biased:
            self.temperature.remove_bias_all()
        v = atoms.v[: atoms.n]
        v[chosen] = v[chosen] * factor
        if biased:
            self.temperature.restore_bias_all()

    def compute_scalar(self) -> float:
        return self.energy

    def restart_global_state(self) -> bytes:
        return struct.pack("d", self.energy)

    def restart_global_restore(self, data: bytes) -> None:
        self.energy = struct.unpack_from("d", data)[0]

    def _release(self) -> None:
        if self.tflag:
            self.system.computes.pop(self.id_temp, None)
            self.tflag = False

    def unfix(self) -> None:
        self._release()

