"""region ID style args ... | region ID delete"""

from __future__ import annotations

from ..errors import LammpsError
from ..registry import command, lookup_style


@command("region")
def region(lmp, args: list[str]) -> None:
    if len(args) < 2:
        raise LammpsError("Illegal region command: missing argument(s)")
    regions = lmp.system.regions
    region_id, name = args[0], args[1]
    if name == "delete":
        if region_id not in regions:
            raise LammpsError(f"Delete region {region_id} does not exist")
        del regions[region_id]
        return
    if region_id in regions:
        raise LammpsError(f"Reuse of region ID {region_id}")
    cls = lookup_style("region", name)
    regions[region_id] = cls(lmp, region_id, args[2:])


def find_region(lmp, region_id: str, message: str):
    """The region called ``region_id``, else LammpsError(message)."""
    found = lmp.system.regions.get(region_id)
    if found is None:
        raise LammpsError(message)
    return found
