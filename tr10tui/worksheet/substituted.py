"""The closed forms with the numbers put in: the lines that let a student follow a step by hand.

Each function returns the lines of one equation of the work area, written as
``symbol = formula = the numbers substituted = result``, with the symbols it
brings in defined the first time they appear (:class:`Definitions`).  The numbers
carried from one line to the next are shown to five significant figures
(:func:`tr10tui.worksheet.format.figures`) and each result to one decimal more
than the step's answer, so that the printed numbers give the printed result to
within rounding; the results themselves are the solver's (from
:func:`tr10tui.physics.stack.fly_stack`), never worked out from the rounded text.

The forms are docs/model.md's: (A1), (A2) §2.3, (B1), (B2) §2.4, (C1), (C2) and
a ≤ 0 §2.7; C, g and ρ0 §1.3; the report's printed constants (235.26, 87.0,
2.7041, 117.63 and 0.369807, printed 3.6981) §1.3 and §3.3, shown in a note for
checking against the paper.  No numpy here (the solver's cold start).
"""

from __future__ import annotations

import math
from dataclasses import field

from tr10tui.physics.constants import C_BETA, G_FTPS2, RHO0_SLUG_FT3
from tr10tui.records import record
from tr10tui.worksheet import format as fmt

__all__ = [
    "C_TEXT",
    "G_TEXT",
    "REPORT_CONSTANTS",
    "Definitions",
    "beta0_line",
    "burnout_lines",
    "coast_altitude_lines",
    "coast_time_lines",
    "upper_stage_lines",
]

#: C as the report prints it in (B1), "7569.386 β" [ft²/s² per oz/in²] (docs/model.md §1.3).
C_TEXT = f"{C_BETA:.3f}"
#: g [ft/s²] as typed in tr10tui.physics.constants (the report's terminology table).
G_TEXT = fmt.given(G_FTPS2)
#: The report's chart-form constants, worked out from C and g and shown to the digits the
#: report prints them with (docs/model.md §1.3; 0.369807 is printed 3.6981, §3.3).
REPORT_CONSTANTS = {
    "C/g": f"{C_BETA / G_FTPS2:.2f}",  # 235.26: (A1), (B3), (C1)
    "√C": f"{math.sqrt(C_BETA):.1f}",  # 87.0: (A2), (B2), (C1), (C2)
    "g/√C": f"{G_FTPS2 / math.sqrt(C_BETA):.6f}",  # 0.369807: (A1), (A2), (C1), (C2)
    "√C/g": f"{math.sqrt(C_BETA) / G_FTPS2:.4f}",  # 2.7041: (B2)
    "C/2g": f"{C_BETA / (2.0 * G_FTPS2):.2f}",  # 117.63: (B1)
}

_SUB = "    "  # a definition's indent under its line (as step 1's motor lines)


@record
class Definitions:
    """The symbols the work area has defined so far: each is defined once, where it first
    appears (the steps are built in order)."""

    done: set = field(default_factory=set)

    def define(self, *pairs: tuple[str, str]) -> list[str]:
        """One indented line of the ``(symbol, words)`` pairs not defined yet (or none)."""
        fresh = [words for symbol, words in pairs if symbol not in self.done]
        self.done.update(symbol for symbol, _ in pairs)
        return [_SUB + "; ".join(fresh)] if fresh else []


def _f(value: float) -> str:
    return fmt.figures(value)


def _result(value: float, unit: str, decimals: int) -> str:
    """A result one decimal finer than the step's answer: '46.1 ft'."""
    return fmt.quantity(value, unit, decimals + 1)


def beta0_line(beta: float, name: str, defs: Definitions) -> tuple[float, list[str]]:
    """``β0 = C·β_t = 7569.386 × 2.8636 = 21,676 ft²/s²`` (``name`` "β0" or "β0c").

    Returns (β0 [ft²/s²], the lines).
    """
    b0 = C_BETA * beta
    symbol = "β_t" if name == "β0" else "β_c"
    lines = [f"{name} = C·{symbol} = {C_TEXT} × {_f(beta)} = {_f(b0)} ft²/s²"]
    lines += defs.define(("β0", "β0 = C·β: the density ballistic coefficient, the derivation's "
                                "W/(C_D·A·½ρ)"))
    lines += defs.define(("C", f"C = (144/16)/(½ρ0) = {C_TEXT} ft²/s² per oz/in² "
                               "(docs/model.md §1.3)"))
    lines += defs.define(("ρ0", f"ρ0 = {RHO0_SLUG_FT3:g} slug/ft³: the sea-level air density"))
    if name == "β0c":
        lines += defs.define(("β0c", "β0c: β0 of the burnt-out rocket, coasting"))
    return b0, lines


def _x_line(a: float, b0: float, burn_s: float, defs: Definitions) -> tuple[float, list[str]]:
    x = G_FTPS2 * burn_s * math.sqrt(a / b0)
    lines = [f"x = g·t_b·√(a/β0) = {G_TEXT} × {fmt.typed_or_figures(burn_s)} s × "
             f"√({_f(a)} / {_f(b0)}) = {_f(x)}"]
    lines += defs.define(("g", f"g = {G_TEXT} ft/s²: standard gravity"),
                         ("t_b", "t_b: the motor's burn time"),
                         ("x", "x: the argument at burnout"))
    return x, lines


def burnout_lines(beta_t: float, a: float, burn_s: float, s_b: float, v_b: float,
                  decimals: tuple[int, int], defs: Definitions) -> list[str]:
    """Step 4: β0, x, then (A1) and (A2) substituted, the first stage from rest (§2.3).

    Parameters
    ----------
    beta_t : float
        Thrusting β, K folded in [oz/in²].
    a : float
        Drag-free acceleration [g's], more than 0.
    burn_s : float
        Burn time t_b [s].
    s_b, v_b : float
        The solver's burnout altitude [ft] and velocity [ft/s], shown as the results.
    decimals : tuple of int
        The step's decimals for S_B and V_B (the lines show one more).
    defs : Definitions
        The symbols defined so far (updated).
    """
    b0, lines = beta0_line(beta_t, "β0", defs)
    x, more = _x_line(a, b0, burn_s, defs)
    lines += more
    lines.append(f"S_B = (β0/g)·ln cosh x = ({_f(b0)} / {G_TEXT})·ln cosh {_f(x)} = "
                 f"{_result(s_b, 'ft', decimals[0])}   (A1)")
    lines.append(f"V_B = √(a·β0)·tanh x = √({_f(a)} × {_f(b0)})·tanh {_f(x)} = "
                 f"{_result(v_b, 'ft/s', decimals[1])}   (A2)")
    return lines


def thrusting_note() -> str:
    """The report's chart forms of (A1), (A2), for checking against the paper."""
    k = REPORT_CONSTANTS
    return (f"in the report's units: S_B = {k['C/g']}·β_t·ln cosh x, V_B = {k['√C']}·√(a·β_t)·"
            f"tanh x, x = {k['g/√C']}·√(a/β_t)·t_b; the report prints the factor of x as 3.6981 "
            "and its (A2) without the √a: docs/model.md §3.2, §3.3")


def upper_stage_lines(k: int, beta_t: float, a: float, burn_s: float, v1: float, gain: float,
                      v_out: float, defs: Definitions) -> list[str]:
    """Step 4.k: stage ``k``'s β0 and (C1), (C2) from V_B(k−1) (§2.7), a > 0, a = 0 or a < 0.

    Parameters
    ----------
    k : int
        The stage, 2 or 3.
    beta_t : float
        The stage's thrusting β [oz/in²].
    a : float
        Its drag-free acceleration [g's] (any sign: an upper stage may have a ≤ 0).
    burn_s : float
        Its burn time t_b [s].
    v1 : float
        V_B(k−1), the burnout velocity of the stage below [ft/s].
    gain, v_out : float
        The solver's S_Bk [ft] and V_Bk [ft/s], shown as the results (to 0.1).
    defs : Definitions
        The symbols defined so far (updated).
    """
    b0, lines = beta0_line(beta_t, "β0", defs)
    below = f"V_B{k - 1}"
    sign = "" if a > 0 else " with a = 0" if a == 0 else " with a < 0"
    s_text = f"{_result(gain, 'ft', 0)}   (C1{sign})"
    v_text = f"{_result(v_out, 'ft/s', 0)}   (C2{sign})"
    where = [(below, f"{below}: the burnout velocity of stage {k - 1}, the speed stage {k} "
                     "lights at")]
    if a > 0:
        x, more = _x_line(a, b0, burn_s, defs)
        lines += more
        v_p = math.sqrt(a * b0)
        r = v1 / v_p
        lines.append(f"v_p = √(a·β0) = √({_f(a)} × {_f(b0)}) = {_f(v_p)} ft/s")
        lines += defs.define(("v_p", "v_p: the powered terminal speed, at which drag and weight "
                                     "together equal the thrust"))
        lines.append(f"r = {below}/v_p = {_f(v1)} / {_f(v_p)} = {_f(r)}")
        lines += defs.define(*where)
        lines += defs.define(("r", f"r: {below} as a fraction of v_p"))
        lines.append(f"S_B{k} = (β0/g)·ln(cosh x + r·sinh x) = ({_f(b0)} / {G_TEXT})·"
                     f"ln(cosh {_f(x)} + {_f(r)} × sinh {_f(x)}) = {s_text}")
        lines.append(f"V_B{k} = v_p·(r + tanh x)/(1 + r·tanh x) = {_f(v_p)} × "
                     f"({_f(r)} + tanh {_f(x)})/(1 + {_f(r)} × tanh {_f(x)}) = {v_text}")
        return lines
    t_b = fmt.typed_or_figures(burn_s)
    if a == 0:  # thrust equals weight: only drag slows it
        q = G_FTPS2 * v1 * burn_s / b0
        lines.append(f"q = g·{below}·t_b/β0 = {G_TEXT} × {_f(v1)} × {t_b} s / {_f(b0)} = {_f(q)}")
        lines += defs.define(*where, ("t_b", "t_b: the motor's burn time"))
        lines.append(f"S_B{k} = (β0/g)·ln(1 + q) = ({_f(b0)} / {G_TEXT})·ln(1 + {_f(q)}) = "
                     f"{s_text}")
        lines.append(f"V_B{k} = {below}/(1 + q) = {_f(v1)} / (1 + {_f(q)}) = {v_text}")
        return lines
    # a < 0: like coasting with gravity scaled by −a; angles to six figures (cos c is small)
    w = math.sqrt(-a * b0)
    c = math.atan(v1 / w)
    y = G_FTPS2 * w * burn_s / b0
    lines.append(f"w = √(−a·β0) = √({_f(-a)} × {_f(b0)}) = {_f(w)} ft/s")
    lines += defs.define(("w", "w: for a < 0, the speed at which drag equals weight less thrust"))
    lines.append(f"c = atan({below}/w) = atan({_f(v1)} / {_f(w)}) = {fmt.figures(c, 6)}")
    lines += defs.define(*where, ("c", "c: an angle in radians"))
    lines.append(f"y = g·w·t_b/β0 = {G_TEXT} × {_f(w)} × {t_b} s / {_f(b0)} = "
                 f"{fmt.figures(y, 6)}")
    lines += defs.define(("t_b", "t_b: the motor's burn time"), ("y", "y: in radians"))
    c6, y6 = fmt.figures(c, 6), fmt.figures(y, 6)
    lines.append(f"S_B{k} = (β0/g)·ln(cos(c − y)/cos c) = ({_f(b0)} / {G_TEXT})·"
                 f"ln(cos({c6} − {y6})/cos {c6}) = {s_text}")
    lines.append(f"V_B{k} = w·tan(c − y) = {_f(w)} × tan({c6} − {y6}) = {v_text}")
    return lines


def upper_stage_note() -> str:
    """The report's printed (C1), (C2), for checking against the paper."""
    k = REPORT_CONSTANTS
    v_p = f"{k['√C']}·√β·√a"
    return (f"the report prints (C1) as S_2 = {k['C/g']}·β·ln{{cosh x + V_B1/({v_p})·sinh x}} "
            f"and (C2) as V_B2 = {v_p}·tanh{{x + tanh⁻¹[V_B1/({v_p})]}}, x = {k['g/√C']}·"
            f"√(a/β)·t (printed 3.6981); {v_p} is v_p, so V_B1/({v_p}) is r. The (C2) above "
            "gives the same number where tanh⁻¹ r has a value (r < 1) and holds for r ≥ 1 "
            "too: docs/model.md §3.5; a ≤ 0: §2.7")


def coast_altitude_lines(beta_c: float, v_b: float, s_c: float, decimals: int,
                         defs: Definitions, top: str | None = None) -> list[str]:
    """Step 6: β0c, then (B1) substituted (§2.4).

    ``beta_c`` [oz/in²], the top stage's burnout velocity ``v_b`` [ft/s], the solver's
    ``s_c`` [ft] shown to ``decimals`` + 1 places; ``top`` names V_B of a multi-stage
    rocket ("V_B2 of step 4.2").
    """
    b0c, lines = beta0_line(beta_c, "β0c", defs)
    lines.append(f"S_C = (β0c/2g)·ln(1 + V_B²/β0c) = ({_f(b0c)} / (2 × {G_TEXT}))·"
                 f"ln(1 + {_f(v_b)}² / {_f(b0c)}) = {_result(s_c, 'ft', decimals)}   (B1)")
    if top:
        lines += defs.define(("V_B top", f"V_B: the top stage's burnout velocity, {top}"))
    return lines


def coast_altitude_note() -> str:
    return f"the report prints (B1) as S_C = {REPORT_CONSTANTS['C/2g']}·β·ln[1 + V_B²/({C_TEXT}·β)]"


def coast_time_lines(beta_c: float, v_b: float, t_c: float, decimals: int) -> list[str]:
    """Step 8: (B2) substituted (§2.4), with step 6's β0c: ``beta_c`` [oz/in²], ``v_b``
    [ft/s], the solver's ``t_c`` [s] shown to ``decimals`` + 1 places."""
    b0c = C_BETA * beta_c
    return [f"t_c = (√β0c/g)·atan(V_B/√β0c) = (√{_f(b0c)} / {G_TEXT})·atan({_f(v_b)} / "
            f"√{_f(b0c)}) = {_result(t_c, 's', decimals)}   (B2, atan in radians)"]


def coast_time_note() -> str:
    k = REPORT_CONSTANTS
    return f"the report prints (B2) as t_C = {k['√C/g']}·√β·tan⁻¹[V_B/({k['√C']}·√β)], in radians"
