"""Rotor loads over the steady revolution: thrust, in-plane force, shaft torque, damper work."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .eom import BladeEquations
from .params import FlightCondition, RotorModel
from .steady import SteadyState


@dataclass(frozen=True)
class RotorLoads:
    """Mean loads of the whole rotor (all blades) over a steady revolution, hub axes.

    Attributes
    ----------
    thrust : float
        Aerodynamic force along the shaft, up [N].
    h_force : float
        Aerodynamic force in the disc plane, aft (downwind) [N].
    side_force : float
        Aerodynamic force in the disc plane towards the advancing side [N].
    shaft_torque : float
        Torque the shaft must supply to hold the rotor speed [N m]: 0 in autorotation, > 0 if the
        rotor would slow down, < 0 if the air would speed it up.
    vertical_force : float
        Rotor force along the vertical for the flight's attitude [N].
    damper_torque : ndarray
        Damper moment on one blade about the lag hinge over the revolution, opposing lag [N m].
    damper_energy : float
        Energy one damper takes out of the blade's motion per revolution [J] (>= 0).
    """

    thrust: float
    h_force: float
    side_force: float
    shaft_torque: float
    vertical_force: float
    damper_torque: np.ndarray
    damper_energy: float


def rotor_loads(model: RotorModel, flight: FlightCondition, steady: SteadyState) -> RotorLoads:
    """Loads of the steady revolution ``steady`` (from :func:`~c30lib.rotor.steady.steady_state`)."""
    eq = BladeEquations(model, flight)
    omega = flight.rotor_speed
    period = 2 * math.pi / omega
    forces, torques = [], []
    b = model.blade
    for psi, y in zip(steady.azimuth, steady.state.T):
        t = psi / omega
        ax = eq.axes(t, y)
        _, _, _, f_y, f_z = eq.element_loads(t, y, ax)
        w = eq.weights
        force = (w @ f_y) * ax["y4"] + (w @ f_z) * ax["z4"]
        # torque about the shaft of the aerodynamic forces and of the blade's weight
        arm_y = eq.e * ax["x1"][1] + eq.stations * ax["x4"][1]
        arm_x = eq.e * ax["x1"][0] + eq.stations * ax["x4"][0]
        fx = f_y * ax["y4"][0] + f_z * ax["z4"][0]
        fy = f_y * ax["y4"][1] + f_z * ax["z4"][1]
        q_aero = w @ (arm_x * fy - arm_y * fx)
        r_cm = eq.e * ax["x1"] + b.centre_of_mass * ax["x4"]
        q_grav = b.mass * (r_cm[0] * eq.g_hub[1] - r_cm[1] * eq.g_hub[0])
        forces.append(force)
        torques.append(q_aero + q_grav)
    forces = np.array(forces).mean(axis=0) * model.blade_count
    torque = -float(np.mean(torques)) * model.blade_count
    tau = flight.shaft_tilt
    vertical = float(forces[2] * math.cos(tau) - forces[0] * math.sin(tau))
    d = model.damper
    rate = steady.state[3]
    damper = d.torque(rate) if d is not None else np.zeros_like(rate)
    energy = float(d.energy_per_revolution(rate, period)) if d is not None else 0.0
    return RotorLoads(thrust=float(forces[2]), h_force=float(forces[0]), side_force=float(forces[1]),
                      shaft_torque=torque, vertical_force=vertical, damper_torque=damper, damper_energy=energy)
