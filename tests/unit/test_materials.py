"""c30lib.materials: the data file and its validation (row and column named)."""

import pandas as pd
import pytest

from c30lib.materials import load_materials, property_table, validate_materials


def _raw():
    return load_materials().reset_index()


def test_data_file_has_22_candidates_in_five_families():
    m = load_materials()
    assert len(m) == 22
    assert m["family"].value_counts().to_dict() == {"Steel": 9, "Aluminium": 7, "Ceramic Composite": 3,
                                                   "Cast Iron": 2, "Titanium": 1}
    assert m.at["852.0", "tensile_strength_MPa"] == 115  # swapped, per Table B.2 (0.106 = 115/1085)


def test_property_table_friction_readings():
    m = load_materials()
    assert property_table(m, "mean").at["SAE 1045", "friction_coefficient"] == pytest.approx(0.35)
    assert property_table(m, "min").at["356.0", "friction_coefficient"] == 0.47
    assert property_table(m, "max").at["356.0", "friction_coefficient"] == 0.61
    with pytest.raises(ValueError, match="friction must be 'mean', 'min' or 'max'"):
        property_table(m, "median")


def test_missing_column():
    with pytest.raises(ValueError, match=r"missing column\(s\) \['cost_usd_per_kg'\]"):
        validate_materials(_raw().drop(columns="cost_usd_per_kg"))


@pytest.mark.parametrize("value, message", [("n/a", "is not numeric"), (None, "value is missing"),
                                            (0, "must be > 0"), (-1.0, "must be > 0"), (float("inf"), "not finite")])
def test_bad_value(value, message):
    t = _raw().astype({"specific_heat_J_kgK": object})
    t.loc[t["grade"] == "AISI 410", "specific_heat_J_kgK"] = value
    with pytest.raises(ValueError, match=rf"row 'AISI 410', column 'specific_heat_J_kgK'.*{message}"):
        validate_materials(t)


def test_friction_range_min_above_max():
    t = _raw()
    t.loc[t["grade"] == "Ti-6Al-4V", "friction_coefficient_min"] = 0.9
    with pytest.raises(ValueError, match=r"row 'Ti-6Al-4V', columns 'friction_coefficient_min'.*min > max"):
        validate_materials(t)


def test_duplicated_grade():
    t = pd.concat([_raw(), _raw().iloc[[0]]])
    with pytest.raises(ValueError, match=r"grade\(s\) \['333.0'\] appear more than once"):
        validate_materials(t)


def test_load_from_a_file(tmp_path):
    f = tmp_path / "m.csv"
    _raw().iloc[:3].to_csv(f, index=False)
    assert list(load_materials(f).index) == ["333.0", "356.0", "514.0"]
