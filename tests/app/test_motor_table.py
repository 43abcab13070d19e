"""The motor picker's table layout (motor_table.py): no cell cut, and what it gives up, in
order, when the room is short."""

import pytest

from tr10tui.app.work_area import motor_list, motor_table
from tr10tui.app.work_area.motor_list import MotorRow


def _row(**kw) -> MotorRow:
    base = dict(kind="library", designation="139-G107-WH_DT", maker="Cesaroni Technology Inc.",
                class_="G", thrust_n=107.0, burn_s=1.3, impulse_ns=139.0, diameter_mm=29.0,
                delays=(6, 8, 9, 10, 11, 13, 14, 16, 18))
    return MotorRow(**(base | kw))


@pytest.mark.parametrize(("maker", "short"), [
    ("Cesaroni Technology Inc.", "Cesaroni"), ("Sky Ripper Systems", "Sky Ripper"),
    ("Roadrunner Rocketry", "Roadrunner"), ("Estes", "Estes"), ("Rockets", "Rockets")])
def test_a_makers_short_name(maker, short):
    assert motor_table.short_maker(maker) == short


@pytest.mark.parametrize(("delays", "plugged", "shown"), [
    ((0, 3, 4, 5), False, "0–5"), ((3, 5), False, "3, 5"), ((3, 5, 7), True, "3–7, P"),
    ((), True, "P"), ((), False, "—")])
def test_the_delays_as_a_range(delays, plugged, shown):
    assert motor_table.delay_range(_row(delays=delays, plugged=plugged)) == shown


def test_the_columns_fit_or_give_up_in_order():
    rows = [_row(), _row(designation="A8", maker="Estes", delays=(3,), gone=True)]
    widths = []
    for room in (200, 110, 90, 80, 60, 10):
        layout = motor_table.layout(rows, "report", room)
        keys = [c.key for c in layout.columns]
        widths.append(layout.width)
        for column in layout.columns:  # no cell wider than its column, heading included
            assert all(len(column.cell(r)) <= column.width for r in rows)
            assert len(column.heading) <= column.width
        if layout.width <= room:
            continue
        # Out of room: everything given up that can be, and it scrolls
        assert keys == ["motor", "maker", "thrust", "burn", "impulse", "diameter", "delays"]
    assert widths == sorted(widths, reverse=True)
    wide = motor_table.layout(rows, "report", 200)
    assert [c.cell(rows[0]) for c in wide.columns][1:2] == ["Cesaroni Technology Inc."]
    assert "status" in [c.key for c in wide.columns] and not wide.status_below
    narrow = motor_table.layout(rows, "report", 60)
    assert narrow.status_below and [c.cell(rows[0]) for c in narrow.columns][1] == "Cesaroni"


def test_thrust_is_a_force_newtons_in_metric():
    row = motor_list.report_rows()[0]
    for system, unit, value in (("report", "ozf", row.thrust_oz), ("metric", "N", row.thrust_n)):
        layout = motor_table.layout([row], system, 200)
        thrust = next(c for c in layout.columns if c.key == "thrust")
        assert thrust.heading == f"thrust {unit}" and thrust.cell(row) == f"{value:.1f}"
