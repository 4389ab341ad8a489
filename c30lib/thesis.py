"""Reference data the thesis states, in SI units (thesis Table 3.1 and section 2.1).

Each constant names its source. Values the thesis does not state are not here: they are named
parameters of the functions that need them.
"""

from __future__ import annotations

from .units import inch_to_metre, lbf_to_newton

#: Hinge eccentricity e_h, rotor axis to hinge [m] (Table 3.1).
HINGE_OFFSET = 0.224
#: Inner radius R_i of the damper washer (ferodo) [m] (Table 3.1).
WASHER_INNER_RADIUS = 0.057
#: Outer radius R_o of the damper washer (ferodo) [m] (Table 3.1).
WASHER_OUTER_RADIUS = 0.070
#: Force on the spring balance at the blade for calibration [N] (Table 3.1): 11.5 lbf.
CALIBRATION_FORCE = 51.155
#: Mass of a blade [kg] (Table 3.1).
BLADE_MASS = 22.2
#: Rotor radius, rotation axis to blade tip [m] (Table 3.1).
ROTOR_RADIUS = 5.639
#: Blade span, hinge to tip [m] (Table 3.1; equals ROTOR_RADIUS - HINGE_OFFSET).
BLADE_SPAN = 5.415
#: Blade chord [m] (Table 3.1).
BLADE_CHORD = 0.279
#: Distance from the hinge to the blade's centre of mass [m] (Table 3.1).
HINGE_TO_CENTRE_OF_MASS = 2.275
#: Friction contact surfaces in one damper: two discs, a washer on each side (section 3.4).
DAMPER_CONTACT_SURFACES = 4
#: Where the manual ties the spring balance: "about 12 inches from the tip" (section 2.1) [m].
BALANCE_DISTANCE_FROM_TIP = inch_to_metre(12.0)
#: The mean balance reading the manual asks for: "approximately 12 lb" (section 2.1) [N].
MANUAL_BALANCE_READING = lbf_to_newton(12.0)
#: Maximum take-off mass of the C.30 [kg] (section 2.3.2.3, after the MAESAL manual).
MTOM = 854.0
