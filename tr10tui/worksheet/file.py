"""Worksheet files: read with ``tomllib`` through the declared schema, saved atomically.

The file format (version 1) is the contract in the project README, declared in
:mod:`.schema`.  Loading checks structure and types only: a value that is out
of range (a negative weight, say) still loads, so that the workbook can show it
marked and nothing a person typed is lost; :func:`~tr10tui.worksheet.solve.solve`
reports it.  Each refusal is one line naming the file, and the line and key
where there is one (the line is found from the key's path, :mod:`.toml_text`).

Reading is guarded: only regular files up to :data:`MAX_FILE_BYTES`, checked
before anything is read; nesting and digit runs that would break ``tomllib``
refused first; a UTF-8 byte-order mark accepted.

Saving: a worksheet loaded from a file is written by updating that file's text
in place (:mod:`.document`, tomlkit), so its comments and key order survive; a
new worksheet is written in the canonical form (``tomli_w``, arrays of tables
as ``[[stage]]``).  Either way save → load → save gives identical bytes, and
what is written is read back before it replaces anything.  The write is atomic
(a hidden temp file in the same folder, fsync, ``os.replace``); through a
symbolic link it writes the file the link points to.
"""

import os
import re
import stat
import time
import tomllib
from pathlib import Path

import msgspec
import tomli_w

from tr10tui.errors import WorksheetFileError
from tr10tui.files import TEMP_SUFFIX, write_text_atomic
from tr10tui.worksheet import schema, toml_text
from tr10tui.worksheet.model import OPENROCKET_KEYS, REPORT_KEYS, PracticeRecord, Stage, Worksheet
from tr10tui.worksheet.schema import FORMAT, VERSION

__all__ = ["EXTRA_TABLES", "FORMAT", "MAX_FILE_BYTES", "VERSION", "dumps", "load", "loads",
           "results_table", "save", "to_data"]

#: A worksheet is a few hundred bytes; anything over this is refused before reading.
MAX_FILE_BYTES = 1_000_000
#: Further top-level tables other parts of tr10tui keep in a worksheet
#: (experiments, studies); loaded as plain data and written back unchanged.
EXTRA_TABLES = ("flights", "experiments", "studies")
#: A save's hidden temp file older than this [s] is a crash's leftover, removed at the next save.
STALE_TEMP_S = 600.0
#: At most this many folder entries are looked at for leftovers.
_SCAN_LIMIT = 10_000
_TEMP_SUFFIX = TEMP_SUFFIX
# Ours (".name.<8 random>.tr10tui.tmp"), and those of tr10tui before 0.2 (".name.toml.<8>.tmp").
_STALE = re.compile(r"\..+\.[a-z0-9_]{8}\.tr10tui\.tmp|\..+\.toml\.[a-z0-9_]{8}\.tmp")


# --------------------------------------------------------------------------- reading


def loads(text: str, path: str | Path = "<worksheet>") -> Worksheet:
    """Parse a worksheet from TOML text; errors name ``path``, the line and the key."""
    return _read(text, Path(path))[0]


def load(path: str | Path) -> Worksheet:
    """Read a worksheet file (see :func:`loads`): a regular file of at most 1 MB."""
    path = Path(path)
    raw = _read_bytes(path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise WorksheetFileError(f"{path}: not a text (UTF-8) file") from None
    return loads(text, path)


def _read_bytes(path: Path) -> bytes:
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise WorksheetFileError(f"{path}: no such file") from None
    except OSError as err:
        raise _unreadable(path, err) from None
    _check_kind(path, info)
    try:  # O_NONBLOCK: should a FIFO be swapped in after the stat, opening it does not wait
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as err:
        raise _unreadable(path, err) from None
    try:
        _check_kind(path, os.fstat(fd))
        with os.fdopen(fd, "rb") as handle:
            fd = None
            raw = handle.read(MAX_FILE_BYTES + 1)
    except OSError as err:
        raise _unreadable(path, err) from None
    finally:
        if fd is not None:
            os.close(fd)
    if len(raw) > MAX_FILE_BYTES:
        raise _too_big(path)
    return raw


def _check_kind(path: Path, info: os.stat_result) -> None:
    if stat.S_ISDIR(info.st_mode):
        raise WorksheetFileError(f"{path}: is a folder, not a worksheet file")
    if not stat.S_ISREG(info.st_mode):
        raise WorksheetFileError(f"{path}: is not a regular file (a device, pipe or socket), "
                                 "so not a worksheet")
    if info.st_size > MAX_FILE_BYTES:
        raise _too_big(path)


def _too_big(path: Path) -> WorksheetFileError:
    return WorksheetFileError(f"{path}: is larger than {MAX_FILE_BYTES // 1_000_000} MB, "
                              "too large for a worksheet")


def _unreadable(path: Path, err: OSError) -> WorksheetFileError:
    if isinstance(err, PermissionError):
        return WorksheetFileError(f"{path}: permission denied")
    return WorksheetFileError(f"{path}: cannot be read ({err.strerror or err})")


def _read(text: str, path: Path) -> tuple[Worksheet, dict]:
    """The worksheet in ``text`` and the parsed TOML it came from."""
    if len(text) > MAX_FILE_BYTES:
        raise _too_big(path)
    if text.startswith("\ufeff"):
        text = text[1:]
    bad = toml_text.hostile(text)
    if bad:
        raise WorksheetFileError(f"{path}, line {bad[0]}: not a valid worksheet: {bad[1]}")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise WorksheetFileError(f"{path}: not a valid TOML file: {err}") from None
    except (ValueError, RecursionError):  # a net under toml_text.hostile
        raise WorksheetFileError(f"{path}: not a valid TOML file: a number too long "
                                 "or arrays nested too deep") from None
    try:
        sheet = schema.read_file(raw)
    except schema.SchemaError as err:
        line = toml_text.line_of(text, err.problem.path)
        where = f"{path}, line {line}" if line else str(path)
        raise WorksheetFileError(f"{where}: {err.problem.message}") from None
    return _worksheet(sheet, raw, text), raw


def _worksheet(sheet: schema.WorksheetFile, raw: dict, text: str) -> Worksheet:
    rocket = sheet.rocket
    return Worksheet(
        title=sheet.title,
        body_tube=rocket.body_tube,
        diameter_in=rocket.diameter_in,
        empty_weight_oz=rocket.empty_weight_oz,
        cd=rocket.cd,
        cda_in2=rocket.cda_in2,
        site_altitude_ft=sheet.site.altitude_ft,
        site_temperature_f=sheet.site.temperature_f,
        site_rod_length_ft=sheet.site.rod_length_ft,
        motor_data=sheet.motor_data,
        stages=[Stage(**msgspec.structs.asdict(st)) for st in sheet.stage],
        report={k: v for k, v in msgspec.structs.asdict(sheet.report).items() if v is not None},
        openrocket={k: v for k, v in msgspec.structs.asdict(sheet.openrocket).items()
                    if v is not None},
        extra={key: raw[key] for key in EXTRA_TABLES if key in raw},
        practice=_practice(sheet.practice),
        source_text=text,
    )


def _practice(table: schema.PracticeTable | None) -> PracticeRecord | None:
    """The ``[practice]`` table as the worksheet keeps it (None: no table)."""
    if table is None:
        return None
    return PracticeRecord(answers=dict(table.answers or {}), revealed=tuple(table.revealed or ()),
                          asked=table.asked, right=table.right,
                          report_readings=table.report_readings, shown=table.shown)


# --------------------------------------------------------------------------- writing


def to_data(ws: Worksheet, results: dict | None = None) -> dict:
    """The worksheet as TOML-ready data (None values are left out)."""
    data = {"format": FORMAT, "version": VERSION, "title": ws.title}
    if ws.motor_data is not None:
        data["motor_data"] = ws.motor_data
    rocket = {
        "body_tube": ws.body_tube,
        "diameter_in": ws.diameter_in,
        "empty_weight_oz": ws.empty_weight_oz,
        "cd": ws.cd,
        "cda_in2": ws.cda_in2,
    }
    data["rocket"] = {k: v for k, v in rocket.items() if v is not None}
    site = {"altitude_ft": ws.site_altitude_ft, "temperature_f": ws.site_temperature_f,
            "rod_length_ft": ws.site_rod_length_ft}
    data["site"] = {k: v for k, v in site.items() if v is not None}
    stages = []
    for st in ws.stages:
        count = st.count
        if isinstance(count, float) and count.is_integer():
            count = int(count)
        entry = {
            "motor": st.motor,
            "manufacturer": st.manufacturer,
            "motor_file": st.motor_file,
            "delay_s": st.delay_s,
            "count": count,
            "airframe_oz": st.airframe_oz,
            "motor_weight_oz": st.motor_weight_oz,
            "propellant_oz": st.propellant_oz,
            "thrust_oz": st.thrust_oz,
            "burn_s": st.burn_s,
        }
        stages.append({k: v for k, v in entry.items() if v is not None})
    data["stage"] = stages
    if ws.report:
        data["report"] = {k: ws.report[k] for k in REPORT_KEYS if k in ws.report}
    if ws.openrocket:
        data["openrocket"] = {k: ws.openrocket[k] for k in OPENROCKET_KEYS if k in ws.openrocket}
    if ws.practice is not None:
        p = ws.practice
        data["practice"] = {"asked": p.asked, "right": p.right,
                            "report_readings": p.report_readings, "shown": p.shown}
        if p.revealed:
            data["practice"]["revealed"] = list(p.revealed)
        if p.answers:
            data["practice"]["answers"] = dict(p.answers)
    for key in EXTRA_TABLES:
        if key in ws.extra:
            data[key] = ws.extra[key]
    if results:
        data["results"] = results
    return data


def dumps(ws: Worksheet, results: dict | None = None) -> str:
    """The TOML text a save writes for ``ws`` (and, for people, its results).

    A worksheet loaded from a file (``ws.source_text``) gives that text with
    what changed changed, comments kept, provided it reads back as the same
    worksheet; otherwise the canonical text (see :func:`_canonical`).

    Raises
    ------
    WorksheetFileError
        When ``ws`` holds something TOML cannot write (a None inside a table).
    """
    data = to_data(ws, results)
    try:
        canonical = _canonical(data)
    except (TypeError, ValueError) as err:
        raise WorksheetFileError(f"{ws.title or 'the worksheet'}: cannot be written as TOML: "
                                 f"{err}") from None
    if ws.source_text is not None:
        try:
            kept = _document().update(ws.source_text, data)
        except Exception:  # noqa: BLE001 -- any tomlkit trouble: fall back to the canonical form
            kept = None
        if kept is not None and _reads_back_as(kept, data):
            return _same_line_ends(ws.source_text, kept, data)
    return canonical


def _document():
    """:mod:`tr10tui.worksheet.document` (tomlkit), imported at the first save, not at every
    start of the workbook or the command line (~7 ms)."""
    from tr10tui.worksheet import document

    return document


def __getattr__(name: str):
    if name == "document":  # file.document, as before the import was deferred
        return _document()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _same_line_ends(source: str, text: str, data: dict) -> str:
    """``text`` with the lines tomlkit added ending in CRLF, when ``source``'s all do."""
    if "\r\n" not in source or re.search(r"(?<!\r)\n", source):
        return text
    crlf = re.sub(r"(?<!\r)\n", "\r\n", text)
    return crlf if _reads_back_as(crlf, data) else text


def _reads_back_as(text: str, data: dict) -> bool:
    try:
        again, raw = _read(text, Path("<check>"))
    except WorksheetFileError:
        return False
    return _document().same(to_data(again, raw.get("results")), data)


def _canonical(data: dict) -> str:
    """The canonical text: top-level keys, then each table, arrays of tables as ``[[key]]``.

    Whatever is not written under a table header (a plain key, ``flights = []``,
    an inline array) goes first, before the tables, so that it stays top-level.
    """
    head = {k: v for k, v in data.items() if not _document().table_like(v)}
    tables = []
    for key, value in data.items():
        if key in head:
            continue
        if isinstance(value, list) and all(
                not any(isinstance(x, (dict, list)) for x in item.values()) for item in value):
            tables += [f"[[{key}]]\n" + tomli_w.dumps(item) for item in value]
            continue
        part = tomli_w.dumps({key: value})
        if part.startswith("["):
            tables.append(part)
        else:  # tomli_w wrote it inline: it belongs before the tables
            head[key] = value
    order = {k: n for n, k in enumerate(data)}
    head = dict(sorted(head.items(), key=lambda kv: order[kv[0]]))
    return "\n".join(part.rstrip("\n") + "\n" for part in [tomli_w.dumps(head), *tables])


def results_table(solution) -> dict:
    """A [results] table for people who read the file; loading ignores it."""
    if not solution.ok:
        return {"note": "not computed: " + solution.first_problem()}
    r = solution.results
    table = {"note": "computed by tr10tui when saved; ignored (recomputed) when loading"}
    for key in ("burnout_altitude_ft", "burnout_velocity_fps", "coast_altitude_ft",
                "apogee_ft", "ejection_altitude_ft"):
        table[key] = round(float(r[key]), 1)
    table["beta_c"] = round(float(r["beta_c"]), 3)
    table["coast_time_s"] = round(float(r["coast_time_s"]), 2)
    if r["delay_s"] is not None:
        table["delay_s"] = float(r["delay_s"])
    if r["recommended_delay_s"] is not None:
        table["recommended_delay_s"] = float(r["recommended_delay_s"])
    table["verdict"] = solution.verdict.headline.lower()
    return table


def save(ws: Worksheet, path: str | Path, results: dict | None = None) -> Path:
    """Write ``ws`` to ``path`` atomically: temp file, flush, fsync, rename.

    The text is :func:`dumps`'s, and it is read back before anything is
    written: a worksheet that would not load again is refused.  When ``path``
    is a symbolic link, the file it points to is written (the link stays).
    A failure (read-only folder, full disk) raises :class:`WorksheetFileError`
    and leaves any existing file untouched.  Leftover temp files of a crashed
    save in the same folder are removed.
    """
    path = Path(path)
    text = dumps(ws, results)
    try:
        _read(text, Path("<unsaved>"))
    except WorksheetFileError as err:
        reason = re.sub(r"^<unsaved>(, line \d+)?: ", "", str(err))
        raise WorksheetFileError(f"{path}: cannot save: the worksheet would not read back "
                                 f"({reason})") from None
    target = Path(os.path.realpath(path)) if path.is_symlink() else path
    folder = target.parent if str(target.parent) else Path(".")
    if target.is_dir():
        raise WorksheetFileError(f"{path}: cannot save: it is a folder")
    if target.exists() and not target.is_file():
        raise WorksheetFileError(f"{path}: cannot save: it is not a regular file")
    _remove_stale_temps(folder)
    write_text_atomic(target, text, shown=path, verb="save")
    return path


def _remove_stale_temps(folder: Path) -> None:
    """Remove a crashed save's hidden temp files (older than :data:`STALE_TEMP_S`) in ``folder``."""
    now = time.time()
    try:
        with os.scandir(folder) as entries:
            for count, entry in enumerate(entries):
                if count >= _SCAN_LIMIT:
                    break
                if _STALE.fullmatch(entry.name) and entry.is_file(follow_symlinks=False) \
                        and now - entry.stat(follow_symlinks=False).st_mtime > STALE_TEMP_S:
                    try:
                        os.unlink(entry.path)
                    except OSError:
                        pass  # another save took it, or no right to: not this save's business
    except OSError:
        pass  # tidying up is a courtesy: the save itself says what went wrong
