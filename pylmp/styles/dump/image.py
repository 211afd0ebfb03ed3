"""dump ID group image N file.*.ppm|jpg|png color diameter [keywords]: a picture of the atoms
as spheres per snapshot, rendered as LAMMPS renders it (src/dump_image.cpp; the renderer is
pylmp.output.render, after src/image.cpp). Atoms are coloured by type, element or any per-atom
value dump custom knows (through a colour map, dump_modify amap) and sized by type, element,
a value or one diameter (adiam); the box edges, the axes and the sub-box (one rank: the box)
are drawn as cylinders. The camera keywords view, center, up and zoom take numbers or
equal-style variables (v_name), evaluated at every snapshot when any is a variable.

fsaa renders at twice the size and writes the means of 2x2 pixels; ssao darkens by image.cpp's
ambient occlusion pass.
Not modelled (they say so): bonds (granular atoms have none: LAMMPS's own error), grid, line,
tri, body and fix objects."""

from __future__ import annotations

import math
import re

import numpy as np

from ... import domain
from ...arguments import Words, option_count
from ...errors import LammpsError
from ...formatting import fmt
from ...numeric import inumeric, numeric
from ...output import values
from ...output.colors import (
    ELEMENT_COLOR,
    ELEMENT_DIAMETER,
    NAMED,
    TYPE_COLOR_CYCLE,
    ColorMap,
    Palette,
)
from ...output.peratom import ATTRIBUTES, OTHER_STYLE_ATTRIBUTES
from ...output.render import Image
from ...registry import style
from .custom import DumpCustom

TYPE, ELEMENT, ATTRIBUTE, NUMERIC = "type", "element", "attribute", "numeric"
_FIELD = re.compile(r"^(c|f|v|i|d|i2|d2)_\S")
_ILLEGAL = "Illegal dump image command"
_ILLEGAL_MODIFY = "Illegal dump_modify command"
_IMAGE_FORMATS = {".jpg": "JPEG", ".jpeg": "JPEG", ".png": "PNG"}
# how many values each dump image keyword takes
_VALUE_COUNTS = {"atom": 1, "adiam": 1, "bond": 2, "grid": 1, "line": 2, "tri": 3, "body": 3,
                 "fix": 4, "size": 2, "view": 2, "center": 4, "up": 3, "zoom": 1, "box": 2,
                 "axes": 3, "subbox": 2, "shiny": 1, "fsaa": 1, "ssao": 3}


def _field_count(args: list[str]) -> int:
    """How many leading words are dump custom attributes (DumpCustom::parse_fields stops at
    the first word that is none; the rest are dump image keywords)."""
    for n, word in enumerate(args):
        if not (word in ATTRIBUTES or word == "element" or word in OTHER_STYLE_ATTRIBUTES
                or _FIELD.match(word)):
            return n
    return len(args)


def _not_modelled(what: str) -> LammpsError:
    return LammpsError(f"{what} exists in LAMMPS but is not modelled by pylmp")


@style("dump", "image")
class DumpImage(DumpCustom):
    binary = True

    def __init__(self, lmp, dump_id, group, every, filename, args):
        if not args:
            raise LammpsError(f"No dump {self.style_label()} arguments specified")
        if filename.endswith(".bin") or "%" in filename:
            raise LammpsError(f"Invalid dump image filename {filename}")
        nfield = _field_count(args)
        if nfield == 0:
            raise LammpsError("Dump image command is missing attributes for color and size")
        try:
            super().__init__(lmp, dump_id, group, every, filename, args[:nfield])
        except LammpsError as err:
            # DumpCustom's messages name the style of the dump (here image or movie)
            raise LammpsError(err.message.replace("dump custom", f"dump {self.style_label()}"))
        if nfield != 2:
            raise LammpsError("Dump image command is missing attributes for color and size")
        suffix = filename[filename.rfind("."):].lower() if "." in filename else ""
        self.file_format = _IMAGE_FORMATS.get(suffix, "PPM")
        self.multifile_override = False
        self.acolor = {"type": TYPE, "element": ELEMENT}.get(args[0], ATTRIBUTE)
        self.adiam = {"type": TYPE, "element": ELEMENT}.get(args[1], ATTRIBUTE)
        self.adiam_value = 1.0
        self.image = Image()
        self.palette = Palette()
        self.maps = [ColorMap(self.palette), ColorMap(self.palette)]   # atoms, grid cells
        self.boxcolor = NAMED["yellow"]
        if self.system.dimension == 2:
            self.image.theta = self.image.phi = 0.0
            self.image.up = [0.0, 1.0, 0.0]
        self.atomflag = True
        self.center_dynamic = False
        self.center = [0.5, 0.5, 0.5]
        # equal-style variables of the camera: name per setting, None for a number
        self.view_vars: dict[str, str | None] = {
            "theta": None, "phi": None, "cx": None, "cy": None, "cz": None,
            "upx": None, "upy": None, "upz": None, "zoom": None}
        self.boxflag, self.boxdiam = True, 0.02
        self.axesflag, self.axeslen, self.axesdiam = False, 0.0, 0.0
        self.subboxflag, self.subboxdiam = False, 0.0
        self._parse_keywords(Words(args[nfield:], "dump image"))
        ntypes = self.system.atoms.ntypes
        self.diamtype = [1.0] * (ntypes + 1)
        self.colortype = [None] + [NAMED[TYPE_COLOR_CYCLE[i % 6]] for i in range(1, ntypes + 1)]
        self.view_dynamic = any(self.view_vars[k] is not None for k in
                                ("theta", "phi", "upx", "upy", "upz", "zoom")) \
            or self.center_dynamic
        if not self.center_dynamic:
            self._box_center()
        if not self.view_dynamic:
            self._view_params()

    def style_label(self) -> str:
        return "image"

    # -- dump image keywords ----------------------------------------------------------------
    def _parse_keywords(self, words: Words) -> None:
        table = {
            "atom": self._kw_atom, "adiam": self._kw_adiam, "bond": self._kw_bond,
            "grid": self._kw_grid, "line": self._kw_shape("line", 3),
            "tri": self._kw_shape("tri", 4), "body": self._kw_shape("body", 4),
            "fix": self._kw_fix, "size": self._kw_size, "view": self._kw_view,
            "center": self._kw_center, "up": self._kw_up, "zoom": self._kw_zoom,
            "box": self._kw_box, "axes": self._kw_axes, "subbox": self._kw_subbox,
            "shiny": self._kw_shiny, "fsaa": self._kw_fsaa, "ssao": self._kw_ssao}
        shapes = []
        fix_id = None
        while words:
            key = words.word()
            handler = table.get(key)
            if handler is None:
                raise LammpsError(_ILLEGAL)
            words.need(_VALUE_COUNTS[key], f"dump image {key}")
            result = handler(words)
            if key in ("line", "tri", "body"):
                shapes.append(key)
            elif key == "fix":
                fix_id = result
        # the atom style checks come after every keyword is read (DumpImage's constructor)
        for shape in ("line", "tri", "body"):
            if shape in shapes:
                yes = " yes" if shape == "body" else ""
                raise LammpsError(f"Dump image {shape}{yes} requires atom style {shape}")
        if fix_id is not None:
            if self.system.find_fix(fix_id) is None:
                raise LammpsError(f"Fix ID {fix_id} for dump image does not exist")
            raise _not_modelled("dump image fix (objects a fix draws)")

    def _kw_atom(self, words: Words) -> None:
        self.atomflag = words.logical()

    def _kw_adiam(self, words: Words) -> None:
        self.adiam = NUMERIC
        self.adiam_value = words.float()
        if self.adiam_value <= 0.0:
            raise LammpsError(f"Illegal dump image adiam value {fmt(self.adiam_value)}")

    def _kw_bond(self, words: Words) -> None:
        raise LammpsError("Dump image bond not allowed with no bond types defined")

    def _kw_grid(self, words: Words) -> None:
        raise _not_modelled("dump image grid")

    @staticmethod
    def _kw_shape(key: str, count: int):
        def read(words: Words) -> None:
            values_ = words.take(count - 1)
            if values_[0] != "type":
                raise LammpsError(_ILLEGAL)
            if key == "tri":
                inumeric(values_[1])
            for word in values_[1 if key != "tri" else 2:]:
                numeric(word)
        return read

    def _kw_fix(self, words: Words) -> str:
        fix_id, color, a, b = words.take(4)
        if color != "type":
            raise LammpsError(_ILLEGAL)
        numeric(a)
        numeric(b)
        return fix_id

    def _kw_size(self, words: Words) -> None:
        width, height = words.int(), words.int()
        if width <= 0 or height <= 0:
            raise LammpsError(_ILLEGAL)
        scale = 2 if self.image.fsaa else 1
        self.image.width, self.image.height = width * scale, height * scale

    def _number_or_variable(self, word: str, key: str):
        """A v_name word sets the camera setting's variable; a number is returned."""
        if word.startswith("v_"):
            self.view_vars[key] = word[2:]
            return None
        return numeric(word)

    def _kw_view(self, words: Words) -> None:
        theta = self._number_or_variable(words.word(), "theta")
        if theta is not None:
            if theta < 0.0 or theta > 180.0:
                raise LammpsError("Invalid dump image theta value")
            self.image.theta = math.pi / 180.0 * theta
        phi = self._number_or_variable(words.word(), "phi")
        if phi is not None:
            self.image.phi = math.pi / 180.0 * phi

    def _kw_center(self, words: Words) -> None:
        flag = words.word()
        if flag not in ("s", "d"):
            raise LammpsError(_ILLEGAL)
        self.center_dynamic = flag == "d"
        for d, key in enumerate(("cx", "cy", "cz")):
            value = self._number_or_variable(words.word(), key)
            if value is None:
                self.center_dynamic = True
            else:
                self.center[d] = value

    def _kw_up(self, words: Words) -> None:
        for d, key in enumerate(("upx", "upy", "upz")):
            value = self._number_or_variable(words.word(), key)
            if value is not None:
                self.image.up[d] = value

    def _kw_zoom(self, words: Words) -> None:
        zoom = self._number_or_variable(words.word(), "zoom")
        if zoom is not None:
            if zoom <= 0.0:
                raise LammpsError(_ILLEGAL)
            self.image.zoom = zoom

    def _kw_box(self, words: Words) -> None:
        self.boxflag, self.boxdiam = self._drawn_with_diameter(words)

    def _kw_axes(self, words: Words) -> None:
        self.axesflag = words.logical()
        self.axeslen, self.axesdiam = words.float(), words.float()
        if self.axeslen < 0.0 or self.axesdiam < 0.0:
            raise LammpsError(_ILLEGAL)

    def _kw_subbox(self, words: Words) -> None:
        self.subboxflag, self.subboxdiam = self._drawn_with_diameter(words)

    @staticmethod
    def _drawn_with_diameter(words: Words) -> tuple[bool, float]:
        """box and subbox: yes/no and the lines' diameter (a fraction of the box), not
        negative."""
        drawn = words.logical()
        diameter = words.float()
        if diameter < 0.0:
            raise LammpsError(_ILLEGAL)
        return drawn, diameter

    def _kw_shiny(self, words: Words) -> None:
        shiny = words.float()
        if shiny < 0.0 or shiny > 1.0:
            raise LammpsError(_ILLEGAL)
        self.image.shiny = shiny

    def _kw_fsaa(self, words: Words) -> None:
        """Anti-aliasing: render at twice the size, write the means of 2x2 pixels."""
        fsaa = words.logical()
        image = self.image
        if fsaa and not image.fsaa:
            image.width, image.height = image.width * 2, image.height * 2
        elif image.fsaa and not fsaa:
            image.width, image.height = image.width // 2, image.height // 2
        image.fsaa = fsaa

    def _kw_ssao(self, words: Words) -> None:
        flag = words.logical()
        seed = words.int()
        if seed <= 0:
            raise LammpsError(f"Illegal dump image ssao seed {seed}")
        strength = words.float()
        if strength < 0.0 or strength > 1.0:
            raise LammpsError(_ILLEGAL)
        self.image.ssao, self.image.ssao_seed = flag, seed
        self.image.ssao_strength = strength

    # -- dump_modify ------------------------------------------------------------------------
    def modify_param(self, args: list[str]) -> int:
        used = super().modify_param(args)
        if used:
            return used
        return option_count(args, {
            "acolor": self._modify_acolor, "adiam": self._modify_adiam,
            "amap": self._modify_map(0), "gmap": self._modify_map(1),
            "bcolor": self._modify_bond("bcolor"), "bdiam": self._modify_bond("bdiam"),
            "backcolor": self._modify_backcolor, "boxcolor": self._modify_boxcolor,
            "color": self._modify_color}, "dump_modify")

    @staticmethod
    def _need(words: Words, n: int) -> None:
        if len(words) < n:
            raise LammpsError(_ILLEGAL_MODIFY)

    def _color(self, name: str):
        color = self.palette.rgb(name)
        if color is None:
            raise LammpsError("Invalid color in dump_modify command")
        return color

    def _modify_acolor(self, words: Words) -> None:
        self._need(words, 2)
        lo, hi = words.bounds(1, self.system.atoms.ntypes)
        names = [name for name in words.word().split("/") if name]
        if not names:
            raise LammpsError("Invalid color in dump_modify command")
        for m, itype in enumerate(range(lo, hi + 1)):
            self.colortype[itype] = self._color(names[m % len(names)])

    def _modify_adiam(self, words: Words) -> None:
        self._need(words, 2)
        lo, hi = words.bounds(1, self.system.atoms.ntypes)
        diam = words.float()
        if diam <= 0.0:
            raise LammpsError(_ILLEGAL_MODIFY)
        for itype in range(lo, hi + 1):
            self.diamtype[itype] = diam

    def _modify_map(self, index: int):
        def read(words: Words) -> None:
            self._need(words, 5)
            args = words.ahead()
            if len(args[2]) != 2 or args[2][0] not in "scd":
                raise LammpsError(_ILLEGAL_MODIFY)
            factor = {"s": 1, "c": 2, "d": 3}[args[2][0]]
            nentry = inumeric(args[4])
            if nentry < 1:
                raise LammpsError(_ILLEGAL_MODIFY)
            n = 5 + factor * nentry
            self._need(words, n)
            if not self.maps[index].reset(words.take(n)):
                raise LammpsError(_ILLEGAL_MODIFY)
        return read

    @staticmethod
    def _modify_bond(key: str):
        def read(words: Words) -> None:
            DumpImage._need(words, 2)
            raise LammpsError(f"Dump modify {key} not allowed with no bond types")
        return read

    def _modify_backcolor(self, words: Words) -> None:
        self._need(words, 1)
        color = self._color(words.word())
        self.image.background = tuple(int(c * 255.0) for c in color)

    def _modify_boxcolor(self, words: Words) -> None:
        self._need(words, 1)
        self.boxcolor = self._color(words.word())

    def _modify_color(self, words: Words) -> None:
        self._need(words, 4)
        name = words.word()
        r, g, b = words.float(), words.float(), words.float()
        if not self.palette.add(name, r, g, b):
            raise LammpsError(_ILLEGAL_MODIFY)

    # -- run setup --------------------------------------------------------------------------
    def init_style(self) -> None:
        if not self.multifile and not self.multifile_override:
            raise LammpsError("Dump image requires file name with '*' requesting one "
                              "snapshot per file")
        if self.sort_flag:
            raise LammpsError("Dump image cannot perform sorting")
        super().init_style()
        names = {"theta": "theta", "phi": "phi", "cx": "center", "cy": "center",
                 "cz": "center", "upx": "center", "upy": "center", "upz": "center",
                 "zoom": "zoom"}   # LAMMPS names the up variables "center" too
        for key, var in self.view_vars.items():
            if var is None:
                continue
            if not values.variable_exists(self.lmp, var):
                raise LammpsError(f"Variable name for dump image {names[key]} does not exist")
            if not values.variable_is_equal_style(self.lmp, var):
                raise LammpsError(f"Variable for dump image {names[key]} is invalid style")
        if self.atomflag and ELEMENT in (self.acolor, self.adiam):
            names_ = self._typenames()
            if any(name not in ELEMENT_COLOR for name in names_[1:]):
                raise LammpsError("Invalid dump image element name")

    def _typenames(self) -> list[str]:
        """Type names for element colours and sizes: dump_modify element's, else carbon
        for every type (DumpCustom's default)."""
        if self.typenames is not None:
            return [""] + list(self.typenames)
        return [""] + ["C"] * self.system.atoms.ntypes

    def _box_center(self) -> None:
        box = self.system.box
        for d, key in enumerate(("cx", "cy", "cz")):
            if self.view_vars[key] is not None:
                self.center[d] = values.equal_variable(self.lmp, self.view_vars[key])
        # a triclinic box is framed by its bounding box (Dump's boxxlo... = boxlo_bound)
        lo, hi = box.bound_lo, box.bound_hi
        self.image.center = [lo[d] + self.center[d] * (hi[d] - lo[d]) for d in range(3)]

    def _view_params(self) -> None:
        image = self.image
        vars_ = self.view_vars
        if vars_["theta"] is not None:
            theta = values.equal_variable(self.lmp, vars_["theta"])
            if theta < 0.0 or theta > 180.0:
                raise LammpsError("Invalid dump image theta value")
            image.theta = math.pi / 180.0 * theta
        if vars_["phi"] is not None:
            image.phi = math.pi / 180.0 * values.equal_variable(self.lmp, vars_["phi"])
        for d, key in enumerate(("upx", "upy", "upz")):
            if vars_[key] is not None:
                image.up[d] = values.equal_variable(self.lmp, vars_[key])
        if vars_["zoom"] is not None:
            image.zoom = values.equal_variable(self.lmp, vars_["zoom"])
        if image.zoom <= 0.0:
            raise LammpsError("Invalid dump image zoom value")
        image.view_params(self.system.box.bound_lo, self.system.box.bound_hi)

    # -- one snapshot -----------------------------------------------------------------------
    def write(self) -> None:
        system = self.system
        if system.ntimestep < self.delaystep:
            return
        if self.skip_var is not None and values.equal_variable(self.lmp, self.skip_var) != 0.0:
            return
        if self.multifile or self.fp is None:
            self.openfile()
        if self.center_dynamic:
            self._box_center()
        if self.view_dynamic:
            self._view_params()
        self.render()
        self.write_picture(self.image.pixels())
        if self.multifile:
            self.close()

    def render(self) -> None:
        """DumpImage::create_image: the chosen atoms, then sub-box, box and axes."""
        image = self.image
        chosen = self.choose()
        color_values = self._values(self.fields[0])[chosen]
        diam_values = self._values(self.fields[1])[chosen]
        atom_map = self.maps[0]
        if self.acolor == ATTRIBUTE and atom_map.dynamic:
            lo = float(np.min(color_values)) if len(color_values) else 1.0e20
            hi = float(np.max(color_values)) if len(color_values) else -1.0e20
            if not atom_map.minmax(lo, hi):
                raise LammpsError("Invalid atom color map min/max values")
        image.clear()
        if self.atomflag:
            types = self.system.atoms.type[chosen]
            image.draw_spheres(self.system.atoms.x[chosen], self._atom_colors(color_values),
                               self._atom_diameters(diam_values, types))
        box = self.system.box
        lo, hi = box.bound_lo, box.bound_hi
        extent = min(hi[0] - lo[0], hi[1] - lo[1])
        largest = max(hi[0] - lo[0], hi[1] - lo[1])
        if self.system.dimension == 3:
            extent = min(extent, hi[2] - lo[2])
            largest = max(largest, hi[2] - lo[2])
        if box.triclinic:   # Domain::box_corners
            corners = [list(c) for c in domain.box_corners(box)]
        else:
            corners = [[(lo, hi)[i & 1][0], (lo, hi)[(i >> 1) & 1][1],
                        (lo, hi)[(i >> 2) & 1][2]] for i in range(8)]
        if self.subboxflag:
            # one rank: its sub-domain is the whole box
            image.draw_box(corners, self.boxcolor, extent * self.subboxdiam)
        if self.boxflag:
            image.draw_box(corners, self.boxcolor, extent * self.boxdiam)
        if self.axesflag:
            offset = largest * 0.1
            origin = [corners[0][d] - offset for d in range(3)]
            ends = [list(corners[1]), list(corners[2]), list(corners[4])]
            diameter = extent * self.axesdiam
            for end, name in zip(ends, ("red", "green", "blue")):
                end = [end[d] - offset for d in range(3)]
                tip = [origin[d] + self.axeslen * (end[d] - origin[d]) for d in range(3)]
                image.draw_cylinder(origin, tip, NAMED[name], diameter, 3)

    def _atom_colors(self, color_values: np.ndarray) -> np.ndarray:
        if self.acolor == TYPE:
            table = np.array([(0.0, 0.0, 0.0)] + self.colortype[1:])
            return table[color_values.astype(np.int64)]
        if self.acolor == ELEMENT:
            table = np.array([(0.0, 0.0, 0.0)]
                             + [ELEMENT_COLOR[name] for name in self._typenames()[1:]])
            return table[color_values.astype(np.int64)]
        return self.maps[0].colors(color_values)

    def _atom_diameters(self, diam_values: np.ndarray, types: np.ndarray) -> np.ndarray:
        if self.adiam == NUMERIC:
            return np.full(len(diam_values), self.adiam_value)
        if self.adiam == TYPE:
            return np.array(self.diamtype)[diam_values.astype(np.int64)]
        if self.adiam == ELEMENT:
            table = np.array([0.0] + [ELEMENT_DIAMETER[n] for n in self._typenames()[1:]])
            return table[diam_values.astype(np.int64)]
        return np.asarray(diam_values, dtype=np.float64)

    def _values(self, column):
        if column.source == "element":
            # the element column packs the type (DumpCustom::pack_type)
            return self.system.atoms.type.astype(np.int64)
        return super()._values(column)

    def write_picture(self, pixels: np.ndarray) -> None:
        """Image::write_PPM / write_JPG (quality 85) / write_PNG of the shaded picture."""
        if self.file_format == "PPM":
            height, width = pixels.shape[:2]
            self.fp.write(f"P6\n{width} {height}\n255\n".encode() + pixels.tobytes())
            self.fp.flush()
            return
        from PIL import Image as PILImage
        from PIL import PngImagePlugin
        picture = PILImage.fromarray(pixels, "RGB")
        if self.file_format == "JPEG":
            picture.save(self.fp, format="JPEG", quality=85)
        else:
            info = PngImagePlugin.PngInfo()
            info.add_text("Software", "pylmp")
            picture.save(self.fp, format="PNG", pnginfo=info, compress_level=9)
        self.fp.flush()
