"""The motor library's index: one :class:`LibraryMotor` per bundled thrust-curve file.

The index (``thrustcurve/index.json`` in :data:`LIBRARY_PACKAGE`, built by
``python -m tr10tui.catalog._build_index``) holds each file's summary figures;
:func:`bundled_index` reads it once (a few milliseconds, no numpy) and groups
the files by motor (maker and common name), each group in its default order
(:func:`preferred`: rule 4 of :mod:`tr10tui.catalog.library`).  A curve is read
from its file the first time :meth:`LibraryMotor.curve` asks for it, then
cached.

No numpy, no textual: this module imports only the standard library,
:mod:`tr10tui.errors` and :mod:`tr10tui.catalog.designations` until a curve is read.
"""

from __future__ import annotations

import functools
import json
import re
from dataclasses import fields

from tr10tui.catalog.designations import IMPULSE_CLASSES, class_bounds
from tr10tui.errors import CatalogError
from tr10tui.records import record

__all__ = [
    "DATA_SOURCES",
    "INDEX_FORMAT",
    "INDEX_NAME",
    "LIBRARY_PACKAGE",
    "LibraryIndex",
    "LibraryMotor",
    "bundled_index",
    "load_index_bytes",
    "name_key",
    "preferred",
]

#: The package holding the files and the index.
LIBRARY_PACKAGE = "tr10tui.catalog.thrustcurve"
#: The index's file name in :data:`LIBRARY_PACKAGE`.
INDEX_NAME = "index.json"
#: The ``format`` the index must declare (bumped when its fields change).
INDEX_FORMAT = "tr10tui motor library index 1"
_FOLDER = LIBRARY_PACKAGE.replace(".", "/")

#: Data sources, best first (see :mod:`tr10tui.catalog.library`).
DATA_SOURCES = ("certification", "manufacturer", "unknown")
_SOURCE_RANK = {name: rank for rank, name in enumerate(DATA_SOURCES)}
_FORMAT_RANK = {"RASP": 0, "RockSim": 1}


def name_key(text: str) -> str:
    """The matching key of a name without a designation: letters and digits, upper case."""
    return re.sub(r"[^0-9A-Za-z/.]", "", text).upper()


@record(frozen=True)
class LibraryMotor:
    """One bundled thrust-curve file: its motor and the figures of its curve.

    The figures were computed from the curve by the index builder (trapezoid rule
    from the implied (0, 0) start to the final zero; burn time = time of the final
    zero), exactly as :class:`~tr10tui.catalog.eng.EngMotor` computes them.

    Attributes
    ----------
    file : str
        The file name in the package, e.g. ``"Estes_C6_1.eng"``.
    format : str
        ``"RASP"`` (``.eng``) or ``"RockSim"`` (``.rse``), as read from the content.
    sha1 : str
        The file's git blob SHA-1 (``git hash-object``), tying the index to its bytes.
    maker : str
        Canonical maker name (:data:`MAKERS`); ``maker_as_written`` is the file's own.
    designation : str
        The designation in the file's header (the file name can differ: ``Estes_F26.eng``
        holds a G80).
    common_name : str
        ``"C6"`` (see :mod:`tr10tui.catalog.library`).
    named_class : str or None
        The impulse class the designation names, ``None`` when it names none.
    suffix : str
        The designation's suffix letters, upper case (``"T"``, ``"W"``, ``""``).
    impulse_class : str
        The NAR class of the curve's total impulse (may differ from ``named_class``:
        ``Estes_C6.eng``'s curve holds 10.02 N·s, a D).
    delays : tuple of int
        Ejection delays [s] made, sorted; ``plugged`` when a version without an
        ejection charge is listed; ``delays_as_written`` the file's field.
    diameter_mm, length_mm : float
        Motor size [mm].
    total_impulse_ns, burn_time_s, average_thrust_n, peak_thrust_n : float
        [N·s], [s], [N], [N], from the curve.
    propellant_g, loaded_g : float
        Propellant and loaded motor mass [g].
    points : int
        Data points written (without the implied start).
    data_source : str
        ``"certification"``, ``"manufacturer"`` or ``"unknown"``; ``measured`` is
        ``data_source == "certification"``; ``source_note`` the comment line that
        decided it (None when the file says nothing).
    out_of_production : bool or None
        True when the file's comments say so (``production_note`` quotes them);
        None when the file does not say (the files carry no availability field).
    """

    file: str
    format: str
    sha1: str
    maker: str
    maker_as_written: str
    designation: str
    common_name: str
    named_class: str | None
    suffix: str
    impulse_class: str
    delays: tuple[int, ...]
    plugged: bool
    delays_as_written: str
    diameter_mm: float
    length_mm: float
    total_impulse_ns: float
    burn_time_s: float
    average_thrust_n: float
    peak_thrust_n: float
    propellant_g: float
    loaded_g: float
    points: int
    data_source: str
    measured: bool
    source_note: str | None
    out_of_production: bool | None
    production_note: str | None

    @functools.cached_property
    def key(self) -> tuple[str, str]:
        """(maker, common name key): the motor this file is a curve of."""
        return self.maker, name_key(self.common_name)

    @property
    def class_(self) -> str:
        """The class a search by class uses: the named one, else the curve's."""
        return self.named_class or self.impulse_class

    @property
    def label(self) -> str:
        """``"Estes C6 (Estes_C6_1.eng, certification data)"``."""
        return f"{self.maker} {self.designation} ({self.file}, {self.data_source} data)"

    def curve(self):
        """The file's motor as an :class:`~tr10tui.catalog.eng.EngMotor` (read once, cached).

        Raises
        ------
        CatalogError
            When the package file is missing, unreadable, or no longer matches the index.
        """
        return _curve(self.file, self.sha1, self.total_impulse_ns)

    def alternatives(self) -> tuple[LibraryMotor, ...]:
        """The other files of the same motor (same maker and common name), default order."""
        return tuple(m for m in bundled_index().groups[self.key] if m.file != self.file)

    def has_delay(self, delay: int) -> bool:
        """The file lists ``delay`` [s] (0: the booster version)."""
        return int(delay) in self.delays


_FIELDS = frozenset(f.name for f in fields(LibraryMotor))
_CLASS_LOWER = {name: class_bounds(name)[0] for name, _ in IMPULSE_CLASSES}


def _rank(motor: LibraryMotor):
    """The default order of a motor's files: in production, measured, RASP, file name."""
    return (
        motor.out_of_production is True,
        _SOURCE_RANK[motor.data_source],
        _FORMAT_RANK[motor.format],
        motor.file,
    )


def _sort_key(motor: LibraryMotor):
    lower = _CLASS_LOWER.get(motor.class_, float("inf"))
    return (lower, motor.average_thrust_n, motor.maker, motor.common_name, _rank(motor))


def preferred(motors) -> LibraryMotor:
    """The default file of ``motors`` (not empty): rule 4 of :mod:`tr10tui.catalog.library`."""
    return min(motors, key=_rank)


class LibraryIndex:
    """The index's files, looked up by file name and grouped by motor.

    Attributes
    ----------
    motors : tuple of LibraryMotor
        Every usable file, in index order.
    refused : tuple of (str, str)
        (file name, reason) of the files the index builder refused.
    by_file : dict
        Case-folded file name → its motor.
    groups : dict
        (maker, :func:`name_key` of the common name) → the motor's files, default first.
    by_name : dict
        :func:`name_key` of a common name → the files of every maker of that name.
    defaults, everything : tuple of LibraryMotor
        Each motor's default file, or every file, by class, average thrust and maker.
    """

    def __init__(self, motors, refused):
        self.motors = motors
        self.refused = refused
        self.by_file = {m.file.casefold(): m for m in motors}
        groups: dict[tuple[str, str], list[LibraryMotor]] = {}
        for motor in motors:
            groups.setdefault(motor.key, []).append(motor)
        self.groups = {key: tuple(sorted(group, key=_rank)) for key, group in groups.items()}
        self.by_name: dict[str, list[LibraryMotor]] = {}
        for (_, name), group in self.groups.items():
            self.by_name.setdefault(name, []).extend(group)
        self.defaults = tuple(sorted((g[0] for g in self.groups.values()), key=_sort_key))
        self.everything = tuple(sorted(motors, key=_sort_key))


def _damaged(reason: str) -> CatalogError:
    return CatalogError(
        f"the bundled motor index {_FOLDER}/{INDEX_NAME} {reason}; "
        "reinstall tr10tui or rebuild it with python -m tr10tui.catalog._build_index",
        field="motor",
    )


def load_index_bytes(data: bytes) -> LibraryIndex:
    """The library of an index's bytes (used by :func:`bundled_index` and benchmarks)."""
    try:
        document = json.loads(data)
    except ValueError:
        raise _damaged("is not valid JSON") from None
    if not isinstance(document, dict) or document.get("format") != INDEX_FORMAT:
        raise _damaged(f"is not a {INDEX_FORMAT!r}")
    motors = []
    for entry in document.get("files", ()):
        if not isinstance(entry, dict) or entry.keys() != _FIELDS:
            raise _damaged("has an entry with missing or unknown fields")
        entry = dict(entry, delays=tuple(entry["delays"]))
        motors.append(LibraryMotor(**entry))
    refused = tuple((r["file"], r["reason"]) for r in document.get("refused", ()))
    return LibraryIndex(tuple(motors), refused)


@functools.lru_cache(maxsize=1)
def bundled_index() -> LibraryIndex:
    """The bundled index, read once (a :class:`~tr10tui.errors.CatalogError` if damaged)."""
    from importlib.resources import files  # its zipfile import: only once a library motor is read

    try:
        data = files(LIBRARY_PACKAGE).joinpath(INDEX_NAME).read_bytes()
    except OSError:
        raise _damaged("is missing or unreadable") from None
    return load_index_bytes(data)


@functools.cache
def _curve(name: str, sha1: str, total_impulse_ns: float):
    from importlib.resources import files

    from tr10tui.catalog.eng import EngFileError  # numpy: only when a curve is needed
    from tr10tui.catalog.motorfile import parse_motor_bytes

    where = f"{_FOLDER}/{name}"
    try:
        data = files(LIBRARY_PACKAGE).joinpath(name).read_bytes()
    except OSError:
        raise CatalogError(
            f"the bundled motor file {where} is missing or unreadable", field="motor"
        ) from None
    try:
        motors = parse_motor_bytes(data, source=where)
    except EngFileError as err:
        raise CatalogError(f"the bundled motor file is damaged: {err}", field="motor") from None
    motor = motors[0]
    if abs(motor.total_impulse_ns - total_impulse_ns) > 1e-6 * total_impulse_ns:
        raise CatalogError(
            f"the bundled motor file {where} no longer matches the index (total impulse "
            f"{motor.total_impulse_ns:.6g} N·s, index {total_impulse_ns:.6g}); rebuild the index",
            field="motor",
        )
    return motor
