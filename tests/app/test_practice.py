"""Practice mode: blank results, answers marked (the report's own readings explained),
Enter moving on, nothing given away, and the score kept in the worksheet."""

import re
import tomllib

import pytest
from textual.widgets import Button, Input

from tests.helpers.app import WORKSHEETS, click, results, running, step_text, summary, text
from tr10tui.app import make_app
from tr10tui.app.session import Session
from tr10tui.app.work_area.practice import AnswerInput, PracticeRow
from tr10tui.app.work_area.text import quantity_text
from tr10tui.worksheet.practice import asked_quantities

#: The A8's data as the report states them (docs/model.md §3.8): thrust [oz], burn [s],
#: propellant [oz], loaded weight [oz]; g [ft/s²] (docs/model.md §1.3).
A8_T, A8_TB, A8_WP, A8_W, G = 28.0, 0.32, 0.110, 0.57, 32.174


def _row(app, number: str, key: str) -> PracticeRow:
    return next(r for r in app.query(PracticeRow) if r.key == (number, key))


def _mark(app, number: str, key: str) -> str:
    return str(_row(app, number, key).query_one(".answer-mark").render())


def _focused_key(app):
    row = app.focused.parent if app.focused is not None else None
    return row.key if isinstance(row, PracticeRow) else None


async def _answer(pilot, number: str, key: str, value: str) -> str:
    """Type ``value`` as the answer to ``key`` of step ``number``, press Enter, return the mark."""
    entry = _row(pilot.app, number, key).query_one(Input)
    entry.focus()
    entry.value = value
    await pilot.press("enter")
    return _mark(pilot.app, number, key)


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_practice_marks_answers_moves_on_and_explains_the_reports_readings():
    app = make_app()  # the report's sample problem
    async with running(app, size=(100, 40)) as pilot:
        await pilot.press("f5")
        assert app.work_area.practice.on
        # Blank results: no value of any step, no report reading, no apogee in view.
        for n in ("1", "2", "3", "4", "5", "6", "7", "8"):
            assert results(app, n) == "", n
        assert not app.query_one("#verdict").display
        assert "Apogee ?" in summary(app) and "550" not in summary(app)
        assert [r.key for r in app.query(PracticeRow)] == [
            ("1", "w_i_oz"), ("2", "cda_in2"), ("3", "beta_t"), ("4", "s_b_ft"), ("4", "v_b_fps"),
            ("5", "beta_c"), ("6", "s_c_ft"), ("7", "apogee_ft"), ("8", "t_c_s")]
        # The first answer has the focus at once; Check and Show are keys, not Tab stops.
        assert _focused_key(app) == ("1", "w_i_oz")
        assert not any(b.can_focus for r in app.query(PracticeRow) for b in r.query(Button))
        # W_I = 0.43 + 0.57 = 1.00 oz (report): 0.9 is 10 % low; the focus stays.
        assert await _answer(pilot, "1", "w_i_oz", "0.9") == \
            "✗ not right yet: low by about 10%; check your work"
        assert _focused_key(app) == ("1", "w_i_oz")
        # Typed key by key, as a person would: Enter on a right answer moves on.
        entry = _row(app, "1", "w_i_oz").query_one(Input)
        entry.focus()
        entry.value = ""
        await pilot.press("1", ".", "0", "0", "enter")
        assert _mark(app, "1", "w_i_oz") == "✓ right: 1.00 oz"
        assert _focused_key(app) == ("2", "cda_in2")
        assert "W_I = 0.43 oz. + 0.57 oz." in step_text(app, "1")  # its working, once right
        # Ctrl+R shows an answer (with the report's reading); Enter there moves on.
        await pilot.press("ctrl+r")
        assert _mark(app, "2", "cda_in2") == "answer: 0.33 in²   (report 0.33 in²)"
        await pilot.press("enter")
        assert _focused_key(app) == ("3", "beta_t")
        await pilot.press("down", "down")
        assert _focused_key(app) == ("4", "v_b_fps")
        await pilot.press("up")
        assert _focused_key(app) == ("4", "s_b_ft")
        # The report's own S_B, 61 ft: its reading, and why it differs, from its A8 data.
        bound = 0.5 * (A8_T / (0.43 + A8_W - A8_WP / 2) - 1) * G * A8_TB**2  # ½·a·g·t_b²
        mark = await _answer(pilot, "4", "s_b_ft", "61")
        assert mark.startswith("≈ the report's own reading: the report prints 61 ft; its A8 data")
        assert f"give at most {bound:.0f} ft even without drag" in mark and "not right" not in mark
        assert _focused_key(app) == ("4", "v_b_fps")
        # S_C shown by the mouse: the Show button still works.
        await click(pilot, _row(app, "6", "s_c_ft").query_one(".reveal"))
        assert _mark(app, "6", "s_c_ft").startswith("answer: 503 ft")
        assert _mark(app, "7", "apogee_ft") == ""
        # Step 7 answered before steps 3 to 5: its working, 46 ft + 503 ft, stays hidden.
        assert (await _answer(pilot, "7", "apogee_ft", "550")).startswith("✓ right")
        assert "Apogee 550 ft" in summary(app)
        assert "46 ft" not in step_text(app, "7") and "503 ft" not in step_text(app, "7")
        assert "2 of 9 right, 1 as the report reads it, 2 shown so far" in summary(app)
        # A new answer clears the mark until it is checked again.
        _row(app, "7", "apogee_ft").query_one(Input).value = "600"
        await pilot.pause()
        assert _mark(app, "7", "apogee_ft") == ""
        # Leaving practice mode fills the work area in again.
        await pilot.press("f5")
        assert not app.query(PracticeRow)
        assert "Apogee = 550 ft" in results(app, "7")

        # Another of the report's readings the model does not accept (Big Bertha's coast
        # time, the other, is tested without the app: tests/worksheet/test_practice_rule.py).
        await pilot.press("f5")
        await app.show_session(Session.open(WORKSHEETS / "gemini-titan.toml", as_example=True))
        await pilot.pause()
        assert app.work_area.practice.on and _mark(app, "7", "apogee_ft") == ""  # afresh
        assert _focused_key(app) == ("1", "w_actual_oz")  # a cluster: W_actual, then W_I
        mark = await _answer(pilot, "5", "beta_c", "1.67")
        assert "4.92 oz over 2.95 in², not over the 2.85 in² it states for C_DA" in mark

        # Practice in metric, on the sample problem afresh.
        await app.show_session(Session.new())
        await pilot.pause()
        await pilot.press("f4")
        assert str(_row(app, "1", "w_i_oz").query_one(".answer-unit").render()) == "g"
        assert "right: 28.3 g" in await _answer(pilot, "1", "w_i_oz", "28.35")  # 1.00 oz
        assert "the answer in oz, where this worksheet asks in g" in \
            await _answer(pilot, "1", "w_i_oz", "1.00")
        assert "right" in await _answer(pilot, "7", "apogee_ft", "167.5")  # 549.5 ft
        # Back to the report's units: the checked answer reads in feet, still right.
        await pilot.press("f4")
        assert _row(app, "7", "apogee_ft").query_one(Input).value == "549.5"
        assert _mark(app, "7", "apogee_ft").startswith("✓ right: 550 ft")


def _screen_texts(app) -> str:
    """Every text the screen shows: titles, the static texts, labels and entries."""
    parts = [app.title, app.sub_title]
    for widget in app.screen.walk_children(with_self=False):
        if isinstance(widget, Input):
            parts += [widget.value, widget.placeholder]
        elif hasattr(widget, "render") and not widget.children:
            try:
                parts.append(text(widget))
            except Exception:  # noqa: BLE001 -- a widget with nothing to say in words
                pass
    return "\n".join(parts)


def _leaks(app, answered: set) -> list[str]:
    """The formatted results of the steps not answered yet that the screen shows."""
    shown = _screen_texts(app)
    system = app.unit_system
    # An answered result may read the same as one not answered (W_actual is W_I for one
    # motor): that figure is on the screen as the student's own.
    given = {quantity_text(q, system) for step, q in asked_quantities(app.solution)
             if (step.number, q.key) in answered}
    found = []
    for step, q in asked_quantities(app.solution):
        value = quantity_text(q, system)
        if (step.number, q.key) in answered or value in given:
            continue
        if re.search(r"(?<![\d.])" + re.escape(value) + r"(?![\d.])", shown):
            found.append(f"step {step.number} {q.key} = {value}")
    return found


async def _walk(pilot, order, *, every: bool = True) -> None:
    """Answer the steps in ``order`` (their right values), checking the screen after each;
    ``every``: ``order`` has every step, and the delay check shows at the end."""
    app = pilot.app
    steps = {s.number: [q for st, q in asked_quantities(app.solution) if st is s]
             for s in app.solution.steps}
    answered = set()
    assert _leaks(app, answered) == []
    for number in order:
        for q in steps[number]:
            entry = _row(app, number, q.key).query_one(Input)
            entry.focus()
            entry.value = quantity_text(q, app.unit_system).split(" ")[0]
            await pilot.press("enter")
            assert _mark(app, number, q.key).startswith("✓ right"), (number, q.key)
            answered.add((number, q.key))
            assert _leaks(app, answered) == [], f"after step {number} {q.key}"
    # The delay check shows once every step is answered.
    assert app.query_one("#verdict").display == every


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_no_value_of_an_unanswered_step_appears_anywhere_on_the_screen():
    app = make_app()  # the sample problem, the last step first
    async with running(app, size=(100, 40)) as pilot:
        await pilot.press("f5")
        await _walk(pilot, ("8", "7", "6", "5", "4", "3", "2", "1"))
        # Two stages (step 4.2: the upper stage), in metric, the later steps first.
        await app.show_session(Session.open(WORKSHEETS / "two-stage.toml", as_example=True))
        await pilot.pause()
        await pilot.press("f4")
        await _walk(pilot, ("7", "4.2", "8", "6"), every=False)


async def test_the_score_survives_save_and_load(tmp_path):
    target = tmp_path / "practised.toml"
    app = make_app(WORKSHEETS / "sample-problem.toml")
    async with running(app, size=(100, 40)) as pilot:
        await pilot.press("f5")
        assert not app.modified  # practice mode alone changes nothing
        assert (await _answer(pilot, "1", "w_i_oz", "1.00")).startswith("✓")
        assert app.modified
        assert (await _answer(pilot, "3", "beta_t", "2.9")).startswith("✓")
        assert (await _answer(pilot, "4", "s_b_ft", "61")).startswith("≈")
        assert (await _answer(pilot, "6", "s_c_ft", "400")).startswith("✗")
        await click(pilot, _row(app, "8", "t_c_s").query_one(".reveal"))
        score = "2 of 9 right, 1 as the report reads it, 1 shown"
        assert score + " so far" in summary(app)
        app.session.write(target)
        table = tomllib.loads(target.read_text(encoding="utf-8"))["practice"]
        assert {k: table[k] for k in ("asked", "right", "report_readings", "shown")} == \
            {"asked": 9, "right": 2, "report_readings": 1, "shown": 1}
        assert table["answers"] == {"1.w_i_oz": 1.0, "3.beta_t": 2.9, "4.s_b_ft": 61.0,
                                    "6.s_c_ft": 400.0}
        assert table["revealed"] == ["8.t_c_s"]
        # Opened again (in practice mode still): the answers, their marks and the score.
        await app.show_session(Session.open(target))
        await pilot.pause()
        assert app.worksheet.practice is not None and score + " so far" in summary(app)
        assert _row(app, "4", "s_b_ft").query_one(Input).value == "61"
        assert _mark(app, "4", "s_b_ft").startswith("≈ the report's own reading")
        assert _mark(app, "6", "s_c_ft").startswith("✗ not right yet")
        assert _mark(app, "8", "t_c_s").startswith("answer: 4.9 s")
        assert isinstance(app.focused, AnswerInput) and _focused_key(app) == ("2", "cda_in2")
        assert not app.modified and app.title == "practised.toml"


@pytest.mark.parametrize("size", [(120, 40), (100, 40)], ids=["two-panes", "one-column"])
async def test_a_mark_is_shown_whole_beside_the_answer_or_under_it(size):
    """Beside the answer when the row has room; under it, across the row, in the narrower
    steps pane of the two-pane layout (beside it there, the mark had one column)."""
    app = make_app()
    async with running(app, size) as pilot:
        await pilot.press("f5")
        words = await _answer(pilot, "1", "w_i_oz", "38")  # far off: a long sentence
        assert words.startswith("✗")
        row = _row(app, "1", "w_i_oz")
        mark = row.query_one(".answer-mark")
        assert row.has_class("-stacked") == (row.size.width < PracticeRow.MARK_BESIDE_FROM)
        assert mark.region.width >= 24 and mark.region.height >= 1
        lines = mark.get_content_height(mark.content_size, mark.content_size, mark.content_size.width)
        assert lines <= mark.content_size.height  # every line of the words in view
        assert row.region.contains_region(mark.region)
        entry = row.query_one(AnswerInput)
        assert mark.region.y > entry.region.y if row.has_class("-stacked") else \
            mark.region.y == entry.region.y


async def test_practice_mode_at_80x24_scrolls_to_the_answer_it_focuses():
    """At 80x24 the answers are below the form: the one F5 focuses is scrolled into view."""
    from tests.helpers.app import settle

    app = make_app()
    async with running(app, (80, 24)) as pilot:
        await pilot.press("f5")
        await settle(pilot)
        entry = app.focused
        assert isinstance(entry, AnswerInput)
        x, y = entry.region.offset
        assert app.screen.region.contains(x, y)
        assert app.get_widget_at(x, y)[0] is entry  # on screen, and not under the footer
