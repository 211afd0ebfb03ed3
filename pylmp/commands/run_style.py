"""run_style NAME args (src/update.cpp, Update::create_integrate): the styles are registered
under kind ``run_style`` (pylmp/styles/run_style/)."""

from __future__ import annotations

from ..arguments import Words
from ..errors import LammpsError
from ..lammps_names import LAMMPS_STYLES
from ..registry import STYLES, command, load_all


@command("run_style")
def run_style(lmp, args: list[str]) -> None:
    system = lmp.system
    system.require_box("Run_style")
    words = Words(args, "run_style")
    name = words.word()
    system.run_style = style_class(name).from_words(lmp, words)


def style_class(name: str) -> type:
    """The registered run style ``name``, with LAMMPS's message for one nobody has (the exact
    name: LAMMPS's create_integrate adds no accelerator suffix unless -suffix asks)."""
    load_all()
    cls = STYLES.get("run_style", {}).get(name)
    if cls is not None:
        return cls
    if name in LAMMPS_STYLES["run_style"]:
        raise LammpsError(f"Run style {name} exists in LAMMPS but is not modelled by pylmp")
    raise LammpsError(f"Unknown integrate style {name}")
