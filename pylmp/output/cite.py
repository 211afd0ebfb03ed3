"""LAMMPS's citation notice (src/citeme.cpp): a command that uses a published method adds its
citation once per session; the pending ones are printed at the next lmp->init() and at the end
of the input, tersely on the screen (one line each) and in full BibTeX in the log file.
``-nocite`` turns the notice off."""

from __future__ import annotations

SEPARATOR = "CITE-" * 12 + "CITE"
NAG = "Your simulation uses code contributions which should be cited:"
LOG_HINT = "The log file lists these citations in BibTeX format."

# (screen line, BibTeX for the log file) as neighbor.cpp 22 Jul 2025 cites them
NEIGHBOR_MULTI = (
    "neighbor multi command: doi:10.1016/j.cpc.2008.03.005, doi:10.1007/s40571-020-00361-2",
    """@Article{Intveld08,
 author =  {in 't Veld, P. J. and S. J.~Plimpton and G. S. Grest},
 title =   {Accurate and Efficient Methods for Modeling Colloidal
            Mixtures in an Explicit Solvent using Molecular Dynamics},
 journal = {Comput.\\ Phys.\\ Commut.},
 year =    2008,
 volume =  179,
 pages =   {320--329}
}

@article{Shire2020,
 author = {Shire, Tom and Hanley, Kevin J. and Stratford, Kevin},
 title = {{DEM} Simulations of Polydisperse Media: Efficient Contact
          Detection Applied to Investigate the Quasi-Static Limit},
 journal = {Computational Particle Mechanics},
 year = {2020}
@article{Monti2022,
 author = {Monti, Joseph M. and Clemmer, Joel T. and Srivastava, 
           Ishan and Silbert, Leonardo E. and Grest, Gary S. 
           and Lechman, Jeremy B.},
 title = {Large-scale frictionless jamming with power-law particle 
          size distributions},
 journal = {Phys. Rev. E},
 volume = {106}
 issue = {3}
 year = {2022}
}""")
NEIGHBOR_MULTI_OLD = (
    "neighbor multi/old command: doi:10.1016/j.cpc.2008.03.005",
    """@Article{Intveld08,
 author =  {in 't Veld, P. J. and S. J. Plimpton and G. S. Grest},
 title =   {Accurate and Efficient Methods for Modeling Colloidal
            Mixtures in an Explicit Solvent using Molecular Dynamics},
 journal = {Comput.\\ Phys.\\ Commun.},
 year =    2008,
 volume =  179,
 number =  5,
 pages =   {320--329}
}""")


def _state(out) -> dict:
    """The session's citations, kept on its Output (one per interpreter)."""
    state = out.__dict__.get("_citations")
    if state is None:
        state = out.__dict__["_citations"] = {"enabled": True, "cited": set(), "pending": []}
    return state


def disable(out) -> None:
    """-nocite."""
    _state(out)["enabled"] = False


def add(out, citation: tuple[str, str]) -> None:
    state = _state(out)
    if state["enabled"] and citation[0] not in state["cited"]:
        state["cited"].add(citation[0])
        state["pending"].append(citation)


def flush(out) -> None:
    """CiteMe::flush: print the pending citations, if any."""
    state = _state(out)
    pending, state["pending"] = state["pending"], []
    if not pending:
        return
    screen = ["", SEPARATOR, "", NAG]
    screen += [f"- {brief}" for brief, _ in pending]
    screen += [LOG_HINT, "", SEPARATOR, ""]
    out.screen_only("\n".join(screen))
    log = ["", SEPARATOR, "", NAG, ""]
    for brief, bibtex in pending:
        log += [f"- {brief}", "", bibtex, ""]
    log += [SEPARATOR, ""]
    out.log_only("\n".join(log))
