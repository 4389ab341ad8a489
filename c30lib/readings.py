"""Evidence for the readings of the source that the book takes (page "Notes on the source").

Each function recomputes the thesis's tables under the alternative readings and counts how many
printed numbers agree, so the book's choice and its evidence come from code run at build time.
"""

from __future__ import annotations

import pandas as pd

from .materials import HIGHER_IS_BETTER, THESIS_REFERENCE, load_materials, property_table, thesis_ranking
from .published import agrees, published
from .selection import scale_properties


def table_3_4_agreement(ranked: pd.DataFrame) -> dict[str, int]:
    """How many of Table 3.4's rows agree with ``ranked``: rank, Delta IoP and Delta C (to 0.1 %)."""
    p = published("table_3_4").set_index("grade")
    r = ranked.reindex(p.index)
    return {"rank": int((r["rank"] == p["rank"]).sum()),
            "delta_iop": int(agrees(r["delta_iop_pct"], p["delta_iop_pct"], 1).sum()),
            "delta_cost": int(agrees(r["delta_cost_pct"], p["delta_cost_pct"], 1).sum()),
            "rows": len(p)}


def reading_table(materials: pd.DataFrame | None = None) -> pd.DataFrame:
    """Agreement with Table 3.4 for each friction reading and conductivity reference."""
    m = load_materials() if materials is None else materials
    kmax = float(m["thermal_conductivity_W_mK"].max())
    rows = []
    for friction in ("min", "mean", "max"):
        for label, as_printed in ((f"{THESIS_REFERENCE['thermal_conductivity']:g} (356.0)", True),
                                  (f"{kmax:g} (column max, eq. 3.3)", False)):
            a = table_3_4_agreement(thesis_ranking(m, as_printed=as_printed, friction=friction))
            rows.append({"friction reading": friction, "conductivity scaled by [W/(m K)]": label,
                         "ΔIoP rows agreeing": a["delta_iop"], "ΔC rows agreeing": a["delta_cost"],
                         "ranks agreeing": a["rank"]})
    return pd.DataFrame(rows)


def table_b2_agreement(materials: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per scaled column of Table B.2: decoded printed values that the thesis reading reproduces."""
    m = load_materials() if materials is None else materials
    scaled = scale_properties(property_table(m, "mean").drop(columns="cost"), HIGHER_IS_BETTER, THESIS_REFERENCE)
    p = published("table_b2_scaled").set_index("grade")
    rows = []
    for c in p.columns:
        printed = p[c].dropna()
        ok = agrees(scaled.loc[printed.index, c], printed, 3)
        rows.append({"property": c, "values decoded": len(printed), "agreeing to 3 decimals": int(ok.sum())})
    return pd.DataFrame(rows)


def cost_for_rank(ranked: pd.DataFrame, grade: str, target_rank: int) -> float:
    """Largest cost per kg at which ``grade`` would reach ``target_rank`` (others unchanged) [US$/kg]."""
    if grade not in ranked.index:
        raise ValueError(f"grade {grade!r} is not in the ranking")
    others = ranked.drop(index=grade)
    if not 1 <= target_rank <= len(ranked):
        raise ValueError(f"target_rank must be in 1..{len(ranked)}; got {target_rank}")
    # To be at target_rank it must beat the material now at that place among the others.
    rival = others.iloc[target_rank - 1]
    row = ranked.loc[grade]
    density = row["cost_per_volume"] / row["cost_per_mass"]
    return float(row["iop"] / (rival["fom"] * density))


def scaling_references(materials: pd.DataFrame | None = None) -> pd.DataFrame:
    """For each property of the ranking: the value it is scaled by in the thesis and whose it is."""
    m = load_materials() if materials is None else materials
    props = property_table(m, "mean")
    rows = []
    for c, higher in HIGHER_IS_BETTER.items():
        col = props[c]
        extreme = col.max() if higher else col.min()
        ref = THESIS_REFERENCE.get(c, extreme)
        holders = ", ".join(col.index[col == ref]) or "(none)"
        rows.append({"property": c, "scaled as": "value / ref (eq. 3.3)" if higher else "ref / value (eq. 3.4)",
                     "column max (or min)": extreme, "ref used by the thesis": ref,
                     "material(s) with that value": holders})
    return pd.DataFrame(rows)
