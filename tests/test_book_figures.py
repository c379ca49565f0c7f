"""Every figure function of the book, drawn on small inputs: its series stay apart in grayscale
and its text is readable on a phone.

Grayscale: within each legend, any two entries differ in grey level (ITU-R 601 luma, what a
grayscale print or screen shows) by at least ``MIN_GRAY_STEP`` or in line style, marker,
hatch or line width; series that a figure tells apart by panel or by axis position (small
multiples, box plots) have no legend and need no style. Phone: every visible text of the
figure is at least ``MIN_PHONE_TEXT_PX`` high when the figure is shown at the content width
of a 390 px phone (``PHONE_COLUMN_PX``), the figure being the image the book saves (its
tight bounding box).
"""
from __future__ import annotations

import itertools
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.container import ErrorbarContainer  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from rinslib import Scheme, get_scheme  # noqa: E402
from rinslib.catalogue import OPTIONS  # noqa: E402
from rinslib.report import plotting as P  # noqa: E402

MIN_GRAY_STEP = 0.15

OPTS = [get_scheme(o) for o in OPTIONS]
DESIGNED = [Scheme.from_sequence("A C B D C A D B D B C A B D A C", name=f"designed-{k}")
            for k in (16, 32)]


def gray(color, alpha=None) -> float:
    """Luma (0 black .. 1 white) of a colour drawn on white."""
    r, g, b, a = to_rgba(color)
    a = a if alpha is None else alpha
    y = 0.299 * r + 0.587 * g + 0.114 * b
    return a * y + (1 - a)


def look(handle) -> dict:
    """What a legend entry looks like without colour."""
    if isinstance(handle, ErrorbarContainer):
        handle = handle.lines[0]
    if isinstance(handle, Line2D):
        marker = handle.get_marker()
        dash = getattr(handle, "_unscaled_dash_pattern", (0, None))[1]
        return {"kind": "line", "gray": gray(handle.get_color(), handle.get_alpha()),
                "dash": tuple(dash) if dash else None,
                "marker": None if marker in (None, "", " ", "None", "none") else marker,
                "width": handle.get_linewidth()}
    if isinstance(handle, Patch):
        face = handle.get_facecolor()
        return {"kind": "patch", "gray": gray(face) if face[3] else 1.0,
                "hatch": handle.get_hatch(), "edge": round(gray(handle.get_edgecolor()), 2)}
    face = handle.get_facecolor()          # a collection (fill_between, scatter)
    return {"kind": "area", "gray": gray(face[0]) if len(face) else 1.0, "hatch": handle.get_hatch()}


def apart(a: dict, b: dict) -> bool:
    if a["kind"] != b["kind"] or abs(a["gray"] - b["gray"]) >= MIN_GRAY_STEP:
        return True
    if a["kind"] == "line":
        wide = max(a["width"], b["width"]) >= 1.8 * min(a["width"], b["width"])
        return a["dash"] != b["dash"] or a["marker"] != b["marker"] or wide
    return a.get("hatch") != b.get("hatch") or a.get("edge") != b.get("edge")


def legends(fig):
    out = list(fig.legends)
    out += [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return out


def check(fig) -> None:
    """The two requirements of the module docstring, for one drawn figure."""
    fig.canvas.draw()
    # the book saves the tight bounding box (the inline backend's bbox_inches="tight", 0.1 in
    # padding): that is the image shown at the phone's column width
    width_in = fig.get_tightbbox(fig.canvas.get_renderer()).width + 0.2
    small = []
    for t in fig.findobj(Text):
        if not (t.get_visible() and t.get_text().strip()) or t.axes is not None and not t.axes.get_visible():
            continue
        px = t.get_fontsize() / 72 * P.PHONE_COLUMN_PX / width_in
        if px < P.MIN_PHONE_TEXT_PX - 1e-9:
            small.append(f"{t.get_text()[:30]!r}: {px:.1f} px")
    assert not small, f"text below {P.MIN_PHONE_TEXT_PX} px on a phone: {small[:5]}"
    drawn = {}                      # label -> the artist drawn in a panel (not the legend's copy)
    for ax in fig.axes:
        for h, label in zip(*ax.get_legend_handles_labels()):
            drawn.setdefault(label, h)
    for leg in legends(fig):
        entries = [(t.get_text(), look(drawn.get(t.get_text(), h)))
                   for t, h in zip(leg.get_texts(), leg.legend_handles)]
        for (ta, a), (tb, b) in itertools.combinations(entries, 2):
            assert apart(a, b), f"legend entries {ta!r} and {tb!r} look alike in grayscale: {a} {b}"


def rng():
    return np.random.default_rng(0)


def _runs(scheme, runs=3, n=400):
    t = np.linspace(0, 24 * 3600, n)
    out = np.sin(t[None, :, None] / 500 + np.arange(7)) * (1 + rng().random((runs, 1, 7)))
    return SimpleNamespace(outputs=out * 1e-3, times=t, config=SimpleNamespace(scheme=scheme),
                           indicators=lambda metric=None: np.abs(out).max(axis=1) * 1e-3)


def _figures():
    from rinslib.report import budget as B
    from rinslib.report import design as RD
    from rinslib.report import envelope as RE
    from rinslib.report import experiment as X
    from rinslib.report import navigation_design as ND
    from rinslib.report import residuals as RS
    from rinslib.report import schemes as S
    from rinslib.report import simulation as R
    from rinslib.report import velocity as V

    n = 200
    t = np.linspace(0, 24 * 3600, n)
    wave = lambda k: np.outer(np.sin(t / 3000 + k), np.ones(7)) * (k + 1)  # noqa: E731
    stats = {(s.name, "a"): {"stats": SimpleNamespace(times=t, mean=wave(k), std=0.1 * abs(wave(k)))}
             for k, s in enumerate(OPTS)}
    xval = {s.name: {"times": t, "nonlinear": wave(k), "linear": 1.01 * wave(k)}
            for k, s in enumerate(OPTS)}
    terms = [f"term{k}" for k in range(26)]
    budgets = {s.name: {"share": rng().dirichlet(np.ones(26), 7).T, "terms": terms} for s in OPTS}
    dwells = np.geomspace(10, 600, 8)
    sens = {"dwell": {"values": dwells, "results": {
        s.name: {"cycle_s": dwells * s.positions, "a_max_rms": 1 + rng().random((8, 7))}
        for s in OPTS}}}
    search = {lab: SimpleNamespace(metrics={k: rng().random((20, 4, 3)) for k in ("max", "mean")})
              for lab in "ABC"}
    spans = {s.name: {s.name: {"values": 1000 + 100 * rng().random(s.positions)}} for s in OPTS}
    env_schemes = {s.name: {s.name: s} for s in OPTS}
    camp = {"results": [SimpleNamespace(navigation=SimpleNamespace(times=t, outputs=wave(k)[None] * 1e-4))
                        for k in range(5)],
            "linear": [wave(k) * 1e-4 for k in range(5)]}
    ranks = SimpleNamespace(maxima={"reconstructed": 1e-3 * (1 + rng().random((50, 5, 7)))})
    sweep_schemes = [OPTS[0], OPTS[2], OPTS[4], *DESIGNED]
    cycles = np.linspace(1300.0, 11000.0, 12)
    sweep = {"cycles": cycles, "schuler_period": 5063.0,
             **{s.name: {"periodic": 1 + rng().random(12), "b_lat": 1000 + 100 * rng().random(12)}
                for s in sweep_schemes}}
    results = {s.name: _runs(s) for s in OPTS}
    return {
        "1.1 cumulative angles": lambda: S.cumulative_angle_figure(),
        "1.2 odd symmetry": lambda: S.odd_symmetry_figure("option5"),
        "2.1-2.3 residual grid": lambda: RS.residual_grid_figure("install", "per rad"),
        "2.4 profile effect": lambda: RS.profile_effect_figure([2.0, 10.0]),
        "3.1 velocity": lambda: V.velocity_horizon_figure("all"),
        "4.1 error curves": lambda: R.plot_error_curves(results, ("lat_m", "lon_m", "ve_mps", "vn_mps")),
        "4.2 error curves (std)": lambda: R.plot_error_curves(results, ("yaw_arcsec",), band="std"),
        "4.3 summary": lambda: R.plot_indicator_summary(results),
        "5.1 mean and std": lambda: B.mean_std_figure(OPTS, stats),
        "5.2 budgets": lambda: B.budgets_figure(OPTS, budgets),
        "5.3 cross-validation": lambda: B.cross_validation_figure(OPTS, xval),
        "5.4-5.6 sensitivity": lambda: B.sens_figure(sens, OPTS, "dwell", "dwell (s)", "log"),
        "6.1 spread": lambda: RD.metric_spread_figure(search),
        "7.1 curves": lambda: X.curves_figure(OPTS, camp),
        "7.2 spread": lambda: X.spread_figure(ranks, OPTS),
        "8.1 start phase": lambda: RE.start_figure(spans, env_schemes),
        "9.1 timing": lambda: ND.timing_figure(sweep, sweep_schemes),
    }


FIGURES = _figures()
SLOW = {"1.1 cumulative angles", "2.1-2.3 residual grid", "4.1 error curves", "5.1 mean and std",
        "5.2 budgets", "5.3 cross-validation", "5.4-5.6 sensitivity", "7.1 curves"}  # > 2 s


@pytest.mark.parametrize("name", [pytest.param(k, marks=pytest.mark.slow) if k in SLOW else k
                                  for k in FIGURES])
def test_figure_reads_in_grayscale_and_on_a_phone(name):
    with matplotlib.rc_context():
        P.use_book_style()
        fig = FIGURES[name]()
        try:
            check(fig)
        finally:
            plt.close(fig)


def test_option_styles_differ_pairwise_without_colour():
    looks = {o: look(Line2D([], [], **st)) for o, st in P.OPTION_STYLES.items()}
    others = [look(Line2D([], [], **P.scheme_style(DESIGNED[0], k))) for k in range(3)]
    for a, b in itertools.combinations(list(looks.values()) + others, 2):
        assert a["dash"] != b["dash"] and a["marker"] != b["marker"]


def test_check_catches_lookalike_series_and_small_text():
    """The check itself fails on what it is meant to catch."""
    with matplotlib.rc_context():
        P.use_book_style()
        fig, ax = plt.subplots(figsize=(7, 3))
        ax.plot([0, 1], [0, 1], color="#2ca02c", ls="-", label="green")   # the old Figure 8.1 pair:
        ax.plot([0, 1], [1, 0], color="#d62728", ls="-", label="red")     # apart in colour only
        ax.legend()
        with pytest.raises(AssertionError, match="look alike in grayscale"):
            check(fig)
        ax.get_legend().remove()
        ax.set_xlabel("tiny", fontsize=7)
        with pytest.raises(AssertionError, match="px on a phone"):
            check(fig)
        plt.close(fig)


def test_band_plot_spans_the_oscillation():
    """A fast oscillation becomes its range per bin, with the bin mean as the line."""
    fig, ax = plt.subplots()
    t = np.linspace(0, 100, 10_001)
    y = np.sin(2 * np.pi * t)                       # 100 periods, far faster than 50 bins
    line = P.band_plot(ax, t, np.stack([y, 2 * y]), bins=50)
    band = ax.collections[0].get_paths()[0].vertices[:, 1]
    assert len(line.get_xdata()) == 50
    assert np.allclose(line.get_ydata(), 0.0, atol=0.03)      # the mean of whole periods
    assert band.max() == pytest.approx(2.0, abs=1e-3) and band.min() == pytest.approx(-2.0, abs=1e-3)
    plt.close(fig)


def test_min_text_pt_follows_the_width():
    assert P.min_text_pt(7.0) == P.MIN_TEXT_PT
    for w in (3.0, 6.4, 7.0, 10.0):
        pt = P.min_text_pt(w)
        assert pt / 72 * P.PHONE_COLUMN_PX / w >= P.MIN_PHONE_TEXT_PX
        assert (pt - 0.5) / 72 * P.PHONE_COLUMN_PX / w < P.MIN_PHONE_TEXT_PX
