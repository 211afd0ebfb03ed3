"""The granular wall kernel of fix wall/gran (src/GRANULAR/fix_wall_gran.cpp driving
GranularModel's classic models: granular_model.cpp and gran_sub_mod_{normal,damping,
tangential}.cpp).

One kernel serves the three classic styles; integer flags pick the sub-models:
  hooke          normal hooke, damping mass_velocity, tangential linear_nohistory
  hooke/history  normal hooke, damping mass_velocity, tangential linear_history_classic
  hertz/history  normal hertz, damping viscoelastic, tangential mindlin_classic
In the 22 Jul 2025 release both history models scale the tangential spring by the contact
radius sqrt(delta Reff), and the Coulomb rescale of the history divides by the bare spring
constant; measured against that release, not the documentation. The arithmetic follows
GranularModel::calculate_forces term by term (math_extra.h vector helpers expanded in their
component order).
"""

from __future__ import annotations

import math

from numba import njit

XPLANE, YPLANE, ZPLANE, ZCYLINDER = 0, 1, 2, 3
NORMAL_HOOKE, NORMAL_HERTZ = 0, 1
TANGENTIAL_NOHISTORY, TANGENTIAL_CLASSIC = 0, 1


@njit(cache=True, error_model="numpy")
def wall_gran(x, v, f, omega, torque, radius, rmass, mask, groupbit, history,
              wallstyle, wlo, whi, cylradius, vwall_in, cylinder_shear, vshear,
              normal_model, tangential_model, kn, damp, kt, xt, mu, dt,
              limit_damping, history_update):
    """Add wall forces and torques to every group atom touching the wall.

    ``history`` is (n, 3) for the history styles and (0, 3) otherwise. ``vwall_in`` is the
    wall velocity for this step; a rotating cylinder (shear x or y on a zcylinder) adds each
    contacting atom's tangential term to it cumulatively, as LAMMPS does."""
    use_history = history.shape[0] > 0
    vwall = vwall_in.copy()
    rwall = 0.0
    hertz = normal_model == NORMAL_HERTZ
    classic = tangential_model == TANGENTIAL_CLASSIC
    for i in range(x.shape[0]):
        if not (mask[i] & groupbit):
            continue
        dx = 0.0
        dy = 0.0
        dz = 0.0
        if wallstyle == XPLANE:
            del1 = x[i, 0] - wlo
            del2 = whi - x[i, 0]
            dx = del1 if del1 < del2 else -del2
        elif wallstyle == YPLANE:
            del1 = x[i, 1] - wlo
            del2 = whi - x[i, 1]
            dy = del1 if del1 < del2 else -del2
        elif wallstyle == ZPLANE:
            del1 = x[i, 2] - wlo
            del2 = whi - x[i, 2]
            dz = del1 if del1 < del2 else -del2
        else:
            delxy = math.sqrt(x[i, 0] * x[i, 0] + x[i, 1] * x[i, 1])
            delr = cylradius - delxy
            if delr > radius[i]:
                dz = cylradius
                rwall = 0.0
            else:
                dx = -delr / delxy * x[i, 0]
                dy = -delr / delxy * x[i, 1]
                # concave inside the cylinder, convex outside
                rwall = -2.0 * cylradius if delxy < cylradius else 2.0 * cylradius
                if cylinder_shear:
                    vwall[0] += vshear * x[i, 1] / delxy
                    vwall[1] += -vshear * x[i, 0] / delxy
                    vwall[2] = 0.0

        # GranularModel::check_contact (contact_type WALL)
        radi = radius[i]
        radj = rwall
        rsq = dx * dx + dy * dy + dz * dz
        radsum = radi
        if radj == 0.0:
            reff = radi
        else:
            reff = radi * radj / (radi + radj)
        if not (rsq < radsum * radsum):
            if use_history:
                history[i, 0] = 0.0
                history[i, 1] = 0.0
                history[i, 2] = 0.0
            continue

        meff = rmass[i]

        # GranularModel::calculate_forces: geometry and relative velocities
        r = math.sqrt(rsq)
        rinv = 1.0 / r
        delta = radsum - r
        dR = delta * reff
        nx0 = rinv * dx
        nx1 = rinv * dy
        nx2 = rinv * dz
        vr0 = v[i, 0] - vwall[0]
        vr1 = v[i, 1] - vwall[1]
        vr2 = v[i, 2] - vwall[2]
        vnnr = vr0 * nx0 + vr1 * nx1 + vr2 * nx2
        vt0 = vr0 - vnnr * nx0
        vt1 = vr1 - vnnr * nx1
        vt2 = vr2 - vnnr * nx2
        # the wall does not spin: omegaj = 0
        wr0 = radi * omega[i, 0] + radj * 0.0
        wr1 = radi * omega[i, 1] + radj * 0.0
        wr2 = radi * omega[i, 2] + radj * 0.0
        vtr0 = vt0 - (wr1 * nx2 - wr2 * nx1)
        vtr1 = vt1 - (wr2 * nx0 - wr0 * nx2)
        vtr2 = vt2 - (wr0 * nx1 - wr1 * nx0)
        vrel = math.sqrt(vtr0 * vtr0 + vtr1 * vtr1 + vtr2 * vtr2)

        # normal force and damping
        contact_radius = math.sqrt(dR) if hertz or classic else 0.0
        if hertz:
            fnormal = kn * contact_radius * delta
            damp_prefactor = damp * meff * contact_radius
        else:
            fnormal = kn * delta
            damp_prefactor = damp * meff
        fdamp = -damp_prefactor * vnnr
        fntot = fnormal + fdamp
        if limit_damping and fntot < 0.0:
            fntot = 0.0
        fncrit = abs(fntot)

        # tangential force
        damp_t = xt * damp_prefactor
        if tangential_model == TANGENTIAL_NOHISTORY:
            fscrit = mu * fncrit
            fsmag = damp_t * vrel
            if vrel != 0.0:
                ft = (fscrit if fscrit < fsmag else fsmag) / vrel
            else:
                ft = 0.0
            fs0 = -ft * vtr0
            fs1 = -ft * vtr1
            fs2 = -ft * vtr2
        else:
            fscrit = fncrit * mu
            h0 = history[i, 0]
            h1 = history[i, 1]
            h2 = history[i, 2]
            if history_update:
                h0 = h0 + dt * vtr0
                h1 = h1 + dt * vtr1
                h2 = h2 + dt * vtr2
            shrmag = math.sqrt(h0 * h0 + h1 * h1 + h2 * h2)
            if history_update:
                rsht = h0 * nx0 + h1 * nx1 + h2 * nx2
                h0 = h0 - rsht * nx0
                h1 = h1 - rsht * nx1
                h2 = h2 - rsht * nx2
            k_scaled = kt * contact_radius
            fs0 = -k_scaled * h0
            fs1 = -k_scaled * h1
            fs2 = -k_scaled * h2
            fs0 = fs0 - damp_t * vtr0
            fs1 = fs1 - damp_t * vtr1
            fs2 = fs2 - damp_t * vtr2
            magfs = math.sqrt(fs0 * fs0 + fs1 * fs1 + fs2 * fs2)
            if magfs > fscrit:
                if shrmag != 0.0:
                    magfs_inv = 1.0 / magfs
                    scale = fscrit * magfs_inv
                    h0 = scale * fs0 + damp_t * vtr0
                    h1 = scale * fs1 + damp_t * vtr1
                    h2 = scale * fs2 + damp_t * vtr2
                    # the spring constant removed without its contact-radius factor, as the
                    # 22 Jul 2025 release does
                    unscale = -1.0 / kt
                    h0 = unscale * h0
                    h1 = unscale * h1
                    h2 = unscale * h2
                    fs0 = scale * fs0
                    fs1 = scale * fs1
                    fs2 = scale * fs2
                else:
                    fs0 = 0.0
                    fs1 = 0.0
                    fs2 = 0.0
            history[i, 0] = h0
            history[i, 1] = h1
            history[i, 2] = h2

        # sum normal and tangential parts; torque = -radi (n x fs)
        f[i, 0] += fntot * nx0 + fs0
        f[i, 1] += fntot * nx1 + fs1
        f[i, 2] += fntot * nx2 + fs2
        torque[i, 0] += radi * (-1.0 * (nx1 * fs2 - nx2 * fs1))
        torque[i, 1] += radi * (-1.0 * (nx2 * fs0 - nx0 * fs2))
        torque[i, 2] += radi * (-1.0 * (nx0 * fs1 - nx1 * fs0))
