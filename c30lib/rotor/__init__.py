"""The blade flap-lag model of thesis chapter 4.

Public API: :func:`thesis_model`, the parameter classes (:class:`RotorModel`, :class:`Blade`,
:class:`Aerofoil`, :class:`Air`, :class:`LagDamper`, :class:`FlightCondition`),
:func:`simulate` and :func:`steady_state`. SI units and radians throughout.
"""

from .params import (Aerofoil, Air, Blade, FlightCondition, LagDamper, RotorModel, naca3316, sea_level_air,
                     thesis_blade, thesis_lag_damper, thesis_model)
from .simulate import SolverError, TimeHistory, simulate
from .steady import NotConvergedError, SteadyState, steady_state

__all__ = ["Aerofoil", "Air", "Blade", "FlightCondition", "LagDamper", "RotorModel", "naca3316", "sea_level_air",
           "thesis_blade", "thesis_lag_damper", "thesis_model", "SolverError", "TimeHistory", "simulate",
           "NotConvergedError", "SteadyState", "steady_state"]
