"""The pylmp command line: lmp's flags, the banner, screen and log destinations, -h."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from pylmp.cli import BANNER, main, parse_args, wall_time

REPO = Path(__file__).resolve().parents[2]


def _run(args, tmp_path, monkeypatch, capsys, deck='print "hello"\n'):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "in.deck").write_text(deck)
    status = main(["-in", "in.deck", *args])
    return status, capsys.readouterr().out


def test_banner_then_output_then_wall_time(tmp_path, monkeypatch, capsys):
    status, out = _run([], tmp_path, monkeypatch, capsys)
    assert status == 0
    assert out.splitlines() == [BANNER, "hello", "Total wall time: 0:00:00"]
    assert BANNER == "pylmp 0.1.0 (LAMMPS 22 Jul 2025 syntax)"
    # the log also echoes the command, as LAMMPS's does by default
    assert (tmp_path / "log.lammps").read_text().splitlines() == [
        BANNER, 'print "hello"', "hello", "Total wall time: 0:00:00"]


def test_log_none_and_named_log(tmp_path, monkeypatch, capsys):
    _run(["-log", "none"], tmp_path, monkeypatch, capsys)
    assert not (tmp_path / "log.lammps").exists()
    _run(["-l", "run.log"], tmp_path, monkeypatch, capsys)
    assert "hello" in (tmp_path / "run.log").read_text().splitlines()


def test_screen_none_and_screen_file(tmp_path, monkeypatch, capsys):
    status, out = _run(["-screen", "none"], tmp_path, monkeypatch, capsys)
    assert status == 0 and out == ""
    assert "hello" in (tmp_path / "log.lammps").read_text()
    status, out = _run(["-sc", "screen.txt", "-log", "none"], tmp_path, monkeypatch, capsys)
    assert out == ""
    assert (tmp_path / "screen.txt").read_text().splitlines()[:2] == [BANNER, "hello"]


def test_var_with_several_values_and_echo(tmp_path, monkeypatch, capsys):
    deck = 'print "$a"\nnext a\nprint "$a ${b}"\n'
    status, out = _run(["-v", "a", "x", "y", "-var", "b", "7", "-e", "screen", "-nocite",
                        "-sf", "omp", "-pk", "omp", "1"], tmp_path, monkeypatch, capsys, deck)
    assert status == 0
    # -pk runs (and echoes) its package command before the deck, as LAMMPS's post_create
    assert out.splitlines() == [BANNER, "package omp 1",
                                "using multi-threaded neighbor list subroutines", 'print "$a"',
                                "x", "next a", 'print "$a ${b}"', "y 7",
                                "Total wall time: 0:00:00"]


def test_parse_args():
    opts = parse_args(["-i", "a.in", "-var", "n", "1", "2", "-log", "none", "--allow-shell"])
    assert opts.input == "a.in" and opts.log is None and opts.allow_shell
    assert opts.variables == [("n", ["1", "2"])]


def test_wall_time_format():
    assert wall_time(0.4) == "Total wall time: 0:00:00"
    assert wall_time(3725.9) == "Total wall time: 1:02:05"


def test_help_lists_registered_commands_and_styles(capsys):
    assert main(["-h"]) == 0
    out = capsys.readouterr().out
    assert out.startswith(BANNER)
    for name in ("print", "variable", "jump", "include", "processors"):
        assert f" {name} " in out or f" {name}\n" in out
    assert "* Pair styles:" in out and "gran/hooke/history" in out
    keywords = out.split("* Thermo keywords:")[1]
    assert {"ke", "step", "vol", "atoms"} <= set(keywords.split())


def test_importing_the_cli_does_not_load_numba():
    code = "import sys, pylmp.cli; print('numba' in sys.modules)"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=REPO, timeout=60)
    assert proc.stdout.strip() == "False"


def test_version_option(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == BANNER
