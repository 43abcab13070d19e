"""Altitude from tracking-station angles, the way model rocketeers reduce them.

TR-10's Appendix II asks for "a two station tracking system as outlined in Estes
Industries Technical Report TR-3, 'Altitude Tracking'".  TR-3's own text is not in
this project; the reductions below are the standard ones it and the NAR's contest
rules use, worked out here from the geometry.  Names: a *station* (tracker) reads
the *elevation angle* E of the rocket at apogee above the horizontal, and, with a
theodolite, its *azimuth angle* A in the horizontal plane, measured from the
*baseline* (the measured line between two stations, length b).  Angles in degrees,
ground flat and level with the pad, the instrument at ground level.

Single station, elevation only (:func:`single_station`)
    The station stands a measured distance d from the pad and assumes the rocket
    went straight up: the right triangle pad–station–rocket gives

        h = d · tan E.

    Nothing checks it: wind-cocking toward or away from the station goes straight
    into the answer.

Two stations, elevation and azimuth (:func:`two_station_azimuth`)
    Stations 1 and 2 at the ends of the baseline; each reads its azimuth from the
    baseline toward the rocket's ground point P (both on the same side of the
    baseline) and its elevation.  The ground triangle 1–2–P has the angles A₁, A₂
    and C = 180° − A₁ − A₂ at P, and the side b opposite C.  The law of sines gives
    each station's horizontal distance to P,

        d₁ = b · sin A₂ / sin C,        d₂ = b · sin A₁ / sin C,

    and each station its own altitude, h₁ = d₁ · tan E₁ and h₂ = d₂ · tan E₂.  The
    two are independent answers; the result is their mean and the *closure* is how
    far each lies from it,

        closure = |h₁ − h₂| / (h₁ + h₂) × 100 %,

    the NAR's measure (G. Landis's TRACK.BAS reduction, "vertical midpoint", in
    the NAR Pink Book's altitude-data appendix).  A track *closes* when the
    closure is at most 10 %; one that does not is reported with a warning (re-read
    the angles, or discard the flight).

Two stations in line with the rocket, elevation only (:func:`two_station_in_line`)
    When the rocket's ground point lies on the line through the two stations, the
    two right triangles share the height h.  With the rocket *between* the
    stations, d₁ + d₂ = b and dᵢ = h / tan Eᵢ, so

        h = b · tan E₁ · tan E₂ / (tan E₁ + tan E₂);

    with both stations on the *same side*, the far one b further away,
    h / tan E_far − h / tan E_near = b, so

        h = b · tan E₁ · tan E₂ / |tan E₁ − tan E₂|.

    Two readings fix the two unknowns (h and where the rocket is along the line),
    so there is no closure to check.
"""

from __future__ import annotations

import math

from tr10tui.records import record

#: A two-station track closes when its closure is at most this [%].
CLOSURE_LIMIT_PERCENT = 10.0
#: Below this angle at the rocket's ground point [deg] the sight lines cross so
#: flatly that a small azimuth error moves the answer a lot.
NARROW_CROSSING_DEG = 15.0


@record(frozen=True)
class TrackingResult:
    """The reduced altitude of one tracked flight.

    Attributes
    ----------
    method : str
        ``"single station"``, ``"two stations, elevation and azimuth"`` or
        ``"two stations in line, elevation only"``.
    altitude_ft : float
        The altitude [ft] (the mean of the stations' answers where there are two).
    station_altitudes_ft : tuple of float
        Each station's own answer [ft] (one entry where the method gives one answer).
    station_distances_ft : tuple of float
        Each station's horizontal distance to the rocket's ground point [ft].
    closure_percent : float or None
        100·|h₁ − h₂|/(h₁ + h₂) [%]; None where the method has no check.
    closed : bool or None
        Closure at most :data:`CLOSURE_LIMIT_PERCENT`; None where there is no check.
    warnings : tuple of str
        In words: an open track, a narrow crossing.
    """

    method: str
    altitude_ft: float
    station_altitudes_ft: tuple[float, ...]
    station_distances_ft: tuple[float, ...]
    closure_percent: float | None
    closed: bool | None
    warnings: tuple[str, ...] = ()


def _length(value, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"the {what} must be a number of feet")
    value = float(value)
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"the {what} must be a positive number of feet, not {value:g}")
    return value


def _angle(value, what: str, high: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{what} must be a number of degrees")
    value = float(value)
    if not math.isfinite(value) or not 0.0 < value < high:
        shown = f"{value:g}°" if math.isfinite(value) else "not finite"
        raise ValueError(
            f"{what} must be more than 0° and less than {high:g}°, not {shown}"
        )
    return value


def _tan(degrees: float) -> float:
    return math.tan(math.radians(degrees))


def single_station(distance_ft: float, elevation_deg: float) -> TrackingResult:
    """One station at a known distance from the pad: h = d·tan E.

    Parameters
    ----------
    distance_ft : float
        Horizontal distance from the station to the pad [ft].
    elevation_deg : float
        Elevation angle of the rocket at apogee [deg], 0 < E < 90.

    Returns
    -------
    TrackingResult
        No closure: one reading cannot check itself.
    """
    d = _length(distance_ft, "distance from the station to the pad")
    e = _angle(elevation_deg, "the elevation angle", 90.0)
    h = d * _tan(e)
    return TrackingResult("single station", h, (h,), (d,), None, None)


def two_station_azimuth(baseline_ft: float, elevation1_deg: float, azimuth1_deg: float,
                        elevation2_deg: float, azimuth2_deg: float) -> TrackingResult:
    """Two theodolites on a measured baseline (law of sines on the ground triangle).

    Parameters
    ----------
    baseline_ft : float
        Distance between the stations [ft].
    elevation1_deg, elevation2_deg : float
        Each station's elevation angle [deg], 0 < E < 90.
    azimuth1_deg, azimuth2_deg : float
        Each station's azimuth from the baseline (toward the other station) to the
        rocket [deg], both on the same side of the baseline: 0 < A, A₁ + A₂ < 180.

    Returns
    -------
    TrackingResult
        The mean of the two answers, their closure, ``closed`` and warnings.
    """
    b = _length(baseline_ft, "baseline")
    e1 = _angle(elevation1_deg, "station 1's elevation angle", 90.0)
    e2 = _angle(elevation2_deg, "station 2's elevation angle", 90.0)
    a1 = _angle(azimuth1_deg, "station 1's azimuth from the baseline", 180.0)
    a2 = _angle(azimuth2_deg, "station 2's azimuth from the baseline", 180.0)
    crossing = 180.0 - a1 - a2
    if crossing <= 0.0:
        raise ValueError(
            f"the two azimuths add up to {a1 + a2:g}°: at 180° or more the sight lines do not "
            "meet on that side of the baseline (measure both from the baseline toward the "
            "other station, on the rocket's side)"
        )
    s = math.sin(math.radians(crossing))
    d1 = b * math.sin(math.radians(a2)) / s
    d2 = b * math.sin(math.radians(a1)) / s
    h1 = d1 * _tan(e1)
    h2 = d2 * _tan(e2)
    closure = 100.0 * abs(h1 - h2) / (h1 + h2)
    closed = closure <= CLOSURE_LIMIT_PERCENT
    warnings = []
    if not closed:
        warnings.append(
            f"the track is not closed: station 1 gives {h1:.0f} ft and station 2 {h2:.0f} ft, "
            f"a closure of {closure:.1f} % (over {CLOSURE_LIMIT_PERCENT:g} %); re-check the "
            "readings before using the mean"
        )
    if crossing < NARROW_CROSSING_DEG:
        warnings.append(
            f"the sight lines cross at only {crossing:.1f}° over the ground: a small azimuth "
            "error moves the answer a lot (a longer baseline helps)"
        )
    return TrackingResult("two stations, elevation and azimuth", 0.5 * (h1 + h2), (h1, h2),
                          (d1, d2), closure, closed, tuple(warnings))


def two_station_in_line(baseline_ft: float, elevation1_deg: float, elevation2_deg: float,
                        same_side: bool) -> TrackingResult:
    """Two elevation-only stations in line with the rocket's ground point.

    Parameters
    ----------
    baseline_ft : float
        Distance between the stations [ft].
    elevation1_deg, elevation2_deg : float
        Each station's elevation angle [deg], 0 < E < 90.
    same_side : bool
        True when both stations are on the same side of the rocket (the nearer
        one reads the larger angle); False when the rocket is between them.

    Returns
    -------
    TrackingResult
        One answer (no closure: two readings, two unknowns).
    """
    b = _length(baseline_ft, "baseline")
    e1 = _angle(elevation1_deg, "station 1's elevation angle", 90.0)
    e2 = _angle(elevation2_deg, "station 2's elevation angle", 90.0)
    t1, t2 = _tan(e1), _tan(e2)
    if same_side:
        if math.isclose(t1, t2, rel_tol=1e-12):
            raise ValueError(
                "both stations read the same elevation from the same side: the sight lines "
                "are parallel and never meet (check the readings)"
            )
        h = b * t1 * t2 / abs(t1 - t2)
        method = "two stations in line (same side), elevation only"
    else:
        h = b * t1 * t2 / (t1 + t2)
        method = "two stations in line (rocket between them), elevation only"
    return TrackingResult(method, h, (h,), (h / t1, h / t2), None, None)
