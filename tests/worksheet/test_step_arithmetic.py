"""Every step's arithmetic can be followed by hand: the substituted lines evaluate to the results.

For each substituted equation, (A1), (A2), (B1), (B2), (C1), (C2) (and the a = 0, a < 0
forms of docs/model.md §2.7), β0 = C·β, x, v_p, r, the thrusting β of step 3 and
the density-corrected β: the numbers are read off the printed line, the formula
is evaluated HERE (the test's own writing of docs/model.md §2.3-§2.7, with
``math``), and the printed result must lie within the rounding of the printed
inputs (each input moved by half a unit in its last printed place, the extremes
taken over every combination) plus half a unit of the printed result.  That result
is then compared with the step's answer at the answer's printed precision, and the
numbers carried from line to line must be the same (β0 of the β0 line is the β0
of (A1), step 3's β_t and a are those of step 4, ...).

Expected constants come from the report: g = 32.174 ft/s² (terminology table),
C = 7569.386 as printed in (B1), and its chart forms 235.26, 87.0, 2.7041, 117.63,
with 0.369807 for the printed 3.6981 (docs/model.md §3.3), each recomputed here
from C and g.
"""

import itertools
import math
import re

import pytest

from tests.helpers.paths import WORKSHEETS
from tr10tui.worksheet import Stage, Worksheet, load, solve
from tr10tui.worksheet.display_units import solver_words
from tr10tui.worksheet.page import page_lines, to_markdown

G = 32.174  # the report's terminology table
C_PRINTED = "7569.386"  # the report's (B1): "7569.386 β"

# A number as the steps print it: 21,676 / 0.37417 / -0.12 / 1.2346e-07.
_NUM = r"-?\d{1,3}(?:,\d{3})+(?:\.\d+)?|-?\d+(?:\.\d+)?(?:e[-+]\d+)?"


class Printed:
    """A printed number: its value and half a unit in its last printed place."""

    def __init__(self, text: str):
        self.text = text
        plain = text.replace(",", "")
        mantissa, _, exponent = plain.partition("e")
        places = len(mantissa.partition(".")[2])
        self.value = float(plain)
        self.half = 0.5 * 10.0 ** (-places) * 10.0 ** int(exponent or 0)

    def __repr__(self):
        return self.text


def _template(text: str) -> re.Pattern:
    """'x = {a} / {b}' → a regex with a named number group per field (repeats must match)."""
    out, seen = [], set()
    for k, part in enumerate(re.split(r"\{(\w+)\}", text)):
        if k % 2 == 0:
            out.append(re.escape(part))
        elif part in seen:
            out.append(f"(?P={part})")
        else:
            seen.add(part)
            out.append(f"(?P<{part}>{_NUM})")
    return re.compile("".join(out) + "$")


def _read(lines, text: str) -> dict:
    """The numbers of the one line of ``lines`` that reads like ``text``."""
    pattern = _template(text)
    found = [m for m in map(pattern.match, lines) if m]
    assert len(found) == 1, f"{len(found)} lines like {text!r} in:\n" + "\n".join(lines)
    return {k: Printed(v) for k, v in found[0].groupdict().items()}


def _bounds(f, args):
    """(min, max) of f over every corner of the printed inputs' rounding box."""
    values = [f(*corner) for corner in itertools.product(
        *[(p.value - p.half, p.value + p.half) for p in args])]
    return min(values), max(values)


def _evaluates(f, args, result: Printed) -> tuple[float, float]:
    """Assert the printed result is f of the printed inputs, to their rounding; return the
    interval the inputs allow."""
    lo, hi = _bounds(f, args)
    slack = result.half + 1e-9 * max(abs(lo), abs(hi), 1.0)
    assert lo - slack <= result.value <= hi + slack, (
        f"{result} is not f{tuple(args)}, which lies in [{lo}, {hi}]")
    return lo, hi


def _agrees(result: Printed, quantity) -> None:
    """The line's result is the step's answer at the answer's printed precision."""
    answer = Printed(quantity.text.split()[0])
    assert abs(result.value - answer.value) <= result.half + answer.half + 1e-9, (
        f"{result} against the step's {quantity.label} {quantity.text}")


def _same(a: Printed, b: Printed) -> None:
    """One number carried from line to line (or against a result), within both roundings."""
    assert abs(a.value - b.value) <= a.half + b.half + 1e-12, (a, b)


# --------------------------------------------------------------------------- the rockets


BUNDLED = sorted(WORKSHEETS.glob("*.toml"))


def _upper(title, empty, second: Stage, **rocket):
    """A D12-0 booster (0.6 oz airframe) under ``second``, on a BT-20, the report's motors."""
    return Worksheet(title=title, body_tube="BT-20", empty_weight_oz=empty, cd=0.75,
                     motor_data="report", stages=[Stage("D12-0", airframe_oz=0.6), second],
                     **rocket)


CONSTRUCTED = {
    # V_B1 > v_p: the printed (C2)'s tanh⁻¹ has no value (docs/model.md §3.5).
    "r-above-1": _upper("fast booster, weak sustainer", 1.0, Stage("1/4A3-3T")),
    # a < 0 while still climbing: w, c, y (docs/model.md §2.7).
    "a-below-0": _upper("heavy sustainer", 10.0, Stage("1/4A3-3T")),
    # a = 0 exactly: T = W_2 − ½W_p = 1.5 − 0.125 oz (overrides; docs/model.md §2.7).
    "a-is-0": _upper("thrust equals weight", 1.0,
                     Stage("C6-5", motor_weight_oz=0.5, propellant_oz=0.25, thrust_oz=1.375,
                           burn_s=1.0)),
    # A cluster above a booster, away from sea level: N·T and (C_DA × K) in a stage 4.2.
    "cluster-upper-k": _upper("clustered sustainer at altitude", 1.0, Stage("A8-5", count=2),
                              site_altitude_ft=5000.0, site_temperature_f=90.0),
}


def _solutions():
    for path in BUNDLED:
        yield path.stem, solve(load(path), base_dir=path.parent)
    for name, ws in CONSTRUCTED.items():
        yield name, solve(ws)


SOLUTIONS = dict(_solutions())


@pytest.fixture(params=sorted(SOLUTIONS), name="sol")
def _sol(request):
    sol = SOLUTIONS[request.param]
    assert sol.ok, sol.problems
    return sol


def test_the_constructed_rockets_take_each_branch():
    """The (C1)/(C2) branches the constructed worksheets are there for."""
    def stage2(name):
        return SOLUTIONS[name].stages[1]

    assert stage2("a-below-0").a < 0
    assert stage2("a-is-0").a == 0.0
    assert stage2("r-above-1").a > 0 and stage2("cluster-upper-k").count == 2
    assert SOLUTIONS["cluster-upper-k"].sigma < 0.8


# --------------------------------------------------------------------------- steps 3 and 5


def _beta_lines(step, weight_name):
    """Steps 3, 5 (and 4.k): '= W oz / C_DA in²' or '= W oz / (C_DA in² × K)', then '= β'."""
    lines = step.lines
    quotient = next(line for line in lines if re.match(rf"= ({_NUM}) oz / ", line))
    beta = _read([lines[lines.index(quotient) + 1]], "= {beta} oz/in²")["beta"]
    if "×" in quotient:
        n = _read([quotient], "= {w} oz / ({cda} in² × {k})")
        _evaluates(lambda w, cda, k: w / (cda * k), [n["w"], n["cda"], n["k"]], beta)
    else:
        n = _read([quotient], "= {w} oz / {cda} in²")
        _evaluates(lambda w, cda: w / cda, [n["w"], n["cda"]], beta)
    _agrees(beta, step.result(weight_name))
    return beta


def test_thrusting_and_coasting_beta_evaluate(sol):
    beta_t = _beta_lines(sol.step("3"), "beta_t")
    beta_c = _beta_lines(sol.step("5"), "beta_c")
    assert beta_t.value > 0 and beta_c.value > 0


def test_density_corrected_beta_divides_by_cda_times_k():
    """Denver: 0.945 oz / (0.1955 in² × 0.785) = 6.16 oz/in², not 0.945/0.1955 × 0.785."""
    sol = SOLUTIONS["denver"]
    step3 = sol.step("3")
    assert "= 0.945 oz / (0.1955 in² × 0.785)" in step3.lines
    assert step3.formula.endswith("/ (C_DA × K)")
    beta = _beta_lines(step3, "beta_t")
    assert beta.value == pytest.approx(0.945 / (0.1955 * 0.785), abs=0.005)
    for step in sol.steps:  # never the unbracketed form
        assert not any(re.search(r"/ \d[\d.]* in² ×", line) for line in step.lines)


def test_drag_free_acceleration_evaluates(sol):
    for st in sol.stages:
        step = sol.step("3" if st.number == 1 else f"4.{st.number}")
        line = next(line for line in step.lines if line.startswith("a = "))
        name = re.match(r"a = (?:N·)?T/\((W_\w+) ", line).group(1)  # W_I, W_actual, W_2
        if st.count > 1:
            n = _read([line], f"a = N·T/({name} − N·½W_p) − 1 = {{n}} × {{t}} oz. / {{w}} oz − 1 "
                              "= {a} g")
            f, args = (lambda n_, t, w: n_ * t / w - 1.0), [n["n"], n["t"], n["w"]]
            assert n["n"].value == st.count
        else:
            n = _read([line], f"a = T/({name} − ½W_p) − 1 = {{t}} oz. / {{w}} oz − 1 = {{a}} g")
            f, args = (lambda t, w: t / w - 1.0), [n["t"], n["w"]]
        assert n["t"].value == pytest.approx(st.thrust_oz, abs=5e-5)
        _evaluates(f, args, n["a"])
        _agrees(n["a"], step.result("a"))


# --------------------------------------------------------------------------- step 4: (A1), (A2)


def _beta0(lines, name="β0", symbol="β_t"):
    n = _read(lines, f"{name} = C·{symbol} = {{c}} × {{beta}} = {{b0}} ft²/s²")
    assert n["c"].text == C_PRINTED
    _evaluates(lambda c, b: c * b, [n["c"], n["beta"]], n["b0"])
    return n["beta"], n["b0"]


def _x(lines, st):
    n = _read(lines, "x = g·t_b·√(a/β0) = {g} × {tb} s × √({a} / {b0}) = {x}")
    assert n["g"].value == G
    assert n["tb"].value == pytest.approx(st.burn_s, abs=n["tb"].half)
    _evaluates(lambda g, tb, a, b0: g * tb * math.sqrt(a / b0),
               [n["g"], n["tb"], n["a"], n["b0"]], n["x"])
    return n


def test_burnout_lines_evaluate_to_step_4(sol):
    """(A1), (A2) with β0 = C·β_t and x = g·t_b·√(a/β0) substituted (docs/model.md §2.3)."""
    step3, step4, first = sol.step("3"), sol.step("4"), sol.stages[0]
    beta, b0 = _beta0(step4.lines)
    _same(beta, Printed(step3.result("beta_t").text.split()[0]))  # step 3's β_t, carried
    x = _x(step4.lines, first)
    _same(x["b0"], b0)
    _same(x["a"], Printed(step3.result("a").text.split()[0]))
    a1 = _read(step4.lines, "S_B = (β0/g)·ln cosh x = ({b0} / {g})·ln cosh {x} = {s} ft   (A1)")
    _same(a1["b0"], b0)
    _same(a1["x"], x["x"])
    _evaluates(lambda b, g, x_: b / g * math.log(math.cosh(x_)), [a1["b0"], a1["g"], a1["x"]],
               a1["s"])
    _agrees(a1["s"], step4.result("s_b_ft"))
    a2 = _read(step4.lines, "V_B = √(a·β0)·tanh x = √({a} × {b0})·tanh {x} = {v} ft/s   (A2)")
    _same(a2["a"], x["a"])
    _evaluates(lambda a, b, x_: math.sqrt(a * b) * math.tanh(x_), [a2["a"], a2["b0"], a2["x"]],
               a2["v"])
    _agrees(a2["v"], step4.result("v_b_fps"))


def test_sample_problem_step_4_as_docs_model_md_works_it():
    """The sample problem's numbers, docs/model.md §6.1: S_B 46.1 ft, V_B 281.7 ft/s."""
    lines = SOLUTIONS["sample-problem"].step("4").lines
    a1 = _read(lines, "S_B = (β0/g)·ln cosh x = ({b0} / {g})·ln cosh {x} = {s} ft   (A1)")
    a2 = _read(lines, "V_B = √(a·β0)·tanh x = √({a} × {b0})·tanh {x} = {v} ft/s   (A2)")
    assert (a1["s"].text, a2["v"].text) == ("46.1", "281.7")
    assert a1["x"].value == pytest.approx(0.374, abs=5e-4)  # docs/model.md §3.3: 0.374
    # β0 = C × 0.945/0.33, worked out here from step 3's weight and C_DA.
    assert a1["b0"].value == pytest.approx(7569.386 * 0.945 / 0.33, abs=1.0)


# --------------------------------------------------------------------------- 4.k: (C1), (C2)


def test_upper_stage_lines_evaluate(sol):
    """(C1), (C2 rewritten) and the a = 0, a < 0 forms, docs/model.md §2.7."""
    for st in sol.stages[1:]:
        k = st.number
        step = sol.step(f"4.{k}")
        lines = step.lines
        _beta_lines(step, "beta_t")
        beta, b0 = _beta0(lines)
        _same(beta, Printed(step.result("beta_t").text.split()[0]))
        below = sol.stages[k - 2]
        v1_name = f"V_B{k - 1}"
        if st.a > 0:
            x = _x(lines, st)["x"]
            vp = _read(lines, "v_p = √(a·β0) = √({a} × {b0}) = {vp} ft/s")
            _evaluates(lambda a, b: math.sqrt(a * b), [vp["a"], vp["b0"]], vp["vp"])
            r = _read(lines, f"r = {v1_name}/v_p = {{v1}} / {{vp}} = {{r}}")
            _same(r["vp"], vp["vp"])
            assert r["v1"].value == pytest.approx(below.burnout_velocity_fps, abs=r["v1"].half)
            _evaluates(lambda v1, v: v1 / v, [r["v1"], r["vp"]], r["r"])
            c1 = _read(lines, f"S_B{k} = (β0/g)·ln(cosh x + r·sinh x) = ({{b0}} / {{g}})·"
                              "ln(cosh {x} + {r} × sinh {x}) = {s} ft   (C1)")
            _same(c1["x"], x)
            _same(c1["r"], r["r"])
            _evaluates(lambda b, g, x_, r_: b / g * math.log(math.cosh(x_) + r_ * math.sinh(x_)),
                       [c1["b0"], c1["g"], c1["x"], c1["r"]], c1["s"])
            c2 = _read(lines, f"V_B{k} = v_p·(r + tanh x)/(1 + r·tanh x) = {{vp}} × "
                              "({r} + tanh {x})/(1 + {r} × tanh {x}) = {v} ft/s   (C2)")
            _same(c2["vp"], vp["vp"])
            _evaluates(lambda v, r_, x_: v * (r_ + math.tanh(x_)) / (1 + r_ * math.tanh(x_)),
                       [c2["vp"], c2["r"], c2["x"]], c2["v"])
        elif st.a == 0:
            q = _read(lines, f"q = g·{v1_name}·t_b/β0 = {{g}} × {{v1}} × {{tb}} s / {{b0}} = {{q}}")
            _evaluates(lambda g, v1, tb, b: g * v1 * tb / b,
                       [q["g"], q["v1"], q["tb"], q["b0"]], q["q"])
            c1 = _read(lines, f"S_B{k} = (β0/g)·ln(1 + q) = ({{b0}} / {{g}})·ln(1 + {{q}}) = "
                              "{s} ft   (C1 with a = 0)")
            _evaluates(lambda b, g, q_: b / g * math.log1p(q_), [c1["b0"], c1["g"], c1["q"]],
                       c1["s"])
            c2 = _read(lines, f"V_B{k} = {v1_name}/(1 + q) = {{v1}} / (1 + {{q}}) = {{v}} ft/s   "
                              "(C2 with a = 0)")
            _evaluates(lambda v1, q_: v1 / (1 + q_), [c2["v1"], c2["q"]], c2["v"])
        else:
            w = _read(lines, "w = √(−a·β0) = √({na} × {b0}) = {w} ft/s")
            assert w["na"].value == pytest.approx(-st.a, abs=w["na"].half)
            _evaluates(lambda na, b: math.sqrt(na * b), [w["na"], w["b0"]], w["w"])
            c = _read(lines, f"c = atan({v1_name}/w) = atan({{v1}} / {{w}}) = {{c}}")
            _evaluates(lambda v1, w_: math.atan(v1 / w_), [c["v1"], c["w"]], c["c"])
            y = _read(lines, "y = g·w·t_b/β0 = {g} × {w} × {tb} s / {b0} = {y}")
            _evaluates(lambda g, w_, tb, b: g * w_ * tb / b, [y["g"], y["w"], y["tb"], y["b0"]],
                       y["y"])
            c1 = _read(lines, f"S_B{k} = (β0/g)·ln(cos(c − y)/cos c) = ({{b0}} / {{g}})·"
                              "ln(cos({c} − {y})/cos {c}) = {s} ft   (C1 with a < 0)")
            _evaluates(lambda b, g, c_, y_: b / g * math.log(math.cos(c_ - y_) / math.cos(c_)),
                       [c1["b0"], c1["g"], c1["c"], c1["y"]], c1["s"])
            c2 = _read(lines, f"V_B{k} = w·tan(c − y) = {{w}} × tan({{c}} − {{y}}) = {{v}} ft/s   "
                              "(C2 with a < 0)")
            _evaluates(lambda w_, c_, y_: w_ * math.tan(c_ - y_), [c2["w"], c2["c"], c2["y"]],
                       c2["v"])
        _agrees(c1["s"], step.result(f"s_b{k}_ft"))
        _agrees(c2["v"], step.result(f"v_b{k}_fps"))


# --------------------------------------------------------------------------- steps 6, 7, 8


def test_coast_lines_evaluate_to_steps_6_and_8(sol):
    """(B1) and (B2) with β0c = C·β_c and the top stage's V_B (docs/model.md §2.4)."""
    s5, s6, s8 = sol.step("5"), sol.step("6"), sol.step("8")
    beta, b0c = _beta0(s6.lines, "β0c", "β_c")
    _same(beta, Printed(s5.result("beta_c").text.split()[0]))
    b1 = _read(s6.lines, "S_C = (β0c/2g)·ln(1 + V_B²/β0c) = ({b0} / (2 × {g}))·"
                         "ln(1 + {v}² / {b0}) = {s} ft   (B1)")
    _same(b1["b0"], b0c)
    top = sol.stages[-1].burnout_velocity_fps
    assert b1["v"].value == pytest.approx(top, abs=b1["v"].half)  # the top stage's V_B
    _evaluates(lambda b, g, v: b / (2 * g) * math.log(1 + v * v / b), [b1["b0"], b1["g"], b1["v"]],
               b1["s"])
    _agrees(b1["s"], s6.result("s_c_ft"))
    b2 = _read(s8.lines, "t_c = (√β0c/g)·atan(V_B/√β0c) = (√{b0} / {g})·atan({v} / √{b0}) = "
                         "{t} s   (B2, atan in radians)")
    _same(b2["b0"], b0c)
    _same(b2["v"], b1["v"])
    _evaluates(lambda b, g, v: math.sqrt(b) / g * math.atan(v / math.sqrt(b)),
               [b2["b0"], b2["g"], b2["v"]], b2["t"])
    _agrees(b2["t"], s8.result("t_c_s"))


def test_apogee_is_the_sum_shown(sol):
    s7 = sol.step("7")
    terms = [Printed(t) for t in re.findall(rf"({_NUM}) ft", s7.lines[0])]
    total = Printed(re.fullmatch(rf"= ({_NUM}) ft", s7.lines[-1]).group(1))
    assert len(terms) == len(sol.stages) + 1
    _evaluates(lambda *xs: sum(xs), terms, total)
    _agrees(total, s7.result("apogee_ft"))


# --------------------------------------------------------------------------- words and forms


def _symbol(symbol: str) -> str:
    """``symbol`` standing alone (not β0 in β0c, not C in C_DA or (C1))."""
    return rf"(?<!\w){re.escape(symbol)}(?![\w²])"


#: Symbols a student meets in the work area: how their definition starts, and a use of them.
DEFINED = {
    "a": ("a: ", _symbol("a")), "T": ("T: ", _symbol("T")), "N": ("N: ", r"N·T"),
    "β0": ("β0 = C·β: ", _symbol("β0")), "C": ("C = (144/16)/(½ρ0)", r"C·β"),
    "ρ0": ("ρ0 = 0.002378 slug/ft³", "ρ0"),
    "g": (f"g = {G} ft/s²", r"g·|/g\)|/2g\)"),  # not the g's of "28.63 g"
    "t_b": ("t_b: ", _symbol("t_b")), "x": ("x: ", _symbol("x")), "β0c": ("β0c: ", "β0c"),
    "v_p": ("v_p: ", _symbol("v_p")), "r": ("r: ", _symbol("r")), "w": ("w: ", _symbol("w")),
    "c": ("c: ", _symbol("c")), "y": ("y: ", _symbol("y")),
}


def test_each_symbol_is_defined_once_where_it_first_appears(sol):
    """Defined once, on an indented line of the step that first uses it (docs/model.md §1.2)."""
    rows = [(step.number, line) for step in sol.steps for line in step.lines]
    for symbol, (opening, use) in DEFINED.items():
        opens = re.compile(rf"(?:^    |; ){re.escape(opening)}")
        defined = [(n, line) for n, line in rows if opens.search(line)]
        used = [n for n, line in rows if re.search(use, line) and not opens.search(line)]
        if not used:
            assert not defined, symbol
            continue
        assert len(defined) == 1, (symbol, defined)
        assert defined[0][0] == used[0], f"{symbol} is first used in step {used[0]}"


def test_report_constants_shown_as_the_report_prints_them():
    """235.26 = C/g, 87.0 = √C, 0.369807 = g/√C (printed 3.6981), 2.7041 = √C/g, 117.63 = C/2g."""
    c = float(C_PRINTED)
    expected = {"235.26": c / G, "87.0": math.sqrt(c), "0.369807": G / math.sqrt(c),
                "2.7041": math.sqrt(c) / G, "117.63": c / (2 * G)}
    for printed, value in expected.items():  # the report's digits are these constants rounded
        places = len(printed.partition(".")[2])
        assert f"{value:.{places}f}" == printed
    sol = SOLUTIONS["two-stage"]
    notes = {n: " ".join(sol.step(n).notes) for n in ("4", "4.2", "6", "8")}
    assert "235.26·β_t·ln cosh x" in notes["4"] and "87.0·√(a·β_t)·tanh x" in notes["4"]
    assert "0.369807·√(a/β_t)·t_b" in notes["4"] and "3.6981" in notes["4"]
    assert "235.26·β·ln{cosh x" in notes["4.2"] and "87.0·√β·√a" in notes["4.2"]
    assert "117.63·β·ln[1 + V_B²/(7569.386·β)]" in notes["6"]
    assert "2.7041·√β·tan⁻¹[V_B/(87.0·√β)]" in notes["8"]


def test_the_same_lines_in_markdown_and_on_the_page():
    """The solution page (plain and Markdown) shows the substituted lines as the steps hold them,
    in the work area's words (a thrust in ozf, an acceleration in g's: display_units.solver_words)."""
    sol = SOLUTIONS["two-stage"]
    markdown = to_markdown(sol)
    page = [text for kind, text in page_lines(sol) if kind == "line"]
    for number in ("4", "4.2", "6", "8"):
        step = sol.step(number)
        for line in step.lines:
            if step.verdict is not None and line == step.verdict.message:
                continue  # the verdict has its own kind
            line = solver_words(line)
            assert f"    {line}\n" in markdown
            assert line in page
