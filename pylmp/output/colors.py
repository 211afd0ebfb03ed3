"""Named colours, element colours and diameters, and colour maps as dump image uses them
(src/image.cpp: Image::color2rgb, element2color, element2diam, Image::addcolor and the
ColorMap class). Colours are RGB triples in [0, 1]; the named table is LAMMPS's own (it keeps
a few values that differ from the CSS names of the same spelling, e.g. peachpuff, tomato)."""

from __future__ import annotations

import numpy as np

from ..numeric import inumeric, numeric

_NAMED = """
aliceblue 240 248 255; antiquewhite 250 235 215; aqua 0 255 255; aquamarine 127 255 212;
azure 240 255 255; beige 245 245 220; bisque 255 228 196; black 0 0 0;
blanchedalmond 255 255 205; blue 0 0 255; blueviolet 138 43 226; brown 165 42 42;
burlywood 222 184 135; cadetblue 95 158 160; chartreuse 127 255 0; chocolate 210 105 30;
coral 255 127 80; cornflowerblue 100 149 237; cornsilk 255 248 220; crimson 220 20 60;
cyan 0 255 255; darkblue 0 0 139; darkcyan 0 139 139; darkgoldenrod 184 134 11;
darkgray 169 169 169; darkgreen 0 100 0; darkkhaki 189 183 107; darkmagenta 139 0 139;
darkolivegreen 85 107 47; darkorange 255 140 0; darkorchid 153 50 204; darkred 139 0 0;
darksalmon 233 150 122; darkseagreen 143 188 143; darkslateblue 72 61 139;
darkslategray 47 79 79; darkturquoise 0 206 209; darkviolet 148 0 211; deeppink 255 20 147;
deepskyblue 0 191 255; dimgray 105 105 105; dodgerblue 30 144 255; firebrick 178 34 34;
floralwhite 255 250 240; forestgreen 34 139 34; fuchsia 255 0 255; gainsboro 220 220 220;
ghostwhite 248 248 255; gold 255 215 0; goldenrod 218 165 32; gray 128 128 128;
green 0 128 0; greenyellow 173 255 47; honeydew 240 255 240; hotpink 255 105 180;
indianred 205 92 92; indigo 75 0 130; ivory 255 240 240; khaki 240 230 140;
lavender 230 230 250; lavenderblush 255 240 245; lawngreen 124 252 0;
lemonchiffon 255 250 205; lightblue 173 216 230; lightcoral 240 128 128;
lightcyan 224 255 255; lightgoldenrodyellow 250 250 210; lightgreen 144 238 144;
lightgrey 211 211 211; lightpink 255 182 193; lightsalmon 255 160 122;
lightseagreen 32 178 170; lightskyblue 135 206 250; lightslategray 119 136 153;
lightsteelblue 176 196 222; lightyellow 255 255 224; lime 0 255 0; limegreen 50 205 50;
linen 250 240 230; magenta 255 0 255; maroon 128 0 0; mediumaquamarine 102 205 170;
mediumblue 0 0 205; mediumorchid 186 85 211; mediumpurple 147 112 219;
mediumseagreen 60 179 113; mediumslateblue 123 104 238; mediumspringgreen 0 250 154;
mediumturquoise 72 209 204; mediumvioletred 199 21 133; midnightblue 25 25 112;
mintcream 245 255 250; mistyrose 255 228 225; moccasin 255 228 181;
navajowhite 255 222 173; navy 0 0 128; oldlace 253 245 230; olive 128 128 0;
olivedrab 107 142 35; orange 255 165 0; orangered 255 69 0; orchid 218 112 214;
palegoldenrod 238 232 170; palegreen 152 251 152; paleturquoise 175 238 238;
palevioletred 219 112 147; papayawhip 255 239 213; peachpuff 255 239 213; peru 205 133 63;
pink 255 192 203; plum 221 160 221; powderblue 176 224 230; purple 128 0 128; red 255 0 0;
rosybrown 188 143 143; royalblue 65 105 225; saddlebrown 139 69 19; salmon 250 128 114;
sandybrown 244 164 96; seagreen 46 139 87; seashell 255 245 238; sienna 160 82 45;
silver 192 192 192; skyblue 135 206 235; slateblue 106 90 205; slategray 112 128 144;
snow 255 250 250; springgreen 0 255 127; steelblue 70 130 180; tan 210 180 140;
teal 0 128 128; thistle 216 191 216; tomato 253 99 71; turquoise 64 224 208;
violet 238 130 238; wheat 245 222 179; white 255 255 255; whitesmoke 245 245 245;
yellow 255 255 0; yellowgreen 154 205 50
"""


def _named_table() -> dict[str, tuple[float, float, float]]:
    table = {}
    for entry in _NAMED.replace("\n", " ").split(";"):
        name, r, g, b = entry.split()
        table[name] = (int(r) / 255.0, int(g) / 255.0, int(b) / 255.0)
    return table


NAMED = _named_table()
NAMED_LIST = list(NAMED.values())   # color2rgb by 1-based index (sequential maps, ALL)

ELEMENTS = """H He Li Be B C N O F Ne Na Mg Al Si P S Cl Ar K Ca Sc Ti V Cr Mn Fe Co Ni Cu Zn
Ga Ge As Se Br Kr Rb Sr Y Zr Nb Mo Tc Ru Rh Pd Ag Cd In Sn Sb Te I Xe Cs Ba La Ce Pr Nd Pm Sm
Eu Gd Tb Dy Ho Er Tm Yb Lu Hf Ta W Re Os Ir Pt Au Hg Tl Pb Bi Po At Rn Fr Ra Ac Th Pa U Np Pu
Am Cm Bk Cf Es Fm Md No Lr Rf Db Sg Bh Hs Mt""".split()

_ELEMENT_DIAMETERS = [
    0.35, 1.785, 1.45, 1.05, 0.85, 0.72, 0.65, 0.6, 0.5, 1.5662,
    1.8, 1.5, 1.4255, 1.07, 1, 1, 1, 1.8597, 2.2, 1.8,
    1.6, 1.4, 1.51995, 1.44225, 1.4, 1.43325, 1.35, 1.35, 1.278, 1.35,
    1.3, 1.25, 1.15, 1.15, 1.15, 2.0223, 2.35, 2, 1.8, 1.55,
    1.6504, 1.3872, 1.35, 1.3, 1.35, 1.4, 1.6, 1.55, 1.55, 1.45,
    1.45, 1.4, 1.4, 2.192, 2.6, 2.15, 1.95, 1.85, 1.85, 1.85,
    1.85, 1.85, 1.85, 1.8, 1.75, 1.75, 1.75, 1.75, 1.75, 1.75,
    1.75, 1.55, 1.6529, 1.5826, 1.35, 1.3, 1.35, 1.35, 1.35, 1.5,
    1.9, 1.8, 1.6, 1.9, 1.6, 1.0, 1.0, 2.15, 1.95, 1.8,
    1.8, 1.75, 1.75, 1.75, 1.75, 1.0, 1.0, 1.6, 1.6, 1.0,
    1.0, 1.0, 1.0, 1.0, 1.6, 1.0, 1.0, 1.0, 1.0]
ELEMENT_DIAMETER = dict(zip(ELEMENTS, _ELEMENT_DIAMETERS))

# AtomEye's element colours as image.cpp lists them: a grey for most, these for the rest
_ELEMENT_GREY = (0.6431372549, 0.6666666667, 0.6784313725)
_ELEMENT_COLORS = {
    "H": (0.8, 0.8, 0.8), "Li": (0.7, 0.7, 0.7), "B": (0.9, 0.4, 0), "C": (0.35, 0.35, 0.35),
    "N": (0.2, 0.2, 0.8), "O": (0.8, 0.2, 0.2), "F": (0.7, 0.85, 0.45), "Na": (0.6, 0.6, 0.6),
    "Mg": (0.6, 0.6, 0.7), "Si": (0.6901960784, 0.768627451, 0.8705882353),
    "P": (0.1, 0.7, 0.3), "S": (0.95, 0.9, 0.2), "Cl": (0.15, 0.5, 0.1), "K": (0.5, 0.5, 0.5),
    "Ca": (0.8, 0.8, 0.7), "Cr": (0, 0.8, 0), "Fe": (0.5176470588, 0.5764705882, 0.6529411765),
    "Ni": (0.257254902, 0.2666666667, 0.271372549),
    "Cu": (0.95, 0.7900735294, 0.01385869565), "Ga": (0.9, 0, 1), "As": (1, 1, 0.3),
    "Br": (0.5, 0.08, 0.12), "I": (0.5, 0.1, 0.5), "Ce": (0.8, 0.8, 0),
    "Gd": (1, 0.8431372549, 0), "Au": (0.9, 0.8, 0), "At": (0.8, 0.2, 0.2),
    "Cf": (0.1, 0.7, 0.3), "Es": (0.1, 0.3, 0.7), "Db": (0.9, 0.8, 0)}
ELEMENT_COLOR = {name: _ELEMENT_COLORS.get(name, _ELEMENT_GREY) for name in ELEMENTS}

# DumpImage's default colour of type i (1-based): cycles through six names
TYPE_COLOR_CYCLE = ("magenta", "red", "green", "blue", "yellow", "aqua")   # index i % 6


class Palette:
    """The named colours of one image: LAMMPS's table plus those dump_modify color adds
    (searched first, as Image::color2rgb does)."""

    def __init__(self):
        self.user: dict[str, tuple[float, float, float]] = {}

    def rgb(self, name: str):
        """The colour of a name, or None if neither list has it."""
        if name in self.user:
            return self.user[name]
        return NAMED.get(name)

    def by_index(self, index: int):
        """color2rgb(nullptr, index): 1-based into the named table, negative into the user's."""
        if index > 0:
            return NAMED_LIST[index - 1] if index <= len(NAMED_LIST) else None
        users = list(self.user.values())
        return users[-index - 1] if -index <= len(users) else None

    def add(self, name: str, r: float, g: float, b: float) -> bool:
        """Image::addcolor: False if a component is outside [0, 1] (LAMMPS keeps the name)."""
        if not (0.0 <= r <= 1.0 and 0.0 <= g <= 1.0 and 0.0 <= b <= 1.0):
            self.user.setdefault(name, (0.0, 0.0, 0.0))
            return False
        self.user[name] = (r, g, b)
        return True


NUMERIC, MINVALUE, MAXVALUE = "numeric", "min", "max"
CONTINUOUS, DISCRETE, SEQUENTIAL = "c", "d", "s"
ABSOLUTE, FRACTIONAL = "a", "f"


class ColorMap:
    """A colour map of dump_modify amap (image.cpp ColorMap): lo/hi bounds (numbers or the
    dynamic min/max of the values), a style (continuous, discrete, sequential) over absolute
    or fractional values, and its entries. The default is min to max, blue to red."""

    def __init__(self, palette: Palette):
        self.palette = palette
        self.dynamic = True
        self.mlo, self.mhi = MINVALUE, MAXVALUE
        self.mlovalue = self.mhivalue = 0.0
        self.mstyle, self.mrange = CONTINUOUS, FRACTIONAL
        self.binsize = 1.0
        # continuous: [kind, value, color]; discrete: [lokind, lo, hikind, hi, color]
        self.entries = [[MINVALUE, 0.0, NAMED["blue"]], [MAXVALUE, 0.0, NAMED["red"]]]
        self.locurrent = self.hicurrent = 0.0

    @staticmethod
    def _bound(word: str, allowed: tuple[str, ...]):
        """A number (a word not starting lower-case) or one of the allowed names, else None."""
        if not word[:1].islower():
            return NUMERIC, numeric(word)
        if word in allowed:
            return word, 0.0
        return None

    def reset(self, args: list[str]) -> bool:
        """ColorMap::reset from ``lo hi style delta N entries...``; False on any bad value."""
        lo = self._bound(args[0], (MINVALUE,))
        hi = self._bound(args[1], (MAXVALUE,))
        if lo is None or hi is None:
            return False
        self.mlo, self.mlovalue = lo
        self.mhi, self.mhivalue = hi
        if self.mlo == NUMERIC and self.mhi == NUMERIC and self.mlovalue >= self.mhivalue:
            return False
        self.dynamic = self.mlo == MINVALUE or self.mhi == MAXVALUE
        style = args[2]
        if len(style) != 2 or style[0] not in "cds" or style[1] not in "af":
            return False
        self.mstyle, self.mrange = style[0], style[1]
        if self.mstyle == SEQUENTIAL:
            self.binsize = numeric(args[3])
            if self.binsize <= 0.0:
                return False
        nentry = inumeric(args[4])
        if nentry < 1:
            return False
        entries = []
        n = 5
        expand = 0
        for i in range(nentry):
            if self.mstyle == CONTINUOUS:
                if n + 2 > len(args):
                    return False
                value = self._bound(args[n], (MINVALUE, MAXVALUE))
                if value is None:
                    return False
                entries.append([value[0], value[1], self.palette.rgb(args[n + 1])])
                n += 2
            elif self.mstyle == DISCRETE:
                if n + 3 > len(args):
                    return False
                lo = self._bound(args[n], (MINVALUE, MAXVALUE))
                hi = self._bound(args[n + 1], (MINVALUE, MAXVALUE))
                if lo is None or hi is None:
                    return False
                entries.append([lo[0], lo[1], hi[0], hi[1], self.palette.rgb(args[n + 2])])
                n += 3
            else:
                if i == 0:
                    if n + 1 > len(args):
                        return False
                    expand = {"ALL": 1, "USER": 2}.get(args[n], 0)
                if expand == 0:
                    if n + 1 > len(args):
                        return False
                    color = self.palette.rgb(args[n])
                else:
                    color = self.palette.by_index(i + 1 if expand == 1 else -(i + 1))
                entries.append([color])
                n += 1
            if entries[-1][-1] is None:
                return False
        if self.mstyle == CONTINUOUS:
            if nentry < 2 or entries[0][0] != MINVALUE or entries[-1][0] != MAXVALUE:
                return False
            for i in range(2, nentry - 1):
                if entries[i][1] <= entries[i - 1][1]:
                    return False
        elif self.mstyle == DISCRETE and (entries[-1][0] != MINVALUE
                                          or entries[-1][2] != MAXVALUE):
            return False
        self.entries = entries
        if not self.dynamic:
            return self.minmax(self.mlovalue, self.mhivalue)
        return True

    def minmax(self, mindynamic: float, maxdynamic: float) -> bool:
        """ColorMap::minmax: the current bounds; False if they cross or (absolute
        continuous maps) cross their neighbouring entries."""
        self.locurrent = mindynamic if self.mlo == MINVALUE else self.mlovalue
        self.hicurrent = maxdynamic if self.mhi == MAXVALUE else self.mhivalue
        if self.locurrent > self.hicurrent:
            return False
        absolute = self.mrange == ABSOLUTE
        if self.mstyle == CONTINUOUS:
            self.entries[0][1] = self.locurrent if absolute else 0.0
            self.entries[-1][1] = self.hicurrent if absolute else 1.0
            if absolute and (self.entries[0][1] > self.entries[1][1]
                             or self.entries[-2][1] > self.entries[-1][1]):
                return False
        elif self.mstyle == DISCRETE:
            for entry in self.entries:
                if entry[0] == MINVALUE:
                    entry[1] = self.locurrent if absolute else 0.0
                if entry[2] == MAXVALUE:
                    entry[3] = self.hicurrent if absolute else 1.0
        return True

    def colors(self, values: np.ndarray) -> np.ndarray:
        """ColorMap::value2color of every value at once: an (n, 3) array; a value no entry
        matches (possible with discrete maps only) gets NaN, which the caller reports."""
        value = np.minimum(np.maximum(np.asarray(values, dtype=np.float64), self.locurrent),
                           self.hicurrent)
        lo = self.locurrent
        if self.mrange == FRACTIONAL:
            if self.locurrent == self.hicurrent:
                value = np.zeros_like(value)
            else:
                value = (value - self.locurrent) / (self.hicurrent - self.locurrent)
            lo = 0.0
        out = np.full((len(value), 3), np.nan)
        todo = np.ones(len(value), dtype=bool)
        if self.mstyle == CONTINUOUS:
            for a, b in zip(self.entries[:-1], self.entries[1:]):
                hit = todo & (value >= a[1]) & (value <= b[1])
                if hit.any():
                    fraction = (value[hit] - a[1]) / (b[1] - a[1])
                    for k in range(3):
                        out[hit, k] = a[2][k] + fraction * (b[2][k] - a[2][k])
                    todo &= ~hit
        elif self.mstyle == DISCRETE:
            for entry in self.entries:
                hit = todo & (value >= entry[1]) & (value <= entry[3])
                out[hit] = entry[4]
                todo &= ~hit
        else:
            ibin = np.trunc((value - lo) * (1.0 / self.binsize)).astype(np.int64)
            table = np.array([entry[0] for entry in self.entries])
            out[:] = table[ibin % len(self.entries)]
        return out
