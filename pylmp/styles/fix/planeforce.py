"""fix planeforce x y z: after the other forces, removes the component of each atom's force along
the direction (x y z), so the atoms move in planes normal to it (src/fix_planeforce.cpp)."""

from __future__ import annotations

from ...registry import style
from .lineforce import FixLineForce


@style("fix", "planeforce")
class FixPlaneForce(FixLineForce):
    dynamic_group_allow = True
    onto_line = False
