"""What every regenerated figure is made of: curves, the worksheet's reading, the chart.

Shared by the chart modules of :mod:`tr10tui.figures` (numpy only; no textual, no rich).
"""

from __future__ import annotations

import math
from dataclasses import field

import numpy as np

from tr10tui.records import record

__all__ = ["Chart", "Curve", "MotorNumbers", "Reading", "axis_top", "with_notes"]

#: Points along each curve.
SAMPLES = 161


@record(frozen=True)
class Curve:
    """One curve of a chart: y against x at a fixed value of the chart's parameter."""

    label: str  #: the parameter as the legend writes it ("1", "0.75", "BT-20")
    value: float  #: the parameter (W_I [oz], β [oz/in²], tube diameter [in], T [°F])
    x: np.ndarray
    y: np.ndarray
    own: bool = False  #: the worksheet's own parameter value, drawn highlighted


@record(frozen=True)
class Reading:
    """The worksheet's operating point on a chart and what the chart reads there."""

    x: float
    y: float
    text: str  #: one line: "W_I = 1.00 oz, β_t = 2.86 oz/in²  →  S_B = 46.1 ft"
    notes: tuple[str, ...] = ()


@record(frozen=True)
class Chart:
    """A regenerated figure: curves, axes and the worksheet's reading."""

    key: str | None  #: "5A", "11B", "2", "1"; None for a motor the report has no chart for
    title: str
    x_label: str
    y_label: str
    parameter: str  #: what labels the curves, with its unit: "W_I [oz]"
    curves: tuple[Curve, ...]
    x_range: tuple[float, float]
    y_range: tuple[float, float]
    reading: Reading | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)


@record(frozen=True)
class MotorNumbers:
    """The numbers a burnout chart is drawn for (a catalogue :class:`~tr10tui.catalog.Motor` also fits)."""

    code: str
    thrust_oz: float  #: average thrust T of one motor [oz]
    burn_s: float  #: burn time t_b [s]
    propellant_oz: float  #: propellant weight W_p of one motor [oz]
    weight_oz: float  #: loaded motor weight [oz]
    figures: tuple[str, ...] = ()


def axis_top(values, floor=0.0) -> float:
    """The top of a y axis: 5 % above the highest finite value (1 when there is none)."""
    finite = [v for v in values if math.isfinite(v)]
    top = max(finite, default=1.0)
    return max(top * 1.05, floor) if top > 0 else 1.0


def with_notes(c: Chart, *notes: str) -> Chart:
    """``c`` with ``notes`` added to its reading (or to the chart when it has none)."""
    if not notes:
        return c
    if c.reading is not None:
        reading = Reading(c.reading.x, c.reading.y, c.reading.text, c.reading.notes + tuple(notes))
        return Chart(c.key, c.title, c.x_label, c.y_label, c.parameter, c.curves, c.x_range,
                     c.y_range, reading, c.notes)
    return Chart(c.key, c.title, c.x_label, c.y_label, c.parameter, c.curves, c.x_range,
                 c.y_range, None, c.notes + tuple(notes))


def curve_max(curves) -> list[float]:
    """The highest value of each curve."""
    return [float(np.max(c.y)) for c in curves]
