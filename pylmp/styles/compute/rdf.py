"""compute ID group rdf Nbin [itype jtype ...] [cutoff Rc]: the radial distribution function
g(r) and the coordination number of the group's atoms, per type pair histogram, in Nbin
bins out to the pair style's largest cutoff or Rc (src/compute_rdf.cpp, 22 Jul 2025). A
global array: the bin centers, then g(r) and coord(r) of each histogram. The pair counts
are integers, so the order the pairs are visited in does not matter; the normalisation
follows LAMMPS's expressions, with the type counts taken again when atoms come or go."""

from __future__ import annotations

import numpy as np

from ...arguments import Words
from ...engine import local_lists
from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import bounds
from ...registry import style
from .common import LammpsCompute
from .occasional import current_list, pair_cutforce

MY_PI = 3.14159265358979323846


@style("compute", "rdf")
class ComputeRDF(LammpsCompute):
    array_flag = True

    def settings(self, args):
        self.nbin = Words(args, "compute rdf").int()
        if self.nbin < 1:
            raise LammpsError("Number of bins for compute rdf must be > 0")
        rest = args[1:]
        split = rest.index("cutoff") if "cutoff" in rest else len(rest)
        type_words, keywords = rest[:split], Words(rest, "compute rdf", pos=split)
        self.cutoff_user = 0.0
        while keywords:
            key = keywords.word()
            if key != "cutoff":
                raise LammpsError(f"Unknown compute rdf keyword {key}")
            self.cutoff_user = keywords.float("compute rdf cutoff")
        self.cutflag = self.cutoff_user > 0.0
        if len(type_words) % 2:
            raise LammpsError("Must provide atom types in pairs for compute rdf command")
        ntypes = self.system.atoms.ntypes
        if not type_words:
            self.ranges = [((1, ntypes), (1, ntypes))]
        else:
            self.ranges = []
            for k in range(0, len(type_words), 2):
                ilo, ihi = bounds(type_words[k], 1, ntypes)
                jlo, jhi = bounds(type_words[k + 1], 1, ntypes)
                self.ranges.append(((ilo, ihi), (jlo, jhi)))
        self.npairs = len(self.ranges)
        self.size_array_rows = self.nbin
        self.size_array_cols = 1 + 2 * self.npairs
        # the histograms each type pair counts in (rdfpair, nrdfpair)
        self.nhisto_of = np.zeros((ntypes + 1, ntypes + 1), np.int64)
        self.histo_of = np.zeros((self.npairs, ntypes + 1, ntypes + 1), np.int64)
        for m, ((ilo, ihi), (jlo, jhi)) in enumerate(self.ranges):
            for i in range(ilo, ihi + 1):
                for j in range(jlo, jhi + 1):
                    self.histo_of[self.nhisto_of[i, j], i, j] = m
                    self.nhisto_of[i, j] += 1
        self.array = np.zeros((self.nbin, self.size_array_cols))
        self.natoms_old = -1

    def init(self) -> None:
        super().init()
        system = self.system
        pair = system.pair
        if pair is None and not self.cutflag:
            raise LammpsError("Compute rdf requires a pair style be defined or cutoff "
                              "specified")
        if self.cutflag:
            skin = system.skin
            cutghost = max(pair_cutforce(pair) + skin if pair is not None else 0.0,
                           system.comm_cutoff or 0.0)
            if self.cutoff_user + skin > cutghost:
                raise LammpsError(f"Compute rdf cutoff plus skin {fmt(self.cutoff_user + skin)} "
                                  f"exceeds ghost atom range {fmt(cutghost)} - use "
                                  "comm_modify cutoff command to increase it")
            self.delr = self.cutoff_user / self.nbin
        else:
            self.delr = pair_cutforce(pair) / self.nbin
        self.delrinv = 1.0 / self.delr
        self.array[:, 0] = (np.arange(self.nbin) + 0.5) * self.delr
        self.natoms_old = system.atoms.n
        self._norm()

    def _norm(self) -> None:
        """init_norm: how many atoms of each histogram's I and J types the group holds."""
        a = self.system.atoms
        n = a.n
        chosen = a.type[:n][(a.mask[:n] & self.groupbit) != 0]
        typecount = np.bincount(chosen, minlength=a.ntypes + 1)
        self.icount, self.jcount, self.duplicates = [], [], []
        for (ilo, ihi), (jlo, jhi) in self.ranges:
            self.icount.append(int(typecount[ilo:ihi + 1].sum()))
            self.jcount.append(int(typecount[jlo:jhi + 1].sum()))
            self.duplicates.append(int(typecount[max(ilo, jlo):min(ihi, jhi) + 1].sum()))

    def compute_array(self) -> np.ndarray:
        system = self.system
        if system.atoms.n != self.natoms_old or self.dynamic_user \
                or self.group in system.groups.dynamic:
            self.natoms_old = system.atoms.n
            self._norm()
        self.invoked_array = system.ntimestep
        nlist = current_list(self.lmp, "rdf")
        cut = self.nbin * self.delr
        ntypes = system.atoms.ntypes
        ex_type, ex1, ex2 = nlist.exclusions
        first, jlist = local_lists.build_full(
            nlist.xall, nlist.type, nlist.mask, nlist.nlocal,
            np.full((ntypes + 1, ntypes + 1), cut * cut), cut, ex_type, ex1, ex2)
        hist = local_lists.rdf_histogram(first, jlist, nlist.xall, nlist.type, nlist.mask,
                                         nlist.nlocal, self.groupbit, self.histo_of,
                                         self.nhisto_of, self.delrinv, self.nbin,
                                         self.npairs)
        prd = system.box.prd
        if system.dimension == 3:
            constant = 4.0 * MY_PI / (3.0 * prd[0] * prd[1] * prd[2])
        else:
            constant = MY_PI / (prd[0] * prd[1])
        delr = self.delr
        for m in range(self.npairs):
            icount, jcount = self.icount[m], self.jcount[m]
            normfac = float(jcount) - float(self.duplicates[m]) / icount if icount > 0 \
                else 0.0
            ncoord = 0.0
            for ibin in range(self.nbin):
                rlower = ibin * delr
                rupper = (ibin + 1) * delr
                if system.dimension == 3:
                    vfrac = constant * (rupper * rupper * rupper - rlower * rlower * rlower)
                else:
                    vfrac = constant * (rupper * rupper - rlower * rlower)
                if vfrac * normfac != 0.0:
                    gr = hist[m, ibin] / (vfrac * normfac * icount)
                else:
                    gr = 0.0
                if icount != 0:
                    ncoord += gr * vfrac * normfac
                self.array[ibin, 1 + 2 * m] = gr
                self.array[ibin, 2 + 2 * m] = ncoord
        return self.array
