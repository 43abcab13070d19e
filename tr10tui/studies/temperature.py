"""Experiment 4 of TR-10's Appendix II: temperature and launch-site altitude (Figure 14).

numpy only: no textual, no rich.
"""

from __future__ import annotations

from typing import ClassVar, NamedTuple

import numpy as np

from tr10tui.errors import InputError
from tr10tui.physics import density_ratio
from tr10tui.records import record
from tr10tui.studies.checks import check_numbers, require_motor
from tr10tui.studies.jsonable import json_fields
from tr10tui.studies.limits import TEMPERATURE_RANGE_F
from tr10tui.studies.rocket import StudyRocket
from tr10tui.worksheet.model import STANDARD_ALTITUDE_FT, STANDARD_TEMPERATURE_F

__all__ = ["REPORT_SITES", "MarkedFlight", "SiteCase", "TemperatureStudy", "temperature_study"]

#: The launch sites of the report's Experiment 4 (altitude ft, temperature °F, the
#: report's apogee for its 1-ounce A8-4 sample rocket that reaches 700 ft at standard).
REPORT_SITES = (
    (f"Standard (sea level, {STANDARD_TEMPERATURE_F:g} °F)", STANDARD_ALTITUDE_FT,
     STANDARD_TEMPERATURE_F, 700.0),
    ("Denver (5,000 ft, 90 °F)", 5000.0, 90.0, 780.0),
    ("Pike's Peak (14,110 ft, 40 °F)", 14110.0, 40.0, 855.0),
)

#: The default temperature axis: -20 to 110 °F (within the accepted range), 1 °F apart.
_DEFAULT_AXIS_F = (-20.0, 110.0, 131)


@record(frozen=True)
class SiteCase:
    """The rocket flown at one launch site and temperature."""

    name: str
    altitude_ft: float  #: [ft]
    temperature_f: float  #: [°F]
    sigma: float  #: K, the report's density factor ρ/ρ0 [unitless] (JSON "K", alias "sigma")
    apogee_ft: float  #: [ft]
    coast_time_s: float  #: [s]
    report_apogee_ft: float | None = None  #: the report's figure for its own sample rocket [ft]

    #: The JSON keys, in order: (key, attribute).  "K" is the report's name for the density
    #: factor, the name every output uses; "sigma" is kept beside it for one version, as
    #: the ``solve --json`` output keeps it (worksheet/solution.py).
    JSON_FIELDS: ClassVar[tuple] = ("name", "altitude_ft", "temperature_f", ("K", "sigma"),
                                    "sigma", "apogee_ft", "coast_time_s", "report_apogee_ft")

    def to_json(self) -> dict:
        """One site of the ``temperature --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


class MarkedFlight(NamedTuple):
    """A measured flight marked on Figure 14 at its launch temperature."""

    temperature_f: float  #: [°F] (the worksheet's when the flight gives none)
    apogee_ft: float  #: [ft]
    note: str


@record
class TemperatureStudy:
    """Experiment 4 (Figure 14): apogee against launch temperature at the site."""

    site_altitude_ft: float  #: [ft]
    temperatures_f: np.ndarray  #: [°F]
    apogee_ft: np.ndarray  #: [ft], NaN where the rocket cannot fly
    coast_time_s: np.ndarray  #: [s]
    current: SiteCase  #: the worksheet's own site and temperature
    cases: list[SiteCase]  #: standard conditions, Denver, Pike's Peak
    flights: list[MarkedFlight]  #: measured (temperature °F, apogee ft, note)

    #: The ``temperature --json`` keys, in order: (key, attribute).
    JSON_FIELDS: ClassVar[tuple] = ("site_altitude_ft", ("temperature_f", "temperatures_f"),
                                    "apogee_ft", "coast_time_s", "current", "cases", "flights")

    def to_json(self) -> dict:
        """The ``temperature --json`` contract."""
        return json_fields(self, self.JSON_FIELDS)


def temperature_study(rocket: StudyRocket, temperatures_f=None, flights=(),
                      site_altitude_ft: float | None = None) -> TemperatureStudy:
    """Experiment 4: apogee against launch temperature at the launch site (Figure 14).

    K = δ(H)·518.67/(T + 459.67) (``docs/model.md §4.2``) for each temperature T [°F]
    at the site altitude H [ft] (the worksheet's unless given).  Measured
    flights with an apogee are marked at their own temperature, or at the
    worksheet's when they give none.  The report's cases (standard conditions,
    Denver, Pike's Peak) are flown with this rocket.

    Parameters
    ----------
    rocket : StudyRocket
    temperatures_f : array_like, optional
        Launch temperatures [°F], within :data:`~tr10tui.studies.limits.TEMPERATURE_RANGE_F`;
        default -20 to 110 °F.
    flights : sequence of FlightRecord, optional
    site_altitude_ft : float, optional
        The launch site [ft] (default the worksheet's).

    Raises
    ------
    tr10tui.errors.InputError
        For no motor, a temperature out of range, or a site the density law refuses.
    """
    require_motor(rocket)
    h = rocket.site_altitude_ft if site_altitude_ft is None else float(site_altitude_ft)
    low, high = TEMPERATURE_RANGE_F
    if temperatures_f is None:
        first, last, count = _DEFAULT_AXIS_F
        temps = np.linspace(max(low, first), min(high, last), count)
    else:
        temps = np.asarray(temperatures_f, dtype=float)
    check_numbers(temps, "launch temperature", "°F", low=low, high=high, field="temperature_f")
    try:
        sigma = density_ratio(h, temps)
    except ValueError as err:
        raise InputError(str(err), "site.altitude_ft") from None
    flight = rocket.fly(sigma=sigma)

    def case(name, alt, temp, report=None):
        s = float(density_ratio(alt, temp))
        f = rocket.fly(sigma=s)
        return SiteCase(name, alt, temp, s, float(f.apogee_ft), float(f.coast_time_s), report)

    current = case("This site", h, rocket.site_temperature_f)
    cases = [case(name, alt, temp, report) for name, alt, temp, report in REPORT_SITES]
    marked = [MarkedFlight(rocket.site_temperature_f if f.temperature_f is None
                           else f.temperature_f, f.apogee_ft, f.note)
              for f in flights if f.apogee_ft is not None]
    return TemperatureStudy(h, temps, flight.apogee_ft, flight.coast_time_s, current, cases, marked)
