"""An entry field draws its label, unit and hint around its one child, the control, in the
columns the CSS gives the control's margins, and grows to the lines its text needs."""

import textwrap

from textual.app import App
from textual.screen import Screen

from tests.helpers.app import running, until
from tr10tui.app.work_area.field import Field, FieldInput

CSS = """
Field { height: auto; }
Field > FieldInput { width: 10; margin: 0 6 0 20; }
"""

HINT = "the average thrust over the burn, total impulse divided by burn time, from the catalogue"


class FieldScreen(Screen):
    """A screen as the work area is to its fields: told what is typed."""

    def __init__(self, make_field):
        super().__init__()
        self.make_field = make_field

    def compose(self):
        yield self.make_field()

    def field_typed(self, entry, text: str) -> None:
        pass


class OneField(App):
    CSS = CSS

    def get_default_screen(self):
        return FieldScreen(lambda: Field("Average thrust T", FieldInput("stage[1].thrust_oz", "ozf", value="28",
                                                   id="thrust"),
                    path="stage[1].thrust_oz", unit="ozf", hint=HINT))


def _rows(field) -> list[str]:
    return field.render().plain.split("\n")


async def test_the_columns_are_the_controls_margins_and_the_hint_wraps_in_its_own():
    app = OneField()
    async with running(app, (80, 10)) as pilot:
        field = app.query_one(Field)
        assert field.control.region.x == 20 and field.control.region.width == 10
        rows = _rows(field)
        hint_width = 80 - 20 - 10 - 6
        expected = textwrap.wrap(HINT, hint_width)
        assert len(rows) == len(expected) == field.region.height
        assert rows[0][:20].rstrip() == "Average thrust T"
        assert rows[0][30:36] == " ozf  "  # the unit in the control's right margin
        assert [r[36:].rstrip() for r in rows] == expected
        assert all(r[:36].strip() == "" for r in rows[1:])  # under label and control: blank
        assert all(len(r) <= 80 for r in rows)

        # A problem in place of the hint: marked, and the field grows to hold it.
        field.set_problem("a number, please: " + "ozf " * 40)
        await pilot.pause()
        rows = _rows(field)
        assert rows[0][36:].startswith("⚠ a number, please:")
        assert field.region.height == len(rows) == len(
            textwrap.wrap("⚠ a number, please: " + "ozf " * 40, hint_width))
        assert field.has_class("-bad")
        field.set_problem(None)
        await pilot.pause()
        assert field.region.height == len(expected)


async def test_too_narrow_for_a_hint_column_the_hint_goes_under_the_control():
    app = OneField()
    async with running(app, (44, 12)) as pilot:  # 44 - 36 = 8 columns: fewer than 12
        field = app.query_one(Field)
        rows = _rows(field)
        assert rows[0][:20].rstrip() == "Average thrust T" and rows[0][36:].strip() == ""
        assert [r[20:].rstrip() for r in rows[1:]] == textwrap.wrap(HINT, 44 - 20)
        assert field.region.height == len(rows)
        assert all(len(r) <= 44 for r in rows)
        await pilot.resize_terminal(80, 12)
        await until(pilot, lambda: field.region.width == 80, "the field laid out at 80 columns")
        assert field.region.height == len(textwrap.wrap(HINT, 80 - 36))


async def test_a_bare_field_has_its_label_alone():
    class Bare(App):
        CSS = "Field { height: auto; }  Field > FieldInput { width: 30; margin: 0 0 0 12; }"

        def get_default_screen(self):
            return FieldScreen(lambda: Field("Rocket", FieldInput("title", value="Alpha"), path="title",
                                     bare=True, unit="oz", hint="not shown"))

    app = Bare()
    async with running(app, (60, 5)):
        field = app.query_one(Field)
        assert _rows(field) == ["Rocket".ljust(12) + " " * 30] and field.region.height == 1
        assert field.unit == "" and field.info == ""
