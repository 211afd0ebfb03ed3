"""dump ID group cfg N file mass type xs ys zs [attr ...]: AtomEye's extended CFG format, one
snapshot per file (src/dump_cfg.cpp): a header with the box matrix and the names of the
auxiliary columns (c_ID[m] written c_ID_m), then per atom its mass and element name on lines
of their own and its scaled coordinates and auxiliary values. With xsu ysu zsu the unwrapped
scaled coordinates are shrunk towards the box centre by 10 (and the header's length scale A
is 10), so images outside the box stay inside AtomEye's unit cell. Attributes, formats,
element names and the other dump_modify keywords are dump custom's."""

from __future__ import annotations

import re

import numpy as np

from ...errors import LammpsError
from ...formatting import line_format, printf
from ...registry import style
from .custom import DumpCustom

UNWRAPEXPAND = 10.0
_INDEXED = re.compile(r"^([cfv]_[^\[]*)\[([^\]]*)\]")


@style("dump", "cfg")
class DumpCFG(DumpCustom):
    def __init__(self, lmp, dump_id, group, every, filename, args):
        super().__init__(lmp, dump_id, group, every, filename, args)
        words = [field.word for field in self.fields]
        if (len(words) < 5 or words[0] != "mass" or words[1] != "type"
                or words[2] not in ("xs", "xsu") or words[3] not in ("ys", "ysu")
                or words[4] not in ("zs", "zsu")):
            raise LammpsError("Dump cfg arguments must start with 'mass type xs ys zs' or "
                              "'mass type xsu ysu zsu'")
        self.unwrap = words[2] == "xsu"
        if any((w in ("ysu", "zsu")) != self.unwrap for w in words[3:5]):
            raise LammpsError("Dump cfg arguments can not mix xs|ys|zs with xsu|ysu|zsu")
        self.auxnames = [_INDEXED.sub(r"\1_\2", w) for w in words[5:]]
        self.multifile_override = False   # write_dump writes one file without a "*"

    def init_style(self) -> None:
        if not self.multifile and not self.multifile_override:
            raise LammpsError("Dump cfg requires one snapshot per file")
        super().init_style()

    def header_text(self, ndump: int) -> str:
        box = self.system.box
        prd = box.hi - box.lo
        scale = UNWRAPEXPAND if self.unwrap else 1.0
        # the cell matrix's tilt rows (zero for an orthogonal box)
        xy, xz, yz = (float(t) for t in box.tilt) if box.triclinic else (0.0, 0.0, 0.0)
        text = (f"Number of particles = {ndump}\n"
                + printf("A = %g Angstrom (basic length-scale)\n", scale)
                + printf("H0(1,1) = %g A\n", prd[0])
                + "H0(1,2) = 0 A\nH0(1,3) = 0 A\n"
                + printf("H0(2,1) = %g A\n", xy)
                + printf("H0(2,2) = %g A\n", prd[1])
                + "H0(2,3) = 0 A\n"
                + printf("H0(3,1) = %g A\n", xz)
                + printf("H0(3,2) = %g A\n", yz)
                + printf("H0(3,3) = %g A\n", prd[2])
                + ".NO_VELOCITY.\n"
                + f"entry_count = {self.size_one - 2}\n")
        return text + "".join(f"auxiliary[{i}] = {name}\n"
                              for i, name in enumerate(self.auxnames))

    def pack(self, chosen: np.ndarray) -> list[np.ndarray]:
        columns = super().pack(chosen)
        names = self.typenames or ["C"] * self.system.atoms.ntypes
        columns[1] = np.array([names[t - 1] for t in columns[1].tolist()], dtype=object)
        if self.unwrap:
            for d in (2, 3, 4):
                columns[d] = (columns[d] - 0.5) / UNWRAPEXPAND + 0.5
        return columns

    def format_lines(self, columns: list[np.ndarray]) -> str:
        """Per atom: "%f \\n" of the mass, "%s \\n" of the element, then the other values."""
        formats = self.line_formats()
        line = ["%f \n", "%s \n", formats[2]] + [" " + f for f in formats[3:]]
        return line_format(line, sep="").rows(columns)
