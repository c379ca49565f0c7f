"""A self-contained HTML report of one rotation scheme, built from :func:`rinslib.evaluate`.

:func:`scheme_report_html` turns an :class:`rinslib.evaluate.Evaluation` into one offline
page (``python -m rinslib report``): the sequence table and the gimbal path (chapter 1),
the properties, the residual curves (Section 4) and the velocity curves (Section 5), the
linear-model indicators of cases a and b and the error budget (Section 6), and the same
indicators for the catalogue's Options 1-5 beside them. Figures are embedded as base64 PNG
and the style is inline: the page makes no request of any kind. The page names what is
assumed (sensor errors, turntable timing, site) and the provenance of every catalogue
scheme (Options 2-5 are reconstructions).
"""
from __future__ import annotations

import base64
import html
import io

import pandas as pd

from ..sensors import PRESETS, SensorErrors
from ..studies.budget import scheme_budget
from ..studies.catalogue import option_evaluations
from ..units import INDICATOR_NAMES
from .budget import budget_frame, budgets_figure
from .plotting import book_table, scheme_label, use_book_style
from .residuals import residual_grid_figure
from .schemes import cumulative_angle_figure, sequence_table
from .velocity import velocity_horizon_figure

__all__ = ["figure_img", "sensor_errors_source", "scheme_report_html"]

CITATION = ("Chen et al., dual-axis rotation modulation schemes for rotational INS, "
            "Sensors 2026, 26(6), 1796")
"""The paper the report's sections refer to (shown as text only)."""

_UNITS = {"drift": "ε/ω", "scale": "unit scale factor", "install": "rad per rad"}

_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#222;
margin:0;background:#fafafa;line-height:1.45}
main{max-width:960px;margin:0 auto;padding:1.2em 1.5em 3em;background:#fff;
overflow-wrap:anywhere}
h1{font-size:1.6em;margin-top:.3em}h2{font-size:1.25em;margin-top:1.8em;
border-bottom:1px solid #ddd;padding-bottom:.2em}h3{font-size:1.05em}
figure{margin:1em 0}figure img{max-width:100%;height:auto;display:block}
figcaption{font-size:.9em;color:#444}
.rl-scroll{max-width:100%;overflow-x:auto}
.note{background:#f3f6fa;border-left:4px solid #5b8bd0;padding:.6em 1em}
code{font-size:.9em;overflow-wrap:anywhere}
footer{margin-top:3em;font-size:.85em;color:#555;border-top:1px solid #ddd;padding-top:.6em}
"""


def figure_img(fig, alt: str, caption: str | None = None) -> str:
    """A figure as an embedded base64 PNG ``<figure>`` with ``alt`` text and caption (figure closed)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    cap = f"<figcaption>{html.escape(caption)}</figcaption>" if caption else ""
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(alt)}">'
            f"{cap}</figure>")


def _table(df, **kw) -> str:
    return f'<div class="rl-scroll">{book_table(df, **kw).data}</div>'


def _properties_frame(props: dict) -> pd.DataFrame:
    cyc = props.get("cyclic_compensation_period") or {}
    rows = [
        ("positions", props["positions"]),
        ("reading", props["reading"]),
        ("max |listed cumulative angle| z (deg)", props["max_cumulative_deg"]["z"]),
        ("max |listed cumulative angle| y (deg)", props["max_cumulative_deg"]["y"]),
        ("max |gimbal angle| alpha, outer (deg)", props["max_gimbal_deg"]["alpha"]),
        ("max |gimbal angle| beta, inner (deg)", props["max_gimbal_deg"]["beta"]),
        ("closed (returns to its start orientation)", "yes" if props["closed"] else "no"),
        ("compensation period (positions)", props["compensation_period"]),
        ("cyclic compensation period (positions, at cut)",
         f"{cyc.get('period')} (cut {cyc.get('cut')})" if cyc else "—"),
        ("dwell balance period (positions)", props["dwell_balance_period"]),
        ("odd symmetries (count)", props["odd_symmetry"]),
        ("status", props["status"]),
    ]
    df = pd.DataFrame(rows, columns=["property", "value"]).set_index("property")
    df["value"] = ["—" if v is None else str(v) for v in df["value"]]
    return df


def _residual_frame(res: dict) -> pd.DataFrame:
    rows = {f"{err} {stat}": rec[stat] for err, rec in res.items() for stat in ("max", "mean")}
    return pd.DataFrame(rows).T


def _velocity_frame(vel: dict) -> pd.DataFrame:
    rows = {f"{src} {stat}": rec[stat] for src, rec in vel.items()
            for stat in ("max", "mean", "final")}
    return pd.DataFrame(rows).T


def _linear_frame(evaluation) -> pd.DataFrame:
    rows = {}
    for case, rec in evaluation.linear.items():
        for stat in ("max_rms", "max_abs_mean", "max_lower_bound", "final", "rms"):
            rows[(case, stat)] = rec[stat]
    df = pd.DataFrame(rows).T[list(INDICATOR_NAMES)]
    df.index.names = ["case", "statistic"]
    return df


def _options_frame(evaluation, options) -> pd.DataFrame:
    rows = {}
    for ev in [evaluation] + [o for o in options if o is not evaluation]:
        for case in ("a", "b"):
            rows[(scheme_label(ev.scheme), case)] = ev.linear[case]["max_rms"]
    df = pd.DataFrame(rows).T[list(INDICATOR_NAMES)]
    df.index.names = ["scheme", "case"]
    return df


PRESET_TEXTS = {
    "default": "assumed inertial-grade values (the paper's 50 µg accelerometer bias; the "
               "other values are not given by the paper)",
    "calibrated": "assumed values of a calibrated IMU (misalignments 1.5 arcsec, scale "
                  "factors 2 ppm; biases and noise as the default preset)",
    "perfect": "every error zero",
}
"""What the assumptions box says of a sensor-error preset (another preset: "assumed values")."""


def sensor_errors_source(errors) -> str:
    """Where the report's sensor errors come from, as HTML: the first preset of
    :data:`rinslib.sensors.PRESETS` equal to ``errors`` (:data:`PRESET_TEXTS`), else the user."""
    given = errors.to_dict()
    for name in PRESETS:
        if SensorErrors.from_preset(name).to_dict() == given:
            what = PRESET_TEXTS.get(name, "assumed values (the conventions chapter)")
            return f"the <code>{html.escape(name)}</code> preset: {what}"
    return "given by the user (<code>--imu</code>)"


def _assumptions(evaluation, options) -> str:
    st = evaluation.settings
    site = st["site"]
    errs = evaluation.errors.to_dict()
    which = sensor_errors_source(evaluation.errors)
    err_text = ", ".join(f"{k} = {v}" for k, v in errs.items())
    prov = "".join(f"<li>{html.escape(scheme_label(o.scheme))}</li>" for o in options)
    return f"""
<div class="note"><p><strong>Assumed items.</strong> These inputs are assumptions, not
results:</p>
<ul>
<li><strong>Sensor errors</strong>: {which}: {html.escape(err_text)}.</li>
<li><strong>Turntable timing</strong> (assumed unless given): rate {st['rate_dps']:g} deg/s,
angular acceleration {st['accel_dps2']:g} deg/s², dwell {st['dwell_s']:g} s per position;
the Section 4 and 5 curves use a dwell of {st['section4_dwell_s']:g} s (rotation phases only
when 0, the paper's idealisation).</li>
<li><strong>Site</strong> (assumed): latitude {site['lat_deg']:g}°, longitude
{site['lon_deg']:g}°, height {site['height_m']:g} m, static; Earth WGS-84.</li>
<li><strong>Duration</strong> of the linear-model indicators: {st['hours']:g} h, output every
{st['dt_s']:g} s.</li>
</ul>
<p><strong>Provenance of the catalogue schemes.</strong> Option 1 is recovered from the
paper; Options 2-5 are reconstructions (their sequences are not public): their numbers are
those of the reconstructed sequences, not of the paper's.</p>
<ul>{prov}</ul></div>"""


def _drawable(scheme):
    """``scheme`` with a name the figures' fonts can draw: its ASCII letters (accents dropped),
    or ``user scheme`` when none are left (the page's text keeps the name itself)."""
    import dataclasses
    import unicodedata

    if scheme.name.isascii():
        return scheme
    name = " ".join(unicodedata.normalize("NFKD", scheme.name).encode("ascii", "ignore")
                    .decode().split())
    return dataclasses.replace(scheme, name=name or "user scheme")


def scheme_report_html(evaluation, options=None, budget: dict | None = None,
                       title: str | None = None) -> str:
    """The self-contained offline HTML page of one :func:`rinslib.evaluate` result: inline CSS,
    figures as base64 PNG, no script and no external resource. ``options`` (the paper's options
    in the same settings) and ``budget`` default to their studies (:func:`rinslib.studies.
    catalogue.option_evaluations`, :func:`rinslib.studies.budget.scheme_budget`)."""
    use_book_style()
    s = evaluation.scheme
    label = scheme_label(s)
    drawn = _drawable(s)  # the scheme as the figures name it (their fonts are Latin only)
    options = option_evaluations(evaluation) if options is None else list(options)
    budget = scheme_budget(evaluation) if budget is None else budget
    title = title or f"Rotation scheme report: {label}"
    st = evaluation.settings
    seq = " ".join(str(s.sequence).split())

    parts = [f"<h1>{html.escape(title)}</h1>",
             f"<p>Scheme <strong>{html.escape(label)}</strong>, {s.positions} positions, "
             f"status <em>{html.escape(s.status)}</em>. Sequence ({html.escape(s.reading)} "
             f"reading): <code>{html.escape(seq)}</code></p>",
             _assumptions(evaluation, options)]

    parts += ["<h2 id=\"sequence\">1. Sequence and gimbal path</h2>",
              f"<p>Every one of the {s.positions} positions: the move, the running sums of the "
              "listed angles, and the orientation reached (physical gimbal angles modulo "
              "360°, the IMU axes pointing up and north).</p>",
              _table(sequence_table(s), digits=6, left="text"),
              figure_img(cumulative_angle_figure([drawn]),
                         f"Cumulative angles of {label}: listed z and y sums and gimbal angles "
                         "alpha and beta against the position",
                         "Left: running sums of the listed z and y angles; right: physical "
                         "gimbal angles alpha (outer) and beta (inner), against the position.")]

    parts += ["<h2 id=\"properties\">2. Properties</h2>",
              _table(_properties_frame(evaluation.properties), left="text")]

    parts += ["<h2 id=\"residuals\">3. Attitude residuals (Section 4)</h2>",
              "<p>One cycle at unit turntable rate, every error component equal to one "
              f"(dwell {st['section4_dwell_s']:g} s). Max and mean over the cycle, per axis.</p>",
              _table(_residual_frame(evaluation.residuals), digits=4)]
    for err, name in (("drift", "gyro drift"), ("scale", "gyro scale factor"),
                      ("install", "gyro installation error")):
        parts.append(figure_img(
            residual_grid_figure(err, _UNITS[err], schemes=[drawn]),
            f"Attitude residual of {label} for a unit {name}, x, y and z axes, against the "
            "swept angle",
            f"Attitude residual / π for a unit {name} ({_UNITS[err]}), x, y, z axes."))

    parts += ["<h2 id=\"velocity\">4. Velocity errors (Section 5)</h2>",
              "<p>East and north velocity error in g/ω per unit error (scale factor 1, "
              "misalignment 1 rad), same normalisation.</p>",
              _table(_velocity_frame(evaluation.velocity), digits=4),
              figure_img(velocity_horizon_figure("all", schemes=[drawn]),
                         f"East and north velocity error of {label} after every position, all "
                         "sources together, against the swept angle",
                         "East and north velocity error after every position, all sources.")]

    parts += [f"<h2 id=\"indicators\">5. {st['hours']:g} h indicators of the linear error "
              "model (Section 6)</h2>",
              "<p>Exact statistics of the linear error model (no sampling). Case a: "
              f"{html.escape(evaluation.linear['a']['description'])}. Case b: "
              f"{html.escape(evaluation.linear['b']['description'])}. Units: m, m/s, "
              "arcsec.</p>",
              _table(_linear_frame(evaluation), digits=3),
              "<h3>Beside the catalogue's Options 1-5 (max RMS, same settings)</h3>",
              _table(_options_frame(evaluation, options), digits=3)]

    parts += ["<h2 id=\"budget\">6. Error budget</h2>",
              "<p>Share (%) of each sensor-error term in the expected mean square of each "
              "indicator over the run, every constant term taken as an independent zero-mean "
              "error of the assumed size (so the total RMS, the last row, in m, m/s, arcsec, is "
              "case b's RMS).</p>",
              _table(budget_frame(budget), digits=3),
              figure_img(budgets_figure([drawn], {drawn.name: budget}),
                         f"Error budget heatmap of {label}: share of each of the 26 sensor-error "
                         "terms per indicator",
                         "Share (%) of each term per indicator.")]

    parts.append(f"<footer><p>Produced by rinslib (<code>python -m rinslib report</code>), the "
                 f"reproducible companion of {html.escape(CITATION)}.</p></footer>")
    body = "\n".join(parts)
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            f"<title>{html.escape(title)}</title><style>{_CSS}</style></head>\n"
            f"<body><main>\n{body}\n</main></body></html>\n")

