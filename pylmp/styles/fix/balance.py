"""fix balance Nfreq thresh style args keyword value ...: dynamic load balancing
(src/fix_balance.cpp), styles ``shift dims Niter stopthresh``, ``rcb`` and ``report``.

On one rank the imbalance factor is always 1, so a rebalance happens exactly when thresh < 1,
at setup and then every Nfreq steps (Nfreq 0: setup only); it moves nothing. Its outputs are
LAMMPS's on one rank: the scalar is the imbalance after the last rebalance (0 before any), the
vector the maximal load per rank (the summed atom weights), the iterations of the last
rebalance (shift: one per dimension, as the fix passes its own threshold as the stopping
one), and the imbalance before it. Each rebalance writes the subdomain to the ``out`` file.
With Nfreq > 0 it forces a neighbor list rebuild every Nfreq steps, as LAMMPS's does."""

from __future__ import annotations

from ... import domain
from ...balance import Balance, check_shift_string, shift_iterations
from ...comm import warn_zero_comm_cutoff
from ...errors import LammpsError
from ...formatting import fmt
from ...hooks import PRE_EXCHANGE, PRE_NEIGHBOR
from ...numeric import inumeric, numeric
from ...registry import style
from ..base import Fix


@style("fix", "balance")
class FixBalance(Fix):
    pre_exchange_migrate = True
    hooks = (PRE_EXCHANGE, PRE_NEIGHBOR)
    scalar_flag = True
    vector_flag = True
    size_vector = 3
    extscalar = False
    extvector = False

    def settings(self, args):
        system = self.system
        if len(args) < 3:
            raise LammpsError("Illegal fix balance command: missing argument(s)")
        self.nevery = inumeric(args[0])
        if self.nevery < 0:
            raise LammpsError(f"Illegal fix balance nevery value {self.nevery}")
        self.thresh = numeric(args[1])
        self.lbstyle = args[2]
        if self.lbstyle not in ("shift", "rcb", "report"):
            raise LammpsError(f"Unknown fix balance style {self.lbstyle}")
        i = 3
        self.dims = ""
        if self.lbstyle == "shift":
            if len(args) < 6:
                raise LammpsError("Illegal fix balance shift command: missing argument(s)")
            self.dims = args[3]
            if len(self.dims) > 3:
                raise LammpsError(f"Illegal fix balance shift argument {self.dims}")
            nitermax = inumeric(args[4])
            if nitermax <= 0:
                raise LammpsError(f"Illegal fix balance shift niter argument {nitermax}")
            stopthresh = numeric(args[5])
            if stopthresh < 1.0:
                raise LammpsError(
                    f"Illegal fix balance stop threshold argument {fmt(stopthresh)}")
            i = 6
            check_shift_string(self.dims, system.dimension,
                               f"Fix balance shift string {self.dims} is invalid")
        if self.lbstyle == "rcb" and getattr(system, "comm_style", "brick") != "tiled":
            raise LammpsError("Fix balance rcb cannot be used with comm_style brick")
        self.balance = Balance(self.lmp)
        self.balance.options(args, i, False)
        self.force_reneighbor = self.nevery > 0
        self.next_reneighbor = -1
        self.lastbalance = -1
        self.itercount = 0
        self.pending = False
        self.imbnow = self.imbfinal = self.imbprev = self.maxloadperproc = 0.0

    def init(self) -> None:
        self.balance.init_imbalance()

    def setup_pre_exchange(self) -> None:
        self._maybe_rebalance()

    def pre_exchange(self) -> None:
        if self.nevery and self.system.ntimestep < self.next_reneighbor:
            return
        self._maybe_rebalance()

    def _maybe_rebalance(self) -> None:
        system = self.system
        if system.ntimestep == self.lastbalance:
            return
        self.lastbalance = system.ntimestep
        domain.pbc(system)
        domain.reset_box(system)
        self.balance.set_weights()
        self.imbnow, self.maxloadperproc = self.balance.imbalance_factor()
        if self.imbnow > self.thresh:
            self.imbprev = self.imbnow
            self.itercount = shift_iterations(self.dims, self.thresh) \
                if self.lbstyle == "shift" else 0
            self.pending = True
            self.balance.dumpout(system.ntimestep)
        if self.nevery:
            self.next_reneighbor = (system.ntimestep // self.nevery) * self.nevery + self.nevery

    def setup(self) -> None:
        self._final_imbalance()

    def _final_imbalance(self) -> None:
        if not self.pending:
            return
        self.imbfinal, self.maxloadperproc = self.balance.imbalance_factor()
        self.pending = False

    def pre_neighbor(self) -> None:
        # the fix changes the subdomains, so each reneighboring sets up communication again
        # (Verlet's box_change branch), warning again about a zero cutoff; once per step
        first = next(f for f in self.system.fixes if isinstance(f, FixBalance))
        if first is self and self.system.run_state is not None:
            warn_zero_comm_cutoff(self.lmp)
        self._final_imbalance()

    def unfix(self) -> None:
        self.balance.close()

    def compute_scalar(self) -> float:
        return self.imbfinal

    def compute_vector(self, i: int) -> float:
        if i == 0:
            return self.maxloadperproc
        if i == 1:
            return float(self.itercount)
        return self.imbprev
