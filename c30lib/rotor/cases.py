"""The thesis's flight cases (Table 4.4) and the book's trimmed counterparts (chapter 4).

Table 4.4 gives eight airspeeds and rotor speeds at an assumed incidence of 30 degrees; it never
gives the blade pitch, the aircraft's attitude or the induced flow. The book

* checks the tip-speed ratios printed against eq. 4.44 (:func:`tip_speed_ratio_check`);
* runs the thesis's cases as stated (incidence 30 deg, the printed rotor speeds, no induced flow,
  level flight, the pitch below), which is the thesis's own set-up;
* trims the rotor in steady level autorotation at each airspeed (:func:`trimmed_cases`).

The blade pitch is the one input the C.30's rotor fixes and the thesis does not state. The book
takes the pitch at which the trimmed rotor carrying the MTOM at the highest airspeed of Table 4.4
(96.6 mph) turns at the 210 rpm the table gives there (:func:`calibrated_pitch`); every other
trimmed rotor speed is then a prediction to compare with Table 4.4.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import thesis
from .._validate import require_non_negative, require_positive
from ..published import published
from ..units import deg_to_rad, rpm_to_rad_s
from .params import FlightCondition, RotorModel
from .trim import Trim, trim_autorotation

#: The incidence the thesis assumes for all its cases (section 4.6) [rad].
THESIS_INCIDENCE = deg_to_rad(30.0)


def tip_speed_ratio(airspeed: float, rotor_speed: float, disc_incidence: float, radius: float) -> float:
    """mu = U cos(alpha) / (Omega R) (thesis eq. 4.44)."""
    require_non_negative("airspeed", airspeed, "m/s")
    require_positive("rotor_speed", rotor_speed, "rad/s")
    require_positive("radius", radius, "m")
    return airspeed * math.cos(disc_incidence) / (rotor_speed * radius)


def table_4_4():
    """Thesis Table 4.4 as printed, with SI columns converted from the printed mph and rpm."""
    t = published("table_4_4")
    t["airspeed"] = t["airspeed_mph"] * 0.44704
    t["rotor_speed"] = t["rotor_speed_rpm"].map(rpm_to_rad_s)
    return t


def tip_speed_ratio_check(radius: float = thesis.ROTOR_RADIUS):
    """Eq. 4.44 at the stated 30 deg beside Table 4.4's printed mu, and the reading that gives it."""
    t = table_4_4()
    t["mu eq. 4.44, cos 30 deg"] = [tip_speed_ratio(u, w, THESIS_INCIDENCE, radius)
                                    for u, w in zip(t["airspeed"], t["rotor_speed"])]
    t["mu with sin 30 deg"] = [u * math.sin(THESIS_INCIDENCE) / (w * radius)
                               for u, w in zip(t["airspeed"], t["rotor_speed"])]
    return t


def thesis_flights(pitch: float) -> list[FlightCondition]:
    """Table 4.4's cases as the thesis states them: 30 deg incidence, printed speeds, level flight."""
    t = table_4_4()
    return [FlightCondition(airspeed=u, rotor_speed=w, disc_incidence=THESIS_INCIDENCE, pitch=pitch)
            for u, w in zip(t["airspeed"], t["rotor_speed"])]


def calibrated_pitch(model: RotorModel, mass: float = thesis.MTOM) -> Trim:
    """Trim at 96.6 mph holding 210 rpm, solving the pitch (see the module docstring)."""
    t = table_4_4().iloc[-1]
    return trim_autorotation(model, float(t["airspeed"]), mass=mass, rotor_speed=float(t["rotor_speed"]),
                             guess=(deg_to_rad(-3.0), deg_to_rad(4.0), 0.8))


@dataclass(frozen=True)
class TrimmedCases:
    pitch: float
    trims: list


def trimmed_cases(model: RotorModel, pitch: float, mass: float = thesis.MTOM) -> TrimmedCases:
    """Level autorotation at each airspeed of Table 4.4 with the pitch held, solving alpha and Omega.

    The cases are solved from the fastest down, each starting from the previous solution.
    """
    t = table_4_4()
    trims = []
    guess = None
    for u in t["airspeed"].to_numpy()[::-1]:
        tr = trim_autorotation(model, float(u), mass=mass, pitch=pitch,
                               guess=guess or (deg_to_rad(-3.0), 22.0, 0.8))
        trims.append(tr)
        guess = (tr.flight.disc_incidence, tr.flight.rotor_speed, tr.model.inflow)
    return TrimmedCases(pitch=pitch, trims=trims[::-1])


def quoted_numbers(steady) -> dict[str, float]:
    """The quantities the thesis's text quotes for its 96.6 mph case, from a steady revolution [deg].

    Flap maximum, minimum and offset (the mean of maximum and minimum, as the thesis reads its
    plot), the azimuths (thesis convention, from the nose) where the flap curve crosses its offset
    (its "inflexion points"), the lag offset and amplitude, and the lag-minus-flap phase.
    """
    psi = steady.azimuth
    b, x = np.degrees(steady.flap), np.degrees(steady.lag)
    off = 0.5 * (b.max() + b.min())
    crossings = []
    for k in range(len(b)):
        j = (k + 1) % len(b)
        if (b[k] - off) * (b[j] - off) < 0:
            frac = (off - b[k]) / (b[j] - b[k])
            crossings.append(math.degrees(psi[k] + frac * (psi[1] - psi[0]) + math.pi) % 360.0)
    return {"flap maximum": float(b.max()), "flap minimum": float(b.min()), "flap offset": float(off),
            "inflexion azimuths (from the nose)": sorted(crossings),
            "lag offset": float(0.5 * (x.max() + x.min())), "lag amplitude": float(0.5 * (x.max() - x.min())),
            "lag - flap phase": float(math.degrees(steady.phase))}


def harmonics_table(named_steady: dict):
    """Fourier table: coning and harmonics 1-3 of flap and lag [deg], classical convention."""
    import pandas as pd

    rows = {}
    for name, s in named_steady.items():
        row = {f"flap {k}": math.degrees(v) for k, v in s.flap_harmonics.items()}
        row.update({f"lag {k}": math.degrees(v) for k, v in s.lag_harmonics.items()})
        row["lag - flap phase"] = math.degrees(s.phase)
        rows[name] = row
    return pd.DataFrame(rows).T


@dataclass(frozen=True)
class CaseHistory:
    """A case of Table 4.4 run from rest as the thesis did, with what its history shows."""

    flight: FlightCondition
    history: object
    settled: bool
    settled_after: int | None
    lag_drift: float  # change of xi over the last revolution [rad]


def settling(history, points_per_revolution: int, tolerance: float = 1e-3) -> tuple[bool, int | None, float]:
    """From a history sampled ``points_per_revolution``: has it settled, after how many revolutions,
    and the lag's change over the last revolution. Settled: from some revolution on, flap and lag
    at psi = 0 change by less than ``tolerance`` rad per revolution (the thesis judged by eye)."""
    ends = history.state[:2, ::points_per_revolution]
    change = np.max(np.abs(np.diff(ends, axis=1)), axis=0)
    ok = change < tolerance
    after = None
    for k in range(len(ok)):
        if ok[k:].all():
            after = k + 1
            break
    return bool(ok[-1]), after, float(ends[1, -1] - ends[1, -2])


def thesis_case_histories(model: RotorModel, pitch: float, revolutions: int = 50,
                          points_per_revolution: int = 36) -> list[CaseHistory]:
    """Table 4.4's cases as stated, 50 revolutions from rest (thesis Figs. C.2-C.17).

    Integrated at rtol = 1e-6: enough for the plots and for the settling check (1e-3 rad).
    """
    from .simulate import simulate

    out = []
    for fl in thesis_flights(pitch):
        h = simulate(model, fl, revolutions, rtol=1e-6, atol=1e-8, points_per_revolution=points_per_revolution)
        settled, after, drift = settling(h, points_per_revolution)
        out.append(CaseHistory(flight=fl, history=h, settled=settled, settled_after=after, lag_drift=drift))
    return out
