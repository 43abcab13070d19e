"""The work area: the report's examples, typing, bad input, clusters, stages, verdicts, units."""

import pytest

from tests.helpers.app import (
    WORKSHEETS,
    click,
    problem,
    results,
    running,
    shown,
    step_text,
    summary,
    type_into,
)
from tr10tui.app import make_app
from tr10tui.app.session import Session
from tr10tui.worksheet import Stage, Worksheet, sample_problem

# Apogees of the model column of docs/model.md §6.1 ("The report's worked examples"),
# typed in here, not computed by the code under test; the workbook shows whole feet.
MODEL_APOGEE_FT = {
    "sample-problem.toml": 549.5,
    "astron-alpha.toml": 357.0,
    "big-bertha.toml": 293.8,
    "astron-streak.toml": 645.3,
    "scrambler.toml": 1077.3,
    "cherokee-d.toml": 1190.8,
    "gemini-titan.toml": 330.3,
}


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_a_worksheet_from_the_command_line_and_each_bundled_one_show_their_apogees():
    app = make_app(WORKSHEETS / "astron-alpha.toml")
    async with running(app) as pilot:
        assert "Apogee 357 ft" in summary(app)  # docs/model.md §6.1: 357.0 ft
        assert app.title == "astron-alpha.toml" and app.sub_title == "Astron Alpha"
        assert not app.modified
        # Then every bundled worksheet, opened in the same app.
        for path in sorted(WORKSHEETS.glob("*.toml")):
            assert await app.files.open_file(path)
            await pilot.pause()
            assert app.solution.ok, (path.name, app.solution.problems)
            assert app.session.path == path and app.title == path.name
            assert "Apogee —" not in summary(app), path.name
            assert len(app.query("StageEditor")) == len(app.worksheet.stages)
            for k, st in enumerate(app.worksheet.stages, start=1):  # the fields show the file
                assert float(app.query_one(f"#stage-{k}-count").value) == st.count, path.name
                assert app.query_one(f"#stage-{k}-motor").value == st.motor, path.name
            if path.name in MODEL_APOGEE_FT:
                apogee = f"{round(MODEL_APOGEE_FT[path.name])} ft"
                assert f"Apogee {apogee}" in summary(app), path.name
                assert f"Apogee = {apogee}" in results(app, "7"), path.name


async def test_a_new_workbook_is_the_sample_problem_and_typing_updates_steps_3_to_8():
    app = make_app()
    async with running(app) as pilot:
        assert app.worksheet == sample_problem() or app.worksheet.title == "Sample problem"
        assert "Apogee 550 ft" in summary(app)  # docs/model.md §6.1: 549.5 ft
        assert "EJECTS BEFORE APOGEE" in summary(app)
        assert "new worksheet" in app.title and not app.modified
        # The report's own readings sit beside the model's values.
        assert "report 571 ft" in results(app, "7")
        assert "report 61 ft" in results(app, "4")
        # Typing a new weight updates steps 3 to 8, key by key.
        before = {n: results(app, n) for n in ("1", "2", "3", "4", "5", "6", "7", "8")}
        await type_into(pilot, "empty-weight", "0.6", key_by_key=True)
        assert app.worksheet.empty_weight_oz == 0.6
        after = {n: results(app, n) for n in before}
        # C_DA does not depend on the weight; the report's readings (for 0.43 oz) are gone.
        assert after["2"] == before["2"].split("   report")[0] == "C_DA = 0.33 in²"
        assert not any("report" in text for text in after.values())
        for n in ("1", "3", "4", "5", "6", "7", "8"):
            assert after[n] != before[n], n
        assert "W_I = 1.17 oz" in after["1"]
        assert app.modified and app.title.endswith("*")
        assert "Apogee 550 ft" not in summary(app)


# Every kind of bad input: (field, typed text, words of the reason, steps blocked, steps still done)
BAD_INPUTS = [
    ("empty-weight", "abc", "must be a number of ounces, not 'abc'", "1345678", "2"),
    ("empty-weight", "-1", "must be more than zero ounces", "1345678", "2"),
    ("empty-weight", "nan", "NaN", "1345678", "2"),
    ("empty-weight", "", "is missing", "1345678", "2"),
    ("stage-1-count", "2.5", "whole number, not 2.5", "1345678", "2"),
    ("site-temperature", "200", "at most 130 °F, not 200", "345678", "12"),
    ("site-altitude", "40000", "at most 36000 feet", "345678", "12"),
    ("cd", "-0.5", "more than zero", "345678", "1"),
    ("stage-1-thrust", "0", "more than zero", "345678", "12"),
]


GOOD = {"empty-weight": "0.43", "stage-1-count": "1", "site-temperature": "59",
        "site-altitude": "0", "cd": "0.75", "stage-1-thrust": ""}


async def test_a_bad_value_marks_its_field_and_blocks_the_steps_that_need_it_then_a_tube_and_motor():
    ws = sample_problem()
    ws.cda_in2 = None  # so that C_D is used
    app = make_app(worksheet=ws)
    async with running(app) as pilot:
        initial = summary(app)
        for input_id, typed, words, blocked, done in BAD_INPUTS:
            case = f"{input_id} = {typed!r}"
            await type_into(pilot, input_id, typed)
            reason = problem(app, input_id)
            assert reason is not None and words in reason, (case, reason)
            assert app.query_one("#" + input_id).value == typed, case  # nothing typed is lost
            for n in blocked:
                assert "—" in results(app, n), (case, n)
                assert "cannot be worked out yet" in step_text(app, n), (case, n)
            for n in done:
                assert "—" not in results(app, n), (case, n)
            assert "Apogee —" in summary(app) and "problem" in summary(app), case
            marked = [f.path for f in app.query("Field") if f.problem]
            assert len(marked) == 1, (case, marked)  # no other field is marked
            # Correcting it brings everything back.
            await type_into(pilot, input_id, GOOD[input_id])
            assert problem(app, input_id) is None, case
            assert app.solution.ok, case
            assert summary(app) == initial, case
        # A rocket too heavy to lift off: said plainly, at the motor.
        await type_into(pilot, "empty-weight", "40")
        reason = problem(app, "stage-1-motor")
        assert reason and "cannot lift off" in reason
        for n in "45678":
            assert "—" in results(app, n)
        assert "cannot lift off" in summary(app)
        # An unknown body tube from a file.
        ws = sample_problem()
        ws.body_tube, ws.diameter_in, ws.cda_in2 = "BT-99", None, None
        await app.show_session(Session(ws))
        await pilot.pause()
        reason = problem(app, "body-tube")
        assert reason and "unknown body tube 'BT-99'" in reason
        assert "—" in results(app, "2") and "—" not in results(app, "1")
        assert app.query_one("#body-tube").value == "BT-99"

        # Then, on the sample problem afresh: a tube, a typed diameter and another motor.
        ws = sample_problem()
        ws.cda_in2 = None
        await app.show_session(Session(ws))
        await pilot.pause()
        await type_into(pilot, "diameter", "1.325")
        assert app.worksheet.body_tube is None and app.worksheet.diameter_in == 1.325
        assert "(1.325 in.)" in step_text(app, "2")
        app.query_one("#body-tube").value = "BT-50"
        await pilot.pause()
        assert app.worksheet.body_tube == "BT-50" and app.worksheet.diameter_in is None
        assert "(0.976 in.)" in step_text(app, "2")
        # The motor: its catalogue figures, and typed ones in their place.
        await type_into(pilot, "stage-1-motor-weight", "0.6")
        assert app.worksheet.stages[0].motor_weight_oz == 0.6
        # Another delay of the same motor keeps the typed weight...
        app.query_one("#stage-1-motor").value = "A8-5"
        await pilot.pause()
        assert app.worksheet.stages[0].motor_weight_oz == 0.6
        # ...another motor brings its own catalogue figures.
        app.query_one("#stage-1-motor").value = "B6-4"
        await pilot.pause()
        st = app.worksheet.stages[0]
        assert st.motor == "B6-4" and st.motor_weight_oz is None
        assert app.query_one("#stage-1-motor-weight").placeholder == "0.78"
        assert "Engine = B6-4" in step_text(app, "1")
        assert "Figure 7A" in step_text(app, "4")


async def test_editing_a_cluster_and_a_two_stage_worksheet_and_adding_and_removing_stages():
    app = make_app(WORKSHEETS / "gemini-titan.toml")
    async with running(app) as pilot:
        assert "2(0.78 oz.)" in step_text(app, "1")
        assert "W_I = 2.68 oz" in results(app, "1")  # the report: 2.68 oz
        await type_into(pilot, "stage-1-count", "3")
        assert app.worksheet.stages[0].count == 3
        assert "3(0.78 oz.)" in step_text(app, "1")
        assert "W_actual = 6.14 oz" in results(app, "1")
        await app.files.open_file(WORKSHEETS / "two-stage.toml")
        await pilot.pause()
        assert app.query_one("#step-4-2").display
        text = step_text(app, "4.2")
        assert "Stage 2 thrusting" in text and "(C1)" in text and "V_B2 =" in text
        assert app.query_one("#stage-1-airframe").value == "0.45"
        await type_into(pilot, "stage-2-motor-weight", "1.0")
        assert app.worksheet.stages[1].motor_weight_oz == 1.0
        assert "Stage 2: Engine = C6-7" in step_text(app, "1")

        # Then stages added to and taken from the sample problem.
        await app.show_session(Session.new())
        await pilot.pause()
        assert not app.query_one("#step-4-2").display
        await click(pilot, "#add-stage")
        ws = app.worksheet
        assert [s.motor for s in ws.stages] == ["A8-0", "A8-3"]
        assert app.query_one("#step-4-2").display
        assert "S_B2 =" in results(app, "4.2")
        await type_into(pilot, "stage-1-airframe", "0.3")
        assert ws.stages[0].airframe_oz == 0.3
        assert "Booster airframe = 0.3 oz." in step_text(app, "1")
        await click(pilot, "#add-stage")
        assert len(ws.stages) == 3 and app.query_one("#add-stage").disabled
        assert app.query_one("#step-4-3").display
        await click(pilot, "#remove-stage-1")
        assert [s.motor for s in ws.stages] == ["A8-0", "A8-3"]
        assert ws.stages[0].airframe_oz == 0.3
        await click(pilot, "#remove-stage-1")
        assert [s.motor for s in ws.stages] == ["A8-3"]
        assert not app.query_one("#step-4-2").display
        assert "Apogee 550 ft" in summary(app)


def _worksheet(motor, empty=0.43, cda=0.33):
    return Worksheet(title="verdicts", body_tube="BT-20", empty_weight_oz=empty, cd=0.75,
                     cda_in2=cda, stages=[Stage(motor=motor, count=1)])


VERDICTS = [
    (_worksheet("A8-3"), "before", "EJECTS BEFORE APOGEE", "Use instead: A8-5"),
    (_worksheet("A8-5"), "near", "EJECTS NEAR APOGEE", "a good choice of delay"),
    (_worksheet("C6-7", empty=1.5, cda=1.5), "after", "EJECTS AFTER APOGEE", "Use instead: C6-3"),
    (_worksheet("A8-0"), "at-burnout", "EJECTS AT BURNOUT", "Use instead: A8-5"),
    (_worksheet("B6-6", empty=6.0, cda=4.0), "lands", "LANDS BEFORE EJECTION", "Use instead"),
]


async def test_the_delay_verdict_stands_out_and_the_units_switch_works():
    app = make_app()
    async with running(app) as pilot:
        for ws, kind, headline, advice in VERDICTS:
            await app.show_session(Session(ws))
            await pilot.pause()
            assert app.solution.verdict.kind == kind
            verdict = app.query_one("#verdict")
            assert verdict.has_class(f"-{kind}"), kind
            words = shown(app, "#verdict")
            assert headline in words and advice in words, words
            assert "Altitude at ejection:" in words
            assert headline in summary(app)
            assert app.query_one("#summary-verdict").has_class(f"-{kind}")

        # The units switch shows and takes metric, and stores the report's units.
        await app.show_session(Session.new())
        await pilot.press("f4")
        assert app.unit_system == "metric"
        assert app.query_one("#empty-weight").value == "12.19"  # 0.43 oz
        assert "Apogee 167.6 m" in summary(app)  # 549.5 ft, shown as 550 ft = 167.6 m
        assert "12.2 g" in step_text(app, "1")
        assert "g/cm²" in results(app, "3")
        # Typing grams stores ounces.
        await type_into(pilot, "empty-weight", "17.01")
        assert app.worksheet.empty_weight_oz == pytest.approx(0.6, abs=1e-4)
        assert "W_I = 33.2 g" in results(app, "1")  # 1.17 oz
        await type_into(pilot, "site-temperature", "100")
        assert "at most 54.44 °C, not 100" in problem(app, "site-temperature")
        await type_into(pilot, "site-temperature", "15")
        await pilot.press("f4")
        assert app.unit_system == "report"
        assert app.query_one("#empty-weight").value == "0.6"
        assert app.query_one("#site-temperature").value == "59"
        assert "ft" in summary(app)


@pytest.mark.slow  # a long pilot walk: CI runs it (pytest -m slow)
async def test_at_80_by_24_the_summary_stays_in_view_and_help_and_themes_work():
    from tr10tui.app.dialogs import HelpScreen

    app = make_app(WORKSHEETS / "three-stage.toml")
    async with running(app, (80, 24)) as pilot:
        await pilot.press("f1")
        assert isinstance(app.screen, HelpScreen)
        source = app.screen.query_one("#help-text").source
        assert "Instructions" in source or "instructions" in source
        # The table of keys comes from the app's bindings: each key, and what it does.
        for key, words in (("Ctrl+S", "save the worksheet"), ("F2", "new name"),
                           ("F7", "figure for the step you are in"), ("Ctrl+Q", "quit"),
                           ("Ctrl+P", "command palette"), ("Tab / Shift+Tab", "next")):
            assert any(line.startswith(f"| {key} |") and words in line
                       for line in source.splitlines()), key
        await pilot.press("escape")
        assert not isinstance(app.screen, HelpScreen)
        dark = app.theme
        await pilot.press("f6")
        assert app.theme != dark
        await pilot.press("f6")
        assert app.theme == dark
        area = app.query_one("#work-area")
        area.scroll_end(animate=False)
        await pilot.pause()
        assert area.scroll_y > 0
        summary_widget = app.query_one("#summary")
        assert summary_widget.region.y >= 1 and summary_widget.region.height >= 2
        assert app.query_one("#summary-verdict").region.width >= 60
        assert "Apogee 2074 ft" in summary(app)
