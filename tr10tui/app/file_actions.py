"""Save, save as, open, new and quit: the dialogs behind Ctrl+S, F2, Ctrl+O, Ctrl+N and Ctrl+Q.

Each runs as a worker of the app (a dialog waits for its answer there), one at a
time; replacing a worksheet with unsaved changes asks first (:meth:`FileActions.may_discard`).
The dialogs are imported when the first one opens: their widgets (a directory tree,
Markdown) would cost the start-up ~35 ms.

Ctrl+O opens an OpenRocket design (``.ork``) too: the motor configuration picked in a
dialog becomes a new worksheet the way ``tr10tui import-ork`` writes it
(:mod:`tr10tui.openrocket.as_worksheet`), its notes kept as comments; saving asks for
a name beside the design (``DESIGN-CONFIG.toml``) and never writes the design.  A
design that cannot be read, or a configuration that cannot be a worksheet, is refused
in a message: nothing is written and the worksheet open stays as it was.
"""

from pathlib import Path
from typing import TYPE_CHECKING

from tr10tui.app.session import Session
from tr10tui.errors import Tr10Error, WorksheetFileError
from tr10tui.records import record

if TYPE_CHECKING:
    from tr10tui.app.app import WorkbookApp


def unsaved_changes(name: str, doing: str):
    """The question asked before a worksheet with unsaved changes is replaced."""
    from tr10tui.app.dialogs import ChoiceScreen

    return ChoiceScreen(
        "Unsaved changes",
        f"{name} has changes that are not saved. Save them before {doing}?",
        [("Save", "save", "primary"), ("Discard changes", "discard", "error"),
         ("Cancel", "cancel", "default")],
    )


@record(eq=False)
class DesignSession(Session):
    """A worksheet imported from an OpenRocket design, not saved yet."""

    #: The design it came from (never written).
    design: Path | None = None
    #: The name Save offers beside the design ("DESIGN-CONFIG.toml").
    design_name: str | None = None

    def suggested_name(self) -> str:
        if self.path is None and self.design is not None and self.design_name:
            return str(self.design.parent / self.design_name)
        return super().suggested_name()


class FileActions:
    """The file dialogs of one workbook app."""

    def __init__(self, app: "WorkbookApp"):
        self.app = app

    async def save(self, ask: bool = False) -> bool:
        """Save (asking for a name when there is none, or ``ask``); True when saved."""
        from tr10tui.app.dialogs import ChoiceScreen, MessageScreen, PathScreen

        app, session = self.app, self.app.session
        why = session.unsaveable(app.solution, app.unit_system)
        if why:
            await app.push_screen_wait(MessageScreen("Not saved", why))
            return False
        path = session.path
        if ask or path is None:
            typed = await app.push_screen_wait(PathScreen("Save worksheet as", session.suggested_name()))
            if not typed:
                return False
            path = Path(typed).expanduser()
            if not path.is_absolute():
                path = Path.cwd() / path
            if not path.suffix:
                path = path.with_suffix(".toml")
            if path.suffix.lower() == ".ork":
                await app.push_screen_wait(MessageScreen(
                    "Not saved", f"{path.name} is an OpenRocket design: a worksheet is saved as a "
                    ".toml file, and no design is ever written. Save again with a .toml name."))
                return False
            if path.exists() and path != session.path:
                choice = await app.push_screen_wait(ChoiceScreen(
                    "Replace the file?", f"{path} exists already. Replace it with this worksheet?",
                    [("Replace", "replace", "error"), ("Cancel", "cancel", "default")]))
                if choice != "replace":
                    return False
        if session.drop_stale_readings():
            app.notify("The report's readings no longer fit this rocket and were left out.",
                       timeout=4)
        moved = session.base_dir != path.parent
        try:
            session.write(path)
        except WorksheetFileError as err:
            await app.push_screen_wait(MessageScreen(
                "Not saved",
                f"{err}.\n\nThe worksheet is still open here with everything you typed; "
                "try Save as (F2) to put it somewhere else."))
            return False
        if moved:  # motor files are found beside the file now
            app.work_area.recompute()
        app.saved()
        app.notify(f"Saved {path.name}", timeout=2)
        return True

    async def may_discard(self, doing: str) -> bool:
        """True when the current worksheet may be replaced (saved, discarded, or unchanged)."""
        app = self.app
        if not app.modified:
            return True
        name = app.session.path.name if app.session.path else "The new worksheet"
        choice = await app.push_screen_wait(unsaved_changes(name, doing))
        if choice == "save":
            return await self.save()
        return choice == "discard"

    async def open(self) -> None:
        """Ctrl+O: pick a file (from the worksheet's folder) and open it: a worksheet, or
        an OpenRocket design (:meth:`open_design`)."""
        from tr10tui.app.dialogs import OpenScreen

        if not await self.may_discard("opening another worksheet"):
            return
        session = self.app.session
        here = session.path or getattr(session, "design", None)
        chosen = await self.app.push_screen_wait(OpenScreen(here.parent if here else Path.cwd()))
        if chosen:
            path = Path(chosen)
            if path.suffix.lower() == ".ork":
                await self.open_design(path)
            else:
                await self.open_file(path)

    async def open_design(self, path: Path, config: int | None = None) -> bool:
        """Import motor configuration ``config`` (1-based; None: asked in a dialog when there
        are several) of the OpenRocket design ``path`` as a new worksheet.

        A design that cannot be read, or a configuration that cannot be a worksheet, is
        reported in a message; nothing is written and the current worksheet stays.
        """
        from tr10tui.app.dialogs import ConfigScreen, MessageScreen
        from tr10tui.openrocket import design_to_worksheets, read_ork
        from tr10tui.openrocket.as_worksheet import imported_worksheet, refusal, worksheet_name

        app = self.app
        kept = "\n\nNothing was written, and the worksheet you had open is unchanged."
        try:
            design = read_ork(path)
            imported = design_to_worksheets(design)
        except Tr10Error as err:
            await app.push_screen_wait(MessageScreen("Cannot open the design", f"{err}.{kept}"))
            return False
        if not imported:
            await app.push_screen_wait(MessageScreen(
                "Cannot open the design", f"{path}: the design has no motor configuration.{kept}"))
            return False
        if config is None and len(imported) > 1:
            config = await app.push_screen_wait(ConfigScreen(path.name, [
                (w.index, w.config_name, _config_words(w), w.problems[0] if w.problems else "")
                for w in imported]))
            if config is None:
                return False
        chosen = next((w for w in imported if w.index == (config or 1)), None)
        if chosen is None:
            await app.push_screen_wait(MessageScreen(
                "Cannot open the design",
                f"{path}: there is no configuration {config}; the design has {len(imported)}.{kept}"))
            return False
        try:
            why = refusal(path, [chosen])
            if why:
                raise WorksheetFileError(why)
            ws = imported_worksheet(chosen, design)
        except WorksheetFileError as err:
            await app.push_screen_wait(MessageScreen("Cannot open the design", f"{err}.{kept}"))
            return False
        await app.show_session(DesignSession(ws, origin=path.name, base_dir=path.parent,
                                             design=path,
                                             design_name=worksheet_name(design, chosen)))
        app.notify(f"Imported configuration {chosen.index} {chosen.config_name} of {path.name}; "
                   "saving writes a worksheet beside it.", timeout=4)
        return True

    async def open_file(self, path: Path, *, as_example: bool = False) -> bool:
        """Load ``path`` in place of the current worksheet (as a new one started from it:
        ``as_example``); a file that cannot be read is reported in a dialog and the
        current worksheet stays."""
        from tr10tui.app.dialogs import MessageScreen

        try:
            session = Session.open(path, as_example=as_example)
        except WorksheetFileError as err:
            await self.app.push_screen_wait(MessageScreen(
                "Cannot open the file", f"{err}.\n\nThe worksheet you had open is unchanged."))
            return False
        await self.app.show_session(session)
        return True

    async def open_example(self, path: Path) -> None:
        """Open a bundled example as a new worksheet (saving asks for a name)."""
        if await self.may_discard("opening an example"):
            await self.open_file(Path(path), as_example=True)

    async def new(self) -> None:
        """Ctrl+N: the report's sample problem as a new worksheet."""
        if await self.may_discard("starting a new worksheet"):
            await self.app.show_session(Session.new())

    async def new_blank(self) -> None:
        if await self.may_discard("starting a new worksheet"):
            await self.app.show_session(Session.blank())

    async def quit(self) -> None:
        if await self.may_discard("quitting"):
            self.app.exit(0)


def _config_words(imported) -> str:
    """One configuration in a few words, for the configuration dialog."""
    stages = imported.data.get("stage", [])
    motors = " + ".join(f"{s['count']:g} × {s['motor']}" if s.get("count", 1) != 1 else
                        str(s.get("motor")) for s in stages)
    apogee = imported.openrocket.get("max_altitude_ft")
    return motors + ("" if apogee is None else f"  (OpenRocket: {apogee:.0f} ft)")
