"""The periodic steady revolution and its harmonics."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import kernel
from .eom import BladeEquations
from .harmonics import first_harmonic_phase, fourier_coefficients
from .params import FlightCondition, RotorModel
from .simulate import FlapLag, integrate

SAMPLES = 144  # per revolution, for the harmonics and the figures
#: RK4 steps per revolution of the shooting map (a multiple of SAMPLES). The blade-element lift
#: jumps where an element's flow crosses its chord normal (inside the reverse-flow region), which
#: caps fixed-step RK4 at about 1e-6 rad per revolution for the C.30; 288 steps reach that cap
#: (harmonics within 1e-6 rad of a tight time integration, a hundred times below the 1e-4 rad
#: asked of them), and the stiffest lag mode (the stuck damper, under 10 ms) needs fewer.
STEPS = 288


class NotConvergedError(RuntimeError):
    """No periodic steady state was found within the allowed revolutions."""


@dataclass(frozen=True)
class SteadyState(FlapLag):
    """The steady periodic revolution.

    Attributes
    ----------
    azimuth : ndarray
        psi over one revolution, [0, 2 pi) from downwind [rad].
    state : ndarray
        Shape (4, SAMPLES): beta, xi [rad], beta_dot, xi_dot [rad/s] at those azimuths.
    flap_harmonics, lag_harmonics : dict
        "a0", "a1", "b1", ... "b3" in the classical convention [rad] (see :mod:`.harmonics`).
    phase : float
        Azimuth of the lag's first-harmonic maximum minus the flap's, in (-pi, pi] [rad].
    converged : bool
        Whether the convergence criterion was met.
    revolutions : int
        Revolutions integrated to reach it (or the limit, if not converged).
    residual : float
        Largest change of beta or xi [rad] over the last revolution, at the same azimuth.
    method : str
        "time integration" or "shooting".
    """

    azimuth: np.ndarray
    state: np.ndarray
    flap_harmonics: dict
    lag_harmonics: dict
    phase: float
    converged: bool
    revolutions: int
    residual: float
    method: str
    jacobian: object = field(default=None, repr=False)  # of the one-revolution map, for warm starts


def summarize(state: np.ndarray) -> tuple[dict, dict, float]:
    """Flap and lag harmonics of one sampled revolution (4, SAMPLES), and the lag-minus-flap phase."""
    fh, lh = fourier_coefficients(state[0]), fourier_coefficients(state[1])
    phase = (first_harmonic_phase(lh) - first_harmonic_phase(fh) + math.pi) % (2 * math.pi) - math.pi
    return fh, lh, phase


def _result(eq: BladeEquations, y_start, converged, revolutions, residual, method, jacobian=None,
            steps: int = STEPS) -> SteadyState:
    """The revolution from ``y_start`` (psi = 0), sampled, with its harmonics."""
    _, samples = kernel.revolution(np.asarray(y_start, dtype=float), eq.params, eq.stations, eq._wx, steps, SAMPLES)
    state = samples.T.copy()
    fh, lh, phase = summarize(state)
    return SteadyState(azimuth=np.linspace(0.0, 2 * math.pi, SAMPLES, endpoint=False), state=state,
                       flap_harmonics=fh, lag_harmonics=lh, phase=phase, converged=converged,
                       revolutions=revolutions, residual=residual, method=method, jacobian=jacobian)


def _check_settings(tolerance, max_revolutions):
    if isinstance(tolerance, bool) or not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"tolerance must be a finite number > 0; got {tolerance!r} rad")
    if isinstance(max_revolutions, bool) or not isinstance(max_revolutions, int) or max_revolutions < 1:
        raise ValueError(f"max_revolutions must be an integer >= 1; got {max_revolutions!r}")


def _one_revolution(eq: BladeEquations, y, rtol: float) -> np.ndarray:
    """The one-revolution map P(y) by solve_ivp (the thesis's kind of integration)."""
    period = 2 * math.pi / eq.omega
    return integrate(eq, y, 0.0, period, points_per_revolution=1, rtol=rtol, atol=rtol * 1e-2).state[:, -1]


def state_scale(omega) -> np.ndarray:
    """Weights that make the convergence criterion: 1 on the angles, 1/Omega on the rates; (n, 4)."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    return np.stack([np.ones_like(omega), np.ones_like(omega), 1 / omega, 1 / omega], axis=1)


def newton(params: np.ndarray, y: np.ndarray, x: np.ndarray, wx: np.ndarray, *, tolerance: float,
           max_iterations: int, steps: int = STEPS, lag_free: bool = True, jacobian=None):
    """Newton's method on the one-revolution map y = P(y) for a batch of n cases at once.

    The Jacobian of P is taken by finite differences on a half-resolution map (unless given) and
    then updated by Broyden's rank-one formula, so that each iteration costs one compiled, parallel
    revolution of the unsolved cases (:func:`c30lib.rotor.kernel.revolutions`). A Newton step of
    more than 0.2 rad in flap or lag is shortened to 0.2 rad.

    Parameters
    ----------
    params : ndarray
        (n, len(kernel.PARAMETERS)).
    y : ndarray
        (n, 4) starting states at psi = 0.
    jacobian : ndarray, optional
        (n, 4, 4) Jacobian of P to start from (a warm start).

    Returns
    -------
    y, residual, converged, jacobian, revolutions
        The states, their residuals (criterion of :func:`steady_state`), whether each met
        ``tolerance``, the Jacobians of P, and the revolutions integrated per case (a float: the
        finite differences run at half resolution).
    """
    y = np.array(y, dtype=float)
    n = y.shape[0]
    scale = state_scale(params[:, 0])
    eye = np.eye(4)
    p = kernel.revolutions(y, params, x, wx, steps)
    revs = 1.0
    if jacobian is None:
        coarse = max(SAMPLES, steps // 2)
        base = kernel.revolutions(y, params, x, wx, coarse)
        jacobian = np.empty((n, 4, 4))
        for j in range(4):
            h = 1e-6 / scale[:, j]
            yj = y.copy()
            yj[:, j] += h
            jacobian[:, :, j] = (kernel.revolutions(yj, params, x, wx, coarse) - base) / h[:, None]
        revs += 5 * coarse / steps
    jac = np.array(jacobian, dtype=float).reshape(n, 4, 4) - eye  # of the residual r(y) = P(y) - y
    if not lag_free:  # a locked lag hinge is no unknown: its rows and columns stay -I, its steps 0
        jac[:, 1, :] = jac[:, :, 1] = jac[:, 3, :] = jac[:, :, 3] = 0.0
        jac[:, 1, 1] = jac[:, 3, 3] = -1.0
    r = p - y
    residual = np.max(np.abs(r) * scale, axis=1)
    done = residual < tolerance
    for _ in range(max_iterations):
        todo = np.flatnonzero(~done)
        if todo.size == 0:
            break
        step = np.linalg.solve(jac[todo], -r[todo][..., None])[..., 0]
        big = np.max(np.abs(step[:, :2]), axis=1)
        step *= np.where(big > 0.2, 0.2 / np.maximum(big, 1e-300), 1.0)[:, None]
        y_new = y[todo] + step
        r_new = kernel.revolutions(y_new, params[todo], x, wx, steps) - y_new
        dr = r_new - r[todo] - np.einsum("nij,nj->ni", jac[todo], step)
        jac[todo] += np.einsum("ni,nj->nij", dr, step) / np.einsum("ni,ni->n", step, step)[:, None, None]
        y[todo], r[todo] = y_new, r_new
        residual[todo] = np.max(np.abs(r_new) * scale[todo], axis=1)
        done = residual < tolerance
        revs += 1
    return y, residual, done, jac + eye, revs


def steady_state(model: RotorModel, flight: FlightCondition, *, tolerance: float = 1e-7,
                 max_revolutions: int = 400, method: str = "shooting", initial_state=(0.0, 0.0, 0.0, 0.0),
                 warm_start: SteadyState | None = None, steps: int = STEPS,
                 raise_if_not_converged: bool = False) -> SteadyState:
    """The periodic steady revolution, its harmonics and the flap-lag phase.

    Convergence criterion (both methods): over one revolution, from psi = 0 to psi = 2 pi, the
    flap and lag angles change by less than ``tolerance`` [rad] and their rates by less than
    ``tolerance * Omega`` [rad/s].

    Parameters
    ----------
    method : {"shooting", "time integration"}
        "time integration": the thesis's method, revolution after revolution from
        ``initial_state`` with ``solve_ivp`` (LSODA) until the criterion holds. "shooting"
        (default): two revolutions from ``initial_state``, then Newton's method (Broyden updates)
        on the one-revolution map, integrated by compiled fixed-step RK4; if Newton does not
        converge in 20 iterations, time integration takes over and the result says so.
    tolerance : float
        See above (> 0).
    max_revolutions : int
        Limit of revolutions integrated (>= 1). If reached, the result has ``converged=False``
        (or NotConvergedError is raised with ``raise_if_not_converged``); a transient is never
        returned as converged.
    warm_start : SteadyState, optional
        A solution at a nearby condition (a slider's previous position): shooting starts from its
        state and its Jacobian, with no revolutions from rest.
    steps : int
        RK4 steps per revolution of the shooting map, a multiple of 144 (default :data:`STEPS`).
    """
    _check_settings(tolerance, max_revolutions)
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < SAMPLES or steps % SAMPLES:
        raise ValueError(f"steps must be a multiple of {SAMPLES}; got {steps!r}")
    if method not in ("shooting", "time integration"):
        raise ValueError(f"method must be 'shooting' or 'time integration'; got {method!r}")
    eq = BladeEquations(model, flight)
    period = 2 * math.pi / eq.omega
    y = np.asarray(initial_state, dtype=float)
    if y.shape != (4,) or not np.all(np.isfinite(y)):
        raise ValueError(f"initial_state must be 4 finite numbers (rad, rad, rad/s, rad/s); got {initial_state!r}")
    scale = state_scale(eq.omega)[0]
    rtol = min(1e-8, tolerance * 1e-2)
    done = 0
    if method == "shooting":
        jac0 = None
        if warm_start is not None:
            y = np.asarray(warm_start.state[:, 0], dtype=float)
            jac0 = None if warm_start.jacobian is None else warm_start.jacobian[None]
        else:
            for _ in range(min(2, max_revolutions)):
                y = kernel.revolution(y, eq.params, eq.stations, eq._wx, steps, 1)[0]
                done += 1
        ys, res, ok, jac, revs = newton(eq.params[None], y[None], eq.stations, eq._wx, tolerance=tolerance,
                                        max_iterations=20, steps=steps, lag_free=model.lag_free, jacobian=jac0)
        done += int(math.ceil(revs)) + 1  # and the revolution that samples the orbit
        if ok[0]:
            return _result(eq, ys[0], True, done, float(res[0]), "shooting", jacobian=jac[0], steps=steps)
        method_used = "time integration (shooting did not converge)"  # from where Newton started
    else:
        method_used = "time integration"
    residual = math.inf
    while done < max_revolutions:
        y_new = _one_revolution(eq, y, rtol)
        done += 1
        residual = float(np.max(np.abs(y_new - y) * scale))
        y = y_new
        if residual < tolerance:
            return _result(eq, y, True, done, residual, method_used)
    if raise_if_not_converged:
        raise NotConvergedError(f"no steady state within {max_revolutions} revolutions: the state still changes by "
                                f"{residual:.3g} rad per revolution (tolerance {tolerance:g} rad)")
    return _result(eq, y, False, done, residual, method_used)
