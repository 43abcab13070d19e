"""The flight's time history (a :class:`tr10tui.studies.profile.Profile`) on plotext figures.

Four panels, one per quantity of :data:`PROFILE_QUANTITIES`, each drawn by
:func:`draw_profile_panel` on any plotext figure; :func:`events_text` says the
marked rows in words.  The app's profile screen and ``tr10tui profile`` both use them.

A measured flight (a :class:`tr10tui.studies.measured.FlightComparison`) is drawn
on the altitude panel as points of its own marker, :data:`MEASURED_MARKER` (in
:data:`~tr10tui.plots.style.POINT`'s colour, but told apart without colour too),
and :func:`measured_text` labels it with that marker and says the differences.
"""

from __future__ import annotations

import math

from rich.text import Text

from tr10tui.plots.style import (
    CURVE,
    EVENT_COLORS,
    EVENT_MARKS,
    GUIDE,
    MARKER,
    POINT,
    POINT_MARKER,
    hex_color,
    thin,
)

__all__ = ["MAX_DRAWN_POINTS", "MEASURED_MARKER", "PROFILE_QUANTITIES", "draw_profile_panel",
           "event_mark", "events_text", "measured_text"]

#: (attribute of a Profile, panel title, unit) in display order.
PROFILE_QUANTITIES = (
    ("altitude_ft", "altitude", "ft"),
    ("velocity_fps", "velocity", "ft/s"),
    ("acceleration_g", "net acceleration", "g's"),
    ("drag_oz", "drag", "ozf"),  # a force: ounce-force, as the thrust
)

#: Most rows of a profile drawn in one panel (a terminal shows a few hundred columns).
MAX_DRAWN_POINTS = 1500
#: How many dashes the drag-free comparison is drawn in (about).
_DASHES = 24
#: Head room above the highest value for the event letters, and below a negative
#: lowest value, as fractions of the span [unitless].
_TOP_ROOM = 0.12
_BOTTOM_ROOM = 0.03
_LETTER_ROOM = 0.04
#: Columns of a panel that are not its data area (the y tick labels and the frame).
_FRAME_COLUMNS = 9
#: The measured flight's marker: no curve of the profile draws with it.
MEASURED_MARKER = POINT_MARKER
#: The measured trace is resampled to one point every this many columns (the
#: prediction's curve stays visible between them), or this many points without a width.
_MEASURED_EVERY = 2
_MEASURED_POINTS = 100


def event_mark(event) -> str:
    """An event's letter and stage: "B", "B2", "A", "E", "G"."""
    return EVENT_MARKS[event.kind] + event.label.removeprefix(event.kind).strip()


def _dashed(plt, x, y, color, dashes=_DASHES) -> None:
    n = len(x)
    run = max(2, n // (2 * dashes))
    for i in range(0, n, 2 * run):
        seg = slice(i, min(n, i + run + 1))
        if seg.stop - seg.start >= 2:
            plt.plot(x[seg], y[seg], marker=MARKER, color=color)


def _drawn(profile, quantity):
    """The rows of ``quantity`` drawn: at most :data:`MAX_DRAWN_POINTS`, every event's row kept."""
    return thin(profile.t_s, getattr(profile, quantity), MAX_DRAWN_POINTS,
                keep=[e.index for e in profile.events])


def draw_profile_panel(plt, profile, quantity, comparison=None, *, title=True, width=None,
                       measured=None):
    """One panel of the flight profile: ``quantity`` (an attribute of a Profile) against time.

    Each event is a vertical line with its letter at the top (B burnout, A
    apogee, E ejection, G ground); ``comparison`` (the drag-free profile) is dashed.
    With the plot's ``width`` in cells, a letter that would overlap the one
    before it is left out (its line stays).  ``measured`` (a measured flight) is
    drawn on the altitude panel in :data:`MEASURED_MARKER` points; every panel then
    runs to its :attr:`~tr10tui.studies.measured.FlightComparison.shown_until_s`.

    Parameters
    ----------
    plt : plotext figure (or the ``plotext`` module)
        The canvas (its data is cleared first).
    profile, comparison : tr10tui.studies.profile.Profile
        The flight, and optionally the drag-free one (or the closed form) beside it.
    quantity : str
        One of the attributes of :data:`PROFILE_QUANTITIES`.
    title : bool
        Write "altitude [ft] against t [s]" above the panel.
    width : int, optional
        The panel's width [columns], to keep event letters apart.
    measured : tr10tui.studies.measured.FlightComparison, optional
        A measured flight beside the prediction.

    Returns
    -------
    ((float, float), (float, float))
        The x range [s] and the y range drawn (for :func:`~tr10tui.plots.ticks.set_ticks`).
    """
    name, unit = next((n, u) for q, n, u in PROFILE_QUANTITIES if q == quantity)
    y = getattr(profile, quantity)
    lo, hi = float(y.min()), float(y.max())
    t_end = float(profile.t_s[-1])
    if comparison is not None:
        yc = getattr(comparison, quantity)
        lo, hi = min(lo, float(yc.min())), max(hi, float(yc.max()))
        t_end = max(t_end, float(comparison.t_s[-1]))
    points = None
    if measured is not None:
        t_end = max(t_end, float(measured.shown_until_s))
        if quantity == "altitude_ft":
            count = _MEASURED_POINTS if width is None else \
                max(2, (width - _FRAME_COLUMNS) // _MEASURED_EVERY)
            points = thin(*measured.points(t_end, count), MAX_DRAWN_POINTS)
            if points[1]:
                lo, hi = min(lo, min(points[1])), max(hi, max(points[1]))
    span = hi - lo if hi > lo else max(abs(hi), 1.0)
    top = hi + _TOP_ROOM * span
    bottom = lo - _BOTTOM_ROOM * span if lo < 0 else min(0.0, lo)
    plt.clear_data()
    if title:
        plt.title(f"{name} [{unit}] against t [s]")
    if lo < 0 < hi:
        plt.horizontal_line(0.0, color=GUIDE)
    if comparison is not None:
        _dashed(plt, *_drawn(comparison, quantity), GUIDE)
    plt.plot(*_drawn(profile, quantity), marker=MARKER, color=CURVE)
    if points is not None and points[0]:
        plt.scatter(*points, marker=MEASURED_MARKER, color=POINT)
    inner = None if width is None else max(1, width - _FRAME_COLUMNS)
    free_from = -math.inf
    for event in profile.events:
        color = EVENT_COLORS[event.kind]
        plt.vertical_line(event.t_s, color=color)
        mark = event_mark(event)
        if inner is not None:
            column = event.t_s / t_end * inner if t_end > 0 else 0.0
            if column - len(mark) / 2 < free_from:
                continue
            free_from = column + len(mark) / 2 + 1
        plt.text(mark, event.t_s, top, color=color, alignment="center")
    y_top = top + _LETTER_ROOM * span
    plt.xlim(0.0, t_end)
    plt.ylim(bottom, y_top)
    return (0.0, t_end), (bottom, y_top)


def events_text(profile, comparison=None) -> Text:
    """The marked rows in words (time, altitude, velocity), then how the profile ends."""
    text = Text()
    for i, e in enumerate(profile.events):
        if i:
            text.append(" │ ", style="dim")
        text.append(event_mark(e) + " ", style=f"bold {hex_color(EVENT_COLORS[e.kind])}")
        speed = f" {e.velocity_fps:+.0f} ft/s" if e.kind in ("burnout", "ejection") else ""
        text.append(f"{e.t_s:.2f} s {e.altitude_ft:.0f} ft{speed}")
    text.append("\nB burnout, A apogee, E ejection, G ground: " + profile.message, style="dim")
    if comparison is not None:
        text.append(f"\n╌╌ drag-free (Experiment 1): apogee {comparison.apogee.altitude_ft:.0f} ft "
                    f"at {comparison.apogee.t_s:.2f} s", style="bold")
    return text


def measured_text(measured) -> Text:
    """A measured flight's label (its marker, in its colour) and its differences, in words.

    ``measured`` is a :class:`tr10tui.studies.measured.FlightComparison`; its
    :meth:`~tr10tui.studies.measured.FlightComparison.lines` are the words.
    """
    first, *rest = measured.lines()
    text = Text()
    text.append(f"{MEASURED_MARKER} {first}", style=f"bold {hex_color(POINT)}")
    for line in rest:
        text.append("\n" + line)
    return text
