"""A flight log in the report's units, and the error a log that cannot be read raises."""

from __future__ import annotations

from dataclasses import field

import numpy as np

from tr10tui.errors import WorksheetFileError
from tr10tui.records import record

__all__ = ["FORMATS", "FlightLog", "FlightLogError"]

#: The formats a log is read in (see :mod:`tr10tui.flightlog.formats`).
FORMATS = ("perfectflite", "stratologger-text", "altos-csv", "csv")


class FlightLogError(WorksheetFileError):
    """A flight log cannot be read: one line naming the file, the line and the problem."""

    def __init__(self, source: str, reason: str, line: int | None = None):
        where = f"{source}, line {line}" if line is not None else str(source)
        super().__init__(f"{where}: {reason}")
        self.source = str(source)
        self.line = line
        self.reason = reason


@record(frozen=True, eq=False)
class FlightLog:
    """One altimeter log, in the report's units.

    Attributes
    ----------
    format : str
        One of :data:`FORMATS`.
    source : str
        The file it came from (as given, control characters shown as ``?``).
    time_s : numpy.ndarray
        Sample times on the log's own clock [s], non-decreasing (AltOS repeats some).
    altitude_ft : numpy.ndarray
        Barometric altitude above the pad [ft].
    velocity_fps, acceleration_fps2 : numpy.ndarray or None
        The altimeter's own vertical velocity [ft/s] and acceleration [ft/s²],
        where the log has them.
    temperature_f : numpy.ndarray or None
        Temperature [°F].
    voltage_v : numpy.ndarray or None
        Battery voltage [V].
    header : dict of str to str
        The header's ``Key: value`` fields as written (PerfectFlite), plus ``model``.
    header_apogee_ft : float or None
        The altimeter's own apogee reading (PerfectFlite ``Apogee:``) [ft above the pad].
    ground_elevation_ft : float or None
        The pad's elevation above sea level [ft].
    main_setting_ft : float or None
        The main-parachute deployment altitude the altimeter was set to [ft].
    apogee_delay_s : float or None
        The altimeter's drogue delay after apogee [s].
    markers : dict of str to float
        Events the altimeter marks, on the log's clock [s]: ``drogue`` and ``main``
        (PerfectFlite ``Drogue At``/``Main At``; AltOS state changes), ``coast``,
        ``landed`` ... (AltOS).
    units : str
        The altitude unit the file was written in, ``"ft"`` or ``"m"``.
    warnings : tuple of str
        Faults the log reports or shows (a header's power loss, a voltage dropping
        to zero, a sample count that disagrees with the header).
    first_data_line : int
        The file's line number of the first data row.
    """

    format: str
    source: str
    time_s: np.ndarray
    altitude_ft: np.ndarray
    velocity_fps: np.ndarray | None = None
    acceleration_fps2: np.ndarray | None = None
    temperature_f: np.ndarray | None = None
    voltage_v: np.ndarray | None = None
    header: dict[str, str] = field(default_factory=dict)
    header_apogee_ft: float | None = None
    ground_elevation_ft: float | None = None
    main_setting_ft: float | None = None
    apogee_delay_s: float | None = None
    markers: dict[str, float] = field(default_factory=dict)
    units: str = "ft"
    warnings: tuple[str, ...] = ()
    first_data_line: int = 1

    @property
    def samples(self) -> int:
        """Number of samples (rows) [unitless]."""
        return int(self.time_s.size)
