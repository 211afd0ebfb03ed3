"""The syntax corpus: each deck of tests/decks/script runs in real LAMMPS and in pylmp, and the
lines they print (print output, echoed commands where echo sends them to the screen, ERROR
lines) must be the same, as must the echo in the log file and the files the deck writes."""

from __future__ import annotations

import re
from concurrent.futures import ThreadPoolExecutor

import pytest
from script_harness import DECKS, error_lines, error_message, printed, run_pylmp, run_reference

# deck -> (extra files it reads, -var variables)
DECKS_OK = {
    "in.loops": ((), None),
    "in.jumps": (("jump_target.lmp",), None),
    "in.include": (("include_sub.lmp",), None),
    "in.quotes": ((), None),
    "in.immediate": ((), None),
    "in.late": ((), None),
    "in.formulas": ((), None),
    "in.ifs": ((), None),
    "in.styles": (("values.txt",), {"cmd": 7, "extra": ["a", "b"]}),
    "in.files": ((), None),
    "in.echo": ((), None),
    "in.quit": ((), None),
    "in.clear": ((), None),
    "in.time_functions": ((), None),
    "in.unicode": ((), None),
}

ERROR_DECKS = sorted(p.name for p in (DECKS / "errors").glob("in.*"))

_BANNER_OR_TIME = re.compile(r"^(LAMMPS \(|pylmp \d|OMP_NUM_THREADS|  using \d+ OpenMP|"
                             r"Total wall time|  \S+ CPU = )")


def _log_lines(text: str) -> list[str]:
    return [error_message(line) if line.startswith("WARNING") else line
            for line in text.splitlines() if not _BANNER_OR_TIME.match(line)]


ENV = ("PYLMP_TEST_VALUE", "from the environment")   # read by in.styles' getenv variable


def _in_parallel(run, decks):
    """LAMMPS runs two at a time: its start-up dominates these small decks."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(decks, pool.map(run, decks)))


@pytest.fixture(scope="module")
def lammps_ok(tmp_path_factory):
    root = tmp_path_factory.mktemp("lammps_ok")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(*ENV)
        return _in_parallel(lambda deck: run_reference(deck, root / deck, DECKS_OK[deck][1],
                                                       DECKS_OK[deck][0]), sorted(DECKS_OK))


@pytest.mark.lammps
@pytest.mark.parametrize("deck", sorted(DECKS_OK))
def test_deck_prints_what_lammps_prints(deck, tmp_path, lammps_ok, monkeypatch):
    monkeypatch.setenv(*ENV)
    files, variables = DECKS_OK[deck]
    ref = lammps_ok[deck]
    got = run_pylmp(deck, tmp_path / "pylmp", variables, files)
    assert ref.returncode == 0 and not error_lines(ref.stdout), ref.stdout
    assert printed(got.stdout) == printed(ref.stdout)
    assert len(printed(ref.stdout)) >= 3
    assert got.returncode == ref.returncode
    assert _log_lines(got.log) == _log_lines(ref.log)


@pytest.mark.lammps
def test_written_files_match_lammps(tmp_path, lammps_ok):
    run_pylmp("in.files", tmp_path / "pylmp")
    for name in ("out.txt", "generated.in", "second.log"):
        expected = (lammps_ok["in.files"].workdir / name).read_text()
        assert (tmp_path / "pylmp" / name).read_text() == expected, name
    assert (tmp_path / "pylmp" / "out.txt").read_text() == \
        "first line\nsecond line\nthird line\n"


def test_quit_inside_loop_stops_without_wall_time(tmp_path):
    got = run_pylmp("in.quit", tmp_path)
    assert printed(got.stdout) == ["before quit", "i=1", "i=2"]
    assert "Total wall time" not in got.stdout


@pytest.mark.lammps
def test_echo_to_screen_from_command_line(tmp_path):
    ref = run_reference("in.late", tmp_path / "lammps", extra=["-echo", "screen"])
    got = run_pylmp("in.late", tmp_path / "pylmp", extra=["-echo", "screen"])
    assert printed(got.stdout) == printed(ref.stdout)
    assert any(line.startswith("variable x equal") for line in printed(got.stdout))


@pytest.fixture(scope="module")
def lammps_errors(tmp_path_factory):
    root = tmp_path_factory.mktemp("lammps_errors")
    return _in_parallel(lambda deck: run_reference(f"errors/{deck}", root / deck), ERROR_DECKS)


@pytest.mark.lammps
@pytest.mark.parametrize("deck", ERROR_DECKS)
def test_error_deck_reports_what_lammps_reports(deck, tmp_path, lammps_errors):
    name = f"errors/{deck}"
    ref = lammps_errors[deck]
    got = run_pylmp(name, tmp_path / "pylmp")
    assert printed(got.stdout) == printed(ref.stdout)
    assert got.returncode == ref.returncode
    text = (DECKS / name).read_text().splitlines()
    if ref.returncode == 1:
        assert error_lines(ref.stdout), ref.stdout
        # pylmp names the deck line of the failing command (the deck's last line) at the end
        # of its message (after LAMMPS's "For more information" line, if it has one)
        lines = got.stdout.splitlines()
        start = next(i for i, line in enumerate(lines) if line.startswith("ERROR"))
        report = lines[start + 1] if lines[start + 1].startswith("For more") else lines[start]
        assert report.endswith(f"({deck}:{len(text)})"), report
        # and shows the command: the line, or the command of an if that failed
        shown = got.stdout.split("Last command: ", 1)[1].splitlines()[0]
        assert shown and shown in text[-1]
