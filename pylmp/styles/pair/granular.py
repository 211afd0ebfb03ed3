"""pair_style granular [cutoff]: per type pair a GranularModel of sub-models
(src/GRANULAR/pair_granular.cpp, granular_model.cpp, gran_sub_mod_*.cpp;
doc/src/pair_granular.rst):

    pair_coeff I J normal args [damping name] [tangential name args] [rolling sds args]
               [twisting marshall | twisting sds args] [limit_damping] [cutoff c]

normal hooke | hertz (k, damp), hertz/material (E, damp, poisson), dmt | jkr (E, damp,
poisson, cohesion); damping velocity | mass_velocity | viscoelastic (the default) | tsuji |
coeff_restitution; tangential linear_nohistory (xt, mu), linear_history (k, xt, mu), mindlin,
mindlin/force, mindlin_rescale, mindlin_rescale/force (k or NULL, xt, mu); rolling sds (k, gamma,
mu); twisting marshall | sds (k, damp, mu). A type pair I J with no pair_coeff of its own mixes
the models of I I and J J (GranularModel::mix_coeffs: geometric means, Young's moduli as
effective moduli). The contact law is pylmp.engine.granular_law; the list, the history kept per
contact across rebuilds, frozen and rigid-body masses are the gran/* styles'
(pylmp.styles.pair.gran_common).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...engine import granular_law as law
from ...engine import neighbor_kernels as neigh_engine
from ...errors import LammpsError
from ...numeric import bounds, numeric
from ...registry import style
from .gran_common import GranularPair

FOURTHIRDS = 1.33333333333333333333
TWOROOTFIVEBYSIX = 1.82574185835055380345
ROOTTHREEBYTWO = 1.22474487139158894067

KINDS = ("normal", "damping", "tangential", "rolling", "twisting", "heat")

# LAMMPS's sub-models (style_gran_sub_mod.h) with their coefficient counts; None: in LAMMPS,
# not modelled here
SUB_MODELS = {
    "normal": {"none": 0, "hooke": 2, "hertz": 2, "hertz/material": 3, "dmt": 4, "jkr": 4,
               "mdr": None},
    "damping": {"none": 0, "velocity": 0, "mass_velocity": 0, "viscoelastic": 0, "tsuji": 0,
                "coeff_restitution": 0, "mdr": None},
    "tangential": {"none": 0, "linear_nohistory": 2, "linear_history": 3, "mindlin": 3,
                   "mindlin/force": 3, "mindlin_rescale": 3, "mindlin_rescale/force": 3,
                   "linear_history_classic": None, "mindlin_classic": None},
    "rolling": {"none": 0, "sds": 3},
    "twisting": {"none": 0, "marshall": 0, "sds": 3},
    "heat": {"none": 0, "radius": None, "area": None},
}
HISTORY_SIZE = {"linear_history": 3, "mindlin": 3, "mindlin/force": 3, "mindlin_rescale": 4,
                "mindlin_rescale/force": 4, "sds": 3, "marshall": 3}
NORMAL_CODES = {"hooke": law.NORMAL_HOOKE, "hertz": law.NORMAL_HERTZ,
                "hertz/material": law.NORMAL_HERTZ_MATERIAL, "dmt": law.NORMAL_DMT,
                "jkr": law.NORMAL_JKR}
DAMPING_CODES = {"velocity": law.DAMPING_VELOCITY, "mass_velocity": law.DAMPING_MASS_VELOCITY,
                 "viscoelastic": law.DAMPING_VISCOELASTIC, "tsuji": law.DAMPING_TSUJI,
                 "coeff_restitution": law.DAMPING_TSUJI}
NORMAL_ERRORS = {"hooke": "Illegal Hooke normal model", "hertz": "Illegal Hertz normal model",
                 "hertz/material": "Illegal Hertz material normal model",
                 "dmt": "Illegal DMT normal model", "jkr": "Illegal JKR normal model"}


def powint(x: float, n: int) -> float:
    """MathSpecial::powint: x**n by repeated squaring, as LAMMPS rounds it."""
    if n == 0:
        return 1.0
    if x == 0.0:
        return 0.0
    result = 1.0
    power = x
    nn = abs(n)
    while nn:
        if nn & 1:
            result *= power
        nn >>= 1
        power *= power
    return result if n > 0 else 1.0 / result


def mix_stiffness_e_wall(e: float, p: float) -> float:
    """GranSubMod::mix_stiffnessE_wall: the effective Young's modulus against a wall."""
    return e / (2 * (1 - p * p))


def mix_stiffness_g_wall(e: float, p: float) -> float:
    """GranSubMod::mix_stiffnessG_wall: the effective shear modulus against a wall."""
    return e / (4.0 * (2 - p) * (1 + p))


def mix_geom(a: float, b: float) -> float:
    return math.sqrt(a * b)


def mix_stiffness_e(e1: float, e2: float, p1: float, p2: float) -> float:
    """GranSubMod::mix_stiffnessE: the effective Young's modulus of two materials."""
    factor1 = (1 - p1 * p1) / e1
    factor2 = (1 - p2 * p2) / e2
    return 1 / (factor1 + factor2)


def mix_stiffness_g(e1: float, e2: float, p1: float, p2: float) -> float:
    """GranSubMod::mix_stiffnessG: the effective shear modulus."""
    factor1 = 2 * (2 - p1) * (1 + p1) / e1
    factor2 = 2 * (2 - p2) * (1 + p2) / e2
    return 1 / (factor1 + factor2)


@dataclass
class SubModel:
    """One sub-model: its name and coefficients as given (NULL is -1), and ``mixed`` when
    the coefficients came from mixing (the normal material models then keep the mixed
    modulus as it is)."""

    name: str = "none"
    coeffs: list = field(default_factory=list)
    mixed: bool = False


class Model:
    """GranularModel: one type pair's sub-models (or a wall's: ``wall``, the material
    models' moduli then mixed with a rigid wall), checked and reduced to the numbers the law
    uses (coeffs_to_local, init)."""

    def __init__(self, wall: bool = False):
        self.sub = {kind: None for kind in KINDS}
        self.limit_damping = False
        self.wall = wall

    # -- pair_coeff -------------------------------------------------------------------------
    def add_sub_model(self, args: list[str], iarg: int, kind: str) -> int:
        """GranularModel::add_sub_model: name, then its coefficients."""
        if iarg >= len(args):
            raise LammpsError("Must specify granular sub model name")
        name = args[iarg]
        iarg += 1
        self.construct(name, kind)
        ncoeffs = SUB_MODELS[kind][name]
        if iarg + ncoeffs > len(args):
            raise LammpsError(f"Insufficient arguments provided for {name} model")
        self.sub[kind].coeffs = [-1.0 if w == "NULL" else numeric(w)
                                 for w in args[iarg: iarg + ncoeffs]]
        self.coeffs_to_local(kind)
        return iarg + ncoeffs

    def construct(self, name: str, kind: str) -> None:
        if name not in SUB_MODELS[kind]:
            raise LammpsError(f"Illegal model type {name}")
        if SUB_MODELS[kind][name] is None:
            raise LammpsError(f"Granular {kind} model {name} exists in LAMMPS but is not "
                              "modelled by pylmp")
        self.sub[kind] = SubModel(name)

    def name(self, kind: str) -> str:
        sub = self.sub[kind]
        return "none" if sub is None else sub.name

    # -- coeffs_to_local ----------------------------------------------------------------------
    def coeffs_to_local(self, kind: str) -> None:
        """The sub-model's checks and derived constants (k of the material models, k of
        mindlin from the normal model's moduli when given as NULL)."""
        sub = self.sub[kind]
        c = sub.coeffs
        name = sub.name
        if kind == "normal" and name != "none":
            if name in ("hooke", "hertz"):
                sub.k = c[0]
            elif not sub.mixed:
                sub.emix = (mix_stiffness_e_wall(c[0], c[2]) if self.wall
                            else mix_stiffness_e(c[0], c[0], c[2], c[2]))
                sub.k = FOURTHIRDS * sub.emix
            else:
                sub.emix = c[0]
                sub.k = FOURTHIRDS * c[0]
            sub.damp = c[1]
            if c[0] < 0.0 or c[1] < 0.0:
                raise LammpsError(NORMAL_ERRORS[name])
        elif kind == "tangential" and name != "none":
            if name == "linear_nohistory":
                sub.k, sub.xt, sub.mu = 0.0, c[0], c[1]
                if sub.xt < 0.0 or sub.mu < 0.0:
                    raise LammpsError("Illegal linear no history tangential model")
            elif name == "linear_history":
                sub.k, sub.xt, sub.mu = c
                if sub.k < 0.0 or sub.xt < 0.0 or sub.mu < 0.0:
                    raise LammpsError("Illegal linear tangential model")
            else:
                sub.k, sub.xt, sub.mu = c
                if sub.k == -1:
                    normal = self.sub["normal"]
                    if normal is None or normal.name not in ("hertz/material", "dmt", "jkr"):
                        raise LammpsError(
                            "Must either specify tangential stiffness or material properties "
                            "for normal model for the Mindlin tangential style")
                    emod, poiss = normal.coeffs[0], normal.coeffs[2]
                    sub.k = 8.0 * (mix_stiffness_g_wall(emod, poiss) if self.wall
                                   else mix_stiffness_g(emod, emod, poiss, poiss))
                if sub.k < 0.0 or sub.xt < 0.0 or sub.mu < 0.0:
                    raise LammpsError("Illegal Mindlin tangential model")
        elif kind == "rolling" and name == "sds":
            if c[0] < 0.0 or c[2] < 0.0 or c[1] < 0.0:
                raise LammpsError("Illegal SDS rolling model")
        elif kind == "twisting" and name == "sds":
            if c[0] < 0.0 or c[2] < 0.0 or c[1] < 0.0:
                raise LammpsError("Illegal SDS twisting model")

    # -- mixing (GranularModel::mix_coeffs) --------------------------------------------------
    @classmethod
    def mixed(cls, one: Model, two: Model) -> Model | str:
        """The model of I J from I I's and J J's, or the kind whose names differ."""
        model = cls()
        for kind in KINDS:
            if one.name(kind) != two.name(kind):
                return kind
            name = one.name(kind)
            model.sub[kind] = SubModel(name)
            a = one.sub[kind].coeffs if one.sub[kind] else []
            b = two.sub[kind].coeffs if two.sub[kind] else []
            sub = model.sub[kind]
            if kind == "normal" and name in ("hertz/material", "dmt", "jkr"):
                sub.coeffs = [mix_stiffness_e(a[0], b[0], a[2], b[2])] + [
                    mix_geom(x, y) for x, y in zip(a[1:], b[1:])]
                sub.mixed = True
            elif kind == "tangential" and name.startswith("mindlin"):
                sub.coeffs = [-1.0 if a[0] == -1 or b[0] == -1 else mix_geom(a[0], b[0]),
                              mix_geom(a[1], b[1]), mix_geom(a[2], b[2])]
            else:
                sub.coeffs = [mix_geom(x, y) for x, y in zip(a, b)]
            if name != "none":
                model.coeffs_to_local(kind)
        model.limit_damping = one.limit_damping or two.limit_damping
        return model

    # -- init (GranularModel::init and the sub-models' init) ---------------------------------
    def init(self) -> None:
        for kind in KINDS:
            if self.sub[kind] is None:
                self.sub[kind] = SubModel("none")
        for kind in ("normal", "damping", "tangential"):
            if self.name(kind) == "none":
                raise LammpsError(f"Must specify {kind} granular model")
        normal = self.name("normal")
        cohesive = normal in ("dmt", "jkr")
        for kind in KINDS:
            if cohesive and self.name(kind) in ("tsuji", "coeff_restitution"):
                raise LammpsError(f"Cannot use {self.name(kind)} model with a cohesive "
                                  f"normal model, {normal}")
        if self.limit_damping and cohesive:
            raise LammpsError(f"Cannot limit damping with a cohesive normal model, {normal}")

    @property
    def beyond_contact(self) -> bool:
        return self.name("normal") == "jkr"

    def history_size(self, kind: str) -> int:
        return HISTORY_SIZE.get(self.name(kind), 0) if kind != "normal" else 0

    def damping_coefficient(self) -> float:
        """GranSubModDamping*::init: the damping model's coefficient from the normal model's
        damp (a restitution coefficient for tsuji and coeff_restitution)."""
        damping = self.name("damping")
        cor = self.sub["normal"].damp
        if damping == "tsuji":
            damp = 1.2728 - 4.2783 * cor + 11.087 * (cor * cor)
            damp += -22.348 * (cor * cor * cor) + 27.467 * powint(cor, 4)
            damp += -18.022 * powint(cor, 5) + 4.8218 * powint(cor, 6)
            return damp
        if damping == "coeff_restitution":
            logcor = math.log(cor)
            if self.name("normal") == "hooke":
                return -2 * logcor / math.sqrt(math.pi * math.pi + logcor * logcor)
            damp = -ROOTTHREEBYTWO * TWOROOTFIVEBYSIX * logcor
            return damp / math.sqrt(math.pi * math.pi + logcor * logcor)
        return cor

    def pulloff_distance(self, radi: float, radj: float) -> float:
        if not self.beyond_contact:
            return 0.0
        normal = self.sub["normal"]
        reff = radi * radj / (radi + radj) if radi + radj != 0.0 else math.nan
        return float(law.jkr_pulloff_distance(reff, normal.coeffs[3], normal.emix))

    def wall_layout(self) -> tuple[dict, int, int]:
        """FixWallGran::init's history layout: (each kind's index, the width, the touch
        flag's column or -1): a beyond-contact model keeps its touch flag first."""
        nxt = 1 if self.beyond_contact else 0
        index = {}
        for kind in KINDS:
            index[kind] = nxt
            nxt += self.history_size(kind)
        return index, nxt, 0 if self.beyond_contact else -1

    def tables(self, history_index: dict) -> tuple[np.ndarray, np.ndarray]:
        """This model's rows of the law's codes and params tables."""
        codes = np.zeros(law.NCODES, np.int64)
        params = np.zeros(law.NPARAMS)
        normal = self.sub["normal"]
        tangential = self.sub["tangential"]
        tname = tangential.name
        codes[law.C_NORMAL] = NORMAL_CODES[normal.name]
        codes[law.C_DAMPING] = DAMPING_CODES[self.name("damping")]
        codes[law.C_TANGENTIAL] = (law.TANGENTIAL_LINEAR_NOHISTORY if tname == "linear_nohistory"
                                   else law.TANGENTIAL_LINEAR_HISTORY
                                   if tname == "linear_history" else law.TANGENTIAL_MINDLIN)
        codes[law.C_MINDLIN_FORCE] = tname.endswith("/force")
        codes[law.C_MINDLIN_RESCALE] = tname.startswith("mindlin_rescale")
        codes[law.C_ROLLING] = law.ROLLING_SDS if self.name("rolling") == "sds" else 0
        codes[law.C_TWISTING] = {"none": law.TWISTING_NONE, "marshall": law.TWISTING_MARSHALL,
                                 "sds": law.TWISTING_SDS}[self.name("twisting")]
        codes[law.C_LIMIT_DAMPING] = self.limit_damping
        codes[law.C_CONTACT_RADIUS] = (normal.name != "hooke"
                                       or self.name("damping") == "viscoelastic"
                                       or tname.startswith("mindlin")
                                       or self.name("twisting") == "marshall")
        codes[law.C_TANGENTIAL_INDEX] = history_index["tangential"]
        codes[law.C_ROLLING_INDEX] = history_index["rolling"]
        codes[law.C_TWISTING_INDEX] = history_index["twisting"]
        params[law.P_KN] = normal.k
        params[law.P_DAMP] = self.damping_coefficient()
        if normal.name in ("dmt", "jkr"):
            params[law.P_COHESION] = normal.coeffs[3]
            params[law.P_EMIX] = normal.emix
        params[law.P_KT] = tangential.k
        params[law.P_XT] = tangential.xt
        params[law.P_MU] = tangential.mu
        if self.name("rolling") == "sds":
            params[law.P_KROLL], params[law.P_GAMMAROLL], params[law.P_MUROLL] = \
                self.sub["rolling"].coeffs
        if self.name("twisting") == "sds":
            params[law.P_KTWIST], params[law.P_DAMPTWIST], params[law.P_MUTWIST] = \
                self.sub["twisting"].coeffs
        return codes, params


WALL_STYLES = ("xplane", "yplane", "zplane", "zcylinder", "region")
SUB_MODEL_KEYWORDS = ("tangential", "damping", "rolling", "twisting", "heat")


def read_wall_model(args: list[str]) -> tuple[Model, int]:
    """FixWallGran's ``granular`` model: args[0] is "granular", then the normal model and
    keywords up to the wall style. Returns the model and the index of the wall style."""
    model = Model(wall=True)

    def wall_style(word: str, iarg: int) -> None:
        if word not in WALL_STYLES:
            raise LammpsError(f"Unknown fix wall/gran keyword {word}")

    return model, read_sub_models(model, args, model.add_sub_model(args, 1, "normal"),
                                  wall_style)


def read_sub_models(model: Model, args: list[str], iarg: int, other) -> int:
    """The keywords after the normal model (sub-models, limit_damping), then the default
    damping model and the model's checks; ``other(word, iarg)`` takes a keyword of the
    command's own and returns the index after it, or None where the keywords end. Returns
    the index where they end."""
    while iarg < len(args):
        word = args[iarg]
        if word in SUB_MODEL_KEYWORDS:
            iarg = model.add_sub_model(args, iarg + 1, word)
        elif word == "limit_damping":
            model.limit_damping = True
            iarg += 1
        else:
            after = other(word, iarg)
            if after is None:
                break
            iarg = after
    if model.sub["damping"] is None:
        model.construct("viscoelastic", "damping")
    model.init()
    return iarg


@style("pair", "granular")
class PairGranular(GranularPair):
    """pair_style granular: GranularPair's lists, history and masses with a GranularModel
    per type pair."""

    single_extra = 12

    def settings(self, args: list[str]) -> None:
        """PairGranular::settings: one argument is a global cutoff; any other count means
        none (LAMMPS checks no more)."""
        self.cutoff_global = numeric(args[0]) if len(args) == 1 else -1.0
        self.limit_damping = False
        if not hasattr(self, "models"):
            self.models: list[Model] = []
            self.type_index: np.ndarray | None = None
            self.cutoff_type: np.ndarray | None = None
            self.history_width = 1
            self.uses_history = False
            self.rescale = False

    @property
    def history(self) -> bool:
        """A history list (fix NEIGH_HISTORY) when any model keeps history or reaches beyond
        contact (PairGranular::init_style)."""
        return self.uses_history

    # -- pair_coeff ---------------------------------------------------------------------------
    def coeff(self, args: list[str]) -> None:
        if len(args) < 3:
            raise LammpsError("Incorrect args for pair coefficients")
        ntypes = self.system.atoms.ntypes
        if self.setflag is None:
            self.setflag = np.zeros((ntypes + 1, ntypes + 1), np.bool_)
            self.type_index = np.full((ntypes + 1, ntypes + 1), -1, np.int64)
            self.cutoff_type = np.full((ntypes + 1, ntypes + 1), -1.0)
        ilo, ihi = bounds(args[0], 1, ntypes)
        jlo, jhi = bounds(args[1], 1, ntypes)
        model = Model()
        cutoff_one = -1.0

        def cutoff(word: str, iarg: int) -> int:
            nonlocal cutoff_one
            if word != "cutoff":
                raise LammpsError(f"Illegal pair_coeff command {word}")
            if iarg + 1 >= len(args):
                raise LammpsError("Illegal pair_coeff command, not enough parameters for "
                                  "cutoff keyword")
            cutoff_one = numeric(args[iarg + 1])
            return iarg + 2

        read_sub_models(model, args, model.add_sub_model(args, 2, "normal"), cutoff)
        self.models.append(model)
        count = 0
        for i in range(ilo, ihi + 1):
            for j in range(max(jlo, i), jhi + 1):
                self.type_index[i, j] = len(self.models) - 1
                self.cutoff_type[i, j] = self.cutoff_type[j, i] = cutoff_one
                self.setflag[i, j] = True
                count += 1
        if count == 0:
            raise LammpsError("Incorrect args for pair coefficients")

    # -- run init (GranularPair.init: every I I set, then init_style) -------------------
    def init_style(self) -> None:
        system = self.system
        if system.atom_style != "sphere":
            raise LammpsError("Pair granular requires atom attributes radius, rmass, omega")
        if not system.comm_vel:
            raise LammpsError("Pair granular requires ghost atoms store velocity")
        freezes = [f for f in system.fixes if f.style_name.startswith("freeze")]
        if len(freezes) > 1:
            raise LammpsError("Only one fix freeze command at a time allowed")
        rigid = [f for f in system.fixes if getattr(f, "rigid_flag", False)]
        if len(rigid) > 1:
            raise LammpsError("Only one fix rigid command at a time allowed")
        # the radii GranularPair finds (cutsq: the classic styles' cutoffs)
        super().init_style()
        self._layout()
        self._init_ones()

    def _layout(self) -> None:
        """PairGranular::init_style: the history of every model is laid out with each kind's
        largest size, in the order tangential, rolling, twisting."""
        used = {int(m) for m in self.type_index[1:, 1:].ravel() if m >= 0}
        models = [self.models[m] for m in sorted(used)]
        size_max = {kind: max(m.history_size(kind) for m in models) for kind in KINDS}
        uses = any(m.beyond_contact or sum(m.history_size(k) for k in KINDS) for m in models)
        self.history_index = {}
        nxt = 0
        for kind in KINDS:
            self.history_index[kind] = nxt
            nxt += size_max[kind]
        self.uses_history = uses
        self.beyond_contact = any(m.beyond_contact for m in models)
        self.history_width = max(nxt, 1) if uses else 1
        self.rescale = any(m.name("tangential").startswith("mindlin_rescale") for m in models)

    def _init_ones(self) -> None:
        """PairGranular::init_one for each I <= J: mixing, then the cutoff."""
        ntypes = self.system.atoms.ntypes
        system = self.system
        atoms = system.atoms
        # maxrad_dynamic / maxrad_frozen as init_style finds them (inserted grains included)
        dynamic = np.zeros(ntypes + 1)
        frozen = np.zeros(ntypes + 1)
        inserters = ([f for f in system.fixes if f.style_name.startswith("pour")]
                     + [f for f in system.fixes if f.style_name.startswith("deposit")])
        for itype in range(1, ntypes + 1):
            for inserter in inserters:
                maxrad = inserter.max_insert_radius(itype)
                if maxrad > 0.0:
                    dynamic[itype] = maxrad
        is_frozen = (atoms.mask & self.freeze_bit) != 0
        np.maximum.at(frozen, atoms.type[is_frozen], atoms.radius[is_frozen])
        np.maximum.at(dynamic, atoms.type[~is_frozen], atoms.radius[~is_frozen])
        self.cutsq = np.zeros((ntypes + 1, ntypes + 1))
        self.type_model = np.zeros((ntypes + 1, ntypes + 1), np.int64)
        tables = {}
        for i in range(1, ntypes + 1):
            for j in range(i, ntypes + 1):
                if not self.setflag[i, j]:
                    one = self.models[self.type_index[i, i]]
                    two = self.models[self.type_index[j, j]]
                    model = Model.mixed(one, two)
                    if isinstance(model, str):
                        raise LammpsError(
                            "Granular pair style functional forms are different, cannot mix "
                            f"coefficients for types {i} and {j} \nwith sub models "
                            f"{one.name(model)} and {two.name(model)}. \nThis combination "
                            "must be set explicitly via a pair_coeff command")
                    model.init()
                    self.cutoff_type[i, j] = self.cutoff_type[j, i] = max(
                        self.cutoff_type[i, i], self.cutoff_type[j, j])
                else:
                    model = self.models[self.type_index[i, j]]
                cut = self._cutoff_of(model, i, j, dynamic, frozen)
                self.cutsq[i, j] = self.cutsq[j, i] = cut * cut
                key = id(model)
                if key not in tables:
                    tables[key] = (len(tables), model.tables(self.history_index))
                self.type_model[i, j] = self.type_model[j, i] = tables[key][0]
        rows = sorted(tables.values(), key=lambda t: t[0])
        self.codes = np.array([codes for _, (codes, _) in rows], np.int64)
        self.params = np.array([params for _, (_, params) in rows])

    def _cutoff_of(self, model: Model, i: int, j: int, dynamic, frozen) -> float:
        if self.cutoff_type[i, j] < 0 and self.cutoff_global < 0:
            if ((dynamic[i] > 0.0 and dynamic[j] > 0.0) or (dynamic[i] > 0.0 and frozen[j] > 0.0)
                    or (frozen[i] > 0.0 and dynamic[j] > 0.0)):
                cut = dynamic[i] + dynamic[j]
                if model.beyond_contact:
                    cut += model.pulloff_distance(dynamic[i], dynamic[j])
                    cut = max(cut, frozen[i] + dynamic[j]
                              + model.pulloff_distance(frozen[i], dynamic[j]))
                    cut = max(cut, dynamic[i] + frozen[j]
                              + model.pulloff_distance(dynamic[i], frozen[j]))
                return cut
            return max(max(2.0 * dynamic[k], 2.0 * frozen[k]) for k in range(1, len(dynamic)))
        if self.cutoff_type[i, j] > 0:
            return self.cutoff_type[i, j]
        if self.cutoff_global > 0:
            return self.cutoff_global
        return 0.0

    # -- history ------------------------------------------------------------------------------
    def sync_history(self, nlist) -> None:
        """GranularPair's transfer to a new list, with mindlin_rescale's contact radius
        (history value 3) carried to the partner unsigned (its transfer factor is +1)."""
        fresh = self.history_list is not nlist
        super().sync_history(nlist)
        if fresh and self.rescale:
            np.abs(self.shear[:, 3], out=self.shear[:, 3])

    def carries(self, nlist) -> np.ndarray:
        """Beyond-contact models (JKR) keep contacts past the radius sum: LAMMPS then keeps
        the history of every listed pair that was in contact."""
        if self.beyond_contact:
            return np.ones(len(nlist.jlist), np.bool_)
        return nlist.touching

    # -- forces -------------------------------------------------------------------------------
    def kernel(self, nlist, fall, tall, shearupdate: bool, tally: bool) -> None:
        shear = self.shear if self.uses_history else np.zeros((0, 1))
        touch = self.touch if self.uses_history else np.zeros(0, np.bool_)
        law.pair_forces(self.codes, self.params, self.type_model, nlist.xall, nlist.vall,
                        nlist.omegaall, nlist.radius, self.contact_masses(nlist), nlist.mask,
                        nlist.type, nlist.nlocal, nlist.first, nlist.jlist, shear, touch,
                        self.uses_history, fall, tall, self.dt, self.freeze_bit, nlist.newton,
                        shearupdate, self._virial, tally, self.vatom)

    @property
    def virial(self) -> np.ndarray:
        return self._virial

    @property
    def model(self):
        raise LammpsError("pair_style granular has no classic contact model")

    # -- compute pair/local ---------------------------------------------------------------------
    def single(self, nlist, pi, pj, rsq):
        """PairGranular::single for each pair (pi[m], pj[m]) of nlist's rows."""
        fforce = np.zeros(len(pi))
        svector = np.zeros((len(pi), self.single_extra))
        if self.uses_history and self.history_list is nlist:
            entries = neigh_engine.find_entries(nlist.first, nlist.jlist, pi, pj)
            shear, touch = self.shear, self.touch
        else:
            entries = np.full(len(pi), -1, np.int64)
            shear, touch = np.zeros((0, self.history_width)), np.zeros(0, np.bool_)
        law.pair_single(self.codes, self.params, self.type_model, nlist.xall, nlist.vall,
                        nlist.omegaall, nlist.radius, self.contact_masses(nlist), nlist.mask,
                        nlist.type, pi, pj, entries, shear, touch, self.uses_history, self.dt,
                        self.freeze_bit, fforce, svector)
        return fforce, svector

    # -- restart files --------------------------------------------------------------------------
    def write_restart(self, writer) -> None:
        raise LammpsError("Restart files with pair_style granular exist in LAMMPS but are "
                          "not modelled by pylmp")

    @classmethod
    def read_restart(cls, lmp, reader):
        raise LammpsError("Restart files with pair_style granular exist in LAMMPS but are "
                          "not modelled by pylmp")
