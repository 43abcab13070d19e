"""OpenRocket's stored answer beside TR-10's, and what the difference is made of.

A worksheet imported from an OpenRocket design (``tr10tui import-ork``) carries
the stored simulation's results in its ``[openrocket]`` table
(:data:`tr10tui.worksheet.model.OPENROCKET_KEYS`).  :func:`compare` puts them
beside the work area's closed-form answer and the assumptions ledger's best
estimate (:func:`tr10tui.studies.ledger.ledger`), one row per quantity
(TR-10's closed form; the best estimate; OpenRocket's key):

* apogee [ft]: S_B + S_C (step 7); its apogee; ``max_altitude_ft``;
* time to apogee [s], from first ignition: Σ t_b + t_c; the curves' burn times +
  its coast (when it flew the curves); ``time_to_apogee_s``;
* coast [s], top-stage burnout to apogee: t_c (B2); its coast; ``optimum_delay_s``;
* delay [s]: the delay step 8 recommends; the one it recommends; ``optimum_delay_s``;
* rod exit speed [ft/s]: the flier's rod-speed check (the closed form); its rod
  exit speed; ``rod_velocity_fps``.

Each difference is *model − OpenRocket* (ft, s or ft/s), and in % of
OpenRocket's value.  OpenRocket's optimum delay is its coast: the time from the
last burnout to the apogee the flight would reach without an early deployment.

Then the apogee's difference, explained as a walk from TR-10's answer to
OpenRocket's, each part a change ``to − from`` (the ledger's sign), so the parts
add up to ``max_altitude_ft − closed form``:

1. *TR-10's simplifications* (closed form → best estimate): the ledger's rows,
   each of the report's assumptions relaxed in turn (today's totals, the real
   thrust curve, the air thinning with height and the launch rod);
2. *OpenRocket's extras* (best estimate → OpenRocket's apogee without an early
   deployment, ``optimum_altitude_ft``): what OpenRocket flies and the best
   estimate does not — the wind (its rocket weathercocks off the vertical), a
   drag that changes with Mach number and with the shape flying (the boosters
   on the stack), its own motor masses; a remainder, not a measured sum;
3. *OpenRocket's early deployment* (``optimum_altitude_ft`` → ``max_altitude_ft``),
   only when the stored max altitude is lower: the parachute opened before apogee.

numpy only (through the ledger); no textual, no rich.
"""

from __future__ import annotations

import math

from tr10tui.errors import Tr10Error
from tr10tui.records import record
from tr10tui.studies.jsonable import json_value
from tr10tui.studies.ledger import measured_stages, rod_length_ft
from tr10tui.textsafe import visible
from tr10tui.units import M_PER_FT
from tr10tui.worksheet.model import OPENROCKET_TEXT_KEYS

__all__ = ["EARLY_DEPLOYMENT_FT", "LARGEST", "Beside", "ExplainedPart", "OpenRocketComparison",
           "compare"]

#: The stored max altitude more than this [ft] below the optimum altitude is an early
#: deployment.  Both are stored to 0.1 ft, so rounding alone puts them at most 0.1 ft apart.
EARLY_DEPLOYMENT_FT = 0.15
#: A stored number larger than this (in its unit: ft, s, ft/s) is no model rocket's: set aside.
LARGEST = 1e6
#: A worksheet's rod or site this far [ft] from the simulation's is called out in a note.
_SAME_FT = 0.01

_MODELS_WITH_CURVES = ("curve", "atmosphere")


@record(frozen=True)
class Beside:
    """One quantity: OpenRocket's stored value beside the closed form's and the best estimate's."""

    quantity: str  #: "apogee", "time_to_apogee", "coast", "delay" or "rod_exit_speed"
    words: str  #: the row's label
    unit: str  #: "ft", "s" or "ft/s"
    openrocket_key: str  #: the ``[openrocket]`` key the value comes from
    openrocket: float
    closed_form: float | None  #: None: the closed form gives none (a plugged motor's delay)
    closed_form_difference: float | None  #: closed form − OpenRocket
    closed_form_difference_percent: float | None  #: that, in % of OpenRocket's (None: it is ≤ 0)
    best_estimate: float | None
    best_estimate_difference: float | None  #: best estimate − OpenRocket
    best_estimate_difference_percent: float | None


@record(frozen=True)
class ExplainedPart:
    """One part of the way from TR-10's apogee to OpenRocket's: ``change_ft = to_ft − from_ft``."""

    kind: str  #: "simplifications", "extras" or "early-deployment"
    part: str  #: in words ("OpenRocket's extras (wind 6.6 ft/s, ...)")
    from_model: str
    to_model: str
    from_ft: float
    to_ft: float
    change_ft: float
    change_percent: float | None  #: in % of ``from_ft`` (None: it is ≤ 0)
    #: The ledger's rows this part is made of: ``{"model", "assumption", "change_ft"}``.
    rows: tuple = ()


@record(frozen=True)
class OpenRocketComparison:
    """Result of :func:`compare`."""

    file: str | None
    configuration: str | None
    simulation: str | None
    stored: dict  #: the worksheet's ``[openrocket]`` table as loaded
    #: :class:`Beside`, in the module's order (a row only where OpenRocket stores the value)
    rows: tuple
    explained: tuple  #: :class:`ExplainedPart`, TR-10's answer first (empty: nothing to explain)
    #: OpenRocket's max altitude − the closed form's apogee [ft]: the parts' sum.
    explained_change_ft: float | None
    notes: tuple  #: sentences: what OpenRocket flew, where the rows do not compare like with like

    def row(self, quantity: str) -> Beside | None:
        """The row of ``quantity`` ("apogee", ...), or None when OpenRocket stores no value."""
        return next((r for r in self.rows if r.quantity == quantity), None)

    def to_json(self) -> dict:
        """The ``solve --json`` ``"openrocket"`` object (plain data, no NaN)."""
        return json_value({
            "file": self.file, "configuration": self.configuration,
            "simulation": self.simulation, "stored": dict(self.stored),
            "compared": list(self.rows),
            "explained": list(self.explained),
            "explained_change_ft": self.explained_change_ft,
            "notes": list(self.notes),
        })

    @property
    def headline(self) -> str | None:
        """One sentence on the apogees, or None when OpenRocket stores none."""
        apogee = self.row("apogee")
        if apogee is None:
            return None
        parts = [f"OpenRocket {apogee.openrocket:.0f} ft"]
        for words, value, diff, pct in (
                ("TR-10", apogee.closed_form, apogee.closed_form_difference,
                 apogee.closed_form_difference_percent),
                ("best estimate", apogee.best_estimate, apogee.best_estimate_difference,
                 apogee.best_estimate_difference_percent)):
            if value is not None:
                parts.append(f"{words} {value:.0f} ft ({_signed(diff, 0, 'ft', pct)})")
        return "Apogee: " + ", ".join(parts)

    def page_lines(self) -> list[tuple[str, str]]:
        """The solution page's "Beside OpenRocket" (kinds as the page's ``page_lines``)."""
        out = [("step", "Beside OpenRocket"), ("note", _source_words(self))]
        if not self.rows:
            out.append(("note", "The [openrocket] table holds no stored results to compare."))
            return out + [("note", n) for n in self.notes]
        out += _table_lines(self.rows)
        if self.explained:
            first, last = self.explained[0], self.explained[-1]
            out.append(("result", f"From TR-10's {first.from_ft:.0f} ft to OpenRocket's "
                                  f"{last.to_ft:.0f} ft: "
                                  f"{_signed(self.explained_change_ft, 0, 'ft')}, of which"))
            for p in self.explained:
                change = _signed(p.change_ft, 0, "ft", p.change_percent)
                out.append(("line", f"{change:<17}{p.part}"))
                out += [("line", f"{'':<4}{_signed(r['change_ft'], 0, 'ft'):<13}{r['assumption']}")
                        for r in p.rows]
        out += [("note", n) for n in self.notes]
        return out


def _signed(value, places: int, unit: str | None, percent=None) -> str:
    """``+11 ft (+1.0%)``, with a minus sign; "—" for None."""
    if value is None:
        return "—"
    text = f"{value:+.{places}f}" + (f" {unit}" if unit else "")
    text = text.replace("-", "−")
    if percent is not None:
        text += f" ({percent:+.1f}%)".replace("-", "−")
    return text


def _plain(value, unit: str) -> str:
    if value is None:
        return "—"
    return f"{value:.0f}" if unit != "s" else f"{value:.2f}"


def _table_lines(rows) -> list[tuple[str, str]]:
    """The rows as a table: the three values, then the two differences (% for ft and ft/s)."""
    labels = [f"{r.words} [{r.unit}]" for r in rows]
    width = max(len(x) for x in labels) + 1
    head = f"{'':<{width}}{'TR-10':>6}{'best':>6}{'OpenRocket':>12}  {'TR-10 − OR':<16}best − OR"
    out = [("line", head)]
    for label, r in zip(labels, rows, strict=True):
        places, pct = (2, False) if r.unit == "s" else (0, True)
        closed = _signed(r.closed_form_difference, places, None,
                         r.closed_form_difference_percent if pct else None)
        best = _signed(r.best_estimate_difference, places, None,
                       r.best_estimate_difference_percent if pct else None)
        values = "".join(f"{_plain(v, r.unit):>{w}}" for v, w in
                         ((r.closed_form, 6), (r.best_estimate, 6), (r.openrocket, 12)))
        out.append(("line", f"{label:<{width}}{values}  {closed:<16}{best}".rstrip()))
    return out


def _source_words(c: OpenRocketComparison) -> str:
    what = [visible(x, 80) for x in (c.file, c.configuration) if x]
    words = "OpenRocket's stored results"
    if c.simulation:
        words += f" ('{visible(c.simulation, 80)}')"
    if what:
        words += " of " + ", ".join(what)
    return words + "; differences are model − OpenRocket."


# --------------------------------------------------------------------------- the computation


def _number(table: dict, key: str) -> float | None:
    """``table[key]`` as a float within ±:data:`LARGEST`, else None (missing, text, NaN, huge)."""
    value = table.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        value = float(value)
    except OverflowError:  # an int past float's range
        return None
    return value if math.isfinite(value) and abs(value) <= LARGEST else None


def _finite(value) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def _percent(diff: float | None, base: float | None) -> float | None:
    if diff is None or base is None or not base > 0:
        return None
    return _finite(100.0 * diff / base)


def _beside(quantity, words, unit, key, stored, closed, best) -> Beside | None:
    theirs = _number(stored, key)
    if theirs is None:
        return None
    closed, best = _finite(closed), _finite(best)
    d_closed = None if closed is None else _finite(closed - theirs)
    d_best = None if best is None else _finite(best - theirs)
    return Beside(quantity, words, unit, key, theirs, closed, d_closed, _percent(d_closed, theirs),
                  best, d_best, _percent(d_best, theirs))


def _best_time_to_apogee(solution, best, base_dir) -> float | None:
    """The best estimate's time from first ignition to apogee [s], when it flew the curves."""
    if best is None or best.model not in _MODELS_WITH_CURVES:
        return None
    try:
        stages = measured_stages(solution, base_dir)
    except (Tr10Error, OSError, ValueError):
        return None
    return sum(float(st.times_s[-1]) for st in stages) + best.coast_time_s


def compare(solution, ledger=None, base_dir=None) -> OpenRocketComparison | None:
    """OpenRocket's stored results beside the worksheet's answers (module docstring).

    Parameters
    ----------
    solution : tr10tui.worksheet.solution.Solution
        ``solve(ws, base_dir)``'s result; the worksheet's ``openrocket`` dict is
        its ``[openrocket]`` table.
    ledger : tr10tui.studies.ledger.Ledger, optional
        The worksheet's assumptions ledger (``ledger(solution, base_dir)``); without it
        there is no best-estimate column and the difference is not explained.
    base_dir : path, optional
        The worksheet's folder (for the best estimate's time to apogee: its motors' curves).

    Returns
    -------
    OpenRocketComparison or None
        None when the worksheet has no ``[openrocket]`` table or did not solve.
    """
    stored = dict(getattr(solution.worksheet, "openrocket", None) or {})
    if not stored or not solution.ok or solution.results is None:
        return None
    r = solution.results
    best = None if ledger is None else ledger.best_estimate
    closed_time = sum(float(s.burn_s) for s in solution.stages) + float(r.coast_time_s)
    rod_check = next((c for c in solution.checks if c.kind == "rod-speed"), None)
    closed_rod = None if rod_check is None else rod_check.value

    def of_best(name):
        return None if best is None else getattr(best, name)

    rows = [
        _beside("apogee", "apogee", "ft", "max_altitude_ft", stored, r.apogee_ft,
                of_best("apogee_ft")),
        _beside("time_to_apogee", "time to apogee", "s", "time_to_apogee_s", stored, closed_time,
                _best_time_to_apogee(solution, best, base_dir)),
        _beside("coast", "coast", "s", "optimum_delay_s", stored, r.coast_time_s,
                of_best("coast_time_s")),
        _beside("delay", "delay", "s", "optimum_delay_s", stored, r.recommended_delay_s,
                of_best("recommended_delay_s")),
        _beside("rod_exit_speed", "rod exit speed", "ft/s", "rod_velocity_fps", stored, closed_rod,
                of_best("rod_exit_speed_fps")),
    ]
    rows = tuple(x for x in rows if x is not None)
    explained, total = _explained(stored, float(r.apogee_ft), ledger)
    text = {k: stored[k] if isinstance(stored.get(k), str) else None
            for k in ("file", "configuration", "simulation")}
    return OpenRocketComparison(text["file"], text["configuration"], text["simulation"], stored,
                                rows, explained, total, tuple(_notes(solution, stored, rows)))


def _extras_words(stored: dict) -> str:
    wind = _number(stored, "wind_average_fps")
    what = [] if wind is None else [f"wind {wind:.1f} ft/s = {wind * M_PER_FT:.1f} m/s"]
    what += ["Mach- and shape-dependent drag", "its motor masses"]
    return "OpenRocket's extras (" + ", ".join(what) + ")"


def _explained(stored: dict, closed_ft: float, ledger) -> tuple[tuple, float | None]:
    """The parts of the way from the closed form's apogee to OpenRocket's, and their sum."""
    theirs = _number(stored, "max_altitude_ft")
    if theirs is None or ledger is None:
        return (), None
    best = ledger.best_estimate
    optimum = _number(stored, "optimum_altitude_ft")
    early = optimum is not None and theirs < optimum - EARLY_DEPLOYMENT_FT
    uncut = optimum if early else theirs
    uncut_words = ("OpenRocket's apogee without the early deployment" if early
                   else "OpenRocket's max altitude")
    rows = tuple({"model": row.model, "assumption": row.assumption, "change_ft": row.change_ft}
                 for row in ledger.rows[1:])
    steps = [("simplifications", "TR-10's simplifications", "TR-10's closed form",
              "the best estimate", closed_ft, best.apogee_ft, rows),
             ("extras", _extras_words(stored), "the best estimate", uncut_words, best.apogee_ft,
              uncut, ())]
    if early:
        steps.append(("early-deployment", "OpenRocket's early deployment (parachute before apogee)",
                      uncut_words, "OpenRocket's max altitude", optimum, theirs, ()))
    parts = []
    for kind, words, start, end, from_ft, to_ft, made_of in steps:
        change = _finite(to_ft - from_ft)
        if change is None:
            return (), None
        parts.append(ExplainedPart(kind, words, start, end, from_ft, to_ft, change,
                                   _percent(change, from_ft), made_of))
    return tuple(parts), _finite(theirs - closed_ft)


def _notes(solution, stored: dict, rows) -> list[str]:
    notes = []
    if any(r.quantity in ("coast", "delay") for r in rows):
        notes.append("coast: top-stage burnout to apogee, against OpenRocket's optimum delay (its "
                     "coast to the apogee without an early deployment); delay: the made delay each "
                     "model recommends, against that optimum delay.")
    odd = [k for k, v in stored.items() if k not in OPENROCKET_TEXT_KEYS and _number(stored, k)
           is None]
    if odd:
        notes.append("Not compared: " + ", ".join(f"openrocket.{visible(k, 40)}" for k in odd)
                     + f" (not a number within ±{LARGEST:,.0f}).")
    early = _number(stored, "optimum_altitude_ft")
    theirs = _number(stored, "max_altitude_ft")
    if early is not None and theirs is not None and theirs < early - EARLY_DEPLOYMENT_FT:
        notes.append(f"OpenRocket's parachute opened before apogee: its max altitude and time to "
                     f"apogee are of the flight cut short; without that it reaches {early:.0f} ft.")
    rod = _number(stored, "rod_length_ft")
    try:
        ours = rod_length_ft(solution.worksheet)
    except Tr10Error:
        ours = None
    if rod is not None and ours is not None and abs(rod - ours) > _SAME_FT \
            and any(r.quantity == "rod_exit_speed" for r in rows):
        notes.append(f"The worksheet's launch rod is {ours:g} ft, OpenRocket's {rod:g} ft: the rod "
                     "exit speeds differ for that too.")
    site = _number(stored, "launch_altitude_ft")
    here = solution.inputs.site_altitude_ft if solution.inputs is not None else None
    if site is not None and here is not None and abs(site - here) > _SAME_FT:
        notes.append(f"The worksheet's site is at {here:g} ft, OpenRocket launched from "
                     f"{site:g} ft.")
    return notes
