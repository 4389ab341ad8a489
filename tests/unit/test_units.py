"""Unit conversions at the edges."""

import math

import pytest

from c30lib import units


def test_conversions():
    assert units.deg_to_rad(180.0) == pytest.approx(math.pi)
    assert units.rad_to_deg(units.deg_to_rad(37.0)) == pytest.approx(37.0)
    assert units.rpm_to_rad_s(60.0) == pytest.approx(2 * math.pi)
    assert units.rad_s_to_rpm(units.rpm_to_rad_s(180.0)) == pytest.approx(180.0)
    assert units.lbf_to_newton(11.5) == pytest.approx(51.155, abs=5e-4)  # Table 3.1's 51.155 N
    assert units.inch_to_metre(12.0) == pytest.approx(0.3048)
