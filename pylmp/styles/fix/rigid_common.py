"""What fix rigid and fix rigid/small share (src/RIGID/fix_rigid.cpp, fix_rigid_small.cpp): the
per-atom columns they keep with the atoms, the checks at run setup, the velocity-Verlet step
around the bodies' own integrator, the Langevin thermostat's body forces, fix_modify
bodyforces, the 2d constraint and the body file beside a restart file.

A subclass holds its bodies' arrays where it likes and names the ones that move the atoms
(``_motion_arrays``: xcm, vcm, omega, ex, ey, ez); it keeps ``atom2body``, ``evflag`` (tally
the constraint virial), ``two_d`` (keep the atoms' motion in the plane) and the per-atom
virial rows (``_vatom_rows``), and provides the steps that differ:
``compute_forces_and_torques`` and the bodies' part of initial_integrate and final_integrate
(``integrate_bodies_initial``, ``integrate_bodies_final``).
"""

from __future__ import annotations

import math

import numpy as np

from ...engine import rigid_atoms
from ...engine.rigid_math import TOLERANCE
from ...errors import LammpsError
from ...formatting import c_format
from ...hooks import FINAL_INTEGRATE, INITIAL_INTEGRATE, POST_FORCE, PRE_NEIGHBOR
from ...math_eigen import transpose_matvec
from ..base import Fix
from .nve import FTM2V

# a line of the body file: ID mass xcm(3) inertia tensor(6) vcm(3) angmom(3) image flags(3)
_BODY_LINE = c_format("%d " + "%-1.16e " * 16 + "%d %d %d\n")


class AtomColumn:
    """A per-atom column of a rigid fix, kept with the atoms (sorted, grown and deleted with
    them): each read is a fresh view of the atoms' rows, which may have grown or moved since.
    The fix's ``_columns`` maps the column's key (the attribute's name unless given) to the
    atoms' name of it."""

    def __init__(self, key: str | None = None):
        self.key = key

    def __set_name__(self, owner, name: str) -> None:
        self.key = self.key or name

    def __get__(self, fix, owner=None):
        if fix is None:
            return self
        atoms = fix.system.atoms
        return atoms.extra[fix._columns[self.key]][: atoms.n]


class RigidFix(Fix):
    """The base of the rigid-body fixes."""

    hooks = (INITIAL_INTEGRATE, PRE_NEIGHBOR, POST_FORCE, FINAL_INTEGRATE)
    time_integrate = True
    rigid_flag = True
    scalar_flag = True
    extscalar = False
    virial_global_flag = True
    virial_peratom_flag = True
    virial_modelled = True   # fix_modify virial yes/no sets thermo_virial
    stores_per_atom = True

    xcmimage = AtomColumn()
    displace = AtomColumn()
    sphere = AtomColumn()

    def _keyword_defaults(self) -> None:
        """What the shared keywords (langevin, infile, reinit, gravity) and fix_modify
        bodyforces leave unless given; the bodies are not set up yet."""
        self.langflag = False
        self.random = None
        self.t_target = 0.0
        self.infile: str | None = None
        self.reinitflag = True
        self.id_gravity: str | None = None
        self.gravity_fix = None
        self.earlyflag = False
        self.setupflag = False

    def _add_columns(self, columns: dict) -> None:
        """The per-atom columns, name: (dtype, width), named afresh for this instance."""
        atoms = self.system.atoms
        self._columns = {}
        for name, (dtype, width) in columns.items():
            self._columns[name] = atoms.extra_name(f"{self.id}:{name}")
            atoms.add_extra(self._columns[name], dtype, width)

    def unfix(self) -> None:
        extra = self.system.atoms.extra
        for name in self._columns.values():
            extra.pop(name, None)

    @property
    def message_name(self) -> str:
        """The fix's name in its LAMMPS messages (FixRigid writes "rigid" for every style)."""
        return self.style_name

    def modify_param(self, words: list[str]) -> int:
        if words[0] != "bodyforces":
            return 0
        if len(words) < 2 or words[1] not in ("early", "late"):
            raise LammpsError("Illegal fix_modify command")
        self.earlyflag = words[1] == "early"
        return 2

    # -- run setup ------------------------------------------------------------------------------
    def _refuse_unmodelled(self) -> None:
        system = self.system
        name = self.style_name
        if getattr(system.box, "triclinic", False):
            # the bodies unwrap and place their atoms with the orthogonal box's periods
            raise LammpsError(f"Fix {name} in a triclinic box exists in LAMMPS but is not "
                              "modelled by pylmp")
        run_style = system.run_style.style_name
        if run_style != "verlet":
            # pylmp/accurate's contact re-integration moves grains one by one: a body would
            # come apart
            raise LammpsError(f"Fix {name} with run_style {run_style} is not modelled by "
                              "pylmp (run_style verlet is)")

    def _check_fixes(self, overlap_warning: bool) -> None:
        """The checks of init against the other fixes: warnings for a second rigid fix, for
        forces changed after the bodies summed them early, for gravity on bodies of
        overlapping particles (``overlap_warning``: the bodies' mass properties are given,
        not summed); rigid fixes before box-changing ones; the gravity keyword's fix. Sets
        the step's dtv, dtf and dtq."""
        system = self.system
        out = self.lmp.out
        fixes = system.fixes
        if sum(1 for fix in fixes if getattr(fix, "rigid_flag", False)) > 1:
            out.warning("More than one fix rigid")
        if self.earlyflag:
            after = False
            for fix in fixes:
                if getattr(fix, "rigid_flag", False):
                    after = True
                elif after and POST_FORCE in fix.hooks:
                    out.warning(f"Fix {fix.style_name} with ID {fix.id} alters forces after "
                                f"fix {self.message_name}")
        if overlap_warning and not self.id_gravity:
            if any(fix.style_name.startswith("gravity") for fix in fixes):
                out.warning("Gravity may not be correctly applied to rigid bodies if they "
                            "consist of overlapped particles")
        boxflag = False
        for fix in fixes:
            if boxflag and fix.style_name.startswith("rigid"):
                raise LammpsError("Rigid fixes must come before any box changing fix")
            if fix.box_change:
                boxflag = True
        self.gravity_fix = None
        if self.id_gravity:
            gravity = system.find_fix(self.id_gravity)
            if gravity is None:
                raise LammpsError(f"Fix {self.message_name} cannot find fix gravity ID "
                                  f"{self.id_gravity}")
            if not gravity.style_name.startswith("gravity"):
                raise LammpsError(f"Fix {self.message_name} gravity fix ID {self.id_gravity} "
                                  "is not a gravity fix style")
            self.gravity_fix = gravity
        dt = system.dt
        self.dtv = dt
        self.dtf = 0.5 * dt * FTM2V
        self.dtq = 0.5 * dt

    def _add_body_forces(self, mass, fcm, torque, langextra) -> None:
        """The thermostat's forces and torques (``langextra``, None: none) and the gravity
        keyword's mass * g (in setup too, as LAMMPS 22 Jul 2025 does) on each body."""
        if langextra is not None:
            fcm += langextra[:, 0:3]
            torque += langextra[:, 3:6]
        gravity = self.gravity_fix
        if gravity is not None:
            fcm += np.array([gravity.xacc, gravity.yacc, gravity.zacc]) * mass[:, None]

    # -- steps ----------------------------------------------------------------------------------
    def initial_integrate(self) -> None:
        self.integrate_bodies_initial()
        self.v_init()
        self.set_xv()

    def post_force(self) -> None:
        if self.langflag:
            self.apply_langevin_thermostat()
        if self.earlyflag:
            self.compute_forces_and_torques()

    def final_integrate(self) -> None:
        if not self.earlyflag:
            self.compute_forces_and_torques()
        self.integrate_bodies_final()
        self.set_v()

    def set_xv(self) -> None:
        """Atoms placed and moved with their bodies, the constraint virial tallied."""
        self._follow_bodies(move_x=True)

    def set_v(self) -> None:
        """Atom velocities from their bodies', the constraint virial tallied."""
        self._follow_bodies(move_x=False)

    def _follow_bodies(self, move_x: bool) -> None:
        atoms = self.system.atoms
        xcm, vcm, omega, ex, ey, ez = self._motion_arrays()
        rigid_atoms.follow_bodies(atoms.x, atoms.v, atoms.f, atoms.omega, atoms.rmass,
                                  self.xcmimage, self.system.box.prd, self.sphere,
                                  self.atom2body, self.extended, self.displace, xcm, vcm,
                                  omega, ex, ey, ez, move_x, self.two_d, self.dtf,
                                  self.evflag, self.virial, self._vatom_rows())

    def _langevin_forces(self, mass, vcm, omega, ex, ey, ez, inertia) -> np.ndarray:
        """The Langevin drag and noise force on each body's centre of mass and torque about
        its principal axes (in the body frame), 6 uniform numbers per body in body order
        (apply_langevin_thermostat); sets t_target."""
        system = self.system
        run = system.run_state
        delta = float(system.ntimestep - run.begin)
        if delta != 0.0:
            delta /= run.end - run.begin
        self.t_target = self.t_start + delta * (self.t_stop - self.t_start)
        tsqrt = math.sqrt(self.t_target)
        units = system.units
        noise = math.sqrt(24.0 * units.boltz / self.t_period / system.dt / units.mvv2e)
        n = len(mass)
        extra = np.zeros((n, 6))
        uniforms = np.asarray(self.random.uniform_many(6 * n)).reshape(n, 6)
        for b in range(n):
            gamma1 = -mass[b] / self.t_period / FTM2V
            gamma2 = math.sqrt(mass[b]) * tsqrt * noise / FTM2V
            for k in range(3):
                extra[b, k] = gamma1 * vcm[b, k] + gamma2 * (uniforms[b, k] - 0.5)
            gamma1 = -1.0 / self.t_period / FTM2V
            gamma2 = tsqrt * noise / FTM2V
            e_x, e_y, e_z = ex[b], ey[b], ez[b]
            wbody = transpose_matvec(e_x, e_y, e_z, omega[b])
            moments = inertia[b]
            tbody = [moments[k] * gamma1 * wbody[k]
                     + math.sqrt(moments[k]) * gamma2 * (uniforms[b, 3 + k] - 0.5)
                     for k in range(3)]
            for k in range(3):
                extra[b, 3 + k] = e_x[k] * tbody[0] + e_y[k] * tbody[1] + e_z[k] * tbody[2]
        return extra


def check_principal_moments(itensor, inertia, skip) -> None:
    """The inertia tensors recomputed in the body frame must give the principal moments and no
    products of inertia (within relative TOLERANCE), the bodies marked in ``skip`` (read from
    an infile) excepted (setup_bodies_static)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        zero = inertia == 0.0
        bad_zero = zero & (np.abs(itensor[:, :3]) > TOLERANCE)
        bad_diag = ~zero & (np.abs((itensor[:, :3] - inertia) / inertia) > TOLERANCE)
        norm = (inertia[:, 0] + inertia[:, 1] + inertia[:, 2]) / 3.0
        bad_off = np.abs(itensor[:, 3:] / norm[:, None]) > TOLERANCE
    bad = bad_zero.any(axis=1) | bad_diag.any(axis=1) | bad_off.any(axis=1)
    if np.any(bad & ~skip):
        raise LammpsError("Fix rigid: Bad principal moments")


def zero_out_of_plane(xcm, vcm, fcm, torque, angmom, omega) -> None:
    """enforce2d of the bodies: no z motion, no spin but about z."""
    xcm[:, 2] = 0.0
    vcm[:, 2] = 0.0
    fcm[:, 2] = 0.0
    torque[:, 0:2] = 0.0
    angmom[:, 0:2] = 0.0
    omega[:, 0:2] = 0.0


def write_body_file(path: str, ntimestep: int, nbody: int, ids, mass, xcm, ex, ey, ez,
                    inertia, vcm, angmom, image) -> None:
    """``path.rigid``: a header counting ``nbody`` bodies, then a line per body in the infile
    format (write_restart_file), the space-frame inertia tensor P diag(I) P^T rebuilt from
    the principal moments and axes, so a later run can read them back with infile."""
    lines = [f"# fix rigid mass, COM, inertia tensor info for {nbody} bodies on timestep "
             f"{ntimestep}\n\n", f"{nbody}\n"]
    for b in range(len(ids)):
        p = np.column_stack([ex[b], ey[b], ez[b]])
        pdiag = p * inertia[b]
        ispace = np.empty((3, 3))
        for i in range(3):
            for j in range(3):
                ispace[i, j] = (pdiag[i, 0] * p[j, 0] + pdiag[i, 1] * p[j, 1]
                                + pdiag[i, 2] * p[j, 2])
        lines.append(_BODY_LINE(int(ids[b]), mass[b], *xcm[b], ispace[0, 0], ispace[1, 1],
                                ispace[2, 2], ispace[0, 1], ispace[0, 2], ispace[1, 2],
                                *vcm[b], *angmom[b], *(int(k) for k in image[b])))
    target = f"{path}.rigid"
    try:
        with open(target, "w") as stream:
            stream.write("".join(lines))
    except OSError as exc:
        raise LammpsError(f"Cannot open fix rigid restart file {target}: "
                          f"{exc.strerror}") from None
