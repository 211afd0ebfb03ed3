"""The compiled region queries (Region::match and Region::surface for many points at once
(src/region.cpp; src/region_block.cpp, region_sphere.cpp, region_cylinder.cpp,
region_cone.cpp, region_plane.cpp, region_prism.cpp surface_interior / surface_exterior /
inside; region_union.cpp, region_intersect.cpp) with the arithmetic of the numpy versions in
pylmp/styles/region/ (each style's ``surface_interior`` / ``surface_exterior``), which are
LAMMPS's: the same operations in the same order, so the contacts are bit-identical): the
layout of their region programs, here, and the kernels, in pylmp.engine.region_queries.

A region is a *program*: ``kind`` (PRIMITIVE, UNION or INTERSECT), the combination's own side
and open flag, and one row per primitive region in ``flags`` (n, NI) and ``F`` (n, NF):

  flags  STYLE, INTERIOR, OPENFLAG, OPEN..OPEN+5 (open faces, the style's internal order),
         MOVE, ROTATE, AXIS, DIM1, DIM2 (cylinder/cone: the axis and transverse dims),
         CAP_DIM (cone: the end caps' delta component), CMAX (iwall offset of the next one)
  F      DISP (dx, dy, dz), SIN_FWD, COS_FWD, SIN_INV, COS_INV (sin/cos of theta, -theta),
         POINT (3), RUNIT (3), then the style's shape from PARAMS (see each style's
         ``kernel_shape`` in pylmp/styles/region/)

A point's contacts come out in LAMMPS's order: per sub-region, interior before exterior for
open regions, face by face.

The kernels are imported when surface_contacts is first used, so a deck whose regions are never
asked for a surface (fix pour's insertion region, create_box's) does not load them.
"""

from __future__ import annotations

import numpy as np

PRIMITIVE, UNION, INTERSECT = 0, 1, 2
BLOCK, SPHERE, CYLINDER, CONE, PLANE, PRISM = range(6)

# ints columns
STYLE, INTERIOR, OPENFLAG, OPEN, MOVE, ROTATE, AXIS, DIM1, DIM2, CAP_DIM, CMAX = (
    0, 1, 2, 3, 9, 10, 11, 12, 13, 14, 15)
NI = 16
# floats columns
DISP, SIN_FWD, COS_FWD, SIN_INV, COS_INV, POINT, RUNIT, PARAMS = 0, 3, 4, 5, 6, 7, 10, 16
NF = PARAMS + 80

BIG_DSQ = 1.0e20
# block: lo (3), hi (3), then per face 4 corners (12 values each)
BLOCK_LO, BLOCK_HI, BLOCK_CORNERS = PARAMS, PARAMS + 3, PARAMS + 6
# prism: xlo ylo zlo, hinv (6), corners (8 x 3), face normals (6 x 3)
PRISM_LO, PRISM_HINV, PRISM_CORNERS, PRISM_FACE = PARAMS, PARAMS + 3, PARAMS + 9, PARAMS + 33
# the three corners of the two triangles of each prism face (pylmp/styles/region/prism.py)
PRISM_TRIANGLES = np.array([(0, 1, 3), (0, 3, 2), (4, 7, 5), (4, 6, 7), (0, 4, 5), (0, 5, 1),
                            (2, 7, 6), (2, 3, 7), (2, 6, 4), (2, 4, 0), (1, 5, 7), (1, 7, 3)],
                           dtype=np.int64)


# a point's contacts, one row each: LAMMPS's r, delx/dely/delz, radius, iwall, varflag
B_R, B_DX, B_DY, B_DZ, B_RAD, B_IWALL, B_VARFLAG = range(7)
NB = 7


def __getattr__(name: str):
    """The compiled queries (surface_contacts), from pylmp.engine.region_queries on first use."""
    if name == "surface_contacts":
        from .region_queries import surface_contacts

        return surface_contacts
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
