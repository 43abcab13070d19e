"""The studies' plots on a plotext figure: curves against one input, a cursor that reads them.

A study screen (or a command) describes what it shows as a :class:`StudyChart`
(curves of :class:`Curve`, the worksheet's own value as a :class:`Mark`) and
:func:`draw_study_chart` draws it on any plotext figure: each curve with its own
colour *and* its own marker, its name written at its end, round ticks
(:func:`~tr10tui.plots.ticks.nice_ticks`) on axes that end on round values, and
an optional cursor.  :func:`cursor_stops` gives the round x values a cursor
steps through and :func:`reading_text` reads every curve at one of them, the
way a student reads a value off the paper chart with a ruler.

Nothing here is physics: the curves come computed from :mod:`tr10tui.studies`;
reading one between two of its points is a straight line between them, as on
paper.  rich is allowed (the reading is :class:`rich.text.Text`); textual is not.
"""

from __future__ import annotations

import math

import numpy as np
from rich.text import Text

from tr10tui.plots.style import (
    CURVE,
    GUIDE,
    MARKER,
    OWN,
    PALETTE,
    PLOT_POINTS,
    POINT,
    POINT_MARKER,
    SECOND,
    curve_marker,
    hex_color,
    thin,
)
from tr10tui.plots.ticks import (
    FRAME_COLUMNS,
    FRAME_ROWS,
    label_rows,
    nice_ticks,
    set_ticks,
    tick_label,
)
from tr10tui.records import record

__all__ = [
    "CURSOR",
    "Curve",
    "Mark",
    "StudyChart",
    "chart_x_range",
    "cursor_stops",
    "draw_bars",
    "draw_study_chart",
    "line_style",
    "nearest_stop",
    "reading_text",
    "round_stops",
    "value_at",
    "x_text",
]

#: The cursor's vertical line (a palette colour no study curve takes).
CURSOR = PALETTE[3]
#: The colours of a chart's line curves, in order (then the rest of the palette).
_LINE_COLORS = (CURVE, SECOND, *(c for c in PALETTE if c not in (CURVE, SECOND, CURSOR)))
#: Cursor steps between two round ticks (the cursor stops on round values).
_STEPS_PER_TICK = 5
#: Ticks an axis is cut into when the cursor's step is chosen.
_CURSOR_TICKS = 6
#: Columns one category name takes on a categorical x axis (a motor sweep).
_NAME_COLUMNS = 9


@record(frozen=True)
class Curve:
    """One curve of a study chart: y against x, a name, and how its values read.

    ``points`` curves (measured flights) are drawn as marks and not read by the cursor.
    """

    x: np.ndarray  #: [unit of the chart's x]
    y: np.ndarray  #: NaN where the variant cannot fly
    name: str  #: in the reading, and at the curve's end when a chart has two or more ("3×C6")
    unit: str = ""  #: of y, in the reading ("ft")
    decimals: int = 0  #: of y, in the reading
    points: bool = False  #: measured points rather than a curve
    color: tuple[int, int, int] | None = None  #: RGB; default by the curve's place


@record(frozen=True)
class Mark:
    """A value marked on a chart: a vertical guide at ``x``, a point at (x, y) when y is given.

    By default the worksheet's own value: a grey guide and a gold point.
    """

    x: float
    y: float | None = None
    color: tuple[int, int, int] = OWN  #: the point's
    guide: bool = True
    guide_color: tuple[int, int, int] = GUIDE


@record(frozen=True)
class StudyChart:
    """What one study plot shows: curves against one input, the worksheet's value marked."""

    title: str
    quantity: str  #: what y is, in the reading ("apogee")
    x_label: str  #: the input in words ("drag coefficient C_D")
    x_unit: str  #: "" for a pure number
    y_unit: str  #: the y axis label ("ft")
    curves: tuple[Curve, ...]
    marks: tuple[Mark, ...] = ()
    x_names: tuple[str, ...] | None = None  #: a categorical axis: the name of x = 0, 1, 2 ...

    @property
    def lines(self) -> tuple[Curve, ...]:
        """The curves the cursor reads (not the measured points)."""
        return tuple(c for c in self.curves if not c.points)


def line_style(i: int, curve: Curve | None = None) -> tuple[tuple[int, int, int], str]:
    """(colour, plotext marker) of a chart's ``i``-th line curve.

    The first is drawn with :data:`~tr10tui.plots.style.MARKER`, each later one
    with its own character (:func:`~tr10tui.plots.style.curve_marker`), so two
    curves differ in shape as well as in colour.
    """
    color = curve.color if curve is not None and curve.color else _LINE_COLORS[i % len(_LINE_COLORS)]
    return color, (MARKER if i == 0 else curve_marker(i, mono=True))


def _finite(values) -> np.ndarray:
    a = np.asarray(values, dtype=float).ravel()
    return a[np.isfinite(a)]


def chart_x_range(chart: StudyChart) -> tuple[float, float]:
    """The x axis: from the first to the last x of the curves (every value swept, flown or not)."""
    if chart.x_names is not None:
        return -0.5, len(chart.x_names) - 0.5
    xs = np.concatenate([_finite(c.x) for c in chart.curves] + [_finite([m.x for m in chart.marks])])
    if xs.size == 0:
        return 0.0, 1.0
    lo, hi = float(xs.min()), float(xs.max())
    return (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)


def _y_range(chart: StudyChart, rows: int) -> tuple[float, float]:
    """The y axis: the curves' values, widened to the round ticks just outside them."""
    ys = np.concatenate([_finite(c.y) for c in chart.curves]
                        + [_finite([m.y for m in chart.marks if m.y is not None])])
    if ys.size == 0:
        return 0.0, 1.0
    lo, hi = float(ys.min()), float(ys.max())
    if hi <= lo:
        pad = max(abs(hi) * 0.1, 1.0)
        lo, hi = lo - pad, hi + pad
    ticks = nice_ticks(lo, hi, max(2, rows))  # a step finer than the ticks': little padding
    step = ticks[1] - ticks[0] if len(ticks) > 1 else hi - lo
    return math.floor(lo / step + 1e-9) * step, math.ceil(hi / step - 1e-9) * step


def draw_study_chart(plt, chart: StudyChart, *, width: int, height: int,
                     cursor: float | None = None, title: bool = True):
    """Draw ``chart`` on the plotext figure ``plt`` (its data cleared first), ticks and all.

    Parameters
    ----------
    plt : plotext figure (or the ``plotext`` module)
        The canvas.
    chart : StudyChart
        What to draw.
    width, height : int
        The plot's size [columns, rows]: the ticks and the curve names are laid out for it.
    cursor : float, optional
        Where the cursor stands [x unit]: a vertical line there.
    title : bool
        Write the chart's title above it.

    Returns
    -------
    ((float, float), (float, float))
        The x and y ranges drawn.
    """
    plt.clear_data()
    if title:
        plt.title(chart.title)
    x_unit = f" [{chart.x_unit}]" if chart.x_unit else ""
    plt.xlabel(chart.x_label + x_unit)
    plt.ylabel(chart.y_unit)
    rows = max(2, height - FRAME_ROWS)
    x_range = chart_x_range(chart)
    y_range = _y_range(chart, rows)
    ends = []
    for i, curve in enumerate(chart.lines):
        color, marker = line_style(i, curve)
        xs, ys = thin(curve.x, curve.y, PLOT_POINTS)
        if len(xs) >= 2 and chart.x_names is None:
            plt.plot(xs, ys, marker=marker, color=color)
        elif xs:
            plt.scatter(xs, ys, marker=POINT_MARKER if i == 0 else marker, color=color)
        if xs and curve.name and chart.x_names is None and len(chart.lines) > 1:
            ends.append((curve.name, xs[-1], ys[-1], color))
    for curve in chart.curves:
        if curve.points:
            xs, ys = thin(curve.x, curve.y, 10**6)
            if xs:
                plt.scatter(xs, ys, marker=POINT_MARKER, color=curve.color or POINT)
    for mark in chart.marks:
        if mark.x is None or not math.isfinite(mark.x):
            continue
        if mark.guide:
            plt.vertical_line(mark.x, color=mark.guide_color)
        if mark.y is not None and math.isfinite(mark.y):
            plt.scatter([mark.x], [mark.y], marker=POINT_MARKER, color=mark.color)
    if cursor is not None and math.isfinite(cursor):
        plt.vertical_line(cursor, color=CURSOR)
    for (name, x, _y, color), y in zip(ends, label_rows([e[2] for e in ends], y_range, rows),
                                       strict=True):
        plt.text(name, x, y, color=color, alignment="right")
    plt.xlim(*x_range)
    plt.ylim(*y_range)
    if chart.x_names is not None:
        set_ticks(plt, y_range, height)
        every = max(1, math.ceil(len(chart.x_names) * _NAME_COLUMNS
                                 / max(width - FRAME_COLUMNS, _NAME_COLUMNS)))
        shown = list(range(0, len(chart.x_names), every))
        plt.xticks(shown, [chart.x_names[i] for i in shown])
    else:
        set_ticks(plt, y_range, height, width, x_range)
    return x_range, y_range


def draw_bars(plt, names, values, title: str, *, height: int, color=CURVE) -> tuple[float, float]:
    """Bars ``values`` [one unit] named ``names``, on a y axis from 0 to a round value above them.

    Returns the y range drawn.
    """
    plt.clear_data()
    plt.title(title)
    plt.bar(list(names), [float(v) for v in values], color=color, width=0.4)
    top = max([float(v) for v in values if math.isfinite(float(v))] + [1.0])
    rows = max(2, height - FRAME_ROWS)
    ticks = nice_ticks(0.0, top, max(2, rows // 2 + 1))
    step = ticks[1] - ticks[0] if len(ticks) > 1 else top
    y_range = (0.0, math.ceil(top / step - 1e-9) * step)
    plt.ylim(*y_range)
    set_ticks(plt, y_range, height)
    return y_range


# --------------------------------------------------------------------------- the cursor


def cursor_stops(chart: StudyChart) -> np.ndarray:
    """The x values a cursor steps through: round values, a fifth of a tick apart.

    A categorical chart (a motor sweep) steps through its categories 0, 1, 2 ...
    """
    if chart.x_names is not None:
        return np.arange(len(chart.x_names), dtype=float)
    return round_stops(*chart_x_range(chart))


def round_stops(lo: float, hi: float) -> np.ndarray:
    """Round values from ``lo`` to ``hi``, a fifth of a round tick apart: a cursor's stops."""
    ticks = nice_ticks(lo, hi, _CURSOR_TICKS)
    step = (ticks[1] - ticks[0]) / _STEPS_PER_TICK if len(ticks) > 1 else (hi - lo) / 25
    first, last = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    stops = np.arange(first, last + 1, dtype=float) * step
    return stops if stops.size else np.array([lo])


def nearest_stop(stops: np.ndarray, x: float | None) -> int:
    """The index of the stop nearest ``x`` (the middle one when there is no x)."""
    if x is None or not math.isfinite(x) or stops.size == 0:
        return stops.size // 2
    return int(np.argmin(np.abs(stops - x)))


def value_at(curve: Curve, x: float) -> float | None:
    """The curve read at ``x``: straight between its two neighbouring points [y unit].

    None outside the curve, or next to a point where it cannot fly (NaN).
    """
    xs = np.asarray(curve.x, dtype=float).ravel()
    ys = np.asarray(curve.y, dtype=float).ravel()
    if xs.size == 0 or not math.isfinite(x) or x < xs[0] - 1e-12 or x > xs[-1] + 1e-12:
        return None
    j = int(np.searchsorted(xs, x))
    if j < xs.size and abs(xs[j] - x) <= 1e-12 * max(1.0, abs(x)):
        y = ys[j]
    elif j == 0 or j >= xs.size:
        return None
    else:
        x0, x1, y0, y1 = xs[j - 1], xs[j], ys[j - 1], ys[j]
        y = y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return float(y) if math.isfinite(y) else None


def x_text(chart: StudyChart, x: float, stops: np.ndarray | None = None) -> str:
    """``x`` in words with its unit, as many decimals as the cursor's step needs."""
    if chart.x_names is not None:
        i = int(round(x))
        return chart.x_names[i] if 0 <= i < len(chart.x_names) else "—"
    stops = cursor_stops(chart) if stops is None else stops
    value = tick_label(x, list(stops[:2]) if stops.size > 1 else [x])
    return f"{value} {chart.x_unit}".rstrip()


def reading_text(charts, x: float) -> Text:
    """Every curve of ``charts`` (sharing one x axis) read at ``x``, in its colour, on one line.

    ``"cursor at drag coefficient C_D 0.80: apogee 540 ft · time 5.12 s"``; a
    curve that does not fly there reads "—".
    """
    charts = list(charts)
    text = Text()
    if not charts:
        return text
    first = charts[0]
    text.append("cursor ", style="dim")
    text.append(f"{first.x_label} {x_text(first, x)}", style="bold")
    text.append(":")
    for k, chart in enumerate(charts):
        lines = chart.lines
        text.append(" · " if k else " ")
        text.append(chart.quantity + (" " if len(lines) == 1 else ": "))
        for i, curve in enumerate(lines):
            color, _marker = line_style(i, curve)
            if chart.x_names is not None:
                j = int(round(x))
                y = float(curve.y[j]) if 0 <= j < len(curve.y) else math.nan
                y = y if math.isfinite(y) else None
            else:
                y = value_at(curve, x)
            shown = "—" if y is None else f"{y:.{curve.decimals}f} {curve.unit}".rstrip()
            if i:
                text.append(", ")
            if len(lines) > 1 and curve.name:
                text.append(f"{curve.name} ", style=hex_color(color))
            text.append(shown, style=hex_color(color) if len(lines) > 1 else "")
    return text
