"""Figure builders, tested on their data, and the offline display."""

import numpy as np
import pytest

from c30lib import budget, figures
from c30lib.display import PLOTLY_JS, show
from c30lib.materials import PROPERTIES, family_means, load_materials, thesis_ranking, thesis_weights
from c30lib.published import published


def test_weights_figure():
    fig = figures.weights_figure(thesis_weights())
    assert len(fig.data) == 1 and np.isclose(sum(fig.data[0].values), 1.0)
    assert list(fig.data[0].labels)[4] == "Specific heat"


def test_family_means_figure_is_fig_b1():
    m = load_materials()
    r = thesis_ranking(m)
    means = family_means(r[list(PROPERTIES)], m)
    fig = figures.family_means_figure(means)
    assert [t.name for t in fig.data] == ["Aluminium", "Steel", "Cast Iron", "Titanium", "Ceramic Composite"]
    assert all(len(t.y) == 6 for t in fig.data)
    # Aluminium leads on friction (all 1.0: they hold the maximum mid-point)
    assert fig.data[0].y[1] == pytest.approx(1.0)
    assert ((means > 0) & (means <= 1.03 + 1e-9)).all().all()


def test_ranking_figure_marks_printed_ranks():
    r = thesis_ranking()
    fig = figures.ranking_figure(r, published("table_3_4").set_index("grade")["rank"])
    assert len(fig.data[0].x) == 22 and fig.data[0].text[7] == "thesis #2"  # 852.0, 8th computed


def test_friction_laws_figure():
    fig = figures.friction_laws_figure(0.47)
    assert len(fig.data) == 3
    for t in fig.data:
        assert np.all(np.asarray(t.y) * np.asarray(t.x) <= 1e-12)  # all oppose the motion


def test_gantt_and_budget_figures():
    g = figures.gantt_figure(budget.HOURS, budget.SUBTASKS)
    assert sum(g.data[0].x) == 450
    b = figures.budget_figure(budget.total_table(4.0))
    assert list(b.data[0].x) == ["Labour", "Equipment", "Software", "Material"]


def test_show_outside_and_inside_the_build(monkeypatch):
    fig = figures.weights_figure(thesis_weights())
    monkeypatch.delenv("C30_BOOK_BUILD", raising=False)
    assert show(fig) is fig
    monkeypatch.setenv("C30_BOOK_BUILD", "1")
    html = show(fig)._repr_html_()
    assert html.startswith(f'<script src="{PLOTLY_JS}"></script>')
    assert "cdn.plot.ly" not in html and "https://" not in html.split("</script>")[0]
