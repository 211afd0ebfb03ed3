"""pylmp.api.lammps behaves like the lammps module's class for driver scripts."""

from __future__ import annotations

import pytest

from pylmp.api import LMP_VAR_STRING, lammps
from pylmp.errors import LammpsError


@pytest.fixture
def L(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "n", "3"]) as instance:
        yield instance


def test_commands_and_variables(L):
    L.command("variable a equal v_n*2")
    L.commands_list(["variable b equal v_a+1", "variable s string hello"])
    L.commands_string('variable c equal "v_b &\n  * 10"\nvariable t string """x\ny"""')
    assert L.extract_variable("a") == 6.0
    assert L.extract_variable("c") == 70.0
    assert L.extract_variable("s", vartype=LMP_VAR_STRING) == "hello"
    assert L.extract_variable("t", vartype=LMP_VAR_STRING) == "x\ny"
    assert L.extract_variable("missing") is None
    assert L.evaluate("v_a/4") == 1.5


def test_full_precision_for_fixes(L):
    L.command("variable third equal 1/3")
    # a formula reading v_third gets its 15-digit text; evaluate() gets the double
    assert L.lmp.variables.evaluate("third") == 1 / 3
    assert L.evaluate("v_third") == 0.333333333333333
    assert L.lmp.variables.exists("third") and not L.lmp.variables.exists("fourth")


def test_file_and_loop(L, tmp_path):
    (tmp_path / "in.loop").write_text(
        "variable i loop 4\nvariable sum equal 0\nlabel top\n"
        "variable sum equal $(v_sum+v_i)\nnext i\njump SELF top\n")
    L.file("in.loop")
    assert L.extract_variable("sum") == 10.0


def test_errors_raise_lammps_error(L):
    with pytest.raises(LammpsError, match="Divide by 0 in variable formula"):
        L.command("print $(1/0)")
    L.command("variable ok equal 1")      # the instance stays usable after an error
    assert L.extract_variable("ok") == 1.0


def test_information(L):
    assert L.version() == 20250722
    assert L.get_natoms() == 0
    assert L.extract_global("ntimestep") == 0
    assert L.extract_global("units") == "lj"
    assert L.extract_global("no_such_global") is None
    assert L.numpy is L
    assert L.extract_atom("x").shape == (0, 3)


def test_close_writes_wall_time_and_closes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    L = lammps(cmdargs=["-screen", "none"])
    L.command('print "to the log"')
    L.close()
    log = (tmp_path / "log.lammps").read_text().splitlines()
    assert log[0].startswith("pylmp ")
    assert log[-2:] == ["to the log", "Total wall time: 0:00:00"]
    with pytest.raises(LammpsError, match="closed"):
        L.command("print again")


def test_in_option_is_refused():
    with pytest.raises(LammpsError, match="-in is not used by the library interface"):
        lammps(cmdargs=["-in", "x.in"])
