"""The work area's two pickers: the body tube (a list), and a stage's motor (a table).

A motor field's value is a designation ("A8-3", "C6"), ``"maker:<maker>::<designation>"``
for a motor of another maker than Estes (the stage's ``manufacturer``), or for a motor
of the user's motor folder ``"file:<path>::<designation>"`` (:func:`pick_value`,
:func:`parse_value`).  The field (:class:`MotorSelect`) opens the motor picker
(:mod:`.motor_picker`) on Enter or a click, which lists the worksheet's motor data
set; :func:`set_stage_motor` puts a pick in the worksheet.
"""

from functools import cache
from pathlib import Path
from typing import NamedTuple

from rich.text import Text
from textual.widgets import Select

from tr10tui.app.work_area.cached import StyledWhenMounted
from tr10tui.catalog import all_motors, all_tubes, designation, get_tube, resolve_designation
from tr10tui.errors import Tr10Error
from tr10tui.worksheet import fields
from tr10tui.worksheet.model import Stage

#: A picker value that names a motor in a .eng file: "file:<path>::<designation>".
FILE_PREFIX = "file:"
#: A picker value that names a motor's maker: "maker:<maker>::<designation>".
MAKER_PREFIX = "maker:"


def _prompt(text: str) -> Text:
    # Rich Text, not str: Textual 8's Select type-to-search only searches Text
    # prompts (typing "C6" in the open list jumps to the C6 motors).
    return Text(text)


def catalogue_tube(name: str | None):
    """The catalogue tube ``name`` names, or None."""
    if not name:
        return None
    try:
        return get_tube(str(name))
    except (Tr10Error, ValueError):
        return None


def catalogue_motor(text: str | None):
    """The catalogue motor a designation names, or None."""
    if not text:
        return None
    try:
        return resolve_designation(str(text))[0]
    except (Tr10Error, ValueError):
        return None


def tube_options(current: str | None = None) -> list[tuple[Text, str]]:
    """The catalogue's tubes, and ``current`` marked when the catalogue lacks it."""
    options = [(_prompt(t.name), t.name) for t in all_tubes()]
    if current and current not in {v for _, v in options}:
        options.append((_prompt(f"{current} (not in the catalogue)"), current))
    return options


class TubeSelect(StyledWhenMounted, Select):
    """The catalogue's body tubes; blank means "I type the diameter"."""

    def __init__(self, value: str | None, **kwargs):
        super().__init__(tube_options(value), value=value if value else Select.NULL,
                         allow_blank=True,
                         prompt="(typed diameter)", compact=True, **kwargs)
        self.path = "rocket.body_tube"

    def show_tube(self, name: str | None) -> None:
        """Show tube ``name`` (None: a typed diameter) without it counting as a pick."""
        with self.prevent(Select.Changed):
            self.set_options(tube_options(name))
            self.value = name if name else Select.NULL


def file_value(path: str, motor: str) -> str:
    return f"{FILE_PREFIX}{path}::{motor}"


def pick_value(motor: str, *, maker: str | None = None, path: str | None = None) -> str:
    """A motor field's value: the designation, with its maker (not Estes) or its file."""
    if path is not None:
        return file_value(path, motor)
    if maker and not _is_estes(maker):
        return f"{MAKER_PREFIX}{maker}::{motor}"
    return motor


def _is_estes(maker: str) -> bool:
    from tr10tui.catalog.makers import canonical_maker  # no library index

    try:
        return canonical_maker(maker) == "Estes"
    except Tr10Error:
        return False


def parse_file_value(value: str | None) -> tuple[str, str | None] | None:
    """(path, designation) of a motor-file picker value, or None for a catalogue one."""
    if not value or not value.startswith(FILE_PREFIX):
        return None
    path, _, motor = value[len(FILE_PREFIX):].rpartition("::")
    return path, motor or None


def parse_value(value: str | None) -> tuple[str | None, str | None, str | None]:
    """(designation, maker, motor file) of a motor field's value (None where there is none)."""
    picked = parse_file_value(value)
    if picked is not None:
        return picked[1], None, picked[0]
    if value and value.startswith(MAKER_PREFIX):
        maker, _, motor = value[len(MAKER_PREFIX):].partition("::")
        return motor or None, maker or None, None
    return value or None, None, None


def stage_select_value(stage: Stage) -> str | None:
    """What a stage's motor field shows: its designation (and maker), or its motor file."""
    if stage.motor_file:
        return file_value(stage.motor_file, stage.motor or "")
    if not stage.motor:
        return None
    maker = str(stage.manufacturer).strip() if stage.manufacturer else None
    return pick_value(stage.motor, maker=maker)


@cache
def _catalogue_designations() -> tuple[tuple[str, str], ...]:
    out = []
    for motor in all_motors():
        for delay in motor.delays:
            name = designation(motor, delay)
            old = motor.discontinued or delay in motor.discontinued_delays
            out.append((f"{name} (not made)" if old else name, name))
    return tuple(out)


class UserMotors(NamedTuple):
    """The user's motor folder, scanned once (:func:`user_motors`)."""

    options: tuple[tuple[str, str], ...]  #: (label, field value) of each motor and delay
    problems: tuple[str, ...]  #: a file left out, in words
    motors: tuple = ()  #: (path, EngMotor) of each motor found


@cache
def user_motors() -> UserMotors:
    """The .eng motors of the user's motor folder, scanned once: (options, problems, motors)."""
    from tr10tui.catalog.user_folder import scan_user_motors

    found, problems = scan_user_motors()
    options = []
    for path, motor in found:
        head, sep, tail = motor.designation.rpartition("-")
        base = head if sep and tail.isdigit() else motor.designation
        for delay in motor.delays or (None,):
            name = base if delay is None else f"{base}-{delay}"
            options.append((f"{name} ({path.name})", file_value(str(path), name)))
    return UserMotors(tuple(options), tuple(problems), tuple(found))


def user_motors_scanned() -> bool:
    """True once :func:`user_motors` has scanned the folder (after the first frame: the
    scan reads its .eng files with numpy, which costs the start a third of its time)."""
    return user_motors.cache_info().currsize > 0


def _listed() -> tuple[tuple[str, str], ...]:
    """The motor fields' options: the catalogue's, and the user's once the folder is scanned."""
    return _catalogue_designations() + (user_motors().options if user_motors_scanned() else ())


def _listed_values() -> frozenset[str]:
    return frozenset(value for _, value in _listed())


def motor_options(current: str | None) -> list[tuple[Text, str]]:
    """Every designation of the catalogue ("(not made)": no longer available), the user's
    own .eng motors, and ``current``."""
    options = [(_prompt(label), value) for label, value in _listed()]
    if current and current not in _listed_values():
        motor, maker, path = parse_value(current)
        label = (f"{motor or 'motor'} ({Path(path).name})" if path
                 else f"{motor} ({maker})" if maker else current)
        options.append((_prompt(label), current))
    return options


class MotorSelect(StyledWhenMounted, Select):
    """A stage's motor: shows the motor, and opens the motor picker (Enter, a click).

    Its options are the report's designations, the user's motor files (once the folder is
    scanned, after the first frame) and the value shown (the picker's list is made when it
    opens: the library's index is read then).
    """

    def __init__(self, k: int, value: str | None, **kwargs):
        super().__init__(motor_options(value), value=value if value else Select.NULL,
                         allow_blank=True, prompt="choose a motor", compact=True,
                         classes="motor-select", type_to_search=False, **kwargs)
        self.stage = k
        self.path = fields.stage_path(k, "motor")
        self._unlisted = bool(value) and value not in _listed_values()
        #: The picker's last answer, read by :func:`set_stage_motor` (None: set directly).
        self.picked = None

    def show_motor(self, value: str | None, *, relist: bool = False) -> None:
        """Show ``value`` (None: no motor) without it counting as a pick (``relist``: make
        the list again, as after the user's motor folder is scanned)."""
        unlisted = bool(value) and value not in _listed_values()
        with self.prevent(Select.Changed):
            if relist or unlisted or self._unlisted:  # the list holds a motor of its own
                self.set_options(motor_options(value))
            self.value = value if value else Select.NULL
        self._unlisted = unlisted

    # The picker in place of the Select's drop-down list.
    def action_show_overlay(self) -> None:
        self.open_picker()

    def _watch_expanded(self, expanded: bool) -> None:
        if expanded:  # a click on the field
            self.expanded = False
            self.open_picker()

    def open_picker(self) -> None:
        """Open the motor picker over the work area for this stage."""
        from tr10tui.app.work_area.motor_picker import MotorPickerScreen
        from tr10tui.worksheet.limits import DEFAULT_MOTOR_DATA

        ws = self.app.worksheet
        n = len(ws.stages)
        current = parse_value(None if self.value is Select.NULL else str(self.value))
        title = "Motor" if n == 1 else f"Stage {self.stage} motor"
        self.app.push_screen(
            MotorPickerScreen(title, ws.motor_data or DEFAULT_MOTOR_DATA, current,
                              user_motors().motors, booster=self.stage < n,
                              system=self.app.unit_system),
            callback=self._picked)

    def _picked(self, pick) -> None:
        if pick is None:
            return
        self.picked = pick
        unlisted = pick.value not in _listed_values()
        if pick.value == self.value:  # the same motor, perhaps from the other data set
            self.post_message(Select.Changed(self, self.value))
        else:
            if unlisted:
                with self.prevent(Select.Changed):
                    self.set_options(motor_options(pick.value))
            self.value = pick.value
        self._unlisted = unlisted
        self.focus()


#: What :func:`set_stage_motor` changed: nothing, the stage, or every stage (the data set).
NOTHING, STAGE, EVERY_STAGE = 0, 1, 2


def set_stage_motor(ws, k: int, value: str | None, pick=None) -> int:
    """Put motor field ``value`` (and the picker's ``pick``) in stage ``k`` of ``ws``.

    A designation sets the stage's ``motor`` and ``manufacturer`` (None for Estes); a
    motor file, its ``motor_file`` and ``motor``.  Another motor (another code or maker)
    clears the stage's typed figures (its overrides): the new motor's replace them; a
    pick clears ``delay_s``, as the designation names the delay.  A pick from the other
    data set sets the worksheet's ``motor_data``.

    Returns
    -------
    int
        :data:`NOTHING`, :data:`STAGE` or :data:`EVERY_STAGE` (the data set changed).
    """
    from tr10tui.catalog.designations import code_of
    from tr10tui.worksheet.limits import DEFAULT_MOTOR_DATA

    st = ws.stages[k - 1]
    data_set = getattr(pick, "data_set", None)
    switch = data_set is not None and data_set != (ws.motor_data or DEFAULT_MOTOR_DATA)
    if value == stage_select_value(st) and not switch:
        return NOTHING
    if switch:
        ws.motor_data = data_set
    motor, maker, path = parse_value(value)
    old = (code_of(st.motor) if st.motor else None, st.manufacturer or None, st.motor_file)
    if path is not None:
        # A motor from the user's .eng folder: the file's curve replaces the catalogue.
        st.motor_file, st.motor, st.manufacturer = path, motor, None
        st.delay_s = None
    else:
        st.motor, st.manufacturer = motor, maker
        if st.motor_file and motor is not None:
            # A designation picked for a stage that read a motor file: the data set's motor.
            st.motor_file, st.delay_s = None, None
        if pick is not None:
            st.delay_s = None
    if old != (code_of(motor) if motor else None, st.manufacturer, st.motor_file) \
            or path is not None:
        # Another motor: its figures replace the old motor's overrides.
        for attr, _ in fields.OVERRIDES:
            setattr(st, attr, None)
    return EVERY_STAGE if switch else STAGE


def booster_for(top: str | None) -> str:
    """A booster (-0) motor for a new first stage: the same motor's if it has one."""
    motor = catalogue_motor(top)
    if motor is not None and 0 in motor.delays:
        return designation(motor, 0)
    for m in all_motors():
        if 0 in m.delays and not m.discontinued and m.code.startswith("C"):
            return designation(m, 0)
    return "C6-0"
