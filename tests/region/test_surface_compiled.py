"""The compiled region queries (pylmp/engine/region_kernels.py) against the styles' numpy
versions, which the LAMMPS tests check: every contact field bit-identical, for every case of
test_surface_lammps (styles, sides, open faces, union/intersect, moving, rotating and
variable regions), and fix wall/gran/region's match-and-surface pass equal to match_points
followed by surface."""

import numpy as np
import pytest
from region_harness import BOX, pylmp_with
from test_surface_lammps import CASES

from pylmp.engine import region_kernels
from pylmp.styles.region import geometry, union

FIELDS = ("atom", "r", "delta", "radius", "iwall", "varflag")


@pytest.fixture
def numpy_regions(monkeypatch):
    """A switch to the numpy queries: no region is compiled while it is on."""
    def numpy_only():
        monkeypatch.setattr(geometry.GeometricRegion, "kernel_program", lambda self: None)
        monkeypatch.setattr(union.CombinedRegion, "kernel_program", lambda self: None)
    return numpy_only


def _region_after(commands: str, steps: int):
    lmp = pylmp_with(BOX + commands)
    region = lmp.system.regions["R"]
    for step in range(steps + 1):
        lmp.system.ntimestep = step
        region.prematch()
    return region


@pytest.mark.parametrize("case", sorted(CASES))
def test_compiled_contacts_are_the_numpy_contacts(case, numpy_regions):
    commands, steps = CASES[case]
    region = _region_after(commands, steps)
    rng = np.random.default_rng(11)
    x = rng.uniform(0.0, 10.0, size=(400, 3))
    cutoff = rng.uniform(0.1, 2.0, len(x))
    # points on the faces, edges and corners of the bounding cube of the scene too
    grid = np.array(np.meshgrid(*[np.linspace(1.0, 9.0, 9)] * 3)).reshape(3, -1).T
    x = np.concatenate([x, grid])
    cutoff = np.concatenate([cutoff, np.full(len(grid), 1.5)])
    compiled = region.surface(x, cutoff)
    program = region.kernel_program()    # None for a nested union: its sub-regions' are
    if program is not None:
        kind, interior, openflag, ints, floats, capacity = program
        wall_pass = region_kernels.surface_contacts(kind, interior, openflag, ints, floats, x,
                                                    cutoff, np.arange(len(x)), True, capacity)
    assert len(compiled) > 20
    numpy_regions()
    reference = region.surface(x, cutoff)
    for field in FIELDS:
        assert np.array_equal(getattr(compiled, field), getattr(reference, field)), field
    if program is None:
        return
    # the wall's pass: the matched rows, then their contacts
    matched, counts, point, r, delta, radius, iwall, varflag = wall_pass
    rows = np.flatnonzero(region.match_points(x))
    assert np.array_equal(matched, rows)
    found = region.surface(x[rows], cutoff[rows])
    assert np.array_equal(counts, found.count(len(rows)))
    for field, value in zip(FIELDS, (point, r, delta, radius, iwall, varflag)):
        assert np.array_equal(value, getattr(found, field)), field


def test_nested_combinations_use_the_numpy_queries():
    region = _region_after(CASES["nested"][0], 0)
    assert region.kernel_program() is None
    assert region.regions[0].kernel_program() is not None
