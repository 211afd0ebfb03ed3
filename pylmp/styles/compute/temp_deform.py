"""compute ID group temp/deform: the temperature after subtracting the streaming velocity a
deforming box imposes, v - (h_rate * lamda + h_ratelo) (src/compute_temp_deform.cpp)."""

from __future__ import annotations

import numpy as np

from ... import domain
from ...registry import style
from .temp import VelocityBiasTemp


@style("compute", "temp/deform")
class ComputeTempDeform(VelocityBiasTemp):
    def init(self) -> None:
        super().init()
        deform = next((f for f in self.system.fixes if f.style_name == "deform"), None)
        if deform is None:
            self.lmp.out.warning("Using compute temp/deform with no fix deform defined")
        elif deform.remap == "x":
            self.lmp.out.warning(
                "Using compute temp/deform with inconsistent fix deform remap option")

    def velocity_bias(self) -> np.ndarray:
        """The box's streaming velocity at each atom's position: the bias remove_bias takes
        from an atom's velocity."""
        system = self.system
        box = system.box
        lamda = domain.lamda_rows(system.atoms.x, box)
        rate, ratelo = box.h_rate, box.h_ratelo
        stream = np.empty_like(lamda)
        stream[:, 0] = (rate[0] * lamda[:, 0] + rate[5] * lamda[:, 1] + rate[4] * lamda[:, 2]
                        + ratelo[0])
        stream[:, 1] = rate[1] * lamda[:, 1] + rate[3] * lamda[:, 2] + ratelo[1]
        stream[:, 2] = rate[2] * lamda[:, 2] + ratelo[2]
        return stream

    def thermal_velocities(self) -> np.ndarray:
        """Each atom's velocity less the box's streaming velocity at its position."""
        return self.system.atoms.v - self.velocity_bias()
