"""The solver's deferred words (the steps, the verdict's and the checks' sentences written when
first read) and its quick constructors give what writing everything at once gave.

Expected values: the report's readings as the sample problem's file holds them (TR-10's
printed answers), the problems' field paths as the form names them, and comparisons of two
ways of reading the same solution (any order, a copy, a pickle) with each other.
"""

import copy
import pickle
from dataclasses import FrozenInstanceError, dataclass

import pytest

from tests.helpers.paths import SAMPLE, WORKSHEETS
from tr10tui.worksheet import load, solve
from tr10tui.worksheet.deferred import DeferredWords
from tr10tui.worksheet.model import Stage
from tr10tui.worksheet.solution import InputGroup, Problem, Solution, Step


def _words(step):
    """Everything a step shows, as plain data."""
    return (step.number, step.name, step.formula, tuple(step.lines), tuple(step.notes),
            step.figure, step.blocked, step.depends,
            tuple((q.key, q.label, q.value, q.unit, q.decimals, q.report) for q in step.results),
            None if step.verdict is None else (step.verdict.kind, step.verdict.message))


@pytest.mark.parametrize("path", sorted(WORKSHEETS.glob("*.toml")), ids=lambda p: p.stem)
def test_steps_read_in_any_order_are_the_same_steps(path):
    ws = load(path)
    whole = [_words(s) for s in solve(ws).steps]
    sol = solve(ws)
    numbers = [w[0] for w in whole]
    later_first = [sol.step(n) for n in reversed(numbers)]  # the last step first
    assert [_words(s) for s in reversed(later_first)] == whole
    assert [s is t for s, t in zip(sol.steps, reversed(later_first), strict=True)] == \
        [True] * len(numbers)
    two = solve(ws)
    assert _words(two.step("2")) == whole[1]
    assert [_words(s) for s in two.steps] == whole


def test_step_writes_the_steps_only_as_far_as_the_one_asked_for():
    written = []

    def writer():
        for number in ("1", "2", "3"):
            written.append(number)
            yield Step(number, f"step {number}")

    sol = Solution(worksheet=None, problems=[], steps=[])
    sol.defer_steps(writer())
    assert sol.step("2").name == "step 2" and written == ["1", "2"]
    assert sol.step("1").name == "step 1" and written == ["1", "2"]
    assert [s.number for s in sol.steps] == ["1", "2", "3"]
    with pytest.raises(StopIteration):  # as before: no such step
        sol.step("9")
    sol.steps = [Step("7", "given")]
    assert sol.step("7").name == "given" and len(sol.steps) == 1


def test_the_words_are_those_of_the_solve_not_of_later_changes():
    ws = load(SAMPLE)
    sol = solve(ws)
    ws.report["apogee_ft"] = 1.0  # after the solve: the solution keeps what it saw
    sol.problems.append(Problem("rocket.empty_weight_oz", "added later", InputGroup.WEIGHTS))
    seven = sol.step("7")
    assert seven.result("apogee_ft").report == 571  # the sample problem's printed apogee
    assert not seven.is_blocked


def test_copies_and_pickles_hold_the_same_words():
    sol = solve(load(SAMPLE))
    other = solve(load(SAMPLE))
    for twin in (copy.copy(sol), copy.deepcopy(other), pickle.loads(pickle.dumps(solve(
            load(SAMPLE))))):
        assert [_words(s) for s in twin.steps] == [_words(s) for s in solve(load(SAMPLE)).steps]
        assert twin.verdict.message == solve(load(SAMPLE)).verdict.message
        assert [c.message for c in twin.checks] == [c.message for c in solve(load(SAMPLE)).checks]
        assert twin.to_json() == solve(load(SAMPLE)).to_json()


def test_a_designation_read_again_records_its_problems_again():
    ws = load(SAMPLE)
    ws.stages[0] = Stage(motor="A8-3", count=1, delay_s=5.0)  # the A8-3 has a 3 s delay
    first, second = solve(ws), solve(ws)
    assert [p.field for p in first.problems] == ["stage[1].delay_s"]
    assert first.problems == second.problems
    ws.stages[0] = Stage(motor="A8-3", count=1, delay_s=3)  # an int: the same delay
    assert solve(ws).ok


# --------------------------------------------------------------------------- DeferredWords


@dataclass(frozen=True)
class _Said:
    kind: str
    words: str = DeferredWords()
    value: float = 0.0


def test_deferred_words_are_written_once_when_first_read():
    calls = []

    def write():
        calls.append(1)
        return "written"

    said = _Said("a", write, 2.0)
    assert calls == []
    assert said.words == "written" and said.words == "written" and calls == [1]
    assert said == _Said("a", "written", 2.0) and hash(said) == hash(_Said("a", "written", 2.0))
    assert repr(_Said("b", "plain")) == "_Said(kind='b', words='plain', value=0.0)"
    with pytest.raises(FrozenInstanceError):
        said.words = "again"
    with pytest.raises(TypeError):  # a required field: no default
        _Said("c")


def test_a_writer_that_fails_fails_every_read_not_only_the_first():
    """Steps whose words fail to be written are never read back as a shorter list."""
    sol = solve(load(SAMPLE))
    written = list(sol.steps)

    def failing():
        yield written[0]
        raise ValueError("a step's words could not be written")

    sol.defer_steps(failing())
    for _ in range(2):
        with pytest.raises(ValueError, match="could not be written"):
            sol.steps  # noqa: B018
    assert sol.step("1") is written[0]  # written before the failure
    with pytest.raises(ValueError, match="could not be written"):
        sol.step("2")


def test_a_solution_made_directly_sets_its_steps_through_their_slot():
    """Solution's steps are a data descriptor: its constructor gives them their value
    through it (tr10tui.records), so a Solution made by hand reads, copies and pickles."""
    import copy
    import dataclasses
    import pickle

    from tr10tui.worksheet import Solution, sample_problem

    sol = Solution(sample_problem(), [], [])
    assert sol.steps == [] and "steps" not in sol.__dict__
    assert copy.copy(sol).steps == [] and pickle.loads(pickle.dumps(sol)).steps == []
    assert dataclasses.replace(sol, problems=[]).steps == []
