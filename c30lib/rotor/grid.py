"""Batched periodic steady states over a grid, and the grid behind the site's sliders.

:func:`steady_state_grid` solves every (flight condition, damper friction coefficient) pair of a
grid at once with the same Newton iteration as :func:`~c30lib.rotor.steady.steady_state`
(:func:`~c30lib.rotor.steady.newton`), each iteration one compiled, parallel RK4 revolution for
all unsolved cases. A case where Newton does not converge falls back to
time integration, and its method says so.

:func:`slider_grid` builds the grid the book's sliders use: the thesis's airspeed range (Table
4.2: 10.7-43.4 m/s), each airspeed trimmed in level autorotation at the nominal friction
coefficient, times friction coefficients from 0.1 to 0.7. The friction coefficient is the pads'
*in-flight* value: the damper is calibrated on the ground with the nominal coefficient, so its
sliding torque scales with the ratio (:class:`~c30lib.rotor.params.LagDamper`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .. import thesis
from . import kernel
from .eom import BladeEquations, parameter_vector
from .harmonics import HARMONICS
from .params import FlightCondition, RotorModel
from .steady import SAMPLES, STEPS, newton, steady_state, summarize

HARMONIC_NAMES = ["a0"] + [f"{c}{k}" for k in range(1, HARMONICS + 1) for c in "ab"]


def _check_axis(name: str, values, unit: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float).ravel()
    if arr.size == 0:
        raise ValueError(f"{name} is empty; the grid needs at least one value")
    bad = arr[~np.isfinite(arr)]
    if bad.size:
        raise ValueError(f"{name} has non-finite value(s) {bad.tolist()} {unit}")
    return arr


@dataclass(frozen=True)
class GridResult:
    """Steady states over a grid (flights x friction coefficients).

    Attributes
    ----------
    friction_coefficients : ndarray
        (m,) in-flight friction coefficients [-].
    flights : list of FlightCondition
        (n,).
    state : ndarray
        (n, m, 4, SAMPLES): beta, xi, beta_dot, xi_dot over the revolution, psi from downwind.
    flap_harmonics, lag_harmonics : ndarray
        (n, m, 7) in the order of :data:`HARMONIC_NAMES` [rad], classical convention.
    phase : ndarray
        (n, m) lag-minus-flap first-harmonic phase [rad].
    converged : ndarray of bool
        (n, m).
    method : ndarray of str
        (n, m) "shooting" or the fallback used.
    """

    friction_coefficients: np.ndarray
    flights: list
    state: np.ndarray
    flap_harmonics: np.ndarray
    lag_harmonics: np.ndarray
    phase: np.ndarray
    converged: np.ndarray
    method: np.ndarray

    @property
    def azimuth(self) -> np.ndarray:
        return np.linspace(0.0, 2 * math.pi, SAMPLES, endpoint=False)


def _with_friction(model: RotorModel, mu: float) -> RotorModel:
    if model.damper is None:
        raise ValueError("the model has no damper (damper=None); a friction-coefficient axis needs one")
    return replace(model, damper=replace(model.damper, friction_coefficient=float(mu)))


def steady_state_grid(model: RotorModel, flights, friction_coefficients, *, tolerance: float = 1e-7,
                      max_iterations: int = 20, initial_states=None) -> GridResult:
    """Periodic steady states for every flight x friction coefficient, solved together.

    Parameters
    ----------
    model : RotorModel
        Must have a damper; its friction coefficient is replaced along the grid's second axis.
    flights : sequence of FlightCondition
    friction_coefficients : sequence of float
        In-flight friction coefficients (> 0).
    tolerance : float
        The convergence criterion of :func:`~c30lib.rotor.steady.steady_state`.
    initial_states : ndarray, optional
        (n, m, 4) starting states at psi = 0; default: two revolutions from rest.
    """
    flights = list(flights)
    if not flights:
        raise ValueError("flights is empty; the grid needs at least one flight condition")
    for f in flights:
        if not isinstance(f, FlightCondition):
            raise ValueError(f"flights must hold FlightCondition objects; got {type(f).__name__}")
    mus = _check_axis("friction_coefficients", friction_coefficients, "(dimensionless)")
    if np.any(mus <= 0):
        raise ValueError(f"friction_coefficients must be > 0; got {mus[mus <= 0].tolist()}")
    n, m = len(flights), mus.size
    models = [_with_friction(model, mu) for mu in mus]
    params = np.array([[parameter_vector(models[j], flights[i]) for j in range(m)] for i in range(n)]).reshape(n * m, -1)
    ref = BladeEquations(models[0], flights[0])  # the span stations are the same for every case
    x, wx = ref.stations, ref._wx

    if initial_states is None:
        y = np.zeros((n * m, 4))
        for _ in range(2):
            y = kernel.revolutions(y, params, x, wx, STEPS)
    else:
        y = np.asarray(initial_states, dtype=float).reshape(n * m, 4).copy()
    y, _, done, _, _ = newton(params, y, x, wx, tolerance=tolerance, max_iterations=max_iterations,
                              lag_free=model.lag_free)

    state = np.empty((n * m, 4, SAMPLES))
    methods = np.full(n * m, "shooting", dtype=object)
    converged = done.copy()
    for k in range(n * m):
        i, j = divmod(k, m)
        if done[k]:
            state[k] = kernel.revolution(y[k], params[k], x, wx, STEPS, SAMPLES)[1].T
        else:
            s = steady_state(models[j], flights[i], tolerance=tolerance, method="time integration")
            state[k], converged[k] = s.state, s.converged
            methods[k] = "time integration (shooting did not converge)"
    summaries = [summarize(state[k]) for k in range(n * m)]
    fh = np.array([[f[c] for c in HARMONIC_NAMES] for f, _, _ in summaries])
    lh = np.array([[g[c] for c in HARMONIC_NAMES] for _, g, _ in summaries])
    phase = np.array([ph for _, _, ph in summaries])
    return GridResult(friction_coefficients=mus, flights=flights, state=state.reshape(n, m, 4, SAMPLES),
                      flap_harmonics=fh.reshape(n, m, -1), lag_harmonics=lh.reshape(n, m, -1),
                      phase=phase.reshape(n, m), converged=converged.reshape(n, m), method=methods.reshape(n, m))


#: The slider grid's friction coefficients: 0.1 to 0.7 in steps of 0.05, and the nominal 0.47 of
#: the cast aluminium 356.0 disc (Table 3.5), at which the damper is calibrated.
SLIDER_FRICTION = np.unique(np.round(np.append(np.linspace(0.1, 0.7, 13), 0.47), 10))
#: The thesis's airspeed range (Table 4.2) [m/s].
AIRSPEED_RANGE = (10.7, 43.4)


@dataclass(frozen=True)
class SliderGrid:
    """The precomputed grid of the site's sliders.

    Attributes
    ----------
    airspeeds : ndarray
        (n,) [m/s].
    trims : list of Trim
        Level autorotation at each airspeed (nominal friction coefficient).
    tip_speed_ratios : ndarray
        (n,) mu = U cos(alpha_d) / (Omega R) of each trim (eq. 4.44).
    result : GridResult
        Steady states for each trim's flight (and induced flow) x friction coefficient.
    """

    airspeeds: np.ndarray
    trims: list
    tip_speed_ratios: np.ndarray
    result: GridResult
    pitch: float


def slider_grid(model: RotorModel, pitch: float, *, n_speeds: int = 15, friction_coefficients=SLIDER_FRICTION,
                mass: float = thesis.MTOM) -> SliderGrid:
    """Trim at ``n_speeds`` airspeeds across Table 4.2's range and solve every friction coefficient.

    The induced flow differs between the trims; the grid solves each trim's flight with its own
    model (only the damper changes along the friction axis).
    """
    from .trim import trim_autorotation

    if isinstance(n_speeds, bool) or not isinstance(n_speeds, int) or n_speeds < 1:
        raise ValueError(f"n_speeds must be an integer >= 1; got {n_speeds!r}")
    speeds = np.linspace(*AIRSPEED_RANGE, n_speeds)
    trims, guess = [], None
    for u in speeds[::-1]:
        tr = trim_autorotation(model, float(u), mass=mass, pitch=pitch,
                               guess=guess or (math.radians(-3.0), 22.0, 0.8))
        trims.append(tr)
        guess = (tr.flight.disc_incidence, tr.flight.rotor_speed, tr.model.inflow)
    trims = trims[::-1]
    parts = [steady_state_grid(tr.model, [tr.flight], friction_coefficients) for tr in trims]
    result = GridResult(
        friction_coefficients=parts[0].friction_coefficients, flights=[tr.flight for tr in trims],
        state=np.concatenate([r.state for r in parts]), flap_harmonics=np.concatenate([r.flap_harmonics for r in parts]),
        lag_harmonics=np.concatenate([r.lag_harmonics for r in parts]), phase=np.concatenate([r.phase for r in parts]),
        converged=np.concatenate([r.converged for r in parts]), method=np.concatenate([r.method for r in parts]))
    mus = np.array([t.tip_speed_ratio for t in trims])
    return SliderGrid(airspeeds=speeds, trims=trims, tip_speed_ratios=mus, result=result, pitch=pitch)
