"""One of the report's charts (a :class:`tr10tui.figures.charts.Chart`) on a plotext figure.

The app's figure screen and ``tr10tui figure`` draw with these, each on its own
canvas: any plotext figure, or the ``plotext`` module itself.  The legend and the
reading are rich :class:`~rich.text.Text`, each curve's name in its curve's colour.
"""

from __future__ import annotations

import math

from rich.text import Text

from tr10tui.plots.study_curves import CURSOR, round_stops, value_at
from tr10tui.plots.style import (
    GUIDE,
    GUIDE_MONO_MARKER,
    MARKER,
    OWN,
    OWN_MONO_MARKER,
    POINT,
    POINT_MARKER,
    curve_color,
    curve_marker,
    hex_color,
)
from tr10tui.plots.ticks import FRAME_ROWS, label_rows, tick_label
from tr10tui.records import record

__all__ = ["CurveStyle", "cursor_stops", "cursor_text", "curve_styles", "draw_chart", "legend_text",
           "reading_text"]


@record(frozen=True)
class CurveStyle:
    """How one curve of a chart is drawn and named in the legend."""

    curve: object  #: the :class:`~tr10tui.figures.charts.Curve`
    color: tuple[int, int, int]  #: RGB
    marker: str  #: the plotext marker
    name: str  #: the legend's name of it ("0.75", "1 (yours)")


def curve_styles(chart, *, mono: bool = False) -> tuple[CurveStyle, ...]:
    """The chart's curves in drawing order with their look: the palette's, the worksheet's own last.

    With ``mono`` (a terminal without colour) each curve has its own character,
    the worksheet's own :data:`~tr10tui.plots.style.OWN_MONO_MARKER`.
    """
    plain = [c for c in chart.curves if not c.own]
    styles = [CurveStyle(c, curve_color(k), curve_marker(k, mono=mono), c.label)
              for k, c in enumerate(plain)]
    own_marker = OWN_MONO_MARKER if mono else MARKER
    styles += [CurveStyle(c, OWN, own_marker, f"{c.label} (yours)")
               for c in chart.curves if c.own]
    return tuple(styles)


def draw_chart(plt, chart, *, title: bool = True, mono: bool = False,
               height: int | None = None, cursor: float | None = None) -> None:
    """Draw ``chart`` on the plotext figure ``plt`` (its data cleared first).

    Curves in the palette, the worksheet's own curve in gold on top; its operating
    point in red with guide lines to both axes, like a reader's ruler (a reading
    with no x, such as Figure 1's K at a site, is a horizontal line).

    Parameters
    ----------
    plt : plotext figure (or the ``plotext`` module)
        The canvas; its size and ticks are the caller's (:func:`~tr10tui.plots.ticks.set_ticks`).
    chart : tr10tui.figures.charts.Chart
        What to draw.
    title : bool
        Write the chart's title above it (the app has its own title bar).
    mono : bool
        For a terminal without colour: each curve with its own character (see
        :func:`curve_styles`), the guides dotted.
    height : int, optional
        The plot's height [rows]: given, each curve's name is written at its right end
        (over its last cells, never two names on a row), so the curves read without colour
        or the legend, as on the paper chart.
    cursor : float, optional
        Where a reader's ruler stands [x unit]: a vertical line there (:func:`cursor_text`
        reads the curves under it).
    """
    plt.clear_data()
    if title:
        plt.title(chart.title)
    plt.xlabel(chart.x_label)
    plt.ylabel(chart.y_label)
    styles = curve_styles(chart, mono=mono)
    for style in styles:
        plt.plot(list(style.curve.x), list(style.curve.y), marker=style.marker, color=style.color)
    r = chart.reading
    if r is not None and math.isfinite(r.y):
        if math.isfinite(r.x):
            guide = GUIDE_MONO_MARKER if mono else MARKER
            plt.plot([chart.x_range[0], r.x], [r.y, r.y], marker=guide, color=GUIDE)
            plt.plot([r.x, r.x], [chart.y_range[0], r.y], marker=guide, color=GUIDE)
            plt.scatter([r.x], [r.y], marker=POINT_MARKER, color=POINT)
        else:
            plt.horizontal_line(r.y, color=GUIDE)
    if cursor is not None and math.isfinite(cursor):
        plt.vertical_line(cursor, color=CURSOR)
    if height is not None and len(styles) > 1:
        _name_the_ends(plt, chart, styles, max(2, height - FRAME_ROWS))
    plt.xlim(*chart.x_range)
    plt.ylim(*chart.y_range)


def _name_the_ends(plt, chart, styles, rows: int) -> None:
    """Each curve's name at its last point inside the chart's ranges, right-aligned."""
    (x_lo, x_hi), (y_lo, y_hi) = chart.x_range, chart.y_range
    ends = []
    for style in styles:
        inside = [(x, y) for x, y in zip(style.curve.x, style.curve.y, strict=True)
                  if math.isfinite(x) and math.isfinite(y) and x_lo <= x <= x_hi
                  and y_lo <= y <= y_hi]
        if inside:
            ends.append((style, *inside[-1]))
    for (style, x, _y), y in zip(ends, label_rows([e[2] for e in ends], chart.y_range, rows, above=False),
                                 strict=True):
        plt.text(style.name, x, y, color=style.color, alignment="right")


def legend_text(chart, *, mono: bool = False) -> Text:
    """One line naming the curves, each in its colour; the worksheet's own last, in bold.

    Each name follows a sample of its line: ``━━`` in colour, or with ``mono`` the
    curve's own character (as :func:`draw_chart` draws it with ``mono``).
    """
    line = Text(f"{chart.parameter}:", style="bold")
    for style in curve_styles(chart, mono=mono):
        line.append("  ")
        sample = style.marker if mono else "━━"
        bold = "bold " if style.curve.own else ""
        line.append(f"{sample} {style.name}", style=bold + hex_color(style.color))
    return line


def reading_text(chart) -> Text:
    """The operating point and its reading; the notes on a second line."""
    text = Text()
    if chart.reading is not None:
        text.append(f"{POINT_MARKER} ", style=hex_color(POINT))
        text.append(chart.reading.text, style="bold")
        notes = chart.reading.notes + chart.notes
    else:
        text.append("no operating point on this chart", style="dim")
        notes = chart.notes
    if notes:
        text.append("\n" + " · ".join(notes), style="dim")
    return text


def cursor_stops(chart):
    """The x values a reader's cursor steps through on ``chart``: round values [x unit]."""
    return round_stops(*chart.x_range)


def cursor_text(chart, x: float) -> Text:
    """Every curve of ``chart`` read at ``x``, in its colour, on one line, as a student
    reads the paper chart with a ruler: ``"cursor at thrusting β_t 3.0 oz/in², S_B [ft]:
    W_I 0.5 → 98.2 · 0.75 → 61.9 …"``; a curve that does not reach ``x`` reads "—"."""
    stops = cursor_stops(chart)
    name, _, unit = chart.x_label.partition(" [")
    value = tick_label(x, list(stops[:2]) if len(stops) > 1 else [x])
    line = Text(f"cursor at {name} {value} {unit.rstrip(']')}".rstrip(), style="bold")
    line.append(f", {chart.y_label}: {chart.parameter.partition(' [')[0]}")
    for k, style in enumerate(curve_styles(chart)):
        y = value_at(style.curve, x)
        line.append(" · " if k else " ")
        read = ("—" if y is None or not math.isfinite(y)
                else f"{y:,.0f}" if abs(y) >= 999.5 else f"{y:.3g}")  # never "1e+03"
        line.append(f"{style.name} → {read}", style=hex_color(style.color))
    return line
