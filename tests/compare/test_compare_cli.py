"""``pylmp compare`` and ``pylmp --engine lammps`` end to end, the negative paths included."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from pylmp.compare.engines import pylmp_env
from pylmp.compare.testing import assert_agrees, compare_deck

DECK = Path(__file__).resolve().parents[1] / "decks" / "compare" / "in.fall"


def pylmp_cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "pylmp", *args], cwd=cwd, env=pylmp_env(),
                          capture_output=True, text=True, stdin=subprocess.DEVNULL)


@pytest.mark.lammps
def test_agreeing_deck_exit_0_report_and_plot(tmp_path):
    proc = pylmp_cli("compare", str(DECK), "--report", "r.json", "--plot", "p.png",
                     cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["agree"] is True and report["worst_scaled_error"] == 0.0
    assert report["thermo"]["rows_compared"] == 4
    assert len(report["dumps"]["grains.dump"]) == 4
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "AGREE" in proc.stdout


@pytest.mark.lammps
def test_injected_difference_names_step_column_and_atom(tmp_path):
    # one grain 1% denser on pylmp's side only: its weight, so fz of atom 3, differs by 1%
    proc = pylmp_cli("compare", str(DECK), "--pylmp-var", "rho3", "1.01", "--report", "r.json",
                     cwd=tmp_path)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["agree"] is False
    assert report["thermo"]["first_differing_step"] == 10      # KE is 0 at step 0
    assert report["thermo"]["first_differing_columns"] == ["KinEng"]
    frame0 = report["dumps"]["grains.dump"][0]
    assert (frame0["step"], frame0["column"], frame0["atom_id"]) == (0, "fz", 3)
    assert frame0["worst_scaled_error"] == pytest.approx(0.01, rel=1e-9)
    assert "DIFFER" in proc.stdout


@pytest.mark.lammps
def test_deck_failing_in_pylmp_exit_2_names_engine(tmp_path):
    deck = tmp_path / "in.atomic"
    deck.write_text("atom_style atomic\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n")
    proc = pylmp_cli("compare", str(deck), "--report", "r.json", cwd=tmp_path)
    assert proc.returncode == 2
    assert "pylmp failed: ERROR: Atom style atomic exists in LAMMPS" in proc.stdout
    assert "lammps failed" not in proc.stdout
    assert json.loads((tmp_path / "r.json").read_text())["agree"] is False


@pytest.mark.lammps
def test_deck_failing_in_lammps_exit_2_names_engine(tmp_path):
    deck = tmp_path / "in.bad"
    deck.write_text("region b block 0 1 0 1 0 1\ncreate_box 1 b\nrun -5\n")
    proc = pylmp_cli("compare", str(deck), cwd=tmp_path)
    assert proc.returncode == 2
    assert "lammps failed: ERROR" in proc.stdout


def test_missing_deck_exit_2(tmp_path):
    assert pylmp_cli("compare", "no-such-deck", cwd=tmp_path).returncode == 2


@pytest.mark.lammps
def test_pytest_helper_one_line(tmp_path):
    report = assert_agrees(DECK, tmp_path)
    assert report["thermo"]["rows_compared"] == 4
    differing = compare_deck(DECK, tmp_path / "again", pylmp_variables={"rho3": "1.01"})
    assert not differing["agree"]


@pytest.mark.lammps
def test_engine_lammps_hands_off_with_lammps_exit_status(tmp_path):
    (tmp_path / "in.ok").write_text('print "hello from the deck"\n')
    (tmp_path / "in.err").write_text("bogus_command 1\n")
    ok = pylmp_cli("--engine", "lammps", "-in", "in.ok", "-log", "none", cwd=tmp_path)
    assert ok.returncode == 0 and ok.stdout.startswith("LAMMPS (")
    assert "hello from the deck" in ok.stdout
    err = pylmp_cli("--engine", "lammps", "-in", "in.err", "-log", "none", cwd=tmp_path)
    assert err.returncode == 1 and "Unknown command" in err.stdout
    two = pylmp_cli("--engine", "lammps", "--np", "2", "-in", "in.ok", "-log", "none",
                    cwd=tmp_path)
    assert two.returncode == 0 and "hello from the deck" in two.stdout


def test_np_without_lammps_engine_is_an_error(tmp_path):
    proc = pylmp_cli("--np", "2", "-in", "x", cwd=tmp_path)
    assert proc.returncode == 1 and "--np needs --engine lammps" in proc.stdout
