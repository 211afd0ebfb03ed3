"""Both engines' thermo curves in one PNG: one panel per column, LAMMPS solid, pylmp dashed."""

from __future__ import annotations

from pathlib import Path

from .engines import EngineRun


def plot_thermo(ref: EngineRun, cand: EngineRun, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ref_rows, cand_rows = ref.thermo(), cand.thermo()
    columns = [c for c in (ref_rows[0] if ref_rows else {}) if c != "Step"]
    fig, axes = plt.subplots(len(columns) or 1, 1, figsize=(8, 2.2 * max(1, len(columns))),
                             sharex=True, squeeze=False)
    for ax, col in zip(axes[:, 0], columns):
        for rows, label, style in ((ref_rows, "LAMMPS", "-"), (cand_rows, "pylmp", "--")):
            pts = [(int(r["Step"]), float(r[col])) for r in rows if col in r]
            if pts:
                ax.plot(*zip(*pts), style, label=label)
        ax.set_ylabel(col)
        ax.legend(loc="best", fontsize="small")
    axes[-1, 0].set_xlabel("Step")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
