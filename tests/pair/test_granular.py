"""pair_style granular against LAMMPS on overlapping polydisperse packs: per-atom x, v, omega,
forces and torques over 100 steps with list rebuilds (history carried between lists), for
each normal, damping, tangential, rolling and twisting model, limit_damping, two types with
mixed coefficients, a frozen group, newton on/off and 2d; compute pair/local's single() values;
a closed-form restitution check for damping coeff_restitution."""

from pathlib import Path

import numpy as np
import pytest
from pair_harness import Scene, overlapping_pack, scaled_errors
from shared_harness import run_deck
from test_gran_parity import run_both
from test_pair_local import local_rows_match_lammps

from pylmp.compare.engines import run_lammps, run_pylmp, thermo_tables

INPUTS = Path(__file__).resolve().parents[2] / "inputs"

SCENES = {
    "3d periodic, newton off": (3, "p p p", False),
    "3d fixed, newton on": (3, "f f f", True),
    "2d periodic, newton on": (2, "p p p", True),
    "2d periodic x, fixed y, newton off": (2, "p f p", False),
}

MODELS = {
    "hooke linear_nohistory velocity":
        "hooke 2000 20 tangential linear_nohistory 1.0 0.5 damping velocity",
    "hooke linear_history mass_velocity limit_damping":
        "hooke 2000 60 tangential linear_history 1000 1.0 0.5 damping mass_velocity "
        "limit_damping",
    "hertz linear_history viscoelastic": "hertz 8000 20 tangential linear_history 3000 1.0 0.4",
    "hertz/material mindlin NULL tsuji":
        "hertz/material 1e4 0.6 0.3 tangential mindlin NULL 1.0 0.4 damping tsuji",
    "hertz/material mindlin_rescale coeff_restitution":
        "hertz/material 1e4 0.6 0.3 tangential mindlin_rescale NULL 1.0 0.4 "
        "damping coeff_restitution",
    "mindlin/force rolling sds twisting sds":
        "hertz/material 1e4 0.4 0.3 tangential mindlin/force 3000 1.0 0.4 "
        "rolling sds 500 20 0.3 twisting sds 200 5 0.2",
    "mindlin_rescale/force twisting marshall":
        "hertz/material 1e4 0.4 0.3 tangential mindlin_rescale/force NULL 0.8 0.4 "
        "twisting marshall",
    "dmt mindlin rolling twisting marshall":
        "dmt 1e4 0.4 0.3 1.0 tangential mindlin NULL 1.0 0.4 rolling sds 500 20 0.3 "
        "twisting marshall",
    "hooke coeff_restitution linear_history rolling":
        "hooke 2000 0.5 tangential linear_history 1000 1.0 0.5 damping coeff_restitution "
        "rolling sds 300 10 0.2",
}
CASES = [(name, sorted(SCENES)[k % len(SCENES)], k % 3 == 1)
         for k, name in enumerate(sorted(MODELS))]


def pack_scene(name, n=100, seed=4, **kw):
    dimension, boundary, newton = SCENES[name]
    periodic = [b == "p" for b in boundary.split()]
    x, rad, lo, hi = overlapping_pack(n, dimension, radius=(0.2, 0.6), seed=seed,
                                      periodic=periodic)
    return Scene(x, rad, lo, hi, dimension=dimension, boundary=boundary, newton=newton,
                 dt=kw.pop("dt", 4.0e-4), **kw)


def commands(coeffs: list[str], scene, frozen=False):
    lines = ["neighbor 0.004 bin", "pair_style granular",
             *[f"pair_coeff {c}" for c in coeffs], "fix 1 all nve/sphere"]
    if frozen:
        lines.append("fix 2 frozen freeze")
    if scene.dimension == 2:
        lines.append("fix 3 all enforce2d")
    return lines


def bit_identical_runs(scene, lines, workdir):
    """LAMMPS's and pylmp's runs (60 + 40 steps) of the scene, every 20 steps' x, v, omega,
    forces and torques bit-identical; returns LAMMPS's run and pylmp."""
    ref, result, lmp = run_both(scene, lines, workdir)
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) == 0.0, errors
    return result, lmp


@pytest.mark.lammps
@pytest.mark.parametrize("model,scene_name,frozen", CASES)
def test_model_matches_lammps(model, scene_name, frozen, tmp_path):
    scene = pack_scene(scene_name, frozen=[2, 9, 17] if frozen else [])
    lines = commands([f"* * {MODELS[model]}"], scene, frozen)
    result, lmp = bit_identical_runs(scene, lines, tmp_path)
    assert lmp.neighbor.ncalls > 5


@pytest.mark.lammps
def test_two_types_mix_as_lammps(tmp_path):
    """1 2 mixes 1 1 and 2 2: effective Young's modulus, geometric means of the rest, the
    larger cutoff; 2 3 is given explicitly."""
    scene = pack_scene("3d periodic, newton off", ntypes=3)
    lines = commands([
        "1 1 hertz/material 1e4 0.5 0.3 tangential mindlin NULL 1.0 0.5 rolling sds 400 10 0.3",
        "2 2 hertz/material 4e4 0.3 0.2 tangential mindlin NULL 0.8 0.3 rolling sds 200 20 0.2",
        "3 3 hertz/material 2e4 0.4 0.25 tangential mindlin 2000 0.5 0.2 rolling sds 100 5 0.1",
        "2 3 hooke 3000 20 tangential linear_history 1000 1.0 0.4 damping mass_velocity"],
        scene)
    result, lmp = bit_identical_runs(scene, lines, tmp_path)
    assert "Generated 0 of 3 mixed pair_coeff terms" in result.stdout    # as LAMMPS says
    assert "Generated 0 of 3 mixed pair_coeff terms" in lmp.out.screen.getvalue()


@pytest.mark.lammps
def test_cutoffs_and_hybrid_overlay(tmp_path):
    """A global cutoff and a per-pair cutoff keyword set the neighbor cutoffs (the info block
    is LAMMPS's); granular as a sub-style of hybrid/overlay with a classic style, on all type
    pairs (bit-identical) and on 1 1 and 2 2 only (a skip list; the granular forces are
    bit-identical, but the classic style's list, built with a shorter cut than the master
    list, sums its contacts in another order than LAMMPS's: 1e-14 scaled)."""
    scene = pack_scene("3d periodic, newton off", ntypes=2)
    lines = ["neighbor 0.004 bin", "pair_style hybrid/overlay granular 1.3 gran/hooke 500 NULL "
             "5 NULL 0.2 1",
             "pair_coeff 1 1 granular hertz 8000 20 tangential mindlin 3000 1.0 0.4",
             "pair_coeff 2 2 granular hertz 6000 10 tangential mindlin 2000 0.5 0.2 cutoff 1.6",
             "pair_coeff * * gran/hooke", "fix 1 all nve/sphere"]
    ref, result, lmp = run_both(scene, lines, tmp_path / "skip")
    errors = scaled_errors(ref, lmp.schedule.frames)
    assert max(errors.values()) <= 1e-10, errors
    block = lmp.neighbor.info_block()
    assert block in result.stdout and "master list distance cutoff = 1.604" in block
    lines.insert(4, "pair_coeff 1 2 granular hertz 7000 15 tangential mindlin 2500 0.7 0.3")
    bit_identical_runs(scene, lines, tmp_path / "all")


@pytest.mark.lammps
def test_jkr_keeps_contacts_past_the_radius_sum_across_rebuilds(tmp_path):
    """JKR (cohesive, contacts held to the pull-off distance, here shorter than the skin):
    a rebuild keeps the history and contact flag of pairs that separated beyond the radius
    sum but not the pull-off distance."""
    scene = pack_scene("3d periodic, newton off")
    lines = ["neighbor 0.02 bin", "pair_style granular",
             "pair_coeff * * jkr 1e4 0.4 0.3 2.0 tangential mindlin NULL 1.0 0.4 "
             "twisting marshall", "fix 1 all nve/sphere"]
    result, lmp = bit_identical_runs(scene, lines, tmp_path)
    assert lmp.neighbor.ncalls > 3
    # LAMMPS lists beyond-contact pairs by type cutoff: no "size" in its info block
    block = lmp.neighbor.info_block()
    assert block in result.stdout and "attributes: half, newton off, history\n" in block


WALL_MODELS = {
    "hertz/material mindlin rolling twisting marshall":
        "hertz/material 1e4 0.5 0.3 tangential mindlin NULL 1.0 0.5 rolling sds 300 10 0.3 "
        "twisting marshall",
    "hooke coeff_restitution linear_history twisting sds":
        "hooke 2000 0.5 damping coeff_restitution tangential linear_history 1000 1.0 0.5 "
        "twisting sds 100 5 0.2",
    "dmt mindlin_rescale/force": "dmt 1e4 0.5 0.3 1.0 tangential mindlin_rescale/force NULL "
                                 "1.0 0.5",
    "jkr linear_nohistory velocity": "jkr 1e4 0.5 0.3 1.0 damping velocity "
                                     "tangential linear_nohistory 1.0 0.5",
}


@pytest.mark.lammps
@pytest.mark.parametrize("model", sorted(WALL_MODELS))
def test_wall_gran_granular_matches_lammps(model, tmp_path):
    """fix wall/gran granular: planes at both ends of z (one with the contacts array) and x,
    the wall's moduli mixed with a rigid wall's; grains start against them."""
    scene = pack_scene("3d fixed, newton on")
    lo, hi = scene.lo, scene.hi
    lines = commands(["* * hooke 2000 20 tangential linear_history 1000 1.0 0.5"], scene) + [
        f"fix w1 all wall/gran granular {WALL_MODELS[model]} zplane {float(lo[2]) + 0.9!r} "
        f"{float(hi[2]) - 0.9!r} contacts",
        f"fix w2 all wall/gran granular {WALL_MODELS[model]} xplane {float(lo[0]) + 0.9!r} NULL"]
    result, lmp = bit_identical_runs(scene, lines, tmp_path)
    assert np.count_nonzero(lmp.system.fixes[-2].compute_peratom()[:, 0]) > 3


@pytest.mark.lammps
def test_pair_local_single_matches_lammps(tmp_path):
    """compute pair/local force fx fy fz p1..p12 (tangential and rolling forces, twisting
    torque, separation) row by row against LAMMPS's dump local."""
    values = "dist force fx fy fz " + " ".join(f"p{k}" for k in range(1, 13))
    scene = pack_scene("3d fixed, newton on")
    lines = commands(["* * hertz/material 1e4 0.4 0.3 tangential mindlin NULL 1.0 0.4 "
                      "rolling sds 500 20 0.3 twisting marshall"], scene)
    rows = local_rows_match_lammps(scene, lines, values, "radius", 40, tmp_path)
    assert np.count_nonzero(rows[:, values.split().index("p8")]) > 20   # rolling forces


@pytest.mark.parametrize("normal", ["hooke 1e5 {e}", "hertz 1e6 {e}"])
def test_coeff_restitution_gives_the_restitution_coefficient(normal):
    """Two equal grains head on, no friction: the speed ratio after/before is e (exact for
    Hookean contacts; Hertzian damping is tuned to give it too), to the accuracy of the time
    step (about 400 steps per contact)."""
    e = 0.6
    coeffs = normal.format(e=e) + " tangential linear_nohistory 0.0 0.0 damping coeff_restitution"

    def restitution(dt):
        deck = ["units lj", "atom_style sphere", "boundary f f f", "comm_modify vel yes",
                "region box block -3 3 -3 3 -3 3", "create_box 1 box",
                "create_atoms 1 single -0.6 0 0", "create_atoms 1 single 0.6 0 0",
                "set type 1 diameter 1.0", "set type 1 density 1.0",
                "velocity all set 1.0 0 0", "group right id 2", "velocity right set -1.0 0 0",
                "pair_style granular", f"pair_coeff * * {coeffs}", "fix 1 all nve/sphere",
                f"timestep {dt}", f"run {round(0.2 / dt)}"]
        run = run_deck(deck)
        v = run.atoms.v[np.argsort(run.atoms.id[: run.atoms.n])]
        assert v[0, 0] < 0.0 < v[1, 0]
        return (v[1, 0] - v[0, 0]) / 2.0

    assert abs(restitution(1e-5) - e) < 1e-3


@pytest.mark.lammps
def test_rigid_clumps_contact_with_their_body_masses(tmp_path):
    """LAMMPS's in.pour.2d.molecule (V-shaped clumps, fix rigid/small) with pair_style
    granular and a granular wall: contacts take the bodies' masses; every printed thermo
    value agrees over 3000 steps, spins included (collisions happen)."""
    deck = (INPUTS / "in.pour.2d.molecule").read_text()
    for classic, modern in [
            ("pair_style      gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 0\npair_coeff	* *",
             "pair_style granular\npair_coeff * * hertz 4000.0 100.0 tangential mindlin "
             "1142.857 0.0 0.5 rolling sds 500 10 0.3 twisting marshall"),
            ("xwalls all wall/gran hertz/history 4000.0 NULL 100.0 NULL 0 1",
             "xwalls all wall/gran granular hertz 4000.0 100.0 tangential mindlin 1142.857 "
             "0.5 0.3 rolling sds 500 10 0.3")]:
        assert classic in deck
        deck = deck.replace(classic, modern)
    (tmp_path / "in.deck").write_text(deck)
    files = [INPUTS / "molecule.vshape"]
    steps = {"steps": 3000, "every": 200}
    ref = run_lammps(tmp_path / "in.deck", tmp_path / "lammps", steps, files)
    ours = run_pylmp(tmp_path / "in.deck", tmp_path / "pylmp", steps, files)
    assert ref.returncode == 0 and ours.returncode == 0, ours.stdout[-2000:]
    ref_rows, our_rows = thermo_tables(ref.log), thermo_tables(ours.log)
    assert our_rows == ref_rows and len(ref_rows) == 16
    assert float(ref_rows[-1]["c_1"]) > 1e-4
