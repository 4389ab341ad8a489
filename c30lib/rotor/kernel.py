"""The compiled hot path: the blade equations in blade-frame components, and RK4 revolutions.

One function, :func:`accelerations`, holds the right-hand side that every integration uses (it
is what :meth:`c30lib.rotor.eom.BladeEquations.accelerations` calls, and what the sympy
derivation checks to round-off). The rest integrates whole revolutions with the classical
fourth-order Runge-Kutta method at a fixed step, one case or a batch of cases, compiled with
numba so that a revolution costs milliseconds.

Parameters travel as one float array, laid out by :data:`PARAMETERS`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

#: Layout of the parameter vector.
PARAMETERS = ("omega", "e", "mass", "x_cm", "ix", "iy", "iz", "cos_theta", "sin_theta", "g_x", "g_z", "v_x", "v_z",
              "half_rho_c", "lift_slope", "alpha0", "cd0", "k_drag", "cl_ideal", "has_drag", "damper_torque",
              "damper_rate", "lag_free")
P = {name: i for i, name in enumerate(PARAMETERS)}


@njit(cache=True, fastmath=False)
def accelerations(t, beta, xi, bd, xd, p, x, wx):
    """[beta_ddot, xi_ddot] for state (beta, xi, beta_dot, xi_dot) at time t [rad/s^2].

    All vectors are in blade-frame (4) components; see :mod:`c30lib.rotor.eom` for the equations.
    """
    om = p[0]
    e = p[1]
    mass = p[2]
    xcm = p[3]
    ix = p[4]
    iy = p[5]
    iz = p[6]
    ct = p[7]
    st = p[8]
    phi = om * t - xi
    cb = math.cos(beta)
    sb = math.sin(beta)
    cx = math.cos(xi)
    sx = math.sin(xi)
    cf = math.cos(phi)
    sf = math.sin(phi)
    # unit vectors: x2, y2, shaft z, x1, y1, hub x (frame-4 components)
    x2_0, x2_1, x2_2 = cb, -st * sb, -ct * sb
    y2_1, y2_2 = ct, -st
    z_0, z_1, z_2 = sb, st * cb, ct * cb
    x1_1 = cx * x2_1 + sx * y2_1
    x1_2 = cx * x2_2 + sx * y2_2
    y1_1 = -sx * x2_1 + cx * y2_1
    y1_2 = -sx * x2_2 + cx * y2_2
    xh_1 = cf * x2_1 - sf * y2_1
    xh_2 = cf * x2_2 - sf * y2_2
    # angular velocity and its rate-independent acceleration
    wl = om - xd
    w0 = wl * z_0
    w1 = wl * z_1 - bd * y2_1
    w2 = wl * z_2 - bd * y2_2
    a0_0 = bd * wl * x2_0
    a0_1 = bd * wl * x2_1
    a0_2 = bd * wl * x2_2
    # -(I a0 + w x I w)
    iw0 = ix * w0
    iw1 = iy * w1
    iw2 = iz * w2
    mx = -(ix * a0_0 + w1 * iw2 - w2 * iw1)
    my = -(iy * a0_1 + w2 * iw0 - w0 * iw2)
    mz = -(iz * a0_2 + w0 * iw1 - w1 * iw0)
    # hinge load: m x_cm Omega^2 e (x4 x x1)
    kh = mass * xcm * om * om * e
    my -= kh * x1_2
    mz += kh * x1_1
    # gravity: m x_cm (x4 x g)
    gx = p[9]
    gz = p[10]
    gy4 = gx * xh_1 + gz * z_1
    gz4 = gx * xh_2 + gz * z_2
    my -= mass * xcm * gz4
    mz += mass * xcm * gy4
    # aerodynamics: chordwise and normal air speeds, linear in x
    hrc = p[13]
    if hrc > 0.0:
        vx = p[11]
        vz = p[12]
        u0y = vx * xh_1 + vz * z_1 - om * e * y1_1
        u0z = vx * xh_2 + vz * z_2 - om * e * y1_2
        a = p[14]
        al0 = p[15]
        cd0 = p[16]
        kd = p[17]
        cli = p[18]
        drag = p[19] > 0.0
        sfy = 0.0
        sfz = 0.0
        for i in range(x.size):
            uy = u0y - x[i] * w2
            uz = u0z + x[i] * w1
            speed = math.sqrt(uy * uy + uz * uz)
            if uy == 0.0:
                aoa = math.copysign(0.5 * math.pi, uz) if uz != 0.0 else 0.0
            else:
                aoa = math.atan(uz / -uy)
            cl = a * (aoa - al0)
            q = hrc * speed
            if drag:
                cd = cd0 + kd * (cl - cli) ** 2
                fy = q * (cl * uz + cd * uy)
                fz = q * (cd * uz - cl * uy)
            else:
                fy = q * cl * uz
                fz = -q * cl * uy
            sfy += wx[i] * fy
            sfz += wx[i] * fz
        my -= sfz
        mz += sfy
    # generalized forces on the flap (-y2) and lag (-z) axes
    q_f = -ct * my + st * mz
    q_l = -z_0 * mx - z_1 * my - z_2 * mz
    if p[20] > 0.0:
        q_l -= p[20] * math.tanh(xd / p[21])
    m_ff = iy * ct * ct + iz * st * st
    if p[22] == 0.0:
        return q_f / m_ff, 0.0
    m_fl = iy * ct * z_1 - iz * st * z_2
    m_ll = ix * z_0 * z_0 + iy * z_1 * z_1 + iz * z_2 * z_2
    det = m_ff * m_ll - m_fl * m_fl
    return (m_ll * q_f - m_fl * q_l) / det, (m_ff * q_l - m_fl * q_f) / det


@njit(cache=True)
def _rk4_step(t, y, h, p, x, wx, out):
    b, xi, bd, xd = y[0], y[1], y[2], y[3]
    a1, c1 = accelerations(t, b, xi, bd, xd, p, x, wx)
    h2 = 0.5 * h
    a2, c2 = accelerations(t + h2, b + h2 * bd, xi + h2 * xd, bd + h2 * a1, xd + h2 * c1, p, x, wx)
    a3, c3 = accelerations(t + h2, b + h2 * (bd + h2 * a1), xi + h2 * (xd + h2 * c1), bd + h2 * a2, xd + h2 * c2,
                           p, x, wx)
    a4, c4 = accelerations(t + h, b + h * (bd + h2 * a2), xi + h * (xd + h2 * c2), bd + h * a3, xd + h * c3, p, x, wx)
    out[0] = b + h / 6.0 * (bd + 2.0 * (bd + h2 * a1) + 2.0 * (bd + h2 * a2) + (bd + h * a3))
    out[1] = xi + h / 6.0 * (xd + 2.0 * (xd + h2 * c1) + 2.0 * (xd + h2 * c2) + (xd + h * c3))
    out[2] = bd + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
    out[3] = xd + h / 6.0 * (c1 + 2.0 * c2 + 2.0 * c3 + c4)


@njit(cache=True)
def revolution(y0, p, x, wx, steps, samples):
    """RK4 over one revolution from psi = 0 in ``steps`` steps; returns (end state, samples x 4 states).

    ``samples`` must divide ``steps``: the states at psi = 2 pi k / samples, k = 0..samples-1.
    """
    period = 2.0 * math.pi / p[0]
    h = period / steps
    y = y0.copy()
    nxt = np.empty(4)
    every = steps // samples
    out = np.empty((samples, 4))
    for k in range(steps):
        if k % every == 0:
            out[k // every, :] = y
        _rk4_step(k * h, y, h, p, x, wx, nxt)
        y[:] = nxt
    return y, out


@njit(cache=True, parallel=True)
def revolutions(y0, params, x, wx, steps):
    """End states of one revolution for a batch: y0 (n, 4), params (n, len(PARAMETERS))."""
    n = y0.shape[0]
    out = np.empty((n, 4))
    for i in prange(n):
        period = 2.0 * math.pi / params[i, 0]
        h = period / steps
        y = y0[i].copy()
        nxt = np.empty(4)
        for k in range(steps):
            _rk4_step(k * h, y, h, params[i], x, wx, nxt)
            y[:] = nxt
        out[i] = y
    return out
