"""fix deposit and fix pour decks run by LAMMPS and by pylmp's interpreter in this process,
each writing the same dump at full precision: the files, the thermo rows and the warnings
must be the same."""

from __future__ import annotations

from pathlib import Path

from shared_harness import run_deck

from pylmp.compare.engines import run_lammps

DUMP_COLUMNS = "id type x y z vx vy vz radius mass"


def dump_lines(every: int, name: str = "ins.dump", columns: str = DUMP_COLUMNS) -> list[str]:
    return [f"dump d all custom {every} {name} {columns}",
            "dump_modify d format float %.17g sort id"]


def notes(text: str) -> list[str]:
    """The warnings, fix pour's schedule line and the thermo rows of a run's printed text (no
    timings, no source places)."""
    out = []
    rows = False
    for line in text.splitlines():
        if line.startswith("WARNING"):
            out.append(line.rsplit(" (", 1)[0])
        elif line.startswith("Particle insertion"):
            out.append(line)
        elif line.lstrip().startswith("Step"):
            rows = True
            out.append(line.split())
        elif line.startswith("Loop time"):
            rows = False
        elif rows:
            out.append(line.split())
    return out


def both(deck: str, tmp_path: Path, files: dict[str, str] | None = None):
    """(LAMMPS run, pylmp in-process run) of one deck; both must finish."""
    ref = run_lammps(deck, tmp_path / "lammps", files=tuple(
        _write(tmp_path / "files", files).values()))
    assert ref.returncode == 0, ref.stdout[-3000:]
    ours = run_deck(deck, tmp_path / "pylmp", files)
    assert ours.error is None, ours.error
    ours.lmp.release()
    return ref, ours


def _write(root: Path, files: dict[str, str] | None) -> dict[str, Path]:
    root.mkdir(parents=True, exist_ok=True)
    paths = {}
    for name, text in (files or {}).items():
        paths[name] = root / name
        paths[name].write_text(text)
    return paths


def assert_same_insertions(deck: str, tmp_path: Path, dumps=("ins.dump",), files=None,
                           warnings_only: bool = False) -> None:
    ref, ours = both(deck, tmp_path, files)
    for name in dumps:
        expected = (tmp_path / "lammps" / name).read_text()
        assert expected.count("ITEM: ATOMS") >= 1
        assert (tmp_path / "pylmp" / name).read_text() == expected, name
    theirs, mine = notes(ref.stdout), notes(ours.screen)
    if warnings_only:
        theirs = [n for n in theirs if isinstance(n, str)]
        mine = [n for n in mine if isinstance(n, str)]
    assert mine == theirs
