"""``pylmp``: the command line of LAMMPS's ``lmp`` (single-dash flags, same meanings), plus
pylmp's own options with double dashes.

    pylmp -in in.pour -var seed 123 -log none
    pylmp < in.pour
    pylmp compare in.pour --report r.json --plot p.png
    pylmp --engine lammps --np 4 -in in.pour
"""

from __future__ import annotations

import gc
import signal
import sys
import textwrap
import time
from dataclasses import dataclass, field

from . import __version__
from .errors import LammpsError, QuitSignal
from .output import cite
from .output.log import Output

LAMMPS_SYNTAX = "22 Jul 2025"
BANNER = f"pylmp {__version__} (LAMMPS {LAMMPS_SYNTAX} syntax)"

USAGE = """\
Usage: pylmp [options] [< input]
       pylmp compare DECK [-var NAME VALUE ...] [--report R.json] [--plot P.png] [--rtol X]
       pylmp --engine lammps [--np N] [lmp options]

Options, as lmp's:
  -in/-i FILE            read commands from FILE (default: standard input)
  -var/-v NAME V1 V2 ..  define index variable NAME with values V1 V2 ...
  -log/-l FILE|none      log file (default: log.lammps)
  -screen/-sc FILE|none  where screen output goes (default: the terminal)
  -echo/-e none|screen|log|both
                         echo commands (default: log)
  -suffix/-sf STYLE      style suffix (pylmp has one engine); omp also runs package omp 0
  -package/-pk ARGS      a package command before the deck (package omp N: N threads)
  -nocite/-nc            no citation notice
  -nonbuf/-nb            flush screen and log after every line
  -help/-h               this text and the commands and styles pylmp has

pylmp's own options:
  --allow-shell          let the deck's shell command run programs
  --engine pylmp|lammps  lammps: hand the same command line to LAMMPS (the lmp of the
                         lammps package), e.g. when a deck outgrows one core
  --np N                 with --engine lammps: run it as mpirun -np N lmp ...
  --threads N            run the parallel kernels on N threads (default OMP_NUM_THREADS,
                         else 1; the results are the same bits at any count; as
                         -pk omp N, which overrides it)
  --version              print the version and exit
"""


@dataclass
class Options:
    input: str | None = None
    variables: list[tuple[str, list[str]]] = field(default_factory=list)
    log: str | None = "log.lammps"
    screen: str | None = "-"          # "-" is the terminal (stdout)
    echo: str | None = None
    allow_shell: bool = False
    unbuffered: bool = False
    nocite: bool = False
    help: bool = False
    version: bool = False
    convert: list[str] | None = None   # -restart2data/-restart2dump: the commands instead
    threads: int | None = None         # None: pylmp.engine.jit's default
    suffix: str | None = None
    packages: list[list[str]] = field(default_factory=list)   # -pk: package commands


def _invalid(arg: str) -> LammpsError:
    return LammpsError(f"Invalid command-line argument: {arg}")


def parse_args(argv: list[str]) -> Options:
    opts = Options()
    i = 0

    def value(k: int) -> str:
        if i + k >= len(argv):
            raise _invalid(argv[i])
        return argv[i + k]

    while i < len(argv):
        arg = argv[i]
        if arg in ("-in", "-i"):
            opts.input = value(1)
            i += 2
        elif arg in ("-var", "-v"):
            name = value(1)
            value(2)   # at least one value
            j = i + 3
            while j < len(argv) and not argv[j].startswith("-"):
                j += 1
            opts.variables.append((name, argv[i + 2: j]))
            i = j
        elif arg in ("-log", "-l"):
            opts.log = None if value(1) == "none" else value(1)
            i += 2
        elif arg in ("-screen", "-sc"):
            opts.screen = None if value(1) == "none" else value(1)
            i += 2
        elif arg in ("-echo", "-e"):
            if value(1) not in ("none", "screen", "log", "both"):
                raise LammpsError(f"Unknown echo keyword: {value(1)}")
            opts.echo = value(1)
            i += 2
        elif arg in ("-suffix", "-sf"):
            opts.suffix = value(1)
            i += 2
        elif arg in ("-package", "-pk"):
            value(1)
            j = i + 2
            while j < len(argv) and not argv[j].startswith("-"):
                j += 1
            opts.packages.append(argv[i + 1: j])
            i = j
        elif arg in ("-nocite", "-nc"):
            opts.nocite = True
            i += 1
        elif arg in ("-nonbuf", "-nb"):
            opts.unbuffered = True
            i += 1
        elif arg in ("-help", "-h"):
            opts.help = True
            i += 1
        elif arg == "--allow-shell":
            opts.allow_shell = True
            i += 1
        elif arg == "--version":
            opts.version = True
            i += 1
        elif arg == "--threads":
            if not value(1).isdigit() or int(value(1)) < 1:
                raise _invalid(arg)
            opts.threads = int(value(1))
            i += 2
        elif arg in ("-restart2data", "-r2data", "-restart2dump", "-r2dump"):
            # LAMMPS: read_restart FILE, then write_data/write_dump ARGS noinit, no deck
            if i + 2 >= len(argv):
                raise _invalid(arg)
            j = i + 2
            while j < len(argv) and not argv[j].startswith("-"):
                j += 1
            writer = "write_data" if "data" in arg else "write_dump"
            opts.convert = [f"read_restart {argv[i + 1]}",
                            " ".join([writer, *argv[i + 2: j], "noinit"])]
            i = j
        elif arg in ("-partition", "-p", "-plog", "-pscreen", "-kokkos", "-k", "-reorder",
                     "-mpicolor",
                     "-cite", "-c", "-skiprun", "-sr", "-mdi"):
            raise LammpsError(f"Command-line option {arg} exists in LAMMPS but is not "
                              "modelled by pylmp")
        else:
            raise _invalid(arg)
    return opts


def open_output(opts: Options) -> Output:
    """Screen and log as the options ask; the banner goes to both, as LAMMPS's does."""
    if opts.screen == "-":
        screen = sys.stdout
    elif opts.screen is None:
        screen = None
    else:
        screen = _open_file(opts.screen, "screen file")
    log = _open_file(opts.log, "logfile") if opts.log else None
    if opts.unbuffered:
        for stream in (screen, log):
            if stream is not None and hasattr(stream, "reconfigure"):
                stream.reconfigure(line_buffering=True)
    out = Output(screen=screen, log=log)
    if opts.nocite:
        cite.disable(out)
    out.message(BANNER)
    return out


def _open_file(path: str, what: str):
    try:
        return open(path, "w")
    except OSError as err:
        raise LammpsError(f"Cannot open {what} {path}: {err.strerror}") from None


def start(opts: Options):
    """An interpreter with the outputs, -var variables, -echo setting, thread count and
    package commands of ``opts`` (-sf omp without -pk omp runs package omp 0, as LAMMPS's
    post_create does)."""
    from .engine import jit
    from .interpreter import Interpreter

    jit.use_threads(jit.default_threads() if opts.threads is None else opts.threads)
    out = open_output(opts)
    lmp = Interpreter(output=out, allow_shell=opts.allow_shell)
    try:
        for name, values in opts.variables:
            lmp.variables.set_index(name, values)
        if opts.echo is not None:
            lmp.execute(["echo", opts.echo], None)
        packages = list(opts.packages)
        if opts.suffix == "omp" and not any(p[:1] == ["omp"] for p in packages):
            packages.insert(0, ["omp", "0"])
        for words in packages:
            lmp.one(" ".join(["package", *words]), None)   # echoed, as LAMMPS's input->one
    except LammpsError:
        out.close()
        raise
    return lmp


def wall_time(seconds: float) -> str:
    total = int(seconds)
    return f"Total wall time: {total // 3600}:{total // 60 % 60:02d}:{total % 60:02d}"


def run(lmp, path: str | None) -> int:
    """Run the deck to its end, a quit, or an error; the exit status."""
    previous = signal.getsignal(signal.SIGINT)

    def interrupt(signum, frame):
        if lmp.interrupted:       # a second Ctrl-C stops at once
            raise KeyboardInterrupt
        lmp.interrupted = True

    if previous is signal.default_int_handler:
        signal.signal(signal.SIGINT, interrupt)
    out = lmp.out
    try:
        lmp.file(path)
        cite.flush(out)   # as LAMMPS's CiteMe does when the input ends
        out.message(wall_time(time.perf_counter() - lmp.start_time))
        return 0
    except QuitSignal as stop:
        if stop.message:
            out.message(stop.message)
        return stop.status
    except LammpsError as err:
        out.message(err.format())
        return 1
    except KeyboardInterrupt:
        out.message("ERROR: Interrupted (Ctrl-C)")
        return 130
    finally:
        if previous is signal.default_int_handler:
            signal.signal(signal.SIGINT, previous)
        lmp.release()
        out.close()
        sys.stdout.flush()


def help_text() -> str:
    from .output import thermo  # noqa: F401  (registers the thermo keywords)
    from .registry import COMMANDS, KEYWORDS, STYLES, load_all

    load_all()
    parts = [BANNER, "", USAGE, "Commands and styles pylmp has (the rest of LAMMPS's are "
             "reported as not modelled):", ""]

    def listing(title: str, names) -> None:
        parts.append(f"* {title}:")
        body = " ".join(sorted(names)) or "(none)"
        parts.append(textwrap.fill(body, width=78, initial_indent="  ",
                                   subsequent_indent="  "))
        parts.append("")

    listing("Commands", COMMANDS)
    for kind in sorted(STYLES):
        listing(f"{kind.capitalize()} styles", STYLES[kind])
    listing("Thermo keywords", KEYWORDS)
    return "\n".join(parts)


def split_engine(argv: list[str]) -> tuple[str, int, list[str]]:
    """Take --engine and --np out of the command line: (engine, nprocs, the rest)."""
    engine, nprocs, rest = "pylmp", 1, []
    i = 0
    while i < len(argv):
        if argv[i] in ("--engine", "--np"):
            if i + 1 >= len(argv):
                raise _invalid(argv[i])
            if argv[i] == "--engine":
                engine = argv[i + 1]
                if engine not in ("pylmp", "lammps"):
                    raise LammpsError(f"Unknown engine {engine}: expected pylmp or lammps")
            else:
                if not argv[i + 1].isdigit() or int(argv[i + 1]) < 1:
                    raise LammpsError(f"Invalid --np value {argv[i + 1]}")
                nprocs = int(argv[i + 1])
            i += 2
        else:
            rest.append(argv[i])
            i += 1
    if nprocs > 1 and engine != "lammps":
        raise LammpsError("--np needs --engine lammps: pylmp runs on one core")
    return engine, nprocs, rest


def main(argv: list[str] | None = None) -> int:
    """The ``pylmp`` program; its exit status. Called as the program (``argv`` None: the
    process ends next), it spares the exit a garbage collection over numba's hundreds of
    thousands of objects (a fifth of a warm ``run 0``): every output is closed by then."""
    if argv is not None:
        return _main(argv)
    status = _main(sys.argv[1:])
    gc.freeze()
    return status


def _main(argv: list[str]) -> int:
    if argv[:1] == ["compare"]:
        from .compare.command import main as compare_main

        return compare_main(argv[1:])
    try:
        engine, nprocs, argv = split_engine(argv)
        if engine == "lammps":
            from .compare.handoff import run_in_lammps

            return run_in_lammps(argv, nprocs)
        opts = parse_args(argv)
        if opts.version:
            print(BANNER)
            return 0
        if opts.help:
            print(help_text())
            return 0
        lmp = start(opts)
    except LammpsError as err:
        print(err.format())
        return 1
    if opts.convert is not None:
        return convert(lmp, opts.convert)
    return run(lmp, opts.input)


def convert(lmp, lines: list[str]) -> int:
    """-restart2data / -restart2dump: the two commands, then exit (no wall-time line)."""
    try:
        lmp.commands_list(lines)
        return 0
    except LammpsError as err:
        lmp.out.message(err.format())
        return 1
    finally:
        lmp.out.close()
        sys.stdout.flush()
