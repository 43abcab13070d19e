"""Figures 2A–10B: burnout altitude S_B (A1) and velocity V_B (A2), one pair per motor.

Each is a plot of Eq. (A1) or (A2) with β_t and a = T/(W_I − ½W_p) − 1, the
report's indexing of its charts: one curve per initial weight W_I against the
thrusting ballistic coefficient β_t (the report's drawing: its text speaks of
"the .5 ounce and .75 ounce curves" and of the curves being "almost flat at
β = 10"), or with ``against="weight"`` one curve per β_t against W_I.
numpy only; no textual, no rich.
"""

from __future__ import annotations

import math

import numpy as np

from tr10tui.figures.base import SAMPLES, Chart, Curve, Reading, axis_top, curve_max
from tr10tui.physics.closed_forms import burnout
from tr10tui.worksheet.format import given as _short
from tr10tui.worksheet.format import number as _num

__all__ = [
    "BETA_AXIS_MAX",
    "BURNOUT_BETAS",
    "BURNOUT_CURVES",
    "BURNOUT_WEIGHTS_OZ",
    "WEIGHT_AXIS_OZ",
    "burnout_chart",
    "curve_weights",
]

#: Initial weights the curves of figures 2A–10B are chosen from [oz].  A chart
#: starts at the heaviest of them that is no heavier than the loaded motor (the
#: report keeps such "theoretical" curves: "the .5 ounce and .75 ounce curves for
#: the bigger motors ... these larger motors weigh almost .75 ounce each") and
#: draws :data:`BURNOUT_CURVES` of them; a weight the motor cannot lift is left out.
BURNOUT_WEIGHTS_OZ = (0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
BURNOUT_CURVES = 7
#: Thrusting β of the curves of figures 2A–10B drawn against W_I [oz/in²].
BURNOUT_BETAS = (0.5, 1.0, 2.0, 3.0, 5.0, 10.0)
#: β_t axis of figures 2A–10B [oz/in²]: the report uses β = 10 for anything above.
BETA_AXIS_MAX = 10.0
#: W_I axis of figures 2A–10B against weight [oz].
WEIGHT_AXIS_OZ = (0.5, 8.0)


def _a_of(motor, w_i):
    """Drag-free acceleration T/(W_I − ½W_p) − 1 [g's] on one motor's share of the rocket."""
    return motor.thrust_oz / (np.asarray(w_i, dtype=float) - 0.5 * motor.propellant_oz) - 1.0


def _burnout_values(motor, beta_t, w_i, quantity):
    s_b, v_b = burnout(beta_t, _a_of(motor, w_i), motor.burn_s)  # (A1), (A2)
    return np.asarray(s_b if quantity == "altitude" else v_b, dtype=float)


def curve_weights(motor) -> tuple[float, ...]:
    """The W_I of the curves of a motor's burnout charts [oz] (see :data:`BURNOUT_WEIGHTS_OZ`)."""
    weight = float(getattr(motor, "weight_oz", 0.0) or 0.0)
    below = [w for w in BURNOUT_WEIGHTS_OZ if w <= weight]
    start = BURNOUT_WEIGHTS_OZ.index(below[-1]) if below else 0
    chosen = [w for w in BURNOUT_WEIGHTS_OZ[start:] if _lifts(motor, w)]
    return tuple(chosen[:BURNOUT_CURVES])


def _lifts(motor, w_i) -> bool:
    return w_i > 0.5 * motor.propellant_oz and float(_a_of(motor, w_i)) > 0.0


def burnout_chart(motor, quantity="altitude", *, against="beta", point=None, key=None,
                  report_value=None):
    """Figure *n*\\ A (``quantity="altitude"``, S_B) or *n*\\ B (``"velocity"``, V_B) for a motor.

    Each point of a curve is Eq. (A1) or (A2) with β_t and a = T/(W_I − ½W_p) − 1,
    the report's indexing of its charts (for a cluster, W_I is the weight per motor).

    Parameters
    ----------
    motor : Motor or MotorNumbers
        Thrust ``thrust_oz`` [oz], ``burn_s`` [s], ``propellant_oz`` [oz], ``code``.
    quantity : {"altitude", "velocity"}
    against : {"beta", "weight"}
        x axis: β_t [oz/in²] with one curve per W_I (the report's drawing), or
        W_I [oz] with one curve per β_t.
    point : (w_i_oz, beta_t) or None
        The worksheet's operating point [oz], [oz/in²]; its own curve is added
        (highlighted) and the chart is read there.
    key : str, optional
        The figure ("5A"); by default the motor's own figure for ``quantity``.
    report_value : float, optional
        What the report printed for this reading, quoted in the notes.

    Raises
    ------
    ValueError
        For an unknown ``quantity`` or ``against``.
    """
    if quantity not in ("altitude", "velocity"):
        raise ValueError(f"quantity must be 'altitude' or 'velocity', not {quantity!r}")
    if against not in ("beta", "weight"):
        raise ValueError(f"against must be 'beta' or 'weight', not {against!r}")
    letter = "A" if quantity == "altitude" else "B"
    figures = tuple(getattr(motor, "figures", ()) or ())
    if key is None:
        key = next((f for f in figures if f.endswith(letter)), None)
    symbol, unit, tag = ("S_B", "ft", "A1") if quantity == "altitude" else ("V_B", "ft/s", "A2")
    name = "burnout altitude" if quantity == "altitude" else "burnout velocity"
    title = (f"Figure {key}  {motor.code}: {name} {symbol}" if key
             else f"{motor.code}: {name} {symbol} ({tag}; the report has no chart for it)")
    w_pt, b_pt = (None, None) if point is None else (float(point[0]), float(point[1]))
    if w_pt is not None and not (math.isfinite(w_pt) and math.isfinite(b_pt) and b_pt > 0):
        w_pt = b_pt = None
    curves = []
    if against == "beta":
        x_max = max(BETA_AXIS_MAX, 1.2 * b_pt) if b_pt is not None else BETA_AXIS_MAX
        beta = np.linspace(0.0, x_max, SAMPLES)
        beta_eval = np.where(beta > 0, beta, 1.0)  # β → 0 gives S_B = V_B = 0
        weights = curve_weights(motor)
        for w in weights:
            y = np.where(beta > 0, _burnout_values(motor, beta_eval, w, quantity), 0.0)
            curves.append(Curve(_short(w), w, beta, y))
        if w_pt is not None and _lifts(motor, w_pt) and not any(abs(w - w_pt) < 1e-9 for w in weights):
            y = np.where(beta > 0, _burnout_values(motor, beta_eval, w_pt, quantity), 0.0)
            curves.append(Curve(_num(w_pt, 2), w_pt, beta, y, own=True))
        elif w_pt is not None:
            curves = [Curve(c.label, c.value, c.x, c.y, own=abs(c.value - w_pt) < 1e-9) for c in curves]
        x_label, parameter = "thrusting β_t [oz/in²]", "W_I [oz]"
        x_range = (0.0, x_max)
    else:
        w_lo = min(WEIGHT_AXIS_OZ[0], 0.9 * w_pt) if w_pt is not None else WEIGHT_AXIS_OZ[0]
        w_hi = max(WEIGHT_AXIS_OZ[1], 1.1 * w_pt) if w_pt is not None else WEIGHT_AXIS_OZ[1]
        # The motor cannot lift more than T + ½W_p: end the axis just short of it.
        w_lift = motor.thrust_oz + 0.5 * motor.propellant_oz
        w_lo = max(w_lo, 0.5 * motor.propellant_oz + 1e-3)
        w_top = min(w_hi, w_lift * (1.0 - 1e-3))
        weights = np.linspace(w_lo, w_top, SAMPLES)
        betas = list(BURNOUT_BETAS)
        for b in betas:
            curves.append(Curve(_short(b), b, weights, _burnout_values(motor, b, weights, quantity)))
        if b_pt is not None and not any(abs(b - b_pt) < 1e-9 for b in betas):
            curves.append(Curve(_num(b_pt, 2), b_pt, weights,
                                _burnout_values(motor, b_pt, weights, quantity), own=True))
        elif b_pt is not None:
            curves = [Curve(c.label, c.value, c.x, c.y, own=abs(c.value - b_pt) < 1e-9) for c in curves]
        x_label, parameter = "initial weight W_I [oz]", "β_t [oz/in²]"
        x_range = (w_lo, w_hi)
    reading = None
    notes = [f"T = {_short(motor.thrust_oz)} ozf, t_b = {_short(motor.burn_s)} s, "
             f"W_p = {_short(motor.propellant_oz)} oz"]
    if w_pt is not None:
        if _lifts(motor, w_pt):
            value = float(_burnout_values(motor, b_pt, w_pt, quantity))
            places = 1
            text = (f"W_I = {_num(w_pt, 2)} oz, β_t = {_num(b_pt, 2)} oz/in²  →  "
                    f"{symbol} = {_num(value, places)} {unit}")
            extra = []
            if report_value is not None:
                extra.append(f"the report read {_short(report_value)} {unit} off its chart")
            x = b_pt if against == "beta" else w_pt
            reading = Reading(x, value, text, tuple(extra))
        else:
            reading = Reading(math.nan, math.nan,
                              f"W_I = {_num(w_pt, 2)} oz: the {motor.code} cannot lift it (a ≤ 0)")
    y_top = axis_top(curve_max(curves) + ([reading.y] if reading is not None else []))
    return Chart(key, title, x_label, f"{symbol} [{unit}]", parameter, tuple(curves), x_range,
                 (0.0, y_top), reading, tuple(notes))
