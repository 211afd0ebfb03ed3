"""Restitution, contact duration and energy of head-on collisions against closed forms:
LAMMPS's velocity Verlet (which pylmp's default reproduces to the bit) is first order in dt;
run_style pylmp/accurate brings the error at dt = t_c/20 below 0.1%."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from collisions import Collision, Cradle, errors, last_frame, measure, reference

from pylmp.compare.engines import run_lammps, run_pylmp

ACCURATE = ["run_style pylmp/accurate"]


def final_state(scene, workdir, engine=run_pylmp):
    deck, _ = scene.write(workdir)
    result = engine(deck, workdir)
    assert result.returncode == 0, result.stdout[-2000:]
    return last_frame(workdir / "final.dump")


def outcome(scene, workdir, engine=run_pylmp):
    frame = final_state(scene, workdir, engine)
    return frame, errors(scene, measure(scene, frame))


@pytest.mark.lammps
def test_verlet_is_lammps_and_first_order(tmp_path):
    """The default integrator is LAMMPS's: identical final states; its restitution error
    halves when dt halves, and is ~7% at t_c/20 as measured with LAMMPS."""
    scene = Collision(model="hooke", gamman=50.0, steps_per_contact=20, npairs=16)
    ref, ref_err = outcome(scene, tmp_path / "lammps", run_lammps)
    ours, our_err = outcome(scene, tmp_path / "pylmp")
    assert np.array_equal(ref, ours)
    assert 0.05 < ref_err.restitution_max < 0.09
    _, finer = outcome(replace(scene, steps_per_contact=40), tmp_path / "pylmp40")
    assert 1.6 < our_err.restitution_max / finer.restitution_max < 2.5


@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_accurate_restitution_below_a_thousandth(tmp_path, model):
    scene = Collision(model=model, gamman=50.0, steps_per_contact=20, npairs=16,
                      extra=ACCURATE)
    _, err = outcome(scene, tmp_path)
    assert err.restitution_max < 1e-3
    assert err.duration_max < 1e-3
    verlet = replace(scene, extra=[])
    _, worse = outcome(verlet, tmp_path / "verlet")
    assert worse.restitution_max > 10 * err.restitution_max


@pytest.mark.parametrize("model", ["hooke", "hertz"])
def test_elastic_energy_kept(tmp_path, model):
    """gamma_n = 0: the kinetic energy of the relative motion comes back; the Hertzian contact
    lasts 2.94328 d_max / v."""
    scene = Collision(model=model, gamman=0.0, steps_per_contact=20, npairs=8, extra=ACCURATE)
    _, err = outcome(scene, tmp_path)
    assert reference(scene)[0] == 1.0
    assert err.energy_max < 1e-4
    assert err.duration_max < 1e-4


def test_accurate_with_several_contacts_at_once(tmp_path):
    """Cradles of 4 grains: the accurate mode at t_c/50 agrees with itself at t_c/400 ten
    times better than velocity Verlet at t_c/50 does."""
    base = Cradle(model="hooke", gamman=50.0, npairs=4, steps_per_contact=400, extra=ACCURATE)
    ref = final_state(base, tmp_path / "ref")
    coarse = replace(base, steps_per_contact=50)
    ours = final_state(coarse, tmp_path / "accurate")
    verlet = final_state(replace(coarse, extra=[]), tmp_path / "verlet")
    accurate_error = np.max(np.abs(ours[:, 2] - ref[:, 2]))
    verlet_error = np.max(np.abs(verlet[:, 2] - ref[:, 2]))
    assert accurate_error < 0.1 * verlet_error
    assert accurate_error < 2e-4 * base.speed
