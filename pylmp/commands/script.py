"""The commands of the script language itself (src/input.cpp): variable, print, include,
label, jump, next, if, log, echo, clear, quit, shell, python. Messages are LAMMPS's."""

from __future__ import annotations

import os
import subprocess
import sys

from ..arguments import Words, missing, options
from ..errors import LammpsError, QuitSignal, Where
from ..numeric import inumeric, logical
from ..registry import command
from ..script.boolean import evaluate_boolean
from ..script.reader import Source


@command("variable")
def variable(lmp, args: list[str]) -> None:
    lmp.variables.command(args)


@command("next")
def next_(lmp, args: list[str]) -> None:
    if lmp.variables.next(args):
        lmp.jump_skip = True


def _open(path: str, mode: str, what: str):
    try:
        return open(path, mode)
    except OSError as err:
        raise LammpsError(f"Cannot open {what} {path}: {err.strerror}") from None


@command("print")
def print_(lmp, args: list[str]) -> None:
    if not args:
        raise missing("print")
    text = lmp.substitute(args[0])
    fp = None
    screen = True
    universe = False

    def flag(key: str):
        def read(words: Words) -> None:
            nonlocal fp, screen, universe
            value = words.word(f"print {key}")
            if key in ("file", "append"):
                if fp is not None:
                    fp.close()
                fp = _open(value, "w" if key == "file" else "a", "print file")
            elif key == "screen":
                screen = logical(value)
            else:
                universe = logical(value)
        return read

    try:
        options(Words(args, "print", pos=1),
                {key: flag(key) for key in ("file", "append", "screen", "universe")},
                "Unknown print keyword: {word}")
        if screen:
            lmp.out.message(text)
        if fp is not None:
            fp.write(text + "\n")
        if universe:   # one partition: the universe screen and log are the world's
            lmp.out.message(text)
    finally:
        if fp is not None:
            fp.close()


@command("include")
def include(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError("Illegal include command")
    lmp.read(Source.open(args[0]))


def _current_source(lmp, name: str) -> Source:
    if not lmp.sources:
        raise LammpsError(f"The {name} command works only within an input script")
    return lmp.sources[-1]


@command("jump")
def jump(lmp, args: list[str]) -> None:
    if len(args) not in (1, 2):
        raise LammpsError(
            f"Illegal jump command: expected 1 or 2 argument(s) but found {len(args)}")
    if lmp.jump_skip:
        lmp.jump_skip = False
        return
    source = _current_source(lmp, "jump")
    if args[0] == "SELF":
        source.rewind()
    else:
        source.replace(args[0])
    if len(args) == 2:
        lmp.label_active = True
        lmp.label = args[1]
        lmp.label_where = lmp.where


@command("label")
def label(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError(f"Illegal label command: expected 1 argument but found {len(args)}")
    if lmp.label_active and lmp.label == args[0]:
        lmp.label_active = False


@command("if")
def if_(lmp, args: list[str]) -> None:
    """if BOOLEAN then CMDS... [elif BOOLEAN CMDS...]... [else CMDS...]"""
    if len(args) < 3:
        raise missing("if")
    if args[1] != "then":
        raise LammpsError(f"Illegal if command: expected \"then\" but found \"{args[1]}\"")
    where = lmp.where
    test = evaluate_boolean(lmp.substitute(args[0]))
    first = 2
    end = _block_end(args, first)
    if test != 0.0:
        _run_block(lmp, args[first:end], "then", where)
        return
    i = end
    while i < len(args):
        if i + 2 > len(args):
            raise missing("if then")
        if args[i] == "elif":
            test = evaluate_boolean(lmp.substitute(args[i + 1]))
            first = i + 2
        else:
            test = 1.0
            first = i + 1
        end = _block_end(args, first)
        if test != 0.0:
            _run_block(lmp, args[first:end], "elif/else", where)
            return
        i = end


def _block_end(args: list[str], first: int) -> int:
    i = first
    while i < len(args) and args[i] not in ("elif", "else"):
        i += 1
    return i


def _run_block(lmp, commands: list[str], kind: str, where: Where) -> None:
    if not commands:
        raise missing(f"if {kind}")
    if any(c == "" for c in commands):
        raise LammpsError(f"Illegal if {kind} command: execute command is empty")
    for text in commands:
        lmp.one(text, Where(where.file, where.line, text))


@command("log")
def log(lmp, args: list[str]) -> None:
    if len(args) not in (1, 2):
        raise LammpsError(
            f"Illegal log command: expected 1 or 2 argument(s) but found {len(args)}")
    append = False
    if len(args) == 2:
        if args[1] != "append":
            raise LammpsError(f"Unknown log keyword: {args[1]}")
        append = True
    path = None if args[0] == "none" else args[0]
    try:
        lmp.out.open_log(path, append)
    except OSError as err:
        raise LammpsError(f"Cannot open logfile {args[0]}: {err.strerror}") from None


@command("echo")
def echo(lmp, args: list[str]) -> None:
    if len(args) != 1:
        raise LammpsError(f"Illegal echo command: expected 1 argument but found {len(args)}")
    settings = {"none": (False, False), "screen": (True, False), "log": (False, True),
                "both": (True, True)}
    if args[0] not in settings:
        raise LammpsError(f"Unknown echo keyword: {args[0]}")
    lmp.echo_screen, lmp.echo_log = settings[args[0]]


@command("clear")
def clear(lmp, args: list[str]) -> None:
    if args:
        raise LammpsError(f"Illegal clear command: unexpected arguments but found {len(args)}")
    lmp.clear()


@command("quit")
def quit_(lmp, args: list[str]) -> None:
    if len(args) > 1:
        raise LammpsError(
            f"Illegal quit command: expected 0 or 1 argument but found {len(args)}")
    raise QuitSignal(inumeric(args[0]) if args else 0)


@command("shell")
def shell(lmp, args: list[str]) -> None:
    """cd, mkdir, mv, rm, rmdir, putenv, or any other program (only with --allow-shell)."""
    if not lmp.allow_shell:
        raise LammpsError("The shell command runs programs named by the deck; "
                          "pylmp refuses it unless started with --allow-shell")
    if not args:
        raise missing("shell")
    sub, rest = args[0], args[1:]
    try:
        if sub == "cd":
            if len(rest) != 1:
                raise LammpsError(f"Illegal shell command: expected 2 arguments but found "
                                  f"{len(args)}")
            _attempt(lmp, f"cd {rest[0]}", os.chdir, rest[0])
        elif sub == "mkdir":
            for path in rest:
                _attempt(lmp, f"mkdir {path}", os.makedirs, path, exist_ok=True)
        elif sub == "mv":
            if len(rest) != 2:
                raise LammpsError(f"Illegal shell command: expected 3 arguments but found "
                                  f"{len(args)}")
            _attempt(lmp, f"mv {rest[0]} {rest[1]}", os.replace, rest[0], rest[1])
        elif sub == "rm":
            for path in rest:
                _attempt(lmp, f"rm {path}", os.unlink, path)
        elif sub == "rmdir":
            for path in rest:
                _attempt(lmp, f"rmdir {path}", os.rmdir, path)
        elif sub == "putenv":
            for item in rest:
                name, _, value = item.partition("=")
                os.environ[name] = value
        else:
            lmp.out.flush()
            sys.stdout.flush()
            line = " ".join(args)
            status = subprocess.run(line, shell=True).returncode
            if status != 0:
                lmp.out.warning(f"Shell command {line} returned with non-zero status")
    except ValueError as err:
        raise LammpsError(f"Illegal shell command: {err}") from None


def _attempt(lmp, description: str, fn, *args, **kwargs) -> None:
    try:
        fn(*args, **kwargs)
    except OSError as err:
        lmp.out.warning(f"Shell command '{description}' failed with error '{err.strerror}'")


@command("python")
def python(lmp, args: list[str]) -> None:
    raise LammpsError("Command python exists in LAMMPS but is not modelled by pylmp "
                      "(pylmp does not run Python code from a deck)")
