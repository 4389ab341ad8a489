"""Parameters of the blade flap-lag model, as frozen dataclasses in SI units and radians.

Presets name their source: the blade of thesis Table 3.1 with the inertia of eqs. 4.16-4.18, the
NACA 3316 polar of Table 4.3, the sea-level air of Table 4.2 and the damper of
:mod:`c30lib.damper`. Inputs the thesis never states are named parameters of
:class:`RotorModel` or :class:`FlightCondition` whose docstrings say which value the book takes
and why. A term of the equations of motion is switched off through the parameters:
``gravity=0.0``, ``damper=None``, zero drag coefficients on the aerofoil, ``hinge_offset=0.0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import thesis
from .._validate import require_finite, require_non_negative, require_positive
from ..damper import Damper, compression_force, thesis_calibration_torque, thesis_damper
from ..units import deg_to_rad

#: Standard gravity [m/s^2] (thesis section 4.3.3).
STANDARD_GRAVITY = 9.80665


@dataclass(frozen=True, kw_only=True)
class Blade:
    """A rigid blade on a flap-and-lag hinge (thesis Table 3.1, eqs. 4.16-4.19).

    Parameters
    ----------
    mass : float
        Blade mass m [kg].
    radius : float
        Rotor radius R, shaft axis to tip [m].
    hinge_offset : float
        Distance e from the shaft axis to the (coincident) lag and flap hinges [m]; 0 <= e < R.
        The blade's aerodynamic span runs from the hinge to the tip, R - e.
    chord : float
        Blade chord c [m].
    centre_of_mass : float
        Distance from the hinge to the blade's centre of mass along its axis [m].
    inertia_x, inertia_y, inertia_z : float
        Principal moments of inertia about the hinge [kg m^2]: about the span axis (feathering),
        the chordwise axis (flapping) and the chord-normal axis (lagging).
    """

    mass: float
    radius: float
    hinge_offset: float
    chord: float
    centre_of_mass: float
    inertia_x: float
    inertia_y: float
    inertia_z: float

    def __post_init__(self) -> None:
        require_positive("mass", self.mass, "kg")
        require_positive("radius", self.radius, "m")
        require_non_negative("hinge_offset", self.hinge_offset, "m")
        if self.hinge_offset >= self.radius:
            raise ValueError(f"hinge_offset must be < radius; got {self.hinge_offset} m >= {self.radius} m")
        require_positive("chord", self.chord, "m")
        require_positive("centre_of_mass", self.centre_of_mass, "m")
        if self.centre_of_mass >= self.span:
            raise ValueError(f"centre_of_mass must lie on the blade, < span {self.span} m; got {self.centre_of_mass} m")
        require_non_negative("inertia_x", self.inertia_x, "kg m^2")
        require_positive("inertia_y", self.inertia_y, "kg m^2")
        require_positive("inertia_z", self.inertia_z, "kg m^2")
        if self.inertia_z > self.inertia_x + self.inertia_y + 1e-12 or self.inertia_y > self.inertia_x + self.inertia_z + 1e-12:
            raise ValueError("inertia_x, inertia_y, inertia_z must satisfy the triangle inequality of a rigid body; "
                             f"got {self.inertia_x}, {self.inertia_y}, {self.inertia_z} kg m^2")
        if self.mass * self.centre_of_mass**2 > self.inertia_y * (1 + 1e-12):
            raise ValueError(f"inertia_y = {self.inertia_y} kg m^2 is below m x_cm^2 = "
                             f"{self.mass * self.centre_of_mass**2} kg m^2: no mass distribution has it")

    @property
    def span(self) -> float:
        """Aerodynamic span from the hinge to the tip, R - e [m]."""
        return self.radius - self.hinge_offset

    @property
    def first_moment(self) -> float:
        """Mass moment about the hinge, S = m x_cm [kg m]."""
        return self.mass * self.centre_of_mass


def thesis_blade() -> Blade:
    """The C.30 blade: Table 3.1, with the flat-plate inertia of eqs. 4.16-4.18 about the hinge.

    I_x = m c^2 / 12, I_y = m b^2 / 3 (217 kg m^2) and I_z = I_x + I_y, b = R - e = 5.415 m.
    Table 3.1 puts the centre of mass 2.275 m from the hinge, not at the b/2 = 2.71 m a uniform
    blade would have; the book keeps both printed values (see chapter 4).
    """
    m, c, b = thesis.BLADE_MASS, thesis.BLADE_CHORD, thesis.BLADE_SPAN
    ix, iy = m * c**2 / 12.0, m * b**2 / 3.0
    return Blade(mass=m, radius=thesis.ROTOR_RADIUS, hinge_offset=thesis.HINGE_OFFSET, chord=c,
                 centre_of_mass=thesis.HINGE_TO_CENTRE_OF_MASS, inertia_x=ix, inertia_y=iy, inertia_z=ix + iy)


@dataclass(frozen=True, kw_only=True)
class Aerofoil:
    """Thin-aerofoil lift and parabolic drag polar (thesis eqs. 4.33-4.34, Table 4.3).

    Cl = a (alpha - alpha_0), Cd = Cd0 + k (Cl - Cl_ideal)^2.

    Parameters
    ----------
    lift_slope : float
        a [1/rad].
    zero_lift_angle : float
        alpha_0 [rad].
    drag_minimum : float
        Cd0 [-], >= 0.
    drag_factor : float
        k [-], >= 0.
    ideal_lift : float
        Cl at minimum drag [-].
    """

    lift_slope: float
    zero_lift_angle: float
    drag_minimum: float
    drag_factor: float
    ideal_lift: float

    def __post_init__(self) -> None:
        require_positive("lift_slope", self.lift_slope, "1/rad")
        require_finite("zero_lift_angle", self.zero_lift_angle, "rad")
        if abs(self.zero_lift_angle) > 0.5:
            raise ValueError(f"zero_lift_angle must be a small angle in radians (|a| <= 0.5); got {self.zero_lift_angle} rad")
        require_non_negative("drag_minimum", self.drag_minimum, "(dimensionless)")
        require_non_negative("drag_factor", self.drag_factor, "(dimensionless)")
        require_finite("ideal_lift", self.ideal_lift, "(dimensionless)")

    @property
    def has_drag(self) -> bool:
        """False when both drag coefficients are zero (profile drag switched off)."""
        return self.drag_minimum > 0.0 or self.drag_factor > 0.0


def naca3316() -> Aerofoil:
    """NACA 3316, the thesis's stand-in for the Goettingen 606 (Table 4.3).

    Table 4.3 prints the lift slope as "1.8 pi deg^-1"; 5.65 per degree is impossible (thin-aerofoil
    theory gives 2 pi per radian). The unit must be per radian: a = 1.8 pi rad^-1.
    """
    return Aerofoil(lift_slope=1.8 * math.pi, zero_lift_angle=deg_to_rad(-2.7), drag_minimum=0.007,
                    drag_factor=0.00678, ideal_lift=0.385)


@dataclass(frozen=True, kw_only=True)
class Air:
    """Air at the flight condition (thesis Table 4.2: ISA sea level).

    Parameters
    ----------
    density : float
        rho [kg/m^3], >= 0; 0 switches the aerodynamics off (in vacuo).
    """

    density: float

    def __post_init__(self) -> None:
        require_non_negative("density", self.density, "kg/m^3")  # 0: in vacuo, no aerodynamic term


def sea_level_air() -> Air:
    """ISA sea-level density, 1.225 kg/m^3 (Table 4.2)."""
    return Air(density=1.225)


@dataclass(frozen=True, kw_only=True)
class LagDamper:
    """The friction damper as the rotor sees it: a Coulomb torque about the lag hinge.

    The damper is calibrated on the ground to ``calibration_torque`` with discs of nominal
    friction coefficient ``nominal_friction``, which fixes the axial force; in flight the pads'
    coefficient is ``friction_coefficient``, so the sliding torque is
    ``calibration_torque * friction_coefficient / nominal_friction``. The law is Coulomb's
    smoothed by tanh (thesis eq. 4.29): M = -M_s tanh(xi_dot / lag_rate_scale).

    Parameters
    ----------
    geometry : Damper
        Washer geometry (:func:`c30lib.damper.thesis_damper`).
    calibration_torque : float
        Torque set on the ground [N m].
    nominal_friction : float
        Friction coefficient of the disc material at calibration [-].
    friction_coefficient : float
        Friction coefficient in flight [-].
    lag_rate_scale : float
        xi_dot_0 of eq. 4.29 [rad/s]: the lag rate below which sticking is replaced by creep.
    """

    geometry: Damper
    calibration_torque: float
    nominal_friction: float
    friction_coefficient: float
    lag_rate_scale: float

    def __post_init__(self) -> None:
        require_positive("calibration_torque", self.calibration_torque, "N m")
        require_positive("nominal_friction", self.nominal_friction, "(dimensionless)")
        require_positive("friction_coefficient", self.friction_coefficient, "(dimensionless)")
        require_positive("lag_rate_scale", self.lag_rate_scale, "rad/s")

    @property
    def compression_force(self) -> float:
        """Axial force set at calibration (eq. 3.9) [N]."""
        return compression_force(self.calibration_torque, self.nominal_friction, self.geometry)

    @property
    def sliding_torque(self) -> float:
        """Torque while sliding in flight [N m]."""
        return self.calibration_torque * self.friction_coefficient / self.nominal_friction

    def torque(self, lag_rate):
        """Moment on the blade about the lag axis, -M_s tanh(xi_dot / xi_dot_0) [N m] (eq. 4.29)."""
        return -self.sliding_torque * np.tanh(np.asarray(lag_rate) / self.lag_rate_scale)

    def energy_per_revolution(self, lag_rate, period):
        """Energy taken out of the lag motion over one revolution [J], from lag rates sampled
        uniformly in time along the last axis; ``period`` [s] broadcasts against the others."""
        rate = np.asarray(lag_rate, dtype=float)
        return -np.mean(self.torque(rate) * rate, axis=-1) * period


def thesis_lag_damper(friction_coefficient: float | None = None, lag_rate_scale: float = 0.01) -> LagDamper:
    """The damper of Table 3.5 with 356.0 discs (nominal mu = 0.47, torque 277.0 N m).

    Parameters
    ----------
    friction_coefficient : float, optional
        In-flight coefficient; default: the nominal 0.47.
    lag_rate_scale : float
        xi_dot_0 [rad/s]. The thesis says only "very low"; 0.01 rad/s is 1/2000 of the rotor
        speed and about 1/20 of the lag rates the damper sees, so the torque is within 0.3 % of
        Coulomb's while sliding (see chapter 4 for the sensitivity).
    """
    mu = 0.47 if friction_coefficient is None else friction_coefficient
    return LagDamper(geometry=thesis_damper(), calibration_torque=thesis_calibration_torque(), nominal_friction=0.47,
                     friction_coefficient=mu, lag_rate_scale=lag_rate_scale)


@dataclass(frozen=True, kw_only=True)
class FlightCondition:
    """Steady flight condition of the rotor (SI units, radians).

    Parameters
    ----------
    airspeed : float
        True airspeed U [m/s], >= 0.
    rotor_speed : float
        Omega [rad/s], > 0 (constant: thesis Table 4.1).
    disc_incidence : float
        Angle between the relative wind and the rotor disc [rad], positive when the air comes up
        through the disc (autorotation). Thesis section 4.6: 30 degrees.
    pitch : float
        Blade pitch, chord to hub plane [rad] (the C.30 has no cyclic or collective control).
    flight_path_angle : float
        Climb angle of the flight path [rad], negative descending. It sets the direction of gravity
        with respect to the shaft: the shaft leans aft of the vertical by
        ``disc_incidence + flight_path_angle``. Default 0, level flight (the thesis states none).
    """

    airspeed: float
    rotor_speed: float
    disc_incidence: float
    pitch: float
    flight_path_angle: float = 0.0

    def __post_init__(self) -> None:
        require_non_negative("airspeed", self.airspeed, "m/s")
        require_positive("rotor_speed", self.rotor_speed, "rad/s")
        require_finite("disc_incidence", self.disc_incidence, "rad")
        if abs(self.disc_incidence) > math.pi / 2 + 1e-12:
            raise ValueError(f"disc_incidence must be within [-pi/2, pi/2] rad; got {self.disc_incidence} rad")
        require_finite("pitch", self.pitch, "rad")
        if abs(self.pitch) > 0.5:
            raise ValueError(f"pitch must be a small angle in radians (|pitch| <= 0.5); got {self.pitch} rad "
                             "(degrees? convert with c30lib.units.deg_to_rad)")
        require_finite("flight_path_angle", self.flight_path_angle, "rad")

    @property
    def shaft_tilt(self) -> float:
        """Aft tilt of the shaft from the vertical [rad]."""
        return self.disc_incidence + self.flight_path_angle


@dataclass(frozen=True, kw_only=True)
class RotorModel:
    """The blade flap-lag model: blade, aerofoil, air, damper and the settings of each term.

    Parameters
    ----------
    blade : Blade
    aerofoil : Aerofoil
    air : Air
    damper : LagDamper or None
        None switches the damper off.
    gravity : float
        Acceleration of gravity [m/s^2]; 0 switches gravity off.
    stations : int
        Span stations of the blade-element trapezoid (eq. 4.42), >= 2; the thesis uses 100.
    blade_count : int
        Number of blades (the C.30: 3); enters the rotor's loads, not the blade's motion.
    inflow : float
        Uniform induced velocity through the disc, downward [m/s]. The thesis ignores the induced
        flow (section 4.6.3); :func:`thesis_model` keeps 0; the trimmed configuration of chapter 4
        sets it from momentum theory.
    lag_free : bool
        False locks the lag hinge (xi = 0), leaving the flap equation alone, as in the thesis's
        eq. 4.25 and in classical flapping theory.
    """

    blade: Blade
    aerofoil: Aerofoil
    air: Air
    damper: LagDamper | None
    gravity: float
    blade_count: int
    stations: int = 100
    inflow: float = 0.0
    lag_free: bool = True

    def __post_init__(self) -> None:
        require_non_negative("gravity", self.gravity, "m/s^2")
        n = self.stations
        if isinstance(n, bool) or not isinstance(n, int) or n < 2:
            raise ValueError(f"stations must be an integer >= 2; got {n!r}")
        require_finite("inflow", self.inflow, "m/s")
        nb = self.blade_count
        if isinstance(nb, bool) or not isinstance(nb, int) or nb < 1:
            raise ValueError(f"blade_count must be an integer >= 1; got {nb!r}")
        if not isinstance(self.lag_free, bool):
            raise ValueError(f"lag_free must be True or False; got {self.lag_free!r}")
        if self.damper is not None and not isinstance(self.damper, LagDamper):
            raise ValueError(f"damper must be a LagDamper or None; got {type(self.damper).__name__}")

    @property
    def lock_number(self) -> float:
        """Lock number gamma = rho a c R^4 / I_y [-]."""
        b = self.blade
        return self.air.density * self.aerofoil.lift_slope * b.chord * b.radius**4 / b.inertia_y


def thesis_model() -> RotorModel:
    """The model with the thesis's data: Table 3.1 blade, NACA 3316, sea level, 356.0 damper."""
    return RotorModel(blade=thesis_blade(), aerofoil=naca3316(), air=sea_level_air(), damper=thesis_lag_damper(),
                      gravity=STANDARD_GRAVITY, blade_count=3, stations=100, inflow=0.0)
