"""What :func:`~tr10tui.flightlog.events.analyse_flight` finds: a :class:`FlightAnalysis`.

Times are from lift-off except ``lift_off_time_s`` (on the log's own clock).
Nothing in :meth:`FlightAnalysis.to_json` is ever NaN or infinite: an event not
found is ``null``.
"""

from __future__ import annotations

import json
import math
from dataclasses import field

import numpy as np

from tr10tui.records import record

__all__ = ["DescentSegment", "FlightAnalysis"]


@record(frozen=True)
class DescentSegment:
    """A straight-line fit to part of the descent.

    Attributes
    ----------
    name : str
        ``drogue``, ``main``, ``descent`` (one rate), or ``first descent`` /
        ``second descent`` (an unmarked change of rate).
    start_s, end_s : float
        The fitted span, from lift-off [s].
    rate_fps : float
        Descent rate, positive downward [ft/s].
    samples : int
        Samples fitted [unitless].
    """

    name: str
    start_s: float
    end_s: float
    rate_fps: float
    samples: int


@record(frozen=True, eq=False)
class FlightAnalysis:
    """The events of one logged flight (see :mod:`tr10tui.flightlog.events` for each).

    Attributes
    ----------
    format, source : str
        The log's format and file.
    samples : int
        Rows in the log [unitless].
    apogee_ft : float or None
        Highest smoothed altitude above the pad [ft].
    apogee_time_s : float or None
        Time of apogee from lift-off [s].
    lift_off_time_s : float or None
        Lift-off on the log's clock [s].
    burnout_time_s, burnout_altitude_ft, max_velocity_fps : float or None
        Burnout from lift-off [s], its altitude [ft] and the velocity there [ft/s].
    coast_time_s : float or None
        Apogee − burnout [s] (TR-10's t_c).
    ejection_time_s, ejection_altitude_ft : float or None
        Ejection from lift-off [s] and the smoothed altitude then [ft].
    ejection_source : str or None
        ``"log"`` (marked by the altimeter) or ``"pressure spike"`` (found).
    ejection_delay_s : float or None
        Ejection − burnout [s]: compare with the motor's delay.
    main_time_s, landing_time_s : float or None
        Main deployment (as marked) and landing, from lift-off [s].
    descent : tuple of DescentSegment
    header_apogee_ft : float or None
        The altimeter's own apogee [ft].
    window_s : float
        The smoothing window [s].
    noise_ft : float
        Robust noise level σ of the altitude [ft].
    spikes : int
        Samples replaced as spikes [unitless].
    warnings : tuple of str
    time_s, altitude_ft, velocity_fps : numpy.ndarray
        The smoothed track on the log's clock (distinct times) [s], [ft], [ft/s].
    """

    format: str
    source: str
    samples: int
    apogee_ft: float | None
    apogee_time_s: float | None
    lift_off_time_s: float | None
    burnout_time_s: float | None
    burnout_altitude_ft: float | None
    max_velocity_fps: float | None
    coast_time_s: float | None
    ejection_time_s: float | None
    ejection_altitude_ft: float | None
    ejection_source: str | None
    ejection_delay_s: float | None
    main_time_s: float | None
    landing_time_s: float | None
    descent: tuple[DescentSegment, ...]
    header_apogee_ft: float | None
    window_s: float
    noise_ft: float
    spikes: int
    warnings: tuple[str, ...]
    time_s: np.ndarray = field(repr=False)
    altitude_ft: np.ndarray = field(repr=False)
    velocity_fps: np.ndarray = field(repr=False)

    @property
    def descent_rates_fps(self) -> list[float]:
        """The descent rates in time order, positive downward [ft/s]."""
        return [segment.rate_fps for segment in self.descent]

    @property
    def smoothing(self) -> str:
        """The smoothing, in words."""
        return (
            f"single-sample spikes (over max(8 sigma, 20 ft) from the 5-sample running "
            f"median) replaced by that median; Savitzky-Golay local quadratic over a "
            f"centred {self.window_s:g} s window; velocity = the fit's slope"
        )

    def to_dict(self) -> dict:
        """A JSON-ready dictionary: finite numbers or ``None`` only."""
        return {
            "format": self.format,
            "source": self.source,
            "samples": self.samples,
            "apogee_ft": _finite(self.apogee_ft, 1),
            "apogee_time_s": _finite(self.apogee_time_s, 3),
            "header_apogee_ft": _finite(self.header_apogee_ft, 1),
            "lift_off_time_s": _finite(self.lift_off_time_s, 3),
            "burnout_time_s": _finite(self.burnout_time_s, 3),
            "burnout_altitude_ft": _finite(self.burnout_altitude_ft, 1),
            "max_velocity_fps": _finite(self.max_velocity_fps, 1),
            "coast_time_s": _finite(self.coast_time_s, 3),
            "ejection_time_s": _finite(self.ejection_time_s, 3),
            "ejection_altitude_ft": _finite(self.ejection_altitude_ft, 1),
            "ejection_source": self.ejection_source,
            "ejection_delay_s": _finite(self.ejection_delay_s, 3),
            "main_time_s": _finite(self.main_time_s, 3),
            "landing_time_s": _finite(self.landing_time_s, 3),
            "descent_rates_fps": [_finite(r, 2) for r in self.descent_rates_fps],
            "descent": [
                {"name": s.name, "start_s": _finite(s.start_s, 3), "end_s": _finite(s.end_s, 3),
                 "rate_fps": _finite(s.rate_fps, 2), "samples": s.samples}
                for s in self.descent
            ],
            "window_s": _finite(self.window_s, 3),
            "noise_ft": _finite(self.noise_ft, 2),
            "spikes_replaced": self.spikes,
            "smoothing": self.smoothing,
            "warnings": list(self.warnings),
        }

    def to_json(self, indent: int | None = 2) -> str:
        """:meth:`to_dict` as JSON text (``allow_nan=False``: never NaN or Infinity)."""
        return json.dumps(self.to_dict(), indent=indent, allow_nan=False)


def _finite(value, digits: int):
    if value is None:
        return None
    value = float(value)
    return round(value, digits) if math.isfinite(value) else None
