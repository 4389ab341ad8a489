"""plotly figure builders for the book. Each returns a ``go.Figure``; none shows it.

The only module, with :mod:`c30lib.display`, that imports plotly; the physics modules never do.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import plotly.graph_objects as go

from . import damper as _damper

_LABELS = {
    "density": "Density", "friction_coefficient": "Friction coefficient",
    "compressive_strength": "Compressive strength", "tensile_strength": "Tensile strength",
    "specific_heat": "Specific heat", "thermal_conductivity": "Thermal conductivity",
}
_FAMILY_COLOURS = {"Aluminium": "black", "Steel": "darkorange", "Cast Iron": "royalblue",
                   "Titanium": "crimson", "Ceramic Composite": "seagreen"}


def weights_figure(weights: pd.Series) -> go.Figure:
    """Thesis Fig. 3.2: relative weights of the properties (pie, percent)."""
    fig = go.Figure(go.Pie(labels=[_LABELS.get(k, str(k)) for k in weights.index], values=weights.to_numpy(),
                           texttemplate="%{label}<br>%{percent:.1%}", sort=False, name="MDL weights"))
    fig.update_layout(title="Relative weights of the properties (MDL)", showlegend=False, height=420)
    return fig


def family_means_figure(means: pd.DataFrame) -> go.Figure:
    """Thesis Fig. B.1: average scaled property of each material family (grouped bars)."""
    fig = go.Figure()
    for fam, row in means.iterrows():
        fig.add_bar(name=str(fam), x=[_LABELS.get(c, c) for c in means.columns], y=row.to_numpy(),
                    marker_color=_FAMILY_COLOURS.get(str(fam)))
    fig.update_layout(barmode="group", title="Average scaled properties by family",
                      yaxis_title="scaled property β [-]", height=450)
    return fig


def ranking_figure(ranked: pd.DataFrame, printed_rank: pd.Series) -> go.Figure:
    """FoM of each candidate (log scale) in computed rank order, marking the thesis's rank."""
    labels = [f"{g} ({ranked.at[g, 'family']})" for g in ranked.index]
    text = [f"thesis #{int(printed_rank[g])}" if g in printed_rank.index else "" for g in ranked.index]
    fig = go.Figure(go.Bar(x=ranked["fom"].to_numpy(), y=labels, orientation="h", text=text,
                           marker_color=[_FAMILY_COLOURS.get(f) for f in ranked["family"]], name="FoM"))
    fig.update_layout(title="Figure of merit γ = IoP / (C ρ), computed ranking",
                      xaxis=dict(type="log", title="γ [m³/USD]"), yaxis=dict(autorange="reversed"),
                      height=640, margin=dict(l=230))
    return fig


def friction_laws_figure(friction_coefficient: float = 0.47, normal_force: float = 1.0,
                         velocity_scale: float = 0.05) -> go.Figure:
    """Thesis Figs. 2.8-2.10: Coulomb, Stribeck and tanh-smoothed Coulomb friction, F/N vs v."""
    v = np.linspace(-1.0, 1.0, 801)
    mu = friction_coefficient
    fig = go.Figure()
    fig.add_scatter(x=v, y=_damper.coulomb(v, normal_force, mu) / normal_force,
                    name="Coulomb (Fig. 2.8)", line_shape="hv")
    fig.add_scatter(x=v, y=_damper.stribeck(v, normal_force, mu, 1.5 * mu, 0.1, 0.2) / normal_force,
                    name="Stribeck (Fig. 2.9)")
    fig.add_scatter(x=v, y=_damper.coulomb_tanh(v, normal_force, mu, velocity_scale) / normal_force,
                    name=f"tanh-smoothed Coulomb, v0 = {velocity_scale} m/s (Fig. 2.10)")
    fig.update_layout(title=f"Friction laws, μ_k = {mu}", xaxis_title="sliding velocity v [m/s]",
                      yaxis_title="F_f / N [-]", height=450)
    return fig


def gantt_figure(hours: dict[str, float], subtasks: dict[str, list[str]]) -> go.Figure:
    """Thesis Fig. D.1 as far as the text gives it: stages, their sub-tasks and hours (Table 6.1)."""
    names = list(hours)
    fig = go.Figure(go.Bar(x=[hours[n] for n in names], y=[f"{i + 1}. {n}" for i, n in enumerate(names)],
                           orientation="h", name="hours",
                           hovertext=["<br>".join(subtasks.get(n, [])) for n in names]))
    fig.update_layout(title="Project stages and time spent (Table 6.1; sub-tasks of Fig. D.1 on hover)",
                      xaxis_title="time [h]", yaxis=dict(autorange="reversed"), height=420, margin=dict(l=260))
    return fig


def budget_figure(totals: pd.Series) -> go.Figure:
    """Table 6.6 as a bar chart (log scale: the categories span three decades)."""
    parts = totals.drop("Total")
    fig = go.Figure(go.Bar(x=parts.index.tolist(), y=parts.to_numpy(), name="cost",
                           text=[f"{v:,.2f} €" for v in parts.to_numpy()]))
    fig.update_layout(title="Budget by category", yaxis=dict(type="log", title="cost [EUR]"), height=400)
    return fig
