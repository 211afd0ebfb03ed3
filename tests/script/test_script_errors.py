"""Error paths pylmp reports in its own words (where LAMMPS would run the command or has a
feature pylmp does not model): each stops with ``ERROR: ...`` naming the deck line, shows the
command, exits with status 1 and never prints a traceback."""

from __future__ import annotations

import subprocess
import sys

import pytest
from script_harness import run_pylmp

from pylmp import registry
from pylmp.compare.engines import pylmp_env


def _error(deck: str, tmp_path, extra=()) -> tuple[str, str]:
    run = run_pylmp(deck, tmp_path, extra=extra)
    assert run.returncode == 1, run.stdout
    errors = [line for line in run.stdout.splitlines() if line.startswith("ERROR")]
    assert len(errors) == 1, run.stdout
    assert "Traceback" not in run.stdout
    return errors[0], run.stdout


@pytest.mark.parametrize("deck, message", [
    ("print hi\nshell echo hello", "The shell command runs programs named by the deck; "
                                   "pylmp refuses it unless started with --allow-shell"),
    ("print hi\npython source here", "Command python exists in LAMMPS but is not modelled by "
                                     "pylmp (pylmp does not run Python code from a deck)"),
    ("print hi\nminimize 0 0 10 10", "Command minimize exists in LAMMPS but is not modelled "
                                     "by pylmp"),
    ("print hi\nprnt hello", "Unknown command: prnt hello (did you mean: print?)"),
    ("print hi\nvariable a atom x*2", "Variable style atom exists in LAMMPS but is not "
                                      "modelled by pylmp"),
    ("print hi\nvariable a universe x y", "Variable style universe exists in LAMMPS but is "
                                          "not modelled by pylmp"),
    ("print hi\nvariable a loop 1.5", "Expected integer parameter instead of '1.5' in input "
                                      "script or data file"),
    ("print hi\nvariable n internal 2x", "Expected floating point parameter instead of '2x' in "
                                         "input script or data file"),
    ("print hi\npartition yes 2 print no", "Numeric index 2 is out of bounds (1-1)"),
    ("print hi\nlog /no/such/dir/x.log", "Cannot open logfile /no/such/dir/x.log: "
                                         "No such file or directory"),
    ("print hi\nprint x file /no/such/dir/x", "Cannot open print file /no/such/dir/x: "
                                              "No such file or directory"),
])
def test_pylmp_message(deck, message, tmp_path):
    line, _ = _error(deck, tmp_path)
    assert line == f"ERROR: {message} (in.deck:2)"


def test_error_in_included_file_names_that_file(tmp_path):
    tmp_path.mkdir(exist_ok=True)
    (tmp_path / "sub.in").write_text("print inner\n\nprint $(1/0)\n")
    line, out = _error("print outer\ninclude sub.in\nprint never", tmp_path)
    assert line == "ERROR: Divide by 0 in variable formula (sub.in:3)"
    assert "Last command: print $(1/0)" in out
    assert "never" not in out


def test_error_in_continued_command_names_its_first_line(tmp_path):
    line, out = _error('print hi\nprint "a" &\n  bogus &\n  x', tmp_path)
    assert line == "ERROR: Unknown print keyword: bogus (in.deck:2)"


def test_error_after_jump_names_the_line_of_the_pass(tmp_path):
    deck = "variable i loop 3\nlabel top\nif \"$i == 3\" then \"print $(1/0)\"\nnext i\n" \
           "jump SELF top\n"
    line, _ = _error(deck, tmp_path)
    assert line == "ERROR: Divide by 0 in variable formula (in.deck:3)"


def test_unexpected_python_exception_becomes_an_error_line(tmp_path, monkeypatch):
    def broken(lmp, args):
        return 1 / 0

    monkeypatch.setitem(registry.COMMANDS, "broken_for_test", broken)
    line, _ = _error("print hi\nbroken_for_test 1 2", tmp_path)
    assert line == ("ERROR: Internal error in command broken_for_test: ZeroDivisionError: "
                    "division by zero (in.deck:2)")


def test_error_is_written_to_the_log_too(tmp_path):
    run = run_pylmp("print hi\nprint $(sqrt(-1))", tmp_path)
    assert "ERROR: Sqrt of negative value in variable formula (in.deck:2)" in run.log
    assert "hi" in run.log.splitlines()


@pytest.mark.parametrize("args, message", [
    (["-bogus"], "ERROR: Invalid command-line argument: -bogus"),
    (["-in"], "ERROR: Invalid command-line argument: -in"),
    (["-var", "x"], "ERROR: Invalid command-line argument: -var"),
    (["-echo", "loud"], "ERROR: Unknown echo keyword: loud"),
    (["-in", "no_such_deck.in"], "ERROR: Cannot open input script no_such_deck.in: "
                                 "No such file or directory"),
    (["-partition", "2x1"], "ERROR: Command-line option -partition exists in LAMMPS but is "
                            "not modelled by pylmp"),
])
def test_command_line_errors(args, message, tmp_path, capsys, monkeypatch):
    from pylmp.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(["-log", "none"] + args) == 1
    assert message in capsys.readouterr().out


def _pylmp(args, cwd, stdin=None):
    return subprocess.run([sys.executable, "-m", "pylmp", *args], cwd=cwd, env=pylmp_env(),
                          input=stdin, capture_output=True, text=True, timeout=120)


def test_exit_status_and_no_traceback_as_a_process(tmp_path):
    (tmp_path / "in.bad").write_text("print start\nvariable a equal 1/0\nprint $a\n")
    proc = _pylmp(["-in", "in.bad"], tmp_path)
    assert proc.returncode == 1
    assert "ERROR: Variable a: Divide by 0 in variable formula (in.bad:3)" in proc.stdout
    assert "Traceback" not in proc.stderr + proc.stdout
    assert (tmp_path / "log.lammps").read_text().splitlines()[-2:] == [
        "ERROR: Variable a: Divide by 0 in variable formula (in.bad:3)",
        "Last command: print $a"]


def test_quit_status_and_stdin_input_as_a_process(tmp_path):
    proc = _pylmp(["-log", "none"], tmp_path, stdin="print piped\nquit 4\nprint never\n")
    assert proc.returncode == 4
    assert proc.stdout.splitlines()[1:] == ["piped"]


def test_shell_runs_with_allow_shell(tmp_path):
    deck = "shell mkdir made\nshell cd made\nprint inside file here.txt\nshell cd ..\n" \
           "shell putenv PYLMP_SHELL_TEST=set\nvariable e getenv PYLMP_SHELL_TEST\nprint $e\n"
    run = run_pylmp(deck, tmp_path, extra=["--allow-shell"])
    assert run.returncode == 0, run.stdout
    assert (tmp_path / "made" / "here.txt").read_text() == "inside\n"
    assert "set" in run.stdout.splitlines()


def test_shell_failure_is_a_warning(tmp_path):
    run = run_pylmp("shell cd /no/such/dir\nprint after", tmp_path, extra=["--allow-shell"])
    assert run.returncode == 0
    assert ("WARNING: Shell command 'cd /no/such/dir' failed with error 'No such file or "
            "directory' (in.deck:1)") in run.stdout
