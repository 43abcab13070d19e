"""The work area screen: TR-10's numbered steps for one worksheet, filled in as you type.

A thin layer over :mod:`tr10tui.worksheet`: every keystroke stores the typed text
in the worksheet (a number in the report's units, or the text itself when it is
not a number), :meth:`~tr10tui.app.session.Session.solve` fills in the steps, and
the widgets show them.  There is no physics here.

The layout follows the width (:mod:`tr10tui.app.work_area.layout`): one column of the
inputs then the steps below 120 columns, the inputs and the steps side by side from 120,
and from 160 a third pane with the focused step's figure or the flight profile.  The
summary stays in view above them at every size.

What a keystroke costs is kept small: the field calls :meth:`WorkAreaScreen.field_typed`
directly, the summary and the fields' problems are shown at once, and the steps (and the
figure pane) after the next frame (a burst of keys is solved once a frame).  The whole
work area is mounted before the first frame, each step made with what it shows: the first
frame is the complete one (mounting the part below the fold after it cost a second round
of layout, and the frame that shows the screen as it stays came some 150 ms later).  Then
the user's motor folder is scanned.  Widgets are styled once, as they mount
(cached.StyledWhenMounted).
"""

from pathlib import Path

from textual import events, on
from textual.containers import ScrollableContainer, Vertical, VerticalScroll
from textual.message import Message
from textual.reactive import var
from textual.screen import Screen

from tr10tui.app.session import Session
from tr10tui.app.startup import resume_collection
from tr10tui.app.work_area import text
from tr10tui.app.work_area.cached import CachedStatic
from tr10tui.app.work_area.choice import Choice
from tr10tui.app.work_area.field import Field, FieldInput, number_field, unit_label
from tr10tui.app.work_area.footer import KeysFooter
from tr10tui.app.work_area.layout import CLASSES, NARROW, WIDER, InputGroup, layout_for
from tr10tui.app.work_area.pickers import (
    EVERY_STAGE,
    NOTHING,
    TubeChoice,
    booster_for,
    catalogue_tube,
    set_stage_motor,
    user_motors,
)
from tr10tui.app.work_area.practice import Practice, PracticeRow, focus_answer
from tr10tui.app.work_area.press import PressLine
from tr10tui.app.work_area.stage_editor import StageEditor
from tr10tui.app.work_area.step_view import StepView
from tr10tui.app.work_area.summary import Summary
from tr10tui.app.work_area.title_bar import TitleBar
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet import fields
from tr10tui.worksheet.checks import data_set_of
from tr10tui.worksheet.limits import DEFAULT_ROD_LENGTH_FT
from tr10tui.worksheet.model import Stage
from tr10tui.worksheet.solve import MAX_STAGES

#: The step views, top to bottom ("4.2", "4.3": upper stages).
STEP_NUMBERS = ("1", "2", "3", "4", "4.2", "4.3", "5", "6", "7", "8")
#: The pause in typing or tabbing after which the figure pane draws [s].
FIGURE_PAUSE_S = 0.15
#: The worksheet paths of the catalogue figures a stage may override.
_OVERRIDE_PATHS = tuple(attr for attr, _ in fields.OVERRIDES)


class WorkAreaScreen(Screen):
    """TR-10's work area for the worksheet of a :class:`~tr10tui.app.session.Session`."""

    CSS_PATH = Path(__file__).with_name("work_area.tcss")

    #: "narrow", "wide" or "wider" (:mod:`~tr10tui.app.work_area.layout`), from the width.
    layout_mode: var[str] = var(NARROW, init=False)

    class Edited(Message):
        """The user changed the worksheet here (the app marks it modified)."""

    def __init__(self, session: Session):
        super().__init__()
        self.session = session
        self.solution = session.solve()
        self.practice = Practice(lambda: self.solution, session.worksheet.practice)
        self._views: dict[str, StepView] = {}
        self._fields: list[Field] = []
        self._editors: list[StageEditor] = []
        self._steps_due = False
        self._resumed = False
        self._first_frame_shown = False
        #: The figure pane (from 160 columns), made the first time the screen is that wide.
        self._figure_pane = None
        self._figure_timer = None

    @property
    def system(self) -> str:
        """The units shown and typed: the app's (report or metric)."""
        return self.app.unit_system

    # ------------------------------------------------------------------ layout

    def compose(self):
        ws, system = self.session.worksheet, self.system

        def number(label, path, unit, input_id, **kwargs):
            return number_field(label, path, fields.get(ws, path), unit, input_id, system, **kwargs)

        self._summary = Summary(id="summary")
        title = Field("Rocket", FieldInput("title", value=ws.title, id="title"), path="title",
                      id="title-field", bare=True)
        rocket = [title, number("Rocket empty weight", "rocket.empty_weight_oz", "oz",
                                "empty-weight", hint="without motors")]
        self._tube = TubeChoice(ws.body_tube, id="body-tube")
        self._tube_field = Field("Body tube", self._tube, path="rocket.body_tube")
        self._diameter = number("Body diameter", "rocket.diameter_in", "in", "diameter")
        self._cd = number("Drag coefficient C_D", "rocket.cd", "", "cd")
        self._cda = number("C_DA (typed)", "rocket.cda_in2", "in²", "cda")
        self._drag_note = CachedStatic("", id="drag-note")
        drag = (self._tube_field, self._diameter, self._cd, self._cda)
        self._temperature = number("Launch temperature", "site.temperature_f", "°F",
                                   "site-temperature", placeholder=_standard_temperature(system),
                                   hint=text.standard_temperature_hint(system))
        self._rod = number("Launch-rod length", "site.rod_length_ft", "ft", "site-rod",
                           placeholder=_default_rod(system),
                           hint=text.rod_hint(DEFAULT_ROD_LENGTH_FT, system))
        site = [number("Launch-site altitude", "site.altitude_ft", "ft", "site-altitude",
                       placeholder="0", hint="blank: sea level"),
                self._temperature, self._rod]
        self._editors = self._stage_editors()
        self._add_stage = PressLine("Add a stage below (a booster)", id="add-stage")
        self._other_problems = CachedStatic("", id="other-problems")
        self._static_fields = [*rocket, *drag, *site]
        self._fields = self._static_fields + [f for e in self._editors for f in e.fields]
        parts = {"rocket": rocket,
                 "motors": (Vertical(*self._editors, id="stages"), self._add_stage,
                            self._other_problems),
                 "drag": (*drag, self._drag_note), "site": site}
        self._groups = {name: InputGroup(step, heading, *parts[name], id=f"{name}-inputs")
                        for name, step, heading in text.INPUT_GROUPS}
        self._views = {n: StepView(n) for n in STEP_NUMBERS}
        # The fields' hints, marks and problems, set before they are mounted: a class a
        # mounted field gains or loses styles it again (tr10tui.app.work_area.cached).
        self._fill_tube_placeholder()
        self._show_problems()
        # The layout of the width the app starts at, before anything is styled (a class
        # set later styles every widget again).
        self.set_reactive(WorkAreaScreen.layout_mode, layout_for(self.app.size.width))
        self.add_class(*CLASSES[self.layout_mode])
        yield TitleBar(icon="▲")
        yield self._summary
        with ScrollableContainer(id="work-area"):
            yield VerticalScroll(*self._groups.values(), id="inputs", can_focus=False)
            yield VerticalScroll(*(self._views[n] for n in STEP_NUMBERS), id="steps",
                                 can_focus=False)
        yield KeysFooter()

    def _stage_editors(self) -> list[StageEditor]:
        stages = self.session.worksheet.stages
        return [StageEditor(k, len(stages), st, self.system, self._data_set)
                for k, st in enumerate(stages, start=1)]

    def _data_set(self) -> str:
        """The worksheet's motor data set ("current" or "report"), as the stages read it."""
        return data_set_of(self.session.worksheet)

    def on_mount(self) -> None:
        self.watch(self.app, "unit_system", self._units_changed, init=False)
        self.show_solution()
        self.call_after_refresh(self._after_first_frame)

    def on_screen_resume(self, event: events.ScreenResume) -> None:
        # Textual styles every widget again when a screen comes to the front.  The first
        # time is at start-up, just after each widget was styled as it mounted: skip it
        # (a fifth of the work before the first frame).  Runs before Screen's own.
        if not self._resumed:
            self._resumed = True
            event.refresh_styles = False

    async def _after_first_frame(self) -> None:
        """The figure pane when the screen is that wide, the focus on the rocket's name, and
        then the rest of the start (:meth:`_started`)."""
        self._first_frame_shown = True
        self.call_after_refresh(self._started)
        if self.layout_mode == WIDER:
            await self._mount_figure_pane()
        if self.focused is None and self.is_current:
            self.query_one("#title").focus()

    def _started(self) -> None:
        """The whole work area is on screen: the garbage collector runs again (it waited,
        tr10tui.app.startup), and the user's motor folder is scanned (it reads .eng files
        with numpy): its motors join the motor picker's list, a bad file is said in words."""
        resume_collection(freeze=True)
        for problem in user_motors().problems:  # a bad file in the motor folder: say so
            self.app.notify(problem, title="Motor folder", severity="warning", timeout=10)

    # ------------------------------------------------------------------ the width

    def on_resize(self, event: events.Resize) -> None:
        self.layout_mode = layout_for(event.size.width)

    async def watch_layout_mode(self, old: str, new: str) -> None:
        for name in ("-wide", "-wider"):
            self.set_class(name in CLASSES[new], name)
        if new == WIDER and self._figure_pane is None and self._first_frame_shown:
            await self._mount_figure_pane()
        elif new == WIDER:
            self._show_figure()

    async def _mount_figure_pane(self) -> None:
        # Loaded here, not at start-up: the plots cost nothing below 160 columns.
        from tr10tui.app.work_area.figure_pane import FigurePane

        self._figure_pane = FigurePane(id="figure-pane")
        await self.query_one("#work-area").mount(self._figure_pane)
        self._show_figure()

    def _show_figure(self) -> None:
        """Show the focused step's figure (or the flight profile) in the figure pane, now."""
        if self._figure_timer is not None:
            self._figure_timer.stop()
            self._figure_timer = None
        pane = self._figure_pane
        if pane is not None and self.layout_mode == WIDER:
            pane.show(self.solution, self.step_holding(self.focused), self.system)

    def _figure_soon(self) -> None:
        """Show the figure once the keys or the Tabs stop for :data:`FIGURE_PAUSE_S`: a
        burst of them draws the plot once, not at every key."""
        if self._figure_pane is None:
            return
        if self._figure_timer is not None:
            self._figure_timer.stop()
        self._figure_timer = self.set_timer(FIGURE_PAUSE_S, self._show_figure)

    def on_descendant_focus(self, event: events.DescendantFocus) -> None:
        self._figure_soon()

    # ------------------------------------------------------------------ showing the solution

    def recompute(self) -> None:
        """Solve the worksheet again and show the result (every edit ends here): the summary
        and the fields' problems at once, the steps after the next frame."""
        self.solution = self.session.solve()
        self.practice.keep(self.session.worksheet)  # the score against the new inputs
        self._show_problems()
        self._summary.show(self.solution, self.system, self.practice)
        if not self._steps_due:
            self._steps_due = True
            self.call_after_refresh(self._show_steps)

    def show_solution(self) -> None:
        """Show the current solution everywhere, now."""
        self._show_problems()
        self._show_steps()
        self._summary.show(self.solution, self.system, self.practice)

    def _show_drag_hints(self) -> None:
        """While a C_DA is typed, C_D, the tube and the diameter say they are not used."""
        ws = self.session.worksheet
        typed = text.cda_typed(ws)
        tube = catalogue_tube(ws.body_tube)
        hints = text.drag_hints(typed, tube.name if tube is not None else None)
        for f in (self._cd, self._cda, self._tube_field, self._diameter):
            f.set_hint(hints[f.path])
            f.set_unused(typed and f is not self._cda)
        self._drag_note.show(text.CDA_TYPED_NOTE if typed else "")

    def _show_problems(self) -> None:
        self._show_drag_hints()
        sol, system = self.solution, self.system
        shown = set()
        for f in self._fields:
            problem = sol.problem_for(f.path)
            f.set_problem(units.convert_message(problem.message, system) if problem else None)
            shown.add(f.path)
        other = [p for p in sol.problems if p.field not in shown]
        self._other_problems.show("\n".join("⚠ " + units.convert_message(p.message, system)
                                            for p in other))

    def _show_steps(self) -> None:
        self._steps_due = False
        sol, system, n = self.solution, self.system, len(self.session.worksheet.stages)
        for number, view in self._views.items():
            step = text.shown_step(sol, number, n)
            view.display = step is not None
            if step is not None:
                view.show(step, system, self.practice)
        self._figure_soon()

    def step_holding(self, widget) -> str:
        """The number of the step holding ``widget``, or whose inputs it is ("4" when none)."""
        for node in widget.ancestors_with_self if widget is not None else ():
            if isinstance(node, (StepView, InputGroup)):
                return node.number
        return "4"

    # ------------------------------------------------------------------ typing

    def edited(self) -> None:
        """The worksheet changed here: solve it again, and tell the app."""
        self.recompute()
        self.post_message(self.Edited())

    def field_typed(self, entry: FieldInput, typed: str) -> None:
        """A keystroke in an entry field (called by the field itself)."""
        ws = self.session.worksheet
        value = typed if entry.path == "title" else units.parse_input(typed, entry.unit, self.system)
        if fields.same(fields.get(ws, entry.path), value):
            return
        if entry.path == "rocket.diameter_in" and ws.body_tube and isinstance(value, float):
            self._typed_diameter(value)
        fields.set_value(ws, entry.path, value)
        if entry.path.endswith(_OVERRIDE_PATHS):
            for editor in self._editors:
                editor.show_override_hints(self.system)
        self.edited()

    def _typed_diameter(self, value: float) -> None:
        """A typed diameter other than the picked tube's: the typed one wins."""
        tube = catalogue_tube(self.session.worksheet.body_tube)
        if tube is not None and abs(tube.diameter_in - value) <= 5e-4:
            return
        self.session.worksheet.body_tube = None
        self._tube.show_tube(None)
        self._fill_tube_placeholder()

    @on(Choice.Changed, "#body-tube")
    def _tube_picked(self, event: Choice.Changed) -> None:
        ws = self.session.worksheet
        value = event.value
        if value == ws.body_tube:
            return
        if value is None:
            # From a tube to a typed diameter: start from the tube's diameter.
            old = catalogue_tube(ws.body_tube)
            if ws.diameter_in is None and old is not None:
                ws.diameter_in = old.diameter_in
        else:
            ws.diameter_in = None
        ws.body_tube = value
        self._diameter.control.show_text(units.input_text(ws.diameter_in, "in", self.system))
        self._fill_tube_placeholder()
        self.edited()
        if value is None:  # a typed diameter: the focus goes where it is typed
            self.call_after_refresh(self._diameter.control.focus)

    def _fill_tube_placeholder(self) -> None:
        tube = catalogue_tube(self.session.worksheet.body_tube)
        entry = self._diameter.control
        entry.placeholder = "" if tube is None else units.input_text(tube.diameter_in, "in", self.system)
        self._show_drag_hints()

    @on(Choice.Changed, ".motor-select")
    def _motor_picked(self, event: Choice.Changed) -> None:
        select, value = event.choice, event.value
        pick, select.picked = select.picked, None
        changed = set_stage_motor(self.session.worksheet, select.stage, value, pick)
        if changed == NOTHING:
            return
        for editor in (self._editors if changed == EVERY_STAGE else [self._editors[select.stage - 1]]):
            editor.refill(self.system)
        self.edited()

    # ------------------------------------------------------------------ stages

    @on(PressLine.Pressed, "#add-stage")
    async def _add_pressed(self) -> None:
        await self.add_stage()

    @on(PressLine.Pressed, ".remove-stage")
    async def _remove_pressed(self, event: PressLine.Pressed) -> None:
        await self.remove_stage(int(str(event.control.id).rsplit("-", 1)[1]))

    async def add_stage(self) -> None:
        """A new first stage (a booster) under the stages there are."""
        stages = self.session.worksheet.stages
        if len(stages) >= MAX_STAGES:
            self.notify(f"TR-10's method covers up to {MAX_STAGES} stages.", severity="warning")
            return
        stages.insert(0, Stage(motor=booster_for(stages[0].motor if stages else None), count=1))
        await self._rebuild_stages()
        self.edited()
        self.query_one("#stage-1-motor").focus()

    async def remove_stage(self, k: int) -> None:
        stages = self.session.worksheet.stages
        if len(stages) <= 1 or not 1 <= k <= len(stages):
            return
        del stages[k - 1]
        if len(stages) == 1 and not stages[0].airframe_oz:
            stages[0].airframe_oz = None  # a single stage drops no airframe: no 0 field left
        await self._rebuild_stages()
        self.edited()
        self.query_one(f"#stage-{min(k, len(stages))}-motor").focus()

    async def _rebuild_stages(self) -> None:
        box = self.query_one("#stages")
        await box.remove_children()
        self._editors = self._stage_editors()
        self._fields = self._static_fields + [f for e in self._editors for f in e.fields]
        await box.mount_all(self._editors)
        self._add_stage.disabled = len(self.session.worksheet.stages) >= MAX_STAGES

    # ------------------------------------------------------------------ another worksheet

    async def show_session(self, session: Session) -> None:
        """Show ``session``'s worksheet in place of the current one."""
        self.session = session
        self.practice.restore(session.worksheet.practice)
        ws, system = session.worksheet, self.system
        n = len(ws.stages)
        if len(self._editors) == n and all(self._editors[k - 1].fits(k, n, st)
                                           for k, st in enumerate(ws.stages, start=1)):
            for editor, st in zip(self._editors, ws.stages, strict=True):
                editor.show_stage(st, system)  # the same fields: no need to make them again
        else:
            await self._rebuild_stages()
        for f in self._static_fields:
            control = f.control
            if isinstance(control, FieldInput):
                control.show_text(ws.title if control.path == "title"
                                  else units.input_text(fields.get(ws, control.path), control.unit,
                                                        system))
        self._tube.show_tube(ws.body_tube)
        self._fill_tube_placeholder()
        self.solution = session.solve()
        self.show_solution()
        for pane in ("#work-area", "#inputs", "#steps"):
            self.query_one(pane).scroll_home(animate=False)

    # ------------------------------------------------------------------ units and practice

    def _units_changed(self, system: str) -> None:
        ws = self.session.worksheet
        for f in self._static_fields:
            control = f.control
            if isinstance(control, FieldInput) and control.path != "title":
                control.show_text(units.input_text(fields.get(ws, control.path), control.unit, system))
                f.set_unit(unit_label(control.unit, system))
        for editor in self._editors:
            for f in editor.fields:
                if isinstance(f.control, FieldInput):
                    f.control.show_text(units.input_text(fields.get(ws, f.control.path),
                                                         f.control.unit, system))
            editor.refill(system)
        self._temperature.control.placeholder = _standard_temperature(system)
        self._temperature.set_hint(text.standard_temperature_hint(system))
        self._rod.control.placeholder = _default_rod(system)
        self._rod.set_hint(text.rod_hint(DEFAULT_ROD_LENGTH_FT, system))
        self._fill_tube_placeholder()
        self.show_solution()

    def toggle_practice(self) -> None:
        """Practice mode on or off (F5); on, the first answer not yet done takes the focus."""
        self.practice.on = not self.practice.on
        self.practice.focus_pending = self.practice.on
        self.show_solution()

    @on(PracticeRow.Typed)
    def _answer_typed(self, event: PracticeRow.Typed) -> None:
        q = self.practice.quantity(*event.key)
        if q is not None and self.practice.typed(event.key[0], q, event.text, self.system):
            self._practised()

    @on(PracticeRow.Checked)
    def _answer_checked(self, event: PracticeRow.Checked) -> None:
        q = self.practice.quantity(*event.key)
        if q is None:
            return
        self.practice.check(event.key[0], q, self.system)
        self._practised()
        if self.practice.done(event.key[0], q):  # right (or the report's): the next answer
            focus_answer(self, self.practice, after=event.row)

    @on(PracticeRow.Revealed)
    def _answer_revealed(self, event: PracticeRow.Revealed) -> None:
        self.practice.reveal(*event.key)
        self._practised()

    def _practised(self) -> None:
        """An answer changed: the steps (an answer may let later working show), the summary,
        and the worksheet's [practice] table (a change to save)."""
        self._show_steps()
        self._summary.show(self.solution, self.system, self.practice)
        if self.practice.keep(self.session.worksheet):
            self.post_message(self.Edited())


def _standard_temperature(system: str) -> str:
    """The temperature field's placeholder: the report's standard day, in ``system``'s units."""
    return units.input_text(text.STANDARD_TEMPERATURE_F, "°F", system)


def _default_rod(system: str) -> str:
    """The rod field's placeholder: the common 3 ft rod, in ``system``'s units."""
    return units.input_text(DEFAULT_ROD_LENGTH_FT, "ft", system)

