"""fix ID group ave/chunk Nevery Nrepeat Nfreq chunkID value ... keyword args ...
(src/fix_ave_chunk.cpp): per-chunk sums of per-atom quantities over the atoms of a compute
chunk/atom, sampled every Nevery steps Nrepeat times ending on multiples of Nfreq, normalised
per ``norm all|sample|none``, combined across epochs per ``ave one|running|window M``,
written to ``file`` in LAMMPS's text layout and offered as the global array f_ID[i][j].

Values: vx vy vz fx fy fz density/number density/mass mass temp c_ID c_ID[i] f_ID f_ID[i]
v_name. Keywords: norm, ave, bias, adof, cdof, file, overwrite, format, title1-3.
Per-chunk sums add atoms in atom order (np.bincount), as LAMMPS's loops do."""

from __future__ import annotations

import re

import numpy as np

from ...errors import LammpsError
from ...formatting import fmt, printf_one
from ...numeric import inumeric, numeric
from ...output.expand import expand_args
from ...registry import style
from .ave_schedule import SamplingFix
from .peratom_inputs import atom_attribute, check_peratom_inputs, sample_peratom_input

_REFERENCE = re.compile(r"^([cfv])_([^\[\]]+)(?:\[(\d+)\])?$")
_ATTRIBUTES = ("vx", "vy", "vz", "fx", "fy", "fz")   # the atom attributes it averages
_SIMPLE = ("density/number", "density/mass", "mass", "temp")
_KEYWORDS = ("norm", "ave", "bias", "adof", "cdof", "file", "format", "title1", "title2",
             "title3")
MV2D = 1.0   # force->mv2d of the unit styles pylmp models (lj, si, cgs)


class _Value:
    def __init__(self, word: str):
        self.word = word
        self.index = 0
        self.id = ""
        if word in _ATTRIBUTES or word in _SIMPLE:
            self.kind = word
            return
        m = _REFERENCE.match(word)
        if m is None:
            raise LammpsError(f"Invalid fix ave/chunk argument: {word}")
        self.kind = m.group(1)
        self.id = m.group(2)
        self.index = int(m.group(3) or 0)


@style("fix", "ave/chunk")
class FixAveChunk(SamplingFix):
    array_flag = True
    extarray = False
    size_array_rows_variable = True   # the row count is the current number of chunks

    def settings(self, args):
        if len(args) < 5:
            raise LammpsError("Illegal fix ave/chunk command: missing argument(s)")
        self.nevery, self.nrepeat, self.nfreq = (inumeric(w) for w in args[:3])
        self.idchunk = args[3]
        self.global_freq = self.nfreq
        i = 4
        value_words = []
        while i < len(args) and (args[i] in _ATTRIBUTES or args[i] in _SIMPLE
                                 or re.match(r"^[cfv]_", args[i])):
            value_words.append(args[i])
            i += 1
        self.normflag = "all"
        self.scaleflag_none = False
        self.ave = "one"
        self.nwindow = 0
        self.bias_id = None
        self.adof = float(self.system.dimension)
        self.cdof = 0.0
        self.filename = None
        self.overwrite = False
        self.format = " %g"
        self.titles: list[str | None] = [None, None, None]
        if not value_words:
            raise LammpsError("No values from computes, fixes, or variables used in fix "
                              "ave/chunk command")
        while i < len(args):
            key = args[i]
            if key == "overwrite":
                self.overwrite = True
                i += 1
                continue
            if key not in _KEYWORDS:
                raise LammpsError(f"Unknown fix ave/chunk keyword: {key}")
            if i + 2 > len(args):
                raise LammpsError(f"Illegal fix ave/chunk {key} command: missing argument(s)")
            value = args[i + 1]
            if key == "norm":
                if value not in ("all", "sample", "none"):
                    raise LammpsError(f"Unknown fix ave/chunk norm mode: {value}")
                self.normflag = "sample" if value == "none" else value
                self.scaleflag_none = value == "none"
            elif key == "ave":
                if value not in ("one", "running", "window"):
                    raise LammpsError(f"Unknown fix ave/chunk ave mode: {value}")
                self.ave = value
                if value == "window":
                    if i + 3 > len(args):
                        raise LammpsError("Illegal fix ave/chunk ave window command: missing "
                                          "argument(s)")
                    self.nwindow = inumeric(args[i + 2])
                    if self.nwindow <= 0:
                        raise LammpsError("Illegal fix ave/chunk number of windows: "
                                          f"{self.nwindow}")
                    i += 1
            elif key == "bias":
                self.bias_id = value
            elif key == "adof":
                self.adof = numeric(value)
            elif key == "cdof":
                self.cdof = numeric(value)
            elif key == "file":
                self.filename = value
            elif key == "format":
                self.format = value
            else:
                self.titles[int(key[-1]) - 1] = value
            i += 2
        for what, value in (("nevery", self.nevery), ("nrepeat", self.nrepeat),
                            ("nfreq", self.nfreq)):
            if value <= 0:
                raise LammpsError(f"Illegal fix ave/chunk {what} value: {value}")
        if self.nfreq % self.nevery or self.nrepeat * self.nevery > self.nfreq:
            raise LammpsError("Inconsistent fix ave/chunk nevery/nrepeat/nfreq values")
        if self.ave != "running" and self.overwrite:
            raise LammpsError("Fix ave/chunk overwrite keyword requires ave running setting")
        self.values = [_Value(w) for w in expand_args(self.lmp, value_words, peratom=True)]
        if self.bias_id is not None:
            self._bias()
        self.densityflag = any(v.kind.startswith("density/") for v in self.values)
        check_peratom_inputs(self, "ave/chunk")
        chunk = self._chunk()
        self.ncoord = self._ncoord(chunk)
        self.colextra = int(chunk.compress) + self.ncoord
        self.size_array_cols = self.colextra + 1 + len(self.values)
        self.lockforever = False
        if self.nrepeat > 1 or self.ave in ("running", "window"):
            chunk.lockcount += 1

        self.fp = None
        if self.filename is not None:
            try:
                self.fp = open(self.filename, "w")  # noqa: SIM115 (held for the run)
            except OSError as err:
                raise LammpsError(f"Cannot open fix ave/chunk file {self.filename}: "
                                  f"{err.strerror}") from None
            self._header(chunk)
            self.filepos = self.fp.tell()

        self.irepeat = 0
        self.iwindow = 0
        self.window_limit = False
        self.normcount = 0
        self.nchunk = 1
        self.size_array_rows = 1
        self._zero_totals(1)
        self.nvalid_last = -1
        self.nvalid = self.next_valid()

    # -- construction ------------------------------------------------------------------------
    def _chunk(self):
        compute = self.system.computes.get(self.idchunk)
        if compute is None or not hasattr(compute, "setup_chunks"):
            raise LammpsError(f"Chunk/atom compute {self.idchunk} does not exist or is "
                              "incorrect style for fix ave/chunk")
        return compute

    def _bias(self) -> None:
        """The bias compute: a temperature compute with a velocity bias, which none of
        pylmp's temperature computes has (so a bias is refused as LAMMPS refuses one)."""
        tbias = self.system.computes.get(self.bias_id)
        if tbias is None:
            raise LammpsError(f"Could not find compute ID {self.bias_id} for temperature bias")
        if not getattr(tbias, "tempbias", False):
            raise LammpsError(f"Bias compute {self.bias_id} does not calculate a velocity "
                              "bias")
        raise LammpsError("Fix ave/chunk bias exists in LAMMPS but is not modelled by pylmp")

    @staticmethod
    def _ncoord(chunk) -> int:
        return {"bin/1d": 1, "bin/2d": 2, "bin/3d": 3, "bin/sphere": 1,
                "bin/cylinder": 2}.get(chunk.which, 0)

    def _header(self, chunk) -> None:
        fp = self.fp
        group = self.group
        titles = [
            self.titles[0] if self.titles[0] is not None else
            f"# Chunk-averaged data for fix {self.id} and group {group}",
            self.titles[1] if self.titles[1] is not None else
            "# Timestep Number-of-chunks Total-count",
        ]
        if self.titles[2] is not None:
            third = self.titles[2]
        else:
            words = ["# Chunk"]
            if chunk.compress:
                words.append("OrigID")
            words += [f"Coord{k + 1}" for k in range(self.ncoord)]
            words.append("Ncount")
            words += [v.word for v in self.values]
            third = " ".join(words)
        fp.write("\n".join(titles + [third]) + "\n")
        fp.flush()

    # -- schedule ----------------------------------------------------------------------------
    def init(self) -> None:
        self.cchunk = self._chunk()
        if self.bias_id is not None:
            self._bias()
        check_peratom_inputs(self, "ave/chunk")
        self.reschedule()

    # -- sampling ----------------------------------------------------------------------------
    def _zero_totals(self, nchunk: int) -> None:
        nvalues = len(self.values)
        self.count_total = np.zeros(nchunk)
        self.values_total = np.zeros((nchunk, nvalues))
        if self.ave == "window":
            self.count_list = np.zeros((self.nwindow, nchunk))
            self.values_list = np.zeros((self.nwindow, nchunk, nvalues))
        self.maxchunk = nchunk

    def _allocate(self) -> None:
        self.size_array_rows = self.nchunk
        if self.nchunk > self.maxchunk:
            self._zero_totals(self.nchunk)   # LAMMPS re-zeroes the totals when they grow

    def _per_atom(self, value: _Value) -> np.ndarray:
        system = self.system
        atoms = system.atoms
        n = atoms.n
        if value.kind in _ATTRIBUTES:
            return atom_attribute(atoms, value.kind)
        if value.kind == "density/number":
            return np.ones(n)
        if value.kind in ("density/mass", "mass"):
            return atoms.rmass[:n]
        if value.kind == "temp":
            v = atoms.v[:n]
            return (v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2]) * \
                atoms.rmass[:n]
        return sample_peratom_input(self, value)

    def end_of_step(self) -> None:
        system = self.system
        step = system.ntimestep
        if step < self.nvalid_last or step > self.nvalid:
            raise LammpsError("Invalid timestep reset for fix ave/chunk")
        if step != self.nvalid:
            return
        self.nvalid_last = self.nvalid
        cchunk = self.cchunk
        nvalues = len(self.values)
        if self.irepeat == 0:
            self.nchunk = cchunk.setup_chunks()
            self._allocate()
            if self.nrepeat > 1 and self.ave == "one":
                cchunk.lock(self, step, step + (self.nrepeat - 1) * self.nevery)
            elif self.ave in ("running", "window") and not self.lockforever:
                cchunk.lock(self, step, -1)
                self.lockforever = True
            self.count_many = np.zeros(self.nchunk)
            self.count_sum = np.zeros(self.nchunk)
            self.values_many = np.zeros((self.nchunk, nvalues))
        elif self.densityflag:
            cchunk.setup_chunks()

        cchunk.compute_ichunk()
        ichunk = cchunk.ichunk
        atoms = system.atoms
        chosen = ((atoms.mask[: atoms.n] & self.groupbit) != 0) & (ichunk > 0)
        index = ichunk[chosen] - 1
        nchunk = self.nchunk
        count_one = np.bincount(index, minlength=nchunk)[:nchunk].astype(np.float64)
        values_one = np.zeros((nchunk, nvalues))
        for m, value in enumerate(self.values):
            data = self._per_atom(value)[chosen]
            values_one[:, m] = np.bincount(index, weights=data, minlength=nchunk)[:nchunk]

        units = system.units
        if self.normflag == "all":
            self.count_many += count_one
            self.values_many += values_one
        else:
            self.count_many = count_one.copy()
            volume = self._volume()
            live = self.count_many > 0.0
            count, vol = self.count_many[live], volume[live]
            for j, value in enumerate(self.values):
                one = values_one[live, j]
                if value.kind == "temp":
                    one = units.mvv2e * one / ((self.cdof + self.adof * count) * units.boltz)
                elif value.kind == "density/number":
                    one = one / vol
                elif value.kind == "density/mass":
                    one = MV2D * (one / vol)
                elif not self.scaleflag_none:
                    one = one / count
                self.values_many[live, j] += one
            self.count_sum += self.count_many

        if not self.sampled(step):
            return
        if self.nrepeat > 1 and self.ave == "one":
            cchunk.unlock(self)

        repeat = float(self.nrepeat)
        if self.normflag == "all":
            count_sum = self.count_many.copy()
            values_sum = self.values_many.copy()
            volume = self._volume()
            live = count_sum > 0.0
            count, vol = count_sum[live], volume[live]
            for j, value in enumerate(self.values):
                column = values_sum[live, j]
                if value.kind == "temp":
                    column *= units.mvv2e / ((repeat * self.cdof + self.adof * count)
                                             * units.boltz)
                elif value.kind == "density/number":
                    column /= vol
                    column /= repeat
                elif value.kind == "density/mass":
                    column /= vol
                    column *= MV2D / repeat
                elif self.scaleflag_none:
                    column /= repeat
                else:
                    column /= count
                values_sum[live, j] = column
            count_sum /= repeat
        else:
            values_sum = self.values_many / repeat
            count_sum = self.count_sum / repeat

        if self.ave == "one":
            self.values_total[:nchunk] = values_sum
            self.count_total[:nchunk] = count_sum
            self.normcount = 1
        elif self.ave == "running":
            self.values_total[:nchunk] += values_sum
            self.count_total[:nchunk] += count_sum
            self.normcount += 1
        else:
            k = self.iwindow
            self.values_total[:nchunk] += values_sum
            if self.window_limit:
                self.values_total[:nchunk] -= self.values_list[k, :nchunk]
            self.values_list[k, :nchunk] = values_sum
            self.count_total[:nchunk] += count_sum
            if self.window_limit:
                self.count_total[:nchunk] -= self.count_list[k, :nchunk]
            self.count_list[k, :nchunk] = count_sum
            self.iwindow += 1
            if self.iwindow == self.nwindow:
                self.iwindow = 0
                self.window_limit = True
            self.normcount = self.nwindow if self.window_limit else self.iwindow
        if self.fp is not None:
            self._write(step)

    def _volume(self) -> np.ndarray:
        cchunk = self.cchunk
        if cchunk.chunk_volume_vec is not None:
            return np.asarray(cchunk.chunk_volume_vec, dtype=np.float64)
        return np.full(self.nchunk, cchunk.chunk_volume_scalar)

    def _write(self, step: int) -> None:
        fp = self.fp
        if self.overwrite:
            fp.seek(self.filepos)
        nchunk = self.nchunk
        count = 0.0
        for m in range(nchunk):
            count += self.count_total[m]
        lines = [f"{step} {nchunk} {fmt(count)}"]
        cchunk = self.cchunk
        coord = cchunk.coord
        norm = self.normcount
        for m in range(nchunk):
            head = f"  {m + 1}"
            if cchunk.compress:
                origin = int(cchunk.chunkID[m])
                head += f" {origin}"
                row = origin - 1
            else:
                row = m
            for k in range(self.ncoord):
                head += " " + printf_one("%g", float(coord[row, k]))
            head += " " + printf_one("%g", self.count_total[m] / norm)
            body = "".join(printf_one(self.format, float(self.values_total[m, j] / norm))
                           for j in range(len(self.values)))
            lines.append(head + body)
        fp.write("\n".join(lines) + "\n")
        fp.flush()
        if self.overwrite:
            fp.truncate()

    # -- outputs -----------------------------------------------------------------------------
    def compute_array(self, i: int, j: int) -> float:
        if i >= self.nchunk:
            return 0.0
        cchunk = self.system.computes.get(self.idchunk)
        if j < self.colextra:
            # the chunk coordinates exist once the chunks were set up (a run's setup)
            if cchunk is None or cchunk.coord is None:
                return 0.0
            if cchunk.compress:
                if j == 0:
                    return float(cchunk.chunkID[i])
                return float(cchunk.coord[i, j - 1])
            return float(cchunk.coord[i, j])
        j -= self.colextra + 1
        if not self.normcount:
            return 0.0
        if j < 0:
            return float(self.count_total[i] / self.normcount)
        return float(self.values_total[i, j] / self.normcount)

    def unfix(self) -> None:
        cchunk = self.system.computes.get(self.idchunk)
        if cchunk is not None and (self.nrepeat > 1 or self.ave in ("running", "window")):
            if self.ave in ("running", "window"):
                cchunk.unlock(self)
            cchunk.lockcount -= 1
        if self.fp is not None:
            self.fp.close()
            self.fp = None
