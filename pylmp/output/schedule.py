"""When output happens (src/output.cpp): thermo every N (or at steps an equal-style variable
names) plus the last step of every run, each dump every N, and the step of the next output.

The interpreter keeps one OutputSchedule as ``lmp.schedule``; like LAMMPS's Output it creates the
computes thermo_temp, thermo_press and thermo_pe and starts with thermo_style one."""

from __future__ import annotations

from .. import virial_steps
from ..arguments import missing
from ..commands.compute import create_compute
from ..errors import LammpsError
from ..formatting import fmt
from ..numeric import inumeric
from ..restart.schedule import RestartSchedule
from . import finish, values
from .thermo import ID_PE, ID_PRESS, ID_TEMP, Thermo
from .timer import Timer


class OutputSchedule:
    def __init__(self, lmp):
        self.lmp = lmp
        create_compute(lmp, [ID_TEMP, "all", "temp"])
        create_compute(lmp, [ID_PRESS, "all", "pressure", ID_TEMP])
        create_compute(lmp, [ID_PE, "all", "pe"])
        self.thermo = Thermo(lmp, ["one"])
        self.thermo_every = 0
        self.var_thermo: str | None = None
        self.timer = Timer()
        self.next = 0
        self.next_thermo = 0
        self.last_thermo = -1
        self.next_dump_any = 0
        self.last_run = None   # the RunState of the last run (thermo keywords between runs)
        self.restart = RestartSchedule(lmp)

    @property
    def dumps(self) -> list:
        return self.lmp.system.dumps

    # -- thermo settings --------------------------------------------------------------------
    def set_thermo(self, args: list[str]) -> None:
        """thermo N | thermo v_name."""
        if len(args) != 1:
            raise LammpsError("Illegal thermo command")
        word = args[0]
        if word.startswith("v_"):
            self.var_thermo = word[2:]
            self.thermo_every = 0
        else:
            every = inumeric(word)
            if every < 0:
                raise LammpsError(f"Illegal thermo output frequency {every}")
            self.thermo_every = every
            self.var_thermo = None

    def create_thermo(self, args: list[str]) -> None:
        """thermo_style: a new Thermo (its thermo_modify settings start over)."""
        if not args:
            raise missing("thermo_style")
        if self.thermo.modified:
            self.lmp.out.warning(
                "New thermo_style command, previous thermo_modify settings will be lost")
        self.thermo = Thermo(self.lmp, args)

    # -- dumps ------------------------------------------------------------------------------
    def find_dump(self, dump_id: str):
        for dump in self.dumps:
            if dump.id == dump_id:
                return dump
        return None

    def add_dump(self, dump) -> None:
        self.dumps.append(dump)

    def delete_dump(self, dump_id: str) -> None:
        dump = self.find_dump(dump_id)
        if dump is None:
            raise LammpsError(f"Could not find undump ID: {dump_id}")
        dump.close()
        self.dumps.remove(dump)

    # -- the run ----------------------------------------------------------------------------
    def init(self) -> None:
        """Output::init at run init: thermo formats and computes, variable checks, dumps."""
        if self.var_thermo is not None:
            if not values.variable_exists(self.lmp, self.var_thermo):
                raise LammpsError("Variable name for thermo every does not exist")
            if not values.variable_is_equal_style(self.lmp, self.var_thermo):
                raise LammpsError("Variable for thermo every is invalid style")
        self.thermo.init()
        for dump in self.dumps:
            dump.init()
            if dump.var_every is not None:
                if not values.variable_exists(self.lmp, dump.var_every):
                    raise LammpsError("Variable name for dump every or delta does not exist")
                if not values.variable_is_equal_style(self.lmp, dump.var_every):
                    raise LammpsError("Variable for dump every or delta is invalid style")

    def setup_banner(self, run) -> None:
        """Verlet::setup's first lines (screen only)."""
        system = self.lmp.system
        self.lmp.out.screen_only(
            "Setting up Verlet run ...\n"
            f"  Unit style    : {system.units.style}\n"
            f"  Current step  : {system.ntimestep}\n"
            f"  Time step     : {fmt(system.dt)}")

    def _variable_step(self, name: str, what: str) -> int:
        step = int(values.equal_variable(self.lmp, name))
        if step <= self.lmp.system.ntimestep:
            raise LammpsError(f"{what} every variable returned a bad timestep")
        return step

    def setup(self, run, memflag: bool = True) -> None:
        """Output::setup: dumps due now, the memory line, the thermo header and first row,
        and the next output step."""
        system = self.lmp.system
        step = system.ntimestep
        self.last_run = run
        if self.dumps:
            for i, dump in enumerate(self.dumps):
                write = (dump.every and step % dump.every == 0 and dump.last_dump != step)
                if dump.last_dump < 0 and dump.first_flag:
                    write = True
                if dump.clearstep or dump.var_every is not None:   # may invoke computes
                    virial_steps.clearstep_compute(system)
                if write:
                    dump.write()
                    dump.last_dump = step
                if dump.every:
                    dump.next_dump = (step // dump.every) * dump.every + dump.every
                else:
                    dump.next_dump = self._variable_step(dump.var_every, "Dump")
                if dump.clearstep or dump.var_every is not None:
                    if write:
                        virial_steps.addstep_compute(system, dump.next_dump)
                    else:
                        virial_steps.addstep_compute_all(system, dump.next_dump)
                self.next_dump_any = (dump.next_dump if i == 0
                                      else min(self.next_dump_any, dump.next_dump))
        else:
            self.next_dump_any = run.last + 1
        if memflag:
            finish.memory_usage(self.lmp)
        if not self.thermo.formats:   # a thermo_style given before a run with pre no
            self.thermo.init()
        virial_steps.clearstep_compute(system)
        self.thermo.header()
        self.thermo.compute(False)
        self.last_thermo = step
        if self.var_thermo is not None:
            self.next_thermo = self._variable_step(self.var_thermo, "Thermo")
        elif self.thermo_every:
            self.next_thermo = min((step // self.thermo_every) * self.thermo_every
                                   + self.thermo_every, run.last)
        else:
            self.next_thermo = run.last
        virial_steps.addstep_compute(system, self.next_thermo)
        self.restart.setup(run)
        self.next = min(self.next_dump_any, self.next_thermo, self.restart.next)

    def write(self, step: int) -> None:
        """Output::write on a step where some output is due."""
        system = self.lmp.system
        run = system.run_state
        if self.next_dump_any == step:
            for i, dump in enumerate(self.dumps):
                if dump.next_dump == step:
                    if dump.clearstep or dump.var_every is not None:
                        virial_steps.clearstep_compute(system)
                    if dump.last_dump != step:
                        dump.write()
                        dump.last_dump = step
                    if dump.every:
                        dump.next_dump += dump.every
                    else:
                        dump.next_dump = self._variable_step(dump.var_every, "Dump")
                    if dump.clearstep or dump.var_every is not None:
                        virial_steps.addstep_compute(system, dump.next_dump)
                self.next_dump_any = (dump.next_dump if i == 0
                                      else min(self.next_dump_any, dump.next_dump))
        if self.restart.next == step:
            self.restart.write(step)
        if self.next_thermo == step:
            virial_steps.clearstep_compute(system)
            if self.last_thermo != step:
                self.thermo.compute(True)
            self.last_thermo = step
            if self.var_thermo is not None:
                self.next_thermo = self._variable_step(self.var_thermo, "Thermo")
            elif self.thermo_every:
                self.next_thermo += self.thermo_every
            else:
                self.next_thermo = run.last
            self.next_thermo = min(self.next_thermo, run.last)
            virial_steps.addstep_compute(system, self.next_thermo)
        self.next = min(self.next_dump_any, self.next_thermo, self.restart.next)

    def reset_timestep(self, step: int) -> None:
        """Output::reset_timestep during a run (dumps must be undumped first): thermo resumes
        at the next multiple of its interval. Between runs the next setup decides."""
        run = self.lmp.system.run_state
        if run is None:
            return
        if self.var_thermo is not None:
            nxt = int(values.equal_variable(self.lmp, self.var_thermo))
            if nxt < step:
                raise LammpsError("Thermo_modify every variable returned a bad timestep")
            self.next_thermo = nxt
        elif self.thermo_every:
            nxt = (step // self.thermo_every) * self.thermo_every
            self.next_thermo = nxt if nxt >= step else nxt + self.thermo_every
        else:
            self.next_thermo = run.last
        self.next = min(self.next_dump_any, self.next_thermo)

    def finish(self, run) -> None:
        """The end of a run: the yaml footer and the loop summary (Finish::end)."""
        self.thermo.footer()
        finish.end(self.lmp, run, full=getattr(run, "post", True))
        self.lmp.system.natoms_lost = 0
