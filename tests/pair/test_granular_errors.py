"""Bad pair_style granular / pair_coeff input and run-time requirements: pylmp stops with
LAMMPS's message (LAMMPS is run on the same deck to read it)."""

import pytest
from pair_harness import Scene, lammps_error, overlapping_pack, pylmp_error

STYLE = "pair_style granular"
TANGENTIAL = "tangential linear_nohistory 1.0 0.5"

CASES = {
    "no model": [STYLE, "pair_coeff 1 1"],
    "unknown normal model": [STYLE, "pair_coeff 1 1 foo 1 2"],
    "unknown damping model": [STYLE, f"pair_coeff 1 1 hooke 1 2 damping foo {TANGENTIAL}"],
    "too few normal coefficients": [STYLE, "pair_coeff 1 1 hooke 1"],
    "too few tangential coefficients": [STYLE, "pair_coeff 1 1 hooke 1 2 tangential mindlin 1"],
    "no sub model name": [STYLE, "pair_coeff 1 1 hooke 1 2 tangential"],
    "coefficient not a number": [STYLE, f"pair_coeff 1 1 hooke x 2 {TANGENTIAL}"],
    "negative hooke k": [STYLE, f"pair_coeff 1 1 hooke -1 2 {TANGENTIAL}"],
    "negative hertz damping": [STYLE, f"pair_coeff 1 1 hertz 1 -2 {TANGENTIAL}"],
    "negative hertz/material modulus": [STYLE,
                                        f"pair_coeff 1 1 hertz/material -1 2 0.3 {TANGENTIAL}"],
    "negative dmt damping": [STYLE, f"pair_coeff 1 1 dmt 1 -2 0.3 1 {TANGENTIAL}"],
    "negative jkr modulus": [STYLE, f"pair_coeff 1 1 jkr -1 2 0.3 1 {TANGENTIAL}"],
    "no tangential model": [STYLE, "pair_coeff 1 1 hooke 1 2"],
    "no normal model": [STYLE, f"pair_coeff 1 1 none {TANGENTIAL}"],
    "damping none": [STYLE, f"pair_coeff 1 1 hooke 1 2 damping none {TANGENTIAL}"],
    "mindlin NULL without material": [STYLE,
                                      "pair_coeff 1 1 hooke 1 2 tangential mindlin NULL 1 1"],
    "negative linear_history k": [STYLE,
                                  "pair_coeff 1 1 hooke 1 2 tangential linear_history -1 1 1"],
    "negative linear_nohistory mu": [STYLE,
                                     "pair_coeff 1 1 hooke 1 2 tangential linear_nohistory 1 -1"],
    "negative mindlin xt": [STYLE, "pair_coeff 1 1 hertz 1 2 tangential mindlin 1 -1 1"],
    "negative rolling k": [STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL} rolling sds -1 1 1"],
    "negative twisting mu": [STYLE,
                             f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL} twisting sds 1 1 -1"],
    "tsuji with dmt": [STYLE, f"pair_coeff 1 1 dmt 1 0.5 0.3 1 damping tsuji {TANGENTIAL}"],
    "coeff_restitution with jkr": [
        STYLE, f"pair_coeff 1 1 jkr 1 0.5 0.3 1 damping coeff_restitution {TANGENTIAL}"],
    "limit_damping with jkr": [STYLE, f"pair_coeff 1 1 jkr 1 2 0.3 1 {TANGENTIAL} limit_damping"],
    "cutoff without value": [STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL} cutoff"],
    "unknown keyword": [STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL} foo"],
    "type out of range": [STYLE, f"pair_coeff 1 3 hooke 1 2 {TANGENTIAL}"],
    "coeffs not set": [STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL}", "run 0"],
    "different models cannot mix": [STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL}",
                                    f"pair_coeff 2 2 hertz 1 2 {TANGENTIAL}", "run 0"],
    "different tangential models cannot mix": [
        STYLE, f"pair_coeff 1 1 hooke 1 2 {TANGENTIAL}",
        "pair_coeff 2 2 hooke 1 2 tangential linear_history 1 1 1", "run 0"],
    "ghost velocities off": ["comm_modify vel no", STYLE,
                             f"pair_coeff * * hooke 1 2 {TANGENTIAL}", "run 0"],
    "wall: unknown keyword": [f"fix w all wall/gran granular hooke 1 2 {TANGENTIAL} foo "
                              "zplane 0 1"],
    "wall: no tangential model": ["fix w all wall/gran granular hooke 1 2 zplane 0 1"],
    "wall: mindlin NULL without material": [
        "fix w all wall/gran granular hertz 1 2 tangential mindlin NULL 1 1 zplane 0 1"],
    "wall: unknown model": ["fix w all wall/gran granular hookean 1 2 zplane 0 1"],
    "wall: no wall style": [f"fix w all wall/gran granular hooke 1 2 {TANGENTIAL}"],
    "wall: periodic": [f"fix w all wall/gran granular hooke 1 2 {TANGENTIAL} xplane 0 1"],
}


def scene():
    x, rad, lo, hi = overlapping_pack(10, 3, seed=1)
    return Scene(x, rad, lo, hi, ntypes=2)


@pytest.mark.lammps
@pytest.mark.parametrize("case", sorted(CASES))
def test_error_matches_lammps(case, tmp_path):
    commands = CASES[case]
    assert pylmp_error(scene(), commands) == lammps_error(tmp_path, scene(), commands)


@pytest.mark.parametrize("words", ["heat radius 1.0", "heat area 1.0"])
def test_heat_models_are_not_modelled(words):
    message = pylmp_error(scene(), [STYLE, f"pair_coeff * * hooke 1 2 {TANGENTIAL} {words}"])
    assert message.endswith("exists in LAMMPS but is not modelled by pylmp")
