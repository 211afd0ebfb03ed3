"""neigh_modify exclude molecule/intra and molecule/inter (Neighbor::exclusion's molecule
rules): pairs dropped from a built list, the rest kept in their order, as LAMMPS's builds skip
them."""

from __future__ import annotations

import numpy as np

from .jit import kernel


@kernel
def drop_molecule_pairs(first, jlist, touching, molecule, mask, bits, intra):
    """The list without its pairs of atoms both in a rule's group (bits[m]) and in the same
    molecule (intra[m]) or in different ones (not intra[m])."""
    n = first.shape[0] - 1
    kept_first = np.empty_like(first)
    kept_j = np.empty_like(jlist)
    kept_touching = np.empty_like(touching)
    k = 0
    for i in range(n):
        kept_first[i] = k
        for p in range(first[i], first[i + 1]):
            j = jlist[p]
            drop = False
            for m in range(bits.shape[0]):
                if (mask[i] & bits[m]) and (mask[j] & bits[m]):
                    if (molecule[i] == molecule[j]) == intra[m]:
                        drop = True
                        break
            if not drop:
                kept_j[k] = j
                if touching.shape[0] > 0:
                    kept_touching[k] = touching[p]
                k += 1
    kept_first[n] = k
    if touching.shape[0] > 0:
        return kept_first, kept_j[:k].copy(), kept_touching[:k].copy()
    return kept_first, kept_j[:k].copy(), kept_touching[:0].copy()
