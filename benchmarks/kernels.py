"""Per-kernel timing of the pair kernel's passes on the chute benchmark's settled pack (3000
grains, ~14000 list entries, ~7600 contacts), in this process: CPU time per call and per item.

    python benchmarks/kernels.py [--threads 1] [--steps 200]

Settles the pack in LAMMPS first (as benchmarks/chute.py does), runs the chute deck in pylmp
for --steps steps, then times each pass on the state reached (best of 5 rounds)."""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))   # this checkout's pylmp, installed or not

from pylmp.api import lammps  # noqa: E402
from pylmp.engine import contact, jit  # noqa: E402


def best(call, repeats: int) -> float:
    """Seconds of CPU per call, best of 5 rounds."""
    call()
    rounds = []
    for _ in range(5):
        t0 = time.process_time()
        for _ in range(repeats):
            call()
        rounds.append((time.process_time() - t0) / repeats)
    return min(rounds)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=200)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="pylmp-kernels-"))
    for name in ("in.settle", "in.chute"):
        shutil.copy(HERE / name, work / name)
    print("settling the pack in LAMMPS ...", flush=True)
    subprocess.run([shutil.which("lmp"), "-in", "in.settle", "-log", "none", "-screen", "none"],
                   cwd=work, check=True)
    os.chdir(work)
    sim = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "steps", str(args.steps),
                          "--threads", str(args.threads)])
    sim.file("in.chute")
    pair = sim.lmp.system.pair
    nlist = sim.lmp.neighbor.list
    nlist.forward(sim.lmp.system.atoms)
    model = pair.model
    nall = nlist.nlocal + nlist.nghost
    fall = np.zeros((nall, 3))
    tall = np.zeros((nall, 3))
    shear = pair.shear.copy()
    touch = pair.touch.copy()
    work = pair.contact_work.arrays(nlist, jit.threaded_for(nlist.nlocal))
    irow, flag, cfirst, results, index = work[:5]
    lists = (nlist.xall, nlist.vall, nlist.omegaall, nlist.radius, nlist.rmass, nlist.mask,
             nlist.nlocal, nlist.first, nlist.jlist, shear, touch)
    npairs = nlist.npairs
    contact._separations(nlist.xall, nlist.radius, nlist.rmass, irow, nlist.jlist, npairs,
                         flag)
    ncontacts = contact._compact(model.history, flag, nlist.first, nlist.nlocal, touch, cfirst,
                                 index)
    rows = [results[r] for r in range(contact.NRESULTS)]
    force, torque = fall[: nlist.nlocal], tall[: nlist.nlocal]
    passes = {
        "separations (dense)": (lambda: contact._separations(
            nlist.xall, nlist.radius, nlist.rmass, irow, nlist.jlist, npairs, flag), npairs),
        "forget apart (dense)": (lambda: contact._forget_apart(flag, shear, npairs), npairs),
        "compact (per atom)": (lambda: contact._compact(
            model.history, flag, nlist.first, nlist.nlocal, touch, cfirst, index), npairs),
        "contact forces (dense)": (lambda: (contact._contact_forces if jit.threads() > 1 else
                                            contact._contact_forces_serial)(
            model, nlist.xall, nlist.vall, nlist.omegaall, nlist.radius, nlist.rmass, nlist.mask,
            pair.freeze_bit, shear, irow, nlist.jlist, index, ncontacts, pair.dt, True, *rows),
            ncontacts),
        "scatter (list order)": (lambda: contact._scatter(
            model.history, results, nlist.jlist, index, cfirst, nlist.nlocal, nlist.newton,
            nlist.radius, force, torque, shear), ncontacts),
        "virial tally (deferred)": (lambda: contact.tally_pass(
            results, irow, nlist.jlist, index, ncontacts, nlist.nlocal, nlist.newton,
            pair.virial, True, None), ncontacts),
        "pair_forces (no tally)": (lambda: contact.pair_forces(
            model, *lists, force, torque, pair.dt, pair.freeze_bit, nlist.newton, True,
            pair.virial, False, None, *work, jit.threaded(),
            jit.threaded_for(nlist.nlocal)), ncontacts),
        "pair.compute (+ ghosts)": (lambda: pair.compute(nlist), ncontacts),
    }
    print(f"{nlist.npairs} list entries, {ncontacts} contacts, {jit.threads()} thread(s)")
    print(f"{'kernel':<28}{'us/call':>10}{'ns/item':>10}")
    for name, (call, items) in passes.items():
        seconds = best(call, args.repeats)
        print(f"{name:<28}{seconds * 1e6:>10.1f}{seconds / max(items, 1) * 1e9:>10.2f}")
    sim.close()
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
