"""The C.30 friction lag damper: geometry, calibration, compression force, stress, friction laws.

The damper is a stack of two friction discs, each squeezed between two annular washers, so one
axial screw force F_comp acts on four annular contact faces (thesis section 3.4, Fig. 3.1). With a
uniform pressure on each face, the friction torque of the stack is

    M_f = n mu F_comp r_eff,   r_eff = (2/3) (R_o^3 - R_i^3) / (R_o^2 - R_i^2),

with n = 4 faces (derivation B.1), which inverted is eq. 3.9. The contact stress is
S = F_comp / (pi (R_o^2 - R_i^2)) (eq. 3.10). The damper is set on the ground by turning the nut
until a spring balance pulling the blade sideways reads its calibration force (section 2.1): that
fixes the torque M_f, and hence F_comp for the nominal friction coefficient of the disc material.

References
----------
Thesis sections 2.1, 2.2.2.2.2, 3.4, appendix B.1; Table 3.5. O. A. Bauchau et al.,
"Semiactive Coulomb friction lead-lag dampers" (2010) for the tanh-smoothed law.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import thesis
from ._validate import require_positive
from .units import MEGAPASCAL


@dataclass(frozen=True, kw_only=True)
class Damper:
    """Geometry of the friction damper stack (thesis Table 3.1, section 3.4).

    Parameters
    ----------
    inner_radius : float
        Inner radius R_i of a friction washer [m].
    outer_radius : float
        Outer radius R_o of a friction washer [m]; must exceed ``inner_radius``.
    contact_surfaces : int
        Number of friction faces the one axial force acts on (the C.30: 4).
    """

    inner_radius: float
    outer_radius: float
    contact_surfaces: int

    def __post_init__(self) -> None:
        require_positive("inner_radius", self.inner_radius, "m")
        require_positive("outer_radius", self.outer_radius, "m")
        if self.outer_radius <= self.inner_radius:
            raise ValueError(f"outer_radius must exceed inner_radius; got outer_radius = "
                             f"{self.outer_radius} m <= inner_radius = {self.inner_radius} m")
        n = self.contact_surfaces
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"contact_surfaces must be an integer >= 1; got {n!r}")

    @property
    def contact_area(self) -> float:
        """Area of one annular face A_c = pi (R_o^2 - R_i^2) [m^2]."""
        return math.pi * (self.outer_radius**2 - self.inner_radius**2)

    @property
    def effective_radius(self) -> float:
        """Friction radius under uniform pressure, (2/3)(R_o^3 - R_i^3)/(R_o^2 - R_i^2) [m]."""
        ro, ri = self.outer_radius, self.inner_radius
        return 2.0 / 3.0 * (ro**3 - ri**3) / (ro**2 - ri**2)


def thesis_damper() -> Damper:
    """The C.30 damper of thesis Table 3.1: R_i = 57 mm, R_o = 70 mm, four faces."""
    return Damper(inner_radius=thesis.WASHER_INNER_RADIUS, outer_radius=thesis.WASHER_OUTER_RADIUS,
                  contact_surfaces=thesis.DAMPER_CONTACT_SURFACES)


def calibration_torque(balance_force: float, lever_arm: float) -> float:
    """Friction torque about the lag hinge that a spring-balance reading stands for [N m].

    Parameters
    ----------
    balance_force : float
        Mean reading of the spring balance pulling the blade in the plane of rotation [N].
    lever_arm : float
        Distance from the lag hinge to where the balance is tied [m].
    """
    require_positive("balance_force", balance_force, "N")
    require_positive("lever_arm", lever_arm, "m")
    return balance_force * lever_arm


def thesis_calibration_torque() -> float:
    """The torque behind Table 3.5: 51.155 N at the blade span 5.415 m (= 277.0 N m).

    Table 3.5's forces and stresses reproduce only with the balance at the blade tip (arm = span);
    the manual ties it about 12 in from the tip (see :func:`manual_calibration_torque`).
    """
    return calibration_torque(thesis.CALIBRATION_FORCE, thesis.BLADE_SPAN)


def manual_calibration_torque(balance_force: float = thesis.CALIBRATION_FORCE) -> float:
    """The torque with the balance where the manual ties it: 12 in inboard of the tip [N m].

    Parameters
    ----------
    balance_force : float
        The reading [N]; default Table 3.1's 51.155 N (11.5 lbf). The manual's text says
        "approximately 12 lb" (:data:`c30lib.thesis.MANUAL_BALANCE_READING`).
    """
    return calibration_torque(balance_force, thesis.BLADE_SPAN - thesis.BALANCE_DISTANCE_FROM_TIP)


def compression_force(torque: float, friction_coefficient: float, damper: Damper) -> float:
    """Axial force that gives ``torque`` with ``friction_coefficient`` (thesis eq. 3.9) [N].

    F_comp = (3 / (2 n)) (R_o^2 - R_i^2) / (R_o^3 - R_i^3) M_f / mu; with n = 4 this is the
    thesis's (3/8) factor.
    """
    require_positive("torque", torque, "N m")
    require_positive("friction_coefficient", friction_coefficient, "(dimensionless)")
    return torque / (damper.contact_surfaces * friction_coefficient * damper.effective_radius)


def friction_torque(force: float, friction_coefficient: float, damper: Damper) -> float:
    """Sliding friction torque of the stack for an axial force (derivation B.1) [N m]."""
    require_positive("force", force, "N")
    require_positive("friction_coefficient", friction_coefficient, "(dimensionless)")
    return damper.contact_surfaces * friction_coefficient * force * damper.effective_radius


def contact_stress(force: float, damper: Damper) -> float:
    """Pressure on a washer face S = F_comp / A_c (thesis eq. 3.10) [Pa]."""
    require_positive("force", force, "N")
    return force / damper.contact_area


def acceptance_check(friction_coefficient: pd.Series, compressive_strength: pd.Series,
                     torque: float, damper: Damper) -> pd.DataFrame:
    """Thesis Table 3.5: force and stress each material needs, and whether S <= S_m.

    Parameters
    ----------
    friction_coefficient : Series
        Friction coefficient per material [-] (the thesis uses the minimum of each range).
    compressive_strength : Series
        S_m per material [Pa].
    torque : float
        Calibrated friction torque [N m].
    damper : Damper
        Geometry.

    Returns
    -------
    DataFrame
        ``friction_coefficient`` [-], ``compressive_strength`` [Pa], ``force`` [N],
        ``stress`` [Pa], ``margin`` (S_m / S) and ``passes`` (S <= S_m), indexed like the input.
    """
    mu = friction_coefficient.astype(float)
    sm = compressive_strength.reindex(mu.index).astype(float)
    for g in mu.index:
        require_positive(f"friction_coefficient[{g!r}]", mu[g], "(dimensionless)")
        require_positive(f"compressive_strength[{g!r}]", sm[g], "Pa")
    force = mu.map(lambda m: compression_force(torque, m, damper))
    stress = force / damper.contact_area
    return pd.DataFrame({"friction_coefficient": mu, "compressive_strength": sm, "force": force,
                         "stress": stress, "margin": sm / stress, "passes": stress <= sm})


def thesis_acceptance_check(materials: pd.DataFrame, torque: float | None = None) -> pd.DataFrame:
    """Table 3.5 from the materials table: minimum friction coefficients and Table 3.5's S_m."""
    t = thesis_calibration_torque() if torque is None else torque
    return acceptance_check(materials["friction_coefficient_min"],
                            materials["compressive_strength_MPa"] * MEGAPASCAL, t, thesis_damper())


# --- friction laws (thesis section 2.2.2.2.2, Figs. 2.8-2.10) ---------------------------------

def _check_law(normal_force: float, friction_coefficient: float) -> None:
    require_positive("normal_force", normal_force, "N")
    require_positive("friction_coefficient", friction_coefficient, "(dimensionless)")


def coulomb(velocity, normal_force: float, friction_coefficient: float):
    """Coulomb's law F = -mu N sign(v) (thesis eq. 2.2, Fig. 2.8); 0 at v = 0 [N]."""
    _check_law(normal_force, friction_coefficient)
    return -friction_coefficient * normal_force * np.sign(velocity)


def coulomb_tanh(velocity, normal_force: float, friction_coefficient: float, velocity_scale: float):
    """Smoothed Coulomb law F = -mu N tanh(v / v0) (Bauchau et al.; thesis Fig. 2.10) [N].

    The thesis prints eq. 2.3 as ``-mu N (v/|v|) tanh(v/v0)``, which equals -mu N |tanh(v/v0)|
    and would push in one direction whatever the velocity; the law it cites, and plots, is this.

    Parameters
    ----------
    velocity : float or array
        Sliding velocity [m/s] (or angular rate [rad/s] with a torque instead of a force).
    velocity_scale : float
        v0 > 0: below it, sticking is replaced by "creep" [same unit as velocity].
    """
    _check_law(normal_force, friction_coefficient)
    require_positive("velocity_scale", velocity_scale, "(unit of velocity)")
    return -friction_coefficient * normal_force * np.tanh(np.asarray(velocity) / velocity_scale)


def stribeck(velocity, normal_force: float, kinetic_coefficient: float, static_coefficient: float,
             stribeck_velocity: float, viscous_coefficient: float = 0.0):
    """A Stribeck friction law (thesis Fig. 2.9) [N].

    F = -sign(v) [mu_k N + (mu_s - mu_k) N exp(-(v/v_s)^2)] - b v: the break-away force mu_s N at
    rest falls to the Coulomb level mu_k N, then a viscous term b v takes over.

    Parameters
    ----------
    kinetic_coefficient, static_coefficient : float
        mu_k > 0 and mu_s >= mu_k [-].
    stribeck_velocity : float
        v_s > 0, the velocity over which friction falls from static to kinetic [m/s].
    viscous_coefficient : float
        b >= 0 [N s/m].
    """
    _check_law(normal_force, kinetic_coefficient)
    require_positive("static_coefficient", static_coefficient, "(dimensionless)")
    if static_coefficient < kinetic_coefficient:
        raise ValueError(f"static_coefficient must be >= kinetic_coefficient; got "
                         f"{static_coefficient} < {kinetic_coefficient}")
    require_positive("stribeck_velocity", stribeck_velocity, "m/s")
    if viscous_coefficient < 0 or not math.isfinite(viscous_coefficient):
        raise ValueError(f"viscous_coefficient must be finite and >= 0; got {viscous_coefficient} N s/m")
    v = np.asarray(velocity, dtype=float)
    level = kinetic_coefficient * normal_force + (static_coefficient - kinetic_coefficient) * normal_force \
        * np.exp(-(v / stribeck_velocity) ** 2)
    return -np.sign(v) * level - viscous_coefficient * v
