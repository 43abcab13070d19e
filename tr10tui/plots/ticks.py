"""Round axis ticks for small terminal plots (plotext's own crowd or skip them there)."""

from __future__ import annotations

import math

__all__ = ["FRAME_COLUMNS", "FRAME_ROWS", "label_rows", "nice_ticks", "set_ticks", "tick_label"]

#: Rows of a plot that are not its data area: title, frame (2), x ticks, x labels.
FRAME_ROWS = 5
#: Columns of a plot that are not its data area (y tick labels and the frame), and
#: the least room one x tick label needs.
FRAME_COLUMNS = 8
_X_TICK_COLUMNS = 9
#: Ten-fold steps tried below the span's own decade (a finer one would never fit).
_DECADES = 4


def nice_ticks(lo: float, hi: float, most: int) -> list[float]:
    """As many round ticks (1, 2, 2.5 or 5 × 10^k apart) inside [lo, hi] as fit in ``most``.

    Parameters
    ----------
    lo, hi : float
        The axis range.
    most : int
        How many ticks fit at most (at least 2 are given where the range allows).

    Returns
    -------
    list of float
        The ticks, in increasing order; ``[lo]`` for an empty or non-finite range.
    """
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= lo:
        return [lo]
    top = math.floor(math.log10(hi - lo)) + 1
    best = [lo, hi]
    for k in range(top, top - _DECADES, -1):
        for m in (5.0, 2.5, 2.0, 1.0):
            step = m * 10.0**k
            first = math.ceil(lo / step - 1e-9)
            last = math.floor(hi / step + 1e-9)
            if last - first + 1 > max(2, most):
                return best
            if last >= first:
                best = [0.0 if i == 0 else i * step for i in range(first, last + 1)]
    return best


def tick_label(value: float, ticks: list[float]) -> str:
    """A tick's label with as many decimals as the tick spacing needs ("0", never "-0")."""
    step = abs(ticks[1] - ticks[0]) if len(ticks) > 1 else 1.0
    places = next((d for d in range(6) if abs(round(step, d) - step) <= 1e-9 * max(1.0, step)), 6)
    text = f"{value:.{places}f}"
    return "0" if float(text) == 0 else text


def set_ticks(plt, y_range, height: int, width: int | None = None, x_range=None) -> None:
    """Round y (and x) ticks on plotext figure ``plt`` for a plot ``height`` rows high.

    Parameters
    ----------
    plt : plotext figure (or the ``plotext`` module)
        Where to set the ticks.
    y_range : (float, float)
        The y axis drawn.
    height : int
        The plot's height [rows]; about every third data row gets a tick (every other one
        puts ticks one row apart where the rows round unevenly).
    width : int, optional
        The plot's width [columns]; with ``x_range``, round x ticks too.
    x_range : (float, float), optional
        The x axis drawn.
    """
    rows = max(2, height - FRAME_ROWS)
    ticks = nice_ticks(y_range[0], y_range[1], max(2, rows // 3 + 1))
    plt.yticks(ticks, [tick_label(t, ticks) for t in ticks])
    if width is not None and x_range is not None:
        most = max(2, (width - FRAME_COLUMNS) // _X_TICK_COLUMNS + 1)
        xt = nice_ticks(x_range[0], x_range[1], most)
        plt.xticks(xt, [tick_label(t, xt) for t in xt])


def label_rows(ends, y_range, rows, *, above: bool = True):
    """Where to write each curve's name [y unit]: one row above its end (or, not ``above``, on
    the end's own row, over the line's last cells), never two names on one row.

    Parameters
    ----------
    ends : sequence of float
        The curves' last values [y unit], in the order their names are written.
    y_range : (float, float)
        The y axis drawn.
    rows : int
        The plot's data rows.
    above : bool
        One row above the end (where a line's neighbours are far apart), or on it (where
        they are one row apart, so a name above a line would sit at the end of the next).
    """
    lo, hi = y_range
    per_row = (hi - lo) / max(rows - 1, 1)
    placed = []
    for y in ends:
        want = y if not above else y + per_row if y + per_row <= hi else y - per_row
        for _ in range(rows):  # bounded: at most one try a row
            if all(abs(want - p) >= 0.99 * per_row for p in placed):
                break
            want = want - per_row if want - per_row >= lo else want + per_row
        placed.append(want)
    return placed
