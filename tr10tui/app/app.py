"""The workbook app: its keys and commands, the title, and the screens over the work area.

Every action the user can reach is in one table, :data:`ACTIONS`: the key bindings
(and so the footer), the command palette's entries and the F1 help's table of keys
are all made from it.  The work area itself is
:class:`~tr10tui.app.work_area.screen.WorkAreaScreen`; the file dialogs are
:class:`~tr10tui.app.file_actions.FileActions`.
"""

from collections.abc import Coroutine
from functools import partial
from pathlib import Path

from textual import on
from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.reactive import var
from textual.screen import Screen
from textual.worker import Worker

from tr10tui.app.commands import ExamplesProvider
from tr10tui.app.file_actions import FileActions
from tr10tui.app.session import Session
from tr10tui.app.startup import pause_collection, resume_collection, thaw
from tr10tui.app.work_area.screen import WorkAreaScreen
from tr10tui.records import record
from tr10tui.textsafe import visible
from tr10tui.worksheet import Solution
from tr10tui.worksheet import display_units as units
from tr10tui.worksheet.model import Worksheet


@record(frozen=True)
class Action:
    """One thing the user can do: its action, the words for it, and the key (if any)."""

    #: The app's action ("save": :meth:`WorkbookApp.action_save`).
    action: str
    #: Its name in the footer.
    label: str
    #: What it does, in the command palette and the F1 help.
    words: str
    #: Its key ("ctrl+s"), or None for a command of the palette alone.
    key: str | None = None
    #: Its name in the command palette (the footer's label when None).
    title: str | None = None
    #: Shown in the footer.
    footer: bool = True
    #: Offered in the command palette (the quit key is: Textual's own "Quit" runs it).
    palette: bool = True
    priority: bool = False
    #: Opens a dialog: off while another dialog waits for an answer.
    dialog: bool = True

    def binding(self) -> Binding:
        return Binding(self.key, self.action, self.label, show=self.footer, priority=self.priority,
                       tooltip=self.words)


ACTIONS = (
    Action("save", "Save", "save the worksheet (asks for a name the first time)", "ctrl+s"),
    Action("save_as", "Save as", "save the worksheet under a new name", "f2"),
    Action("open", "Open", "open a worksheet file", "ctrl+o"),
    Action("new", "New", "a new worksheet: the report's sample problem", "ctrl+n",
           title="New worksheet"),
    Action("new_blank", "New blank worksheet", "a new worksheet with every input empty"),
    Action("toggle_units", "Units", "units: the report's (oz, ozf, in, ft) or metric "
           "(g, N, mm, m)", "f4"),
    Action("toggle_practice", "Practice", "practice mode on / off: blank results to fill in "
           "and check", "f5", title="Practice mode"),
    Action("add_stage", "Add a stage", "add a booster stage below the others"),
    # The classroom (tr10tui/app/classroom.py): palette commands.
    Action("print_page", "Print a page", "write this worksheet's printed page (the solution B, "
           "the blank work area A, or the answer key) as HTML beside it"),
    Action("practice_problem", "New practice problem", "a new rocket to work out in practice "
           "mode, from a random problem set"),
    Action("help", "Help", "TR-10's instructions for using the graphs, and these keys", "f1"),
    Action("toggle_theme", "Light/dark", "light / dark theme", "f6",
           title="Light or dark", dialog=False),
    Action("figure", "Figure", "the report's figure for the step you are in, with this rocket's "
           "reading", "f7"),
    Action("profile", "Profile", "the flight profile: altitude, velocity, acceleration and drag "
           "against time", "f8", title="Flight profile"),
    Action("ledger", "Assumptions", "what each TR-10 assumption costs: the closed form, today's "
           "motor totals, the real thrust curve, the thinning air", "f10",
           title="Assumptions ledger"),
    Action("studies", "Experiments", "the experiments of Appendix II and the trade studies", "f9",
           title="Experiments and studies"),
    Action("quit", "Quit", "quit (asks first when there are unsaved changes)", "ctrl+q",
           palette=False, priority=True),
)

#: Actions that open a dialog; not offered while another dialog is open.
_DIALOG_ACTIONS = frozenset(a.action for a in ACTIONS if a.dialog)

#: The footer's keys, most important first: it shows those that fit its width (at 120
#: columns all but the last), in the order of ACTIONS.  Every key is in the F1 help.
FOOTER_RANK = ("help", "save", "open", "figure", "profile", "studies", "toggle_units",
               "toggle_practice", "quit", "new", "save_as", "toggle_theme")


class WorkbookApp(App[int]):
    """TR-10's work area for one worksheet at a time."""

    TITLE = "tr10tui"
    # Textual reads a screen's CSS_PATH when the screen is pushed (parsing all the CSS
    # again, ~50 ms), and never for the default screen: the app reads the work area's and
    # the dialogs' (dialogs.Dialog.CSS_PATH) at start-up, with its own, parsed once.
    CSS_PATH = [WorkAreaScreen.CSS_PATH, Path(__file__).with_name("dialogs.tcss")]
    # Focus the first field after the first frame is on screen (the work area does), not before.
    AUTO_FOCUS = None
    COMMANDS = App.COMMANDS | {ExamplesProvider}
    BINDINGS = [a.binding() for a in ACTIONS if a.key]
    FOOTER_RANK = FOOTER_RANK

    #: "report" (oz, in, ft, ft/s) or "metric" (g, mm, m, m/s), for display and entry.
    unit_system: var[str] = var(units.REPORT, init=False)
    #: The worksheet has changes that are not saved (the title ends in " *").
    modified: var[bool] = var(False, init=False)

    def __init__(self, session: Session):
        super().__init__()
        self.session = session
        self.files = FileActions(self)
        self.work_area = WorkAreaScreen(session)

    def get_default_screen(self) -> Screen:
        return self.work_area

    # The work area's state, for the screens opened over it.
    @property
    def worksheet(self) -> Worksheet:
        return self.session.worksheet

    @property
    def base_dir(self):
        return self.session.base_dir

    @property
    def solution(self) -> Solution:
        return self.work_area.solution

    def on_load(self) -> None:
        # No garbage collection from here until the work area is all on screen (it resumes
        # it then, or on_unmount does): tr10tui.app.startup says why.
        pause_collection()

    def on_unmount(self) -> None:
        resume_collection()
        thaw()  # what the start froze can be collected again

    def on_mount(self) -> None:
        # The user's motor folder is scanned once the whole work area is on screen (the
        # work area's _started), and a bad file in it is said then.
        self._show_title()

    # ------------------------------------------------------------------ the worksheet

    def watch_modified(self, modified: bool) -> None:
        self._show_title()

    def _show_title(self) -> None:
        # A file's name and a title may hold control characters: shown visible, never obeyed.
        self.title = visible(self.session.file_label) + (" *" if self.modified else "")
        self.sub_title = visible(self.session.worksheet.title) or "untitled"

    @on(WorkAreaScreen.Edited)
    def _edited(self) -> None:
        self.modified = True
        self._show_title()  # the rocket's name may have changed

    def mark_modified(self) -> None:
        """Call after changing the worksheet's tables from outside the work area
        (a study screen's flights): marks unsaved changes and solves again."""
        self.work_area.recompute()
        self.modified = True

    def saved(self) -> None:
        """The worksheet was just saved (to ``session.path``)."""
        self.modified = False
        self._show_title()

    async def show_session(self, session: Session) -> None:
        """Show ``session`` (another file, or a new worksheet) in place of the current one."""
        self.session = session
        await self.work_area.show_session(session)
        self.modified = False
        self._show_title()

    # ------------------------------------------------------------------ keys and commands

    def check_action(self, action: str, parameters) -> bool | None:
        # One question at a time: while a dialog waits for an answer, the keys that
        # would open another are off (the help screen and the palette do not count);
        # off, not gone: the footer keeps them, dimmed (None), and shows them on again
        # when the dialog's work is done (_dialog_done).
        if action in _DIALOG_ACTIONS and self.dialog_open():
            return None
        return True

    def dialog_open(self) -> bool:
        return any(w.group == "dialog" and not w.is_finished for w in self.workers)

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.worker.group == "dialog" and event.worker.is_finished:
            self._dialog_done()

    def _dialog_done(self) -> None:
        """A dialog's work is done (a file opened, a save, a cancel): its keys are on again."""
        stack = self.screen_stack
        if self._exit or not stack:  # quitting: no screen to show them on
            return
        self.work_area.refresh_bindings()
        if stack[-1] is not self.work_area:
            stack[-1].refresh_bindings()

    def _dialog(self, job: Coroutine) -> None:
        self.run_worker(job, group="dialog", exclusive=True)

    def get_system_commands(self, screen: Screen):
        from tr10tui.app.dialogs import key_name

        yield from super().get_system_commands(screen)
        for a in ACTIONS:
            if a.palette:
                words = a.words[0].upper() + a.words[1:]
                yield SystemCommand(a.title or a.label,
                                    f"{words} ({key_name(a.key)})" if a.key else words,
                                    partial(self.run_action, a.action))
        from tr10tui.app.studies import STUDIES  # plots load on first use, not at start-up

        for key, title, help_text, _cls in STUDIES:
            yield SystemCommand(title, help_text, lambda key=key: self.action_studies(key))

    def help_keys(self) -> list[tuple[str, str]]:
        """The F1 help's keys: (key, what it does), from the bindings, and the palette's."""
        from tr10tui.app.dialogs import key_name

        keys = [(key_name(b.key), b.tooltip) for b in self.BINDINGS]
        keys.append((key_name(self.COMMAND_PALETTE_BINDING),
                     "command palette: actions and the report's examples"))
        return keys

    # ------------------------------------------------------------------ actions

    def action_save(self) -> None:
        self._dialog(self.files.save())

    def action_save_as(self) -> None:
        self._dialog(self.files.save(ask=True))

    def action_open(self) -> None:
        self._dialog(self.files.open())

    def action_new(self) -> None:
        self._dialog(self.files.new())

    def action_new_blank(self) -> None:
        self._dialog(self.files.new_blank())

    def action_quit(self) -> None:
        self._dialog(self.files.quit())

    def open_example(self, path) -> None:
        """Open a bundled example as a new worksheet (the command palette's examples)."""
        self._dialog(self.files.open_example(path))

    def action_toggle_units(self) -> None:
        self.unit_system = units.METRIC if self.unit_system == units.REPORT else units.REPORT

    def action_toggle_practice(self) -> None:
        self.work_area.toggle_practice()

    def action_print_page(self) -> None:
        from tr10tui.app.classroom import print_page

        self._dialog(print_page(self))

    def action_practice_problem(self) -> None:
        from tr10tui.app.classroom import practice_problem

        self._dialog(practice_problem(self))

    async def action_add_stage(self) -> None:
        await self.work_area.add_stage()

    async def action_help(self) -> None:
        from tr10tui.app.dialogs import HelpScreen

        await self.push_screen(HelpScreen(self.help_keys()))

    def action_toggle_theme(self) -> None:
        self.theme = "textual-light" if self.theme == "textual-dark" else "textual-dark"

    def action_figure(self) -> None:
        """Open the report's figure for the focused step (Figure 5A, 11A, ...)."""
        from tr10tui.app.figures import FigureScreen

        screen = FigureScreen.for_step(self.solution, self.work_area.step_holding(self.focused))
        if screen is None:  # a step that reads no chart: the burnout chart
            screen = FigureScreen.for_step(self.solution, "4")
        if screen is None:
            self.notify("No chart can be drawn until the worksheet's problems are corrected.",
                        severity="warning")
            return
        if self.work_area.practice.on:  # the rocket's reading would give the answers away
            screen = FigureScreen(None, screen.figure)
        self.push_screen(screen)

    def action_profile(self) -> None:
        """Open the flight profile from lift-off to ejection."""
        from tr10tui.app.figures import ProfileScreen

        if not self.solution.ok:
            self.notify("The flight profile needs a worksheet without problems: "
                        + self.solution.first_problem(), severity="warning")
            return
        if self.work_area.practice.on:
            self.notify("The flight profile would give the answers away: leave practice mode "
                        "(F5) to see it.", severity="warning")
            return
        self.push_screen(ProfileScreen(self.solution, base_dir=self.base_dir))

    def action_ledger(self) -> None:
        """Open the assumptions ledger (computed in a worker when it opens)."""
        from tr10tui.app.ledger_screen import LedgerScreen

        if not self.solution.ok:
            self.notify("The assumptions ledger needs a worksheet without problems: "
                        + self.solution.first_problem(), severity="warning")
            return
        self.push_screen(LedgerScreen(self.solution, self.base_dir, self.unit_system))

    def action_studies(self, key: str | None = None) -> None:
        """Open the experiments and trade studies (a menu, or study ``key``)."""
        from tr10tui.app.studies import open_study

        open_study(self, self.worksheet, self.base_dir, key=key, on_change=self.mark_modified)
