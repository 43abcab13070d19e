"""tr10tui.records.record makes the class dataclasses.dataclass makes: each behaviour is
checked against a twin class made by dataclasses itself."""

import dataclasses
import inspect
import math
import pickle

import pytest

from tr10tui.records import record
from tr10tui.worksheet.deferred import DeferredWords


def _twins(frozen: bool, body):
    """The same class body made by record and by dataclasses.dataclass."""
    return record(frozen=frozen)(body()), dataclasses.dataclass(frozen=frozen)(body())


def _point():
    class Point:
        """A point."""

        x: float
        y: float = 0.0
        tags: list = dataclasses.field(default_factory=list)
        note: str = dataclasses.field(default="", compare=False, repr=False)
        seen: int = dataclasses.field(default=0, init=False)

    return Point


@pytest.mark.parametrize("frozen", [True, False])
def test_fields_signature_defaults_and_factories(frozen):
    mine, theirs = _twins(frozen, _point)
    assert dataclasses.is_dataclass(mine)
    assert [(f.name, f.default, f.init, f.repr, f.compare) for f in dataclasses.fields(mine)] == \
        [(f.name, f.default, f.init, f.repr, f.compare) for f in dataclasses.fields(theirs)]
    # The same signature, a factory's default shown as dataclasses shows it.
    assert str(inspect.signature(mine)) == str(inspect.signature(theirs))
    assert "tags: list = <factory>" in str(inspect.signature(mine))
    # And dataclasses reports the class as it is.
    for key in ("init", "repr", "eq", "frozen", "order"):
        assert getattr(mine.__dataclass_params__, key) == getattr(theirs.__dataclass_params__, key)
    a, b = mine(1.5), mine(1.5)
    assert (a.x, a.y, a.tags, a.note, a.seen) == (1.5, 0.0, [], "", 0)
    assert a.tags is not b.tags  # a new list each time, as the factory promises
    assert mine(2, 3, [1], "n").tags == [1]
    with pytest.raises(TypeError):
        mine()  # x is required
    with pytest.raises(TypeError):
        mine(1, seen=2)  # not an init field


@pytest.mark.parametrize("frozen", [True, False])
def test_repr_eq_and_hash_as_dataclasses_has_them(frozen):
    mine, theirs = _twins(frozen, _point)
    m, t = mine(1, 2, [3], "x"), theirs(1, 2, [3], "x")
    assert repr(m).replace("Point", "P") == repr(t).replace("Point", "P")
    assert m == mine(1, 2, [3], "another note")  # note does not compare
    assert m != mine(1, 2, [4])
    assert (m == t) is False  # another class: not equal (NotImplemented both ways)
    if frozen:  # hashed by the compared fields: a list among them cannot be hashed
        for cls in (mine, theirs):
            with pytest.raises(TypeError, match="unhashable"):
                hash(cls(1))
        pair = record(frozen=True)(_pair())
        assert hash(pair(1, 2)) == hash(pair(1, 2)) == hash((1, 2))
        assert hash(pair(1, 2)) == hash(dataclasses.dataclass(frozen=True)(_pair())(1, 2))
    else:
        assert mine.__hash__ is None and theirs.__hash__ is None


def _pair():
    class Pair:
        """Two numbers."""

        a: int
        b: int

    return Pair


@record(frozen=True)
class Pickled:
    """A record at module level (pickle finds its class by name)."""

    a: int
    b: tuple = ()


def test_a_record_that_holds_itself_has_a_repr_as_dataclasses_gives_it():
    def body():
        class Node:
            """A node."""

            child: object = None

        return Node

    mine, theirs = _twins(False, body)
    m, t = mine(), theirs()
    m.child, t.child = m, t
    assert repr(m) == repr(t) and repr(m).endswith(".Node(child=...)")


def test_equality_of_one_nan_field_follows_tuple_identity_as_dataclasses_does():
    def body():
        class One:
            """One value."""

            v: float

        return One

    mine, theirs = _twins(True, body)
    nan = math.nan
    assert (mine(nan) == mine(nan)) == (theirs(nan) == theirs(nan))  # the same nan object


def test_frozen_refuses_assignment_and_deletion_and_replace_works():
    mine, _ = _twins(True, _point)
    p = mine(1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.x = 2
    with pytest.raises(dataclasses.FrozenInstanceError):
        del p.y
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.other = 1  # not a field either: the class itself is frozen
    q = dataclasses.replace(p, y=5)
    assert (q.x, q.y) == (1, 5) and isinstance(q, mine)
    assert dataclasses.asdict(q) == {"x": 1, "y": 5, "tags": [], "note": "", "seen": 0}
    assert pickle.loads(pickle.dumps(Pickled(1, (2,)))) == Pickled(1, (2,))


def test_post_init_runs_and_a_subclass_of_a_frozen_record_may_add_attributes():
    @record(frozen=True)
    class Base:
        """A base."""

        a: int
        b: int = dataclasses.field(init=False, default=0)

        def __post_init__(self):
            object.__setattr__(self, "b", self.a * 2)

    assert Base(3).b == 6

    class Sub(Base):
        pass

    s = Sub(1)
    s.extra = "allowed"  # as dataclasses allows it: not Base's own instance, not a field
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.a = 2


def test_methods_the_class_defines_itself_are_kept():
    @record(frozen=True)
    class Own:
        """Its own repr and eq."""

        a: int

        def __repr__(self):
            return "own"

        def __eq__(self, other):
            return True

    assert repr(Own(1)) == "own" and Own(1) == Own(2)
    assert Own.__hash__ is not None  # __hash__ = None from Python, not the class's: replaced


def test_a_deferred_words_field_is_written_when_first_read():
    calls = []

    @record(frozen=True)
    class Said:
        """Words that wait."""

        n: int
        words = DeferredWords()
        words: str

    said = Said(1, lambda: calls.append(1) or "hello")
    assert calls == []
    assert said.words == "hello" and said.words == "hello" and calls == [1]


def test_frozen_and_plain_inherit_as_dataclasses_allows():
    @record(frozen=True)
    class Frozen:
        """Frozen."""

        a: int

    @dataclasses.dataclass(frozen=True)
    class TheirFrozenChild(Frozen):  # dataclasses itself accepts a frozen record as a base
        b: int = 0

    assert TheirFrozenChild(1, 2).b == 2

    @record(frozen=True)
    class MyFrozenChild(Frozen):
        """Frozen too."""

        b: int = 0

    child = MyFrozenChild(1, 2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        child.b = 3
    with pytest.raises(TypeError, match="non-frozen dataclass from a frozen"):
        @record
        class Thawed(Frozen):
            c: int = 0

    @record
    class Plain:
        """Plain."""

        a: int

    with pytest.raises(TypeError, match="frozen dataclass from a non-frozen"):
        @record(frozen=True)
        class Refrozen(Plain):
            b: int = 0


def test_a_plain_record_sets_its_fields_through_setattr_and_descriptors():
    seen = []

    class Watched:
        def __setattr__(self, name, value):
            seen.append(name)
            super().__setattr__(name, value)

    @record
    class Child(Watched):
        """Its fields set as attributes, as a dataclass's are."""

        a: int
        b: int = 2

    assert Child(1).b == 2 and seen == ["a", "b"]

    class Slot:
        """A data descriptor that keeps its value under another name (and no slot)."""

        def __set_name__(self, owner, name):
            self.key = "_" + name

        def __get__(self, obj, owner=None):
            if obj is None:
                raise AttributeError
            return obj.__dict__[self.key]

        def __set__(self, obj, value):
            obj.__dict__[self.key] = value * 10

    for frozen in (False, True):
        @record(frozen=frozen)
        class Held:
            """One descriptor field."""

            n: int = Slot()  # noqa: RUF009  (a descriptor: the dataclass protocol)

        held = Held(4)
        assert held.n == 40 and "n" not in held.__dict__, frozen
        assert dataclasses.replace(held, n=5).n == 50


def test_what_it_does_not_do_is_refused_when_the_class_is_made():
    with pytest.raises(TypeError, match="keyword-only"):
        @record
        class KwOnly:
            a: int = dataclasses.field(default=0, kw_only=True)

    with pytest.raises(TypeError, match="follows default"):
        @record
        class Order:
            a: int = 0
            b: int

    with pytest.raises(TypeError, match="__setattr__"):
        @record(frozen=True)
        class OwnSet:
            a: int

            def __setattr__(self, name, value):
                pass


def test_an_undocumented_record_is_documented_by_its_signature_as_dataclasses_does():
    def body():
        class Bare:
            a: int
            b: str = "x"

        return Bare

    mine, theirs = _twins(False, body)
    assert mine.__doc__ == theirs.__doc__ == "Bare(a: int, b: str = 'x')"
