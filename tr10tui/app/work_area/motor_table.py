"""The motor picker's table: which columns, how wide, and what each cell says, for the
room the dialog has.  No textual here (the picker is :mod:`.motor_picker`).

Every column is as wide as its widest heading or cell, over the whole list, so no cell is
cut and the columns keep still while a search narrows the list.  When they do not all fit
(an 80-column terminal, or today's motors: "Cesaroni Technology Inc.", nine delays), the
table gives up, in this order, what it can say more shortly or elsewhere:

1. the maker's full name, for its short one ("Cesaroni");
2. long headings, for short ones ("N·s" for "impulse N·s");
3. the status column (the line under the table says "no longer made");
4. each delay, for their range ("4–17 s": the Delay list under the table has each one);
5. the class (the designation's letter).

What still does not fit scrolls sideways: the table never cuts a cell.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from tr10tui.app.work_area.motor_list import MotorRow
from tr10tui.records import record
from tr10tui.worksheet import display_units as units

#: A DataTable's padding either side of each cell.
CELL_PADDING = 1
#: Words a maker's short name leaves off at its end ("Cesaroni Technology Inc.").
_MAKER_TAILS = {"inc.", "inc", "technology", "rocketry", "rockets", "systems", "mountain"}


@record(frozen=True)
class Column:
    """One column: its heading, its width (cells) and what it shows of a row."""

    key: str
    heading: str
    width: int
    cell: Callable[[MotorRow], str]


@record(frozen=True)
class Layout:
    """The table's columns, and whether the status went to the line under the table."""

    columns: tuple[Column, ...]
    status_below: bool

    @property
    def width(self) -> int:
        """The cells the columns take, padding included."""
        return sum(c.width + 2 * CELL_PADDING for c in self.columns)

    def cells(self, row: MotorRow) -> list[str]:
        return [c.cell(row) for c in self.columns]


def status(row: MotorRow) -> str:
    """A row's status: "no longer made", "not made: 4, 5 s", "your file", or ''."""
    return row.status or ("your file" if row.kind == "file" else "")


def short_maker(maker: str) -> str:
    """"Cesaroni Technology Inc." → "Cesaroni", "Sky Ripper Systems" → "Sky Ripper"."""
    words = maker.split()
    while len(words) > 1 and words[-1].lower() in _MAKER_TAILS:
        words.pop()
    return " ".join(words)


def delay_range(row: MotorRow) -> str:
    """The delays as a range: "0, 3, 4, 5" → "0–5", "3, 5" → "3, 5", "3–7, P", "P", "—"."""
    delays = sorted(row.delays)
    words = [f"{delays[0]}–{delays[-1]}"] if len(delays) > 2 else [str(d) for d in delays]
    words += ["P"] if row.plugged else []
    return ", ".join(words) or "—"


def layout(rows: Sequence[MotorRow], system: str, room: int) -> Layout:
    """The columns for ``rows`` (the whole list) in ``room`` cells, in ``system``'s units."""
    thrust = units.unit_label("ozf", system)

    def thrust_cell(row: MotorRow) -> str:
        return f"{units.to_display(row.thrust_oz, 'ozf', system):.1f}"

    def diameter(row: MotorRow) -> str:
        return "?" if row.diameter_mm is None else f"{row.diameter_mm:g}"

    #: (key, heading, short heading, cell), in the table's order.
    full = [("motor", "motor", "motor", lambda r: r.designation),
            ("maker", "maker", "maker", lambda r: r.maker),
            ("class", "class", "class", lambda r: r.class_),
            ("thrust", f"thrust {thrust}", f"T {thrust}", thrust_cell),
            ("burn", "burn s", "burn s", lambda r: f"{r.burn_s:.2f}"),
            ("impulse", "impulse N·s", "N·s", lambda r: f"{r.impulse_ns:.2f}"),
            ("diameter", "dia mm", "mm", diameter),
            ("delays", "delays s", "delays s", lambda r: r.delays_text),
            ("status", "", "", status)]
    short = {"maker": lambda r: short_maker(r.maker), "delays": delay_range}
    steps = ["maker", "headings", "status", "delays", "class"]
    best = None
    for k in range(len(steps) + 1):
        given_up = set(steps[:k])
        columns = []
        for key, heading, short_heading, cell in full:
            if key in given_up and key in ("status", "class"):
                continue
            if key in given_up and key in short:
                cell = short[key]
            if "headings" in given_up:
                heading = short_heading
            width = max([len(heading), *(len(cell(r)) for r in rows)])
            if key == "status" and width == 0:
                continue  # no row has a status: no column for it
            columns.append(Column(key, heading, max(width, 1), cell))
        best = Layout(tuple(columns), status_below="status" in given_up)
        if best.width <= room:
            break
    return best
