"""What each speed knob costs in accuracy: error against closed forms (and LAMMPS) and the cost
per atom-step, for the timestep, the neighbor skin/every/check, and pylmp's integrators.

    python benchmarks/tradeoff/sweep.py [--quick] [--out benchmarks/tradeoff]

Writes tradeoff.md (tables), tradeoff.png (error against cost) and tradeoff.json (all numbers)
into --out. Runs on demand, not in CI; a few minutes on one core (--quick: about one).

* Collisions (collisions.Collision): 64 head-on pairs of equal grains per run, their contact
  onsets spread over one step; worst relative error over the pairs of the restitution
  coefficient, the contact duration and (gamma_n = 0) the kinetic energy kept. Hookean
  (gran/hooke) and Hertzian (gran/hertz/history) contacts, dt = t_c/5 ... t_c/1000, in LAMMPS
  (velocity Verlet), pylmp's default (the same, to the bit: the "vs LAMMPS" column) and
  pylmp's run_style pylmp/accurate variants.
* Cradles (collisions.Cradle): rows of 4 grains struck at one end, grains in several contacts
  at once; error = worst final velocity difference to a run at dt = t_c/400 (in units of the
  impact speed).
* Neighbor knobs on the collisions at dt = t_c/50 with speed 10 (pairs approach by 0.0075
  per step, starting 27 steps from contact): skin 0.3, 0.05, 0.01 with every 1 / 10 and check
  yes / no. LAMMPS computes through missed contacts; pylmp's guard stops the run with an ERROR
  instead.
* Cost: wall time per atom-step of the run itself (the collision decks), and of 1000 steps of
  a settled 3000-grain chute flow (LAMMPS's in.pour pack, benchmarks/in.chute) for every
  integrator and neighbor setting, with and without pylmp's run-time guards.

pylmp runs in this process (pylmp.api) so numba compiles once; LAMMPS runs as ``lmp``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import asdict, replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1]))

import numpy as np  # noqa: E402
from collisions import Collision, Cradle, errors, last_frame, measure, reference  # noqa: E402

from pylmp import guards  # noqa: E402
from pylmp.api import lammps  # noqa: E402
from pylmp.compare.engines import run_lammps  # noqa: E402
from pylmp.errors import LammpsError  # noqa: E402

# integrators: label -> extra commands (None: real LAMMPS)
INTEGRATORS = {
    "LAMMPS verlet": None,
    "pylmp verlet": [],
    "pylmp accurate c0": ["run_style pylmp/accurate corrections 0"],
    "pylmp accurate c1": ["run_style pylmp/accurate"],
    "pylmp accurate c1 events": ["run_style pylmp/accurate reintegrate events"],
}
_LOOP = re.compile(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms")


def loop_cost(log: str) -> float:
    """Microseconds per atom-step of the last run in a log."""
    seconds, steps, natoms = _LOOP.findall(log)[-1]
    return float(seconds) / (int(steps) * max(int(natoms), 1)) * 1e6


def run_pylmp_here(deck: str, workdir: Path, variables=None, with_guards=True):
    """pylmp in this process: (log text, error message or None)."""
    here = os.getcwd()
    os.chdir(workdir)
    guards.ENABLED = with_guards
    args = ["-log", "log.lammps", "-screen", "none"]
    for name, value in (variables or {}).items():
        args += ["-var", name, str(value)]
    error = None
    try:
        instance = lammps(cmdargs=args)
        try:
            instance.commands_string(deck)
        except LammpsError as err:
            error = err.message
        instance.close()
    finally:
        guards.ENABLED = True
        os.chdir(here)
    return (workdir / "log.lammps").read_text(), error


def run_scene(scene, label: str, workdir: Path):
    """Run a collision or cradle scene: (final frame or None, cost, error message)."""
    extra = INTEGRATORS[label]
    scene = replace(scene, extra=list(extra or []))
    deck, _ = scene.write(workdir)
    if extra is None:
        result = run_lammps(deck, workdir)
        if result.returncode != 0:
            return None, math.nan, "LAMMPS failed"
        log, error = result.log, None
    else:
        log, error = run_pylmp_here(deck, workdir)
        if error is not None:
            return None, math.nan, error
    return last_frame(workdir / "final.dump"), loop_cost(log), None


# -- parts of the sweep --------------------------------------------------------------------------
def collisions_part(work: Path, steps_list, rows: list) -> None:
    cases = [("hooke", 50.0), ("hertz", 50.0), ("hooke", 0.0), ("hertz", 0.0)]
    for model, gamman in cases:
        for steps in steps_list:
            frames = {}
            for label in INTEGRATORS:
                scene = Collision(model=model, gamman=gamman, steps_per_contact=steps)
                wd = work / f"col_{model}_{gamman:g}_{steps}_{label.replace(' ', '_')}"
                frame, cost, error = run_scene(scene, label, wd)
                row = {"scene": "collision", "model": model, "gamma_n": gamman,
                       "steps_per_contact": steps, "integrator": label, "cost_run": cost,
                       "error": error}
                if frame is not None:
                    frames[label] = frame
                    errs = errors(scene, measure(scene, frame))
                    row.update(asdict(errs))
                    if "LAMMPS verlet" in frames:
                        ref = frames["LAMMPS verlet"][:, 2]
                        row["vs_lammps"] = float(np.max(np.abs(frame[:, 2] - ref))
                                                 / scene.speed)
                rows.append(row)
                print(f"  {model} g={gamman:g} dt=t_c/{steps} {label}: "
                      f"e err {row.get('restitution_max', math.nan):.3g}", flush=True)


def cradle_part(work: Path, steps_list, rows: list) -> None:
    base = Cradle(model="hooke", gamman=50.0, steps_per_contact=400)
    ref, _, _ = run_scene(base, "pylmp accurate c1", work / "cradle_ref")
    for steps in steps_list:
        for label in INTEGRATORS:
            scene = replace(base, steps_per_contact=steps)
            wd = work / f"cradle_{steps}_{label.replace(' ', '_')}"
            frame, cost, error = run_scene(scene, label, wd)
            row = {"scene": "cradle", "model": "hooke", "gamma_n": 50.0,
                   "steps_per_contact": steps, "integrator": label, "cost_run": cost,
                   "error": error}
            if frame is not None:
                row["velocity_max"] = float(np.max(np.abs(frame[:, 2] - ref[:, 2]))
                                            / scene.speed)
            rows.append(row)
            print(f"  cradle dt=t_c/{steps} {label}: {row.get('velocity_max', math.nan):.3g}",
                  flush=True)


NEIGHBOR_KNOBS = [(0.3, 1, True), (0.3, 10, False), (0.05, 1, True), (0.05, 10, True),
                  (0.05, 10, False), (0.01, 10, False)]


def neighbor_part(work: Path, rows: list) -> None:
    for skin, every, check in NEIGHBOR_KNOBS:
        for label in ("LAMMPS verlet", "pylmp verlet"):
            scene = Collision(model="hooke", gamman=50.0, steps_per_contact=50, speed=10.0,
                              skin=skin, every=every, check=check, lead=27)
            wd = work / f"neigh_{skin}_{every}_{check}_{label.replace(' ', '_')}"
            frame, cost, error = run_scene(scene, label, wd)
            row = {"scene": "neighbor", "skin": skin, "every": every, "check": check,
                   "integrator": label, "cost_run": cost, "error": error}
            if frame is not None:
                row.update(asdict(errors(scene, measure(scene, frame))))
            rows.append(row)
            print(f"  skin {skin} every {every} check {check} {label}: "
                  f"{row.get('restitution_max', error)}", flush=True)


def pack_costs(work: Path, nsteps: int, repeats: int) -> dict:
    """Microseconds per atom-step of the chute flow, per integrator / neighbor setting."""
    pack = work / "pack"
    pack.mkdir(parents=True, exist_ok=True)
    for name in ("in.settle", "in.chute"):
        shutil.copy(HERE.parent / name, pack / name)
    print("  settling the 3000-grain pack in LAMMPS ...", flush=True)
    settle = run_lammps((pack / "in.settle").read_text(), pack)
    if settle.returncode != 0:
        raise SystemExit("LAMMPS could not settle the pack")
    chute = (pack / "in.chute").read_text()

    def variant(extra: list[str], neighbor: str | None = None) -> str:
        deck = chute
        if neighbor is not None:
            deck = deck.replace("neighbor\t0.2 bin\nneigh_modify\tdelay 0\n", neighbor)
        return deck.replace("run\t\t${steps}", "\n".join(extra + ["run\t\t${steps}"]))

    costs: dict = {}

    def measure_cost(key, deck, lammps_too=False, with_guards=True):
        samples = []
        for _ in range(repeats):
            log, error = run_pylmp_here(deck, pack, {"steps": nsteps}, with_guards)
            if error is not None:
                costs[key] = {"error": error}
                return
            samples.append(loop_cost(log))
        costs[key] = {"pylmp": statistics.median(samples)}
        if lammps_too:
            result = run_lammps(deck, pack, variables={"steps": nsteps})
            costs[key]["lammps"] = loop_cost(result.log)
        print(f"  pack {key}: {costs[key]}", flush=True)

    run_pylmp_here(variant([]), pack, {"steps": 50})   # compile everything once
    for label, extra in INTEGRATORS.items():
        if extra is not None:
            measure_cost(label, variant(extra), lammps_too=(label == "pylmp verlet"))
    # the guards' cost: the same run without them, alternating to share the machine's noise
    on, off = [], []
    for _ in range(max(repeats, 3)):
        off.append(loop_cost(run_pylmp_here(variant([]), pack, {"steps": nsteps}, False)[0]))
        on.append(loop_cost(run_pylmp_here(variant([]), pack, {"steps": nsteps}, True)[0]))
    costs["guards"] = {"on": statistics.median(on), "off": statistics.median(off),
                       "hooks": guard_hook_cost(pack, variant([]))}
    print(f"  guards: {costs['guards']}", flush=True)
    for skin, every, check in NEIGHBOR_KNOBS:
        settings = (f"neighbor {skin} bin\nneigh_modify every {every} delay 0 check "
                    f"{'yes' if check else 'no'}\n")
        measure_cost(f"neighbor {skin} {every} {check}", variant([], settings),
                     lammps_too=True)
    return costs


def guard_hook_cost(pack: Path, deck: str, calls: int = 500) -> float:
    """Microseconds per atom-step of the guards' own per-step work, timed directly on the
    chute state (the difference of whole runs drowns in the machine's noise)."""
    here = os.getcwd()
    os.chdir(pack)
    try:
        instance = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "steps", "0"])
        instance.commands_string(deck)
        lmp = instance.lmp
        guard = guards.RunGuard(lmp)
        t0 = time.perf_counter()
        for _ in range(calls):
            guard.after_post_integrate()
            guard.after_end_of_step()
        elapsed = time.perf_counter() - t0
        natoms = lmp.system.atoms.n
        instance.close()
    finally:
        os.chdir(here)
    return elapsed / (calls * natoms) * 1e6


# -- report --------------------------------------------------------------------------------------
def pct(x) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{100.0 * x:.3g}%"


def sci(x) -> str:
    return "-" if x is None else f"{x:.1e}"


def us(x) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3g}"


def pack_of(costs: dict, label: str):
    if label == "LAMMPS verlet":
        return costs.get("pylmp verlet", {}).get("lammps")
    return costs.get(label, {}).get("pylmp")


def write_markdown(path: Path, rows: list, costs: dict) -> None:
    out = ["# Accuracy against cost", "",
           "Generated by `python benchmarks/tradeoff/sweep.py` (see its docstring for the "
           "scenes); plot: tradeoff.png. Errors are relative and the worst over 64 collision "
           "phases (contact onsets spread over one step).", "",
           "* integrators: `LAMMPS verlet` is real LAMMPS; `pylmp verlet` the default "
           "(LAMMPS's velocity Verlet); `pylmp accurate c1` is `run_style pylmp/accurate` "
           "(one corrector evaluation, every contact re-integrated), `c0` the same with "
           "`corrections 0`, `c1 events` with `reintegrate events` (only onsets, ends and "
           "shallow contacts re-integrated).",
           "* vs LAMMPS: the largest final velocity difference to LAMMPS's run of the same "
           "deck, in units of the impact speed (0: identical to the bit).",
           "* cost: wall microseconds per atom-step, measured in this sweep on this machine: "
           "`run` in the collision run itself (128 atoms, mostly per-step overhead), `pack` "
           "in 1000 steps of a settled 3000-grain chute flow (benchmarks/in.chute). The "
           "cost of resolving a contact is the pack cost times the steps per contact.", ""]
    for model in ("hooke", "hertz"):
        e_ref, t_ref, source = reference(Collision(model=model, gamman=50.0))
        title = "Hookean (gran/hooke)" if model == "hooke" else "Hertzian (gran/hertz/history)"
        out += [f"## {title}"
                f", kn 2000, gamma_n 50, head-on at speed 1", "",
                f"Reference ({source}): e = {e_ref:.6g}, t_c = {t_ref:.6g}; energy kept "
                "with gamma_n = 0 is 1.", "",
                "| integrator | dt | restitution error | contact-time error | energy error "
                "(gamma_n 0) | vs LAMMPS | cost, run | cost, pack |",
                "|---|---|---|---|---|---|---|---|"]
        elastic = {(r["steps_per_contact"], r["integrator"]): r for r in rows
                   if r["scene"] == "collision" and r["model"] == model
                   and r["gamma_n"] == 0.0}
        for r in rows:
            if r["scene"] != "collision" or r["model"] != model or r["gamma_n"] == 0.0:
                continue
            el = elastic.get((r["steps_per_contact"], r["integrator"]), {})
            out.append(
                f"| {r['integrator']} | t_c/{r['steps_per_contact']:g} | "
                f"{pct(r.get('restitution_max')) if not r['error'] else r['error']} | "
                f"{pct(r.get('duration_max'))} | {pct(el.get('energy_max'))} | "
                f"{sci(r.get('vs_lammps'))} | "
                f"{us(r.get('cost_run'))} | {us(pack_of(costs, r['integrator']))} |")
        out.append("")
    out += ["## Several contacts at once (cradles of 4 grains, Hookean, gamma_n 50)", "",
            "Error: worst final velocity difference to pylmp accurate at dt = t_c/400, in "
            "units of the impact speed.", "",
            "| integrator | dt | velocity error | cost, run |", "|---|---|---|---|"]
    for r in rows:
        if r["scene"] == "cradle":
            out.append(f"| {r['integrator']} | t_c/{r['steps_per_contact']:g} | "
                       f"{pct(r.get('velocity_max')) if not r['error'] else r['error']} | "
                       f"{us(r.get('cost_run'))} |")
    out += ["", "## Neighbor skin, every, check (Hookean collisions at speed 10, dt = t_c/50)",
            "", "Pairs start 27 steps from contact; they approach by 0.0075 per step. A stale list "
            "starts contacts late: LAMMPS "
            "goes on with the wrong restitution, pylmp stops with an ERROR naming the atoms.", "",
            "| skin | every | check | LAMMPS restitution error | pylmp | cost, pack, LAMMPS | "
            "cost, pack, pylmp |", "|---|---|---|---|---|---|---|"]
    for skin, every, check in NEIGHBOR_KNOBS:
        pair = {r["integrator"]: r for r in rows if r["scene"] == "neighbor"
                and (r["skin"], r["every"], r["check"]) == (skin, every, check)}
        ref = pair.get("LAMMPS verlet", {})
        ours = pair.get("pylmp verlet", {})
        ours_text = (f"stops: {ours['error'][:70]}..." if ours.get("error")
                     else pct(ours.get("restitution_max")))
        cost = costs.get(f"neighbor {skin} {every} {check}", {})
        pack_py = us(cost.get("pylmp")) if "error" not in cost else "stops"
        out.append(f"| {skin} | {every} | {'yes' if check else 'no'} | "
                   f"{pct(ref.get('restitution_max'))} | {ours_text} | "
                   f"{us(cost.get('lammps'))} | {pack_py} |")
    g = costs.get("guards", {})
    if g:
        extra = (g["on"] - g["off"]) / g["off"] * 100.0
        out += ["", "## Run-time guards", "",
                f"Chute pack, 1000 steps, median of alternating runs: {g['on']:.4g} us per "
                f"atom-step with the guards, {g['off']:.4g} without ({extra:+.1f}%, within "
                f"the noise). Timed directly, the guards' per-step checks take "
                f"{g['hooks'] * 1e3:.3g} ns per atom-step "
                f"({g['hooks'] / g['off'] * 100.0:.2g}% of a step).", ""]
    path.write_text("\n".join(out) + "\n")


def write_plot(path: Path, rows: list, costs: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    markers = dict(zip(INTEGRATORS, "osD^v"))
    for ax, model, title in ((axes[0], "hooke", "Hookean"), (axes[1], "hertz", "Hertzian")):
        for label in INTEGRATORS:
            pts = [(r["steps_per_contact"] * pack_of(costs, label), r["restitution_max"])
                   for r in rows if r["scene"] == "collision" and r["model"] == model
                   and r["gamma_n"] == 50.0 and r["integrator"] == label
                   and r.get("restitution_max") is not None and pack_of(costs, label)]
            if pts:
                x, y = zip(*pts)
                ax.loglog(x, [max(v, 1e-9) for v in y], marker=markers[label], label=label)
        ax.set_xlabel("cost per contact: us per atom-step (chute pack) x steps per contact")
        ax.set_ylabel("worst restitution error")
        ax.set_title(f"{title} contact, dt = t_c/5 ... t_c/1000")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    for engine, key, marker in (("LAMMPS", "LAMMPS verlet", "o"), ("pylmp", "pylmp verlet", "s")):
        for skin, every, check in NEIGHBOR_KNOBS:
            r = next((r for r in rows if r["scene"] == "neighbor" and r["integrator"] == key
                      and (r["skin"], r["every"], r["check"]) == (skin, every, check)), None)
            cost = costs.get(f"neighbor {skin} {every} {check}", {}).get(engine.lower())
            if r is None or cost is None:
                continue
            if r.get("error"):
                ax.scatter([cost], [1.0], marker="x", color="red")
                continue
            ax.scatter([cost], [max(r["restitution_max"], 1e-9)], marker=marker,
                       label=f"{engine} skin {skin} every {every} check {'y' if check else 'n'}")
    ax.set_yscale("log")
    ax.set_xlabel("us per atom-step (chute pack)")
    ax.set_ylabel("worst restitution error (x: pylmp stopped)")
    ax.set_title("neighbor skin / every / check at dt = t_c/50")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer timesteps, one repeat")
    ap.add_argument("--out", type=Path, default=HERE)
    ap.add_argument("--pack-steps", type=int, default=1000)
    args = ap.parse_args()
    steps_list = (5, 20, 100, 1000) if args.quick else (5, 10, 20, 50, 100, 200, 1000)
    cradle_steps = (20, 50) if args.quick else (10, 20, 50, 100)
    repeats = 1 if args.quick else 3
    work = Path(tempfile.mkdtemp(prefix="pylmp-tradeoff-"))
    t0 = time.perf_counter()
    rows: list = []
    print("pack costs", flush=True)
    costs = pack_costs(work, args.pack_steps, repeats)
    print("collisions", flush=True)
    collisions_part(work, steps_list, rows)
    print("cradles", flush=True)
    cradle_part(work, cradle_steps, rows)
    print("neighbor knobs", flush=True)
    neighbor_part(work, rows)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "tradeoff.json").write_text(json.dumps({"rows": rows, "pack": costs},
                                                       indent=1, default=str))
    write_markdown(args.out / "tradeoff.md", rows, costs)
    write_plot(args.out / "tradeoff.png", rows, costs)
    shutil.rmtree(work, ignore_errors=True)
    print(f"wrote {args.out / 'tradeoff.md'} and tradeoff.png in "
          f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
