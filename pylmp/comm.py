"""The ghost-atom cutoff (src/comm.cpp Comm::get_comm_cutoff) and CommBrick::setup's warning
when there would be no ghost atoms (src/comm_brick.cpp). The newton and comm_modify commands
that set it are in pylmp.commands.comm."""

from __future__ import annotations


def comm_cutoff(lmp) -> float:
    """Comm::get_comm_cutoff: the larger of the neighbor cutoff and comm_modify cutoff."""
    return max(float(getattr(lmp.neighbor, "cutneighmax", 0.0) or 0.0),
               lmp.system.comm_cutoff or 0.0)


def warn_zero_comm_cutoff(lmp) -> None:
    """CommBrick::setup's warning when ghost atoms would not exist at all."""
    if comm_cutoff(lmp) == 0.0:
        lmp.out.warning("Communication cutoff is 0.0. No ghost atoms will be generated. "
                        "Energies and forces may be wrong and atoms may get lost.")
