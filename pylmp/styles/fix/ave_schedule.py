"""When the fix ave/* styles sample: the nextvalid() of FixAveAtom, FixAveChunk, FixAveTime."""


def next_valid(step: int, nevery: int, nrepeat: int, nfreq: int, startstep: int = 0) -> int:
    """The first step of the Nrepeat samples (Nevery apart) that end on the next multiple of
    Nfreq at or after ``startstep``: this step itself when it is such a multiple and Nrepeat
    is 1."""
    nvalid = (step // nfreq) * nfreq + nfreq
    while nvalid < startstep:
        nvalid += nfreq
    if nvalid - nfreq == step and nrepeat == 1:
        nvalid = step
    else:
        nvalid -= (nrepeat - 1) * nevery
    if nvalid < step:
        nvalid += nfreq
    return nvalid
