"""Numbers as the report prints them: fixed decimals per quantity, with units."""

import math

#: Decimals the report's solution pages use for each kind of quantity.
DECIMALS = {
    "oz": 2,
    "oz3": 3,  # propellant and average weights: 0.110 oz, 1.315 oz
    "in": 3,
    "in²": 2,
    "oz/in²": 2,
    "ft": 0,
    "ft/s": 0,
    "s": 1,
    "g's": 2,
    "": 3,
}


# The solver formats some fifty numbers per keystroke: format() with a ready-made
# spec is the quickest spelling of f"{value:.{decimals}f}".
_SPECS = {d: f".{d}f" for d in range(10)}


#: From this size up a number is written in scientific notation: no quantity of a model
#: rocket comes near ten million, and 21 digits are unreadable.
HUGE = 1e7
#: Below this size (a millionth) a number that is not zero is written in scientific
#: notation by :func:`number`, down to :data:`ZERO_NOISE`.
TINY = 1e-6
#: Below this size a number is the rounding noise of a zero, and printed as one.
ZERO_NOISE = 1e-12
#: Below this size :func:`given`'s four decimals would show nothing of a typed input.
GIVEN_TINY = 1e-4


def scientific(value: float, tiny: float = TINY) -> str | None:
    """``value`` in scientific notation when it is huge or tiny, else None.

    The one rule of every number the worksheet prints (the work area, ``solve``, the
    printed page): a value of :data:`HUGE` or more, or a tiny one that is not zero
    (under ``tiny``, but not the rounding noise of a zero, under :data:`ZERO_NOISE`),
    is written with three significant digits: '1.00e+20', '5.89e-11'.

    Parameters
    ----------
    value : float
        A finite number.
    tiny : float
        The least size the caller's fixed decimals show [same unit as ``value``].
    """
    size = abs(value)
    if size >= HUGE or ZERO_NOISE <= size < tiny:
        return format(value, ".2e")
    return None


def number(value: float, decimals: int) -> str:
    """``value`` with ``decimals`` places; '—' for a value that is not finite; never "-0.00".

    A huge or tiny value is written in scientific notation (:func:`scientific`):
    '1.00e+20', '5.89e-11'.
    """
    if value is None or not math.isfinite(value):
        return "—"
    shown = scientific(value)
    if shown is not None:
        return shown
    text = format(value, _SPECS.get(decimals) or f".{decimals}f")
    return "0" + text[2:] if text[0] == "-" and float(text) == 0 else text


def given(value: float) -> str:
    """An input as a person typed it: up to four decimals, no trailing zeros.

    A huge input, or one too small for four decimals to show (under
    :data:`GIVEN_TINY`, not zero), is written in scientific notation
    (:func:`scientific`): '1.00e+20 oz', '7.00e-05 in²', never 21 digits or '0.0001'.
    """
    if value is None or not math.isfinite(value):
        return "—"
    shown = scientific(value, GIVEN_TINY)
    if shown is not None:
        return shown
    text = format(value, ".4f").rstrip("0").rstrip(".")
    return text if text not in ("", "-0") else "0"


def quantity(value: float, unit: str, decimals: int | None = None) -> str:
    """'1.37 oz', '44 ft', '4.0 s'."""
    places = DECIMALS.get(unit, 2) if decimals is None else decimals
    shown_unit = "oz" if unit == "oz3" else unit
    text = number(value, places)
    return f"{text} {shown_unit}" if shown_unit else text


def figures(value: float, digits: int = 5) -> str:
    """``value`` to ``digits`` significant figures, for a number carried into the next line.

    '21,676', '0.37421', '2.8636'; a whole number of more than ``digits`` figures is
    shown in full, thousands grouped from 10,000 on; below 10⁻⁴ (or from 10¹⁵) in
    exponent form, '1.2346e-07'.  '—' for a value that is not finite.
    """
    if value is None or not math.isfinite(value):
        return "—"
    size = abs(value)
    if size == 0:
        return "0"
    if size < 1e-4 or size >= 1e15:
        return format(value, f".{digits - 1}e")
    places = max(0, digits - 1 - math.floor(math.log10(size)))
    text = format(value, f".{places}f")
    whole = text.lstrip("-").partition(".")[0]
    if len(whole) >= 5:  # 21,676: grouped from 10,000 on
        text = format(float(text), f",.{places}f")
    return "0" + text[2:] if text[0] == "-" and float(text.replace(",", "")) == 0 else text


def typed_or_figures(value: float, digits: int = 5) -> str:
    """A typed input as typed ('0.32'), else ``value`` to ``digits`` figures (:func:`figures`)."""
    text = given(value)
    return text if text != "—" and float(text) == value else figures(value, digits)
