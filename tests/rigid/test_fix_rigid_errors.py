"""fix rigid and rigid/nve refuse bad arguments with LAMMPS's ERROR texts
(src/RIGID/fix_rigid.cpp)."""

from __future__ import annotations

import pytest
from error_decks import lammps_errors, pylmp_error
from fix_rigid_harness import Deck

pytestmark = pytest.mark.lammps

BAD = [
    "rigid",
    "rigid bogus",
    "rigid group 0",
    "rigid group 2 c1",
    "rigid group 1 nosuch",
    "rigid group 2 c1 c1",
    "rigid group 2 c1 nobody",
    "rigid molecule",
    "rigid custom",
    "rigid custom v_nosuch",
    "rigid custom v_onevalue",
    "rigid custom i_flag",
    "rigid custom i_real",
    "rigid custom xyz",
    "rigid single bogus",
    "rigid single force 1 on on",
    "rigid single force 1 on on maybe",
    "rigid single force 2 on on on",
    "rigid single force 0 on on on",
    "rigid single torque 1 on on",
    "rigid single torque 1 off on yes",
    "rigid single langevin 1 1 0 5",
    "rigid single langevin 1 1 1 -5",
    "rigid single langevin 1 1 1",
    "rigid single temp 1 1 1",
    "rigid single temp 1 1",
    "rigid single iso 0 0 1",
    "rigid single aniso 0 0 1",
    "rigid single x 0 0 1",
    "rigid single tparam 1 1 1",
    "rigid single pchain 1",
    "rigid single couple foo",
    "rigid single couple",
    "rigid single dilate nosuch",
    "rigid single reinit maybe",
    "rigid single reinit",
    "rigid single infile",
    "rigid single infile nosuch.rigid",
    "rigid single gravity",
    "rigid single gravity nosuch",
    "rigid single gravity w",
    "rigid/nve single temp 1 1 1",
    "rigid/nve group 2 c1 c4",
    "rigid/nve single langevin 1 1 0 5",
]


def test_bad_arguments(tmp_path):
    decks = [Deck(fix=fix, pair=False, nsteps=0, body_thermo=False, thermo=("c_ts",),
                  before=["group nobody empty", "group c4 id 4",
                          "variable onevalue atom 1.0",
                          "fix props all property/atom d_real i2_pair 2"]).text()
             for fix in BAD]
    expected = lammps_errors(decks, tmp_path / "lammps")
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert None not in expected, [fix for fix, e in zip(BAD, expected) if e is None]
    mismatched = [(fix, e, g) for fix, e, g in zip(BAD, expected, got) if e != g]
    assert not mismatched, mismatched


MODIFY = ["velocity all zero linear rigid g", "velocity all zero angular rigid nosuch",
          "fix_modify r energy yes", "fix_modify r bodyforces", "fix_modify r bodyforces soon",
          "fix_modify r bogus 1"]


def test_bad_fix_modify(tmp_path):
    decks = [Deck(pair=False, nsteps=0, body_thermo=False, thermo=("c_ts",),
                  after=[line]).text() for line in MODIFY]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert list(zip(MODIFY, got)) == list(zip(MODIFY, expected))


def test_bodies_of_spheres_leave_compute_temp_negative_dof(tmp_path):
    """compute temp counts 3 per atom; bodies of spheres remove 6 per sphere but 6: LAMMPS's
    error for the negative count (temp/sphere is the temperature for such bodies)."""
    decks = [Deck(fix=fix, pair=False, nsteps=0, body_thermo=False, thermo=("temp",),
                  thermo_temp=None).text() for fix in ("rigid group 3 c1 c2 c3",
                                                       "rigid/nve single")]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert expected == ["Temperature compute degrees of freedom < 0"] * 2
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert got == expected


INFILES = {
    "short_line": "1\n1 3.5 2.4 3.2 1.3 0.9 1.1 1.4 0.05 -0.02 0.01 0.5 0.1 -0.4 0.2 0.0 -0.3 0 0\n",
    "bad_id": "1\n5 3.5 2.4 3.2 1.3 0.9 1.1 1.4 0.05 -0.02 0.01 0.5 0.1 -0.4 0.2 0.0 -0.3 0 0 0\n",
    "bad_mol": "1\n3 3.5 2.4 3.2 1.3 0.9 1.1 1.4 0.05 -0.02 0.01 0.5 0.1 -0.4 0.2 0.0 -0.3 0 0 0\n",
    "negative": "# bodies\n-2\n",
    "truncated": "2\n1 3.5 2.4 3.2 1.3 0.9 1.1 1.4 0.05 -0.02 0.01 0.5 0.1 -0.4 0.2 0.0 -0.3 0 0 0\n",
    "no_count": "# nothing\n\n",
}


def test_bad_infiles(tmp_path):
    """The infile's format errors (FixRigid::readfile): the files given by absolute path."""
    cases = []
    for name, text in INFILES.items():
        path = tmp_path / f"{name}.txt"
        path.write_text(text)
        style = "molecule" if name == "bad_mol" else "group 3 c1 c2 c3"
        cases.append(f"rigid {style} infile {path}")
    decks = [Deck(fix=fix, pair=False, nsteps=0, body_thermo=False, thermo=("c_ts",),
                  before=["fix prop all property/atom mol ghost yes", "set group c1 mol 2",
                          "set group c2 mol 4", "set group c3 mol 6"]).text()
             for fix in cases]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected, list(zip(INFILES, expected))
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert list(zip(INFILES, got)) == list(zip(INFILES, expected))


@pytest.mark.parametrize("style", ["rigid/nvt", "rigid/npt", "rigid/nph", "rigid/nvt/small",
                                   "rigid/npt/small", "rigid/nph/small"])
def test_thermostat_and_barostat_styles_are_not_modelled(style, tmp_path):
    deck = Deck(fix=f"{style} single temp 1 1 1", pair=False, nsteps=0, body_thermo=False,
                thermo=("c_ts",)).text()
    assert pylmp_error(deck, tmp_path) == (f"Fix style {style} exists in LAMMPS but is not "
                                           "modelled by pylmp")


def test_rigid_fix_after_a_box_changing_fix(tmp_path):
    decks = [Deck(fix=fix, pair=False, nsteps=0, body_thermo=False, thermo=("temp",),
                  before=["fix d all deform 10 x erate 0.01 remap x"]).text()
             for fix in ("rigid single", "rigid/nve group 3 c1 c2 c3")]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert expected == ["Rigid fixes must come before any box changing fix"] * 2
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert got == expected


ENERGY_COMPUTES = ["compute k all ke/rigid", "compute k all ke/rigid r extra",
                   "compute k all ke/rigid nosuch", "compute k all ke/rigid g",
                   "compute k all erotate/rigid", "compute k all erotate/rigid nosuch",
                   "compute k all erotate/rigid g"]


def test_bad_body_energy_computes(tmp_path):
    decks = [Deck(pair=False, nsteps=0, body_thermo=False, thermo=("temp", "c_k"),
                  after=[line]).text() for line in ENERGY_COMPUTES]
    expected = lammps_errors(decks, tmp_path / "lammps")
    assert None not in expected
    got = [pylmp_error(deck, tmp_path / "pylmp" / str(k)) for k, deck in enumerate(decks)]
    assert list(zip(ENERGY_COMPUTES, got)) == list(zip(ENERGY_COMPUTES, expected))


@pytest.mark.parametrize("style", ["rigid single", "rigid/nve group 3 c1 c2 c3",
                                   "rigid/nve/small molecule"])
def test_accurate_run_style_refuses_rigid_bodies(style, tmp_path):
    """pylmp's own run_style pylmp/accurate re-integrates contacts grain by grain, which
    would pull a body apart: it stops instead."""
    deck = Deck(fix=style, nsteps=10, body_thermo=False, thermo=("temp",),
                before=["fix prop all property/atom mol ghost yes", "set group all mol 1",
                        "run_style pylmp/accurate"]).text()
    fix = style.split()[0]
    assert pylmp_error(deck, tmp_path) == (f"Fix {fix} with run_style pylmp/accurate is not "
                                           "modelled by pylmp (run_style verlet is)")
