"""Display units: the report's (oz, ozf, in, ft, ft/s, °F) or metric (g, N, mm, m, m/s, °C).

Worksheets, files and :func:`~tr10tui.worksheet.solve.solve` always work in the
report's units; this module converts numbers and the work area's text for
display, and converts what a person types in metric back to the report's units.
No textual and no rich here.

Metric choices: weights (the report's ounces are ounce-force) are shown in
grams(-force), a motor's thrust in newtons (in the report's units, ounces-force:
"ozf"), diameters in millimetres, the drag form factor C_DA in cm², the
ballistic coefficient β in g/cm², altitudes in metres, velocities in m/s and
temperatures in °C.  Seconds, accelerations (in g's, never "g", which is grams) and
C_D are the same in both.

The solver's words pass through :func:`solver_words` on their way to the screen, in
either system: the thrust of step 3's acceleration line in ozf, the acceleration in g's,
no "(unitless)" in a message.
"""

import math
import re

from tr10tui.records import record
from tr10tui.units import CM2_PER_IN2, G_PER_OZ, M_PER_FT, MM_PER_IN, N_PER_OZF
from tr10tui.worksheet import format as fmt

__all__ = ["CM2_PER_IN2", "CONVERSIONS", "G_PER_OZ", "METRIC", "MM_PER_IN", "M_PER_FT",
           "N_PER_OZF", "REPORT", "SYSTEMS", "Conversion", "check_system", "convert_message",
           "convert_text", "decimals", "input_text", "parse_input", "quantity", "significant",
           "solver_words", "to_display", "to_report", "unit_label"]

REPORT = "report"
METRIC = "metric"
SYSTEMS = (REPORT, METRIC)


@record(frozen=True)
class Conversion:
    """From a report unit to its metric counterpart: metric = factor·report + offset.

    ``shift`` is how many more decimals the metric number needs than the
    report's to carry the same precision (61 ft → 18.6 m: one more).
    """

    report: str
    metric: str
    factor: float
    offset: float = 0.0
    shift: int = 0

    def to_metric(self, value: float) -> float:
        return value * self.factor + self.offset

    def from_metric(self, value: float) -> float:
        return (value - self.offset) / self.factor


_F_TO_C = Conversion("°F", "°C", 5.0 / 9.0, -32.0 * 5.0 / 9.0, 1)

#: Report unit → conversion.  "oz3" is format.py's three-decimal ounces; "ozf" a thrust
#: (ounces-force, shown in newtons: 1 ozf = 0.278 N, one decimal more).
CONVERSIONS: dict[str, Conversion] = {
    "oz": Conversion("oz", "g", G_PER_OZ, shift=-1),
    "oz3": Conversion("oz", "g", G_PER_OZ, shift=-1),
    "ozf": Conversion("ozf", "N", N_PER_OZF, shift=1),
    "in": Conversion("in", "mm", MM_PER_IN, shift=-1),
    "in²": Conversion("in²", "cm²", CM2_PER_IN2, shift=0),
    "oz/in²": Conversion("oz/in²", "g/cm²", G_PER_OZ / CM2_PER_IN2, shift=0),
    "ft": Conversion("ft", "m", M_PER_FT, shift=1),
    "ft/s": Conversion("ft/s", "m/s", M_PER_FT, shift=1),
    "°F": _F_TO_C,
}


def check_system(system: str) -> str:
    if system not in SYSTEMS:
        raise ValueError(f"units must be one of {', '.join(SYSTEMS)}, not {system!r}")
    return system


def unit_label(unit: str, system: str) -> str:
    """The unit as shown in ``system`` ('oz' → 'g' in metric)."""
    conv = CONVERSIONS.get(unit)
    if conv is None:
        return unit
    return conv.metric if check_system(system) == METRIC else conv.report


def to_display(value: float, unit: str, system: str) -> float:
    """A report-unit value in ``system``'s unit."""
    conv = CONVERSIONS.get(unit)
    if conv is None or check_system(system) == REPORT:
        return value
    return conv.to_metric(value)


def to_report(value: float, unit: str, system: str) -> float:
    """A value typed in ``system``'s unit, in the report's unit (the inverse of to_display)."""
    conv = CONVERSIONS.get(unit)
    if conv is None or check_system(system) == REPORT:
        return value
    return conv.from_metric(value)


def decimals(unit: str, report_decimals: int, system: str) -> int:
    """Decimals that carry a report-precision number into ``system``."""
    conv = CONVERSIONS.get(unit)
    if conv is None or check_system(system) == REPORT:
        return report_decimals
    return max(0, report_decimals + conv.shift)


def quantity(value: float, unit: str, report_decimals: int, system: str) -> str:
    """'1.00 oz' in the report's units, '28.3 g' in metric; '—' for a non-finite value.

    In metric the value is first rounded as the report prints it, then
    converted, exactly as :func:`convert_text` converts the work area's lines:
    a result then always agrees with the line above it (330 ft → 100.6 m on
    both, not 100.7 m from 330.28 ft).
    """
    places = decimals(unit, report_decimals, system)
    if check_system(system) == METRIC and unit in CONVERSIONS and math.isfinite(value):
        value = float(fmt.number(value, report_decimals))
    shown = to_display(value, unit, system)
    return fmt.quantity(shown, unit_label(unit, system), places)


def significant(value: float, digits: int = 4) -> float:
    """``value`` rounded to ``digits`` significant digits (0 stays 0)."""
    if value == 0 or not math.isfinite(value):
        return value
    return round(value, digits - 1 - int(math.floor(math.log10(abs(value)))))


def input_text(value, unit: str, system: str) -> str:
    """How a stored input shows in an entry field: '0.43' (oz) or '12.19' (g).

    ``None`` shows as ''; text that is not a number is shown exactly as stored.
    """
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    value = float(value)
    if math.isnan(value):
        return "nan"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    if check_system(system) == REPORT or unit not in CONVERSIONS:
        return fmt.given(value)
    return fmt.given(significant(to_display(value, unit, system), 4))


def parse_input(text: str, unit: str, system: str):
    """What a typed entry means in report units.

    Returns ``None`` for a blank entry, a float (converted from metric) for a
    number — including NaN and infinity, which the worksheet checker reports —
    and otherwise the text itself, so that the checker can say what is wrong
    and nothing typed is lost.
    """
    stripped = text.strip()
    if not stripped:
        return None
    try:
        number = float(stripped)
    except ValueError:
        return text
    if not math.isfinite(number):
        return number
    return to_report(number, unit, system)


# ----------------------------------------------------------------- text of the work area

#: A number as the solver writes it: "-0.43", "28", "1.00e+20" (format.number's huge ones).
_NUM = r"[-−]?\d+(?:\.\d+)?(?:e[-+]\d+)?"
_NUMBER = r"(?<![\w.])(?P<num>" + _NUM + ")"
_TEXT_UNITS = {
    # longest first; the optional trailing "." is the report's abbreviation dot
    "oz/in²": "oz/in²",
    "oz./in.²": "oz/in²",
    "in²": "in²",
    "in.²": "in²",
    "ft/s": "ft/s",
    "ft./sec.": "ft/s",
    "ozf": "ozf",
    "oz": "oz",
    "in": "in",
    "ft": "ft",
    "°F": "°F",
}
_UNIT_RE = "|".join(re.escape(u) for u in sorted(_TEXT_UNITS, key=len, reverse=True))
_QUANTITY_RE = re.compile(_NUMBER + r"(?P<sp>\s?)(?P<unit>" + _UNIT_RE + r")(?P<dot>\.?)(?![\w/²])")


def _decimals_of(number: str) -> int:
    mantissa = number.split("e", 1)[0]
    return len(mantissa.split(".", 1)[1]) if "." in mantissa else 0


# ----------------------------------------------------------------- the solver's words

#: Step 3's acceleration line, "a = N·T/(W − N·½W_p) − 1 = 28 oz. / 0.945 oz − 1 = 28.63 g":
#: the thrust (an ounce-force) and the acceleration (in g's).
_ACCELERATION_LINE_RE = re.compile(
    r"= (?P<thrust>" + _NUM + r") oz\.? / (?P<weight>" + _NUM + r" oz) − 1 = (?P<a>" + _NUM
    + r") g(?![\w'])")
#: A solver's message about the thrust: "28 oz of average thrust".
_THRUST_WORDS_RE = re.compile(r"(?<![\w.])(?P<num>" + _NUM + r") oz(?= of (?:average )?thrust)")
#: "a number of (unitless)", "more than zero (unitless)": a plain number has no unit to name.
_UNITLESS_RE = re.compile(r" (?:of )?\(unitless\)")
#: A number of eight digits or more before its point, as format.given writes a huge input.
_LONG_NUMBER_RE = re.compile(r"(?<![\w.])(?P<num>[-−]?\d{8,}(?:\.\d+)?)(?![\w.])")


def solver_words(text: str) -> str:
    """The solver's ``text`` in the work area's words, the same in both systems.

    The thrust of step 3's acceleration line is an ounce-force ("28 ozf"), its
    acceleration in g's ("28.63 g's"); "a number of (unitless)" is "a number"; a
    number of eight digits or more is written as :func:`format.number` writes a huge one
    ("1.00e+20").
    """
    if " − 1 = " in text:
        text = _ACCELERATION_LINE_RE.sub(
            lambda m: f"= {m['thrust']} ozf / {m['weight']} − 1 = {m['a']} g's", text)
    if "thrust" in text:
        text = _THRUST_WORDS_RE.sub(lambda m: f"{m['num']} ozf", text)
    if "(unitless)" in text:
        text = _UNITLESS_RE.sub("", text)
    return _LONG_NUMBER_RE.sub(lambda m: fmt.number(float(m["num"].replace("−", "-")), 0), text)


def _convert_match(match: re.Match) -> str:
    unit = _TEXT_UNITS[match["unit"]]
    conv = CONVERSIONS[unit]
    raw = match["num"].replace("−", "-")
    value = conv.to_metric(float(raw))
    places = max(0, _decimals_of(raw) + conv.shift)
    return f"{fmt.number(value, places)}{match['sp'] or ' '}{conv.metric}"


def convert_text(text: str, system: str) -> str:
    """The work area's text with every 'number unit' in ``system``, in its words
    (:func:`solver_words`).

    '0.43 oz. + 0.57 oz.' → '12.2 g + 16.2 g'; in the report's units, the words alone.
    """
    text = solver_words(text)
    if check_system(system) == REPORT:
        return text
    if " ozf / " in text:  # thrust over weight: both forces, both in newtons
        text = _FORCE_RATIO_RE.sub(_force_ratio, text)
    return _QUANTITY_RE.sub(_convert_match, text)


#: The acceleration line's thrust over weight, once in the work area's words: "28 ozf / 0.945 oz".
_FORCE_RATIO_RE = re.compile(r"(?P<t>" + _NUM + r") ozf / (?P<w>" + _NUM + r") oz(?= − 1 = )")


def _force_ratio(match: re.Match) -> str:
    conv = CONVERSIONS["ozf"]
    t, w = (match[k].replace("−", "-") for k in ("t", "w"))
    return (f"{fmt.number(conv.to_metric(float(t)), _decimals_of(t) + conv.shift)} N / "
            f"{fmt.number(conv.to_metric(float(w)), _decimals_of(w) + conv.shift)} N")


_WORD_UNITS = {
    "square inches": "in²",
    "ounces": "oz",
    "inches": "in",
    "feet": "ft",
    "°F": "°F",
}
_METRIC_WORDS = {
    "in²": "square centimetres",
    "oz": "grams",
    "in": "millimetres",
    "ft": "metres",
    "°F": "°C",
}
_WORDS_RE = "|".join(re.escape(w) for w in _WORD_UNITS)
# "at least -60 °F", "at most 36000 feet"
_BOUND_RE = re.compile(r"(?P<lead>at (?:least|most) )(?P<num>[-−]?\d+(?:\.\d+)?) (?P<word>" + _WORDS_RE + ")")
# "... more than zero ounces, not -5" (the number given, in the unit named before it)
_GIVEN_RE = re.compile(r"(?P<word>" + _WORDS_RE + r")(?P<mid>, not )(?P<num>[-−]?\d+(?:\.\d+)?)$")
_PLAIN_WORD_RE = re.compile(r"(?<![\w-])(?P<word>" + _WORDS_RE + r")(?![\w-])")


def _metric_number(raw: str, unit: str) -> str:
    conv = CONVERSIONS[unit]
    value = conv.to_metric(float(raw.replace("−", "-")))
    return fmt.given(significant(value, 4))


def convert_message(message: str, system: str) -> str:
    """A checker's message with its numbers and unit words in ``system``.

    'launch temperature must be at most 130 °F, not 140' →
    'launch temperature must be at most 54.44 °C, not 60' in metric; in either system,
    in the work area's words (:func:`solver_words`).
    """
    if check_system(system) == REPORT:
        return solver_words(message)

    def bound(m):
        unit = _WORD_UNITS[m["word"]]
        return f"{m['lead']}{_metric_number(m['num'], unit)} {_METRIC_WORDS[unit]}"

    def given(m):
        unit = _WORD_UNITS[m["word"]]
        return f"{m['word']}{m['mid']}{_metric_number(m['num'], unit)}"

    out = _GIVEN_RE.sub(given, message)
    out = _BOUND_RE.sub(bound, out)
    out = convert_text(out, system)
    return _PLAIN_WORD_RE.sub(lambda m: _METRIC_WORDS[_WORD_UNITS[m["word"]]], out)
