"""Dataclasses that cost the start nothing to define: :func:`record`.

:func:`dataclasses.dataclass` writes a class's ``__init__``, ``__repr__``, ``__eq__``,
``__hash__`` (and, frozen, ``__setattr__`` and ``__delattr__``) as source text, and
compiles each one: some half a millisecond a class on these machines.  The workbook
defines some thirty classes before its first frame, so that compiling was a tenth of its
start (tests/benchmarks/bench_app.py measures the start).

:func:`record` makes the same class as dataclasses sees it: ``dataclasses.fields``,
``replace``, ``asdict`` and ``is_dataclass`` work on it, and it has the same constructor
signature, defaults, factories, ``__post_init__``, repr, equality, hash and frozenness
(``dataclasses.FrozenInstanceError``).  Only the ``__init__`` is compiled (it is called on
every solve, and a function of the class's own parameters is the quickest there is); the
rest are closures over the field names.  A frozen record's ``__init__`` fills the new
instance's ``__dict__`` in one update rather than a call of ``object.__setattr__`` per field
(the solver makes some hundred fields per keystroke).

Not supported (a TypeError when the class is defined): ``order``, ``slots``, keyword-only
fields and ``InitVar``.  tests/test_records.py checks each behaviour against
:func:`dataclasses.dataclass` itself.

A field may be a data descriptor (:class:`~tr10tui.worksheet.deferred.DeferredWords`, a
sentence written when first read): the constructor gives it its value through its
``__set__``, as dataclasses' does.
"""

from __future__ import annotations

import dataclasses
import reprlib
from dataclasses import MISSING, FrozenInstanceError
from operator import attrgetter

__all__ = ["record"]


def record(cls=None, /, *, frozen: bool = False, eq: bool = True, repr: bool = True):  # noqa: A002
    """Make ``cls`` a dataclass (``frozen``, ``eq``, ``repr`` as :func:`dataclasses.dataclass`
    takes them), compiling its ``__init__`` alone."""

    def wrap(cls):
        return _make(cls, frozen=frozen, eq=eq, with_repr=repr)

    return wrap if cls is None else wrap(cls)


def _make(cls, *, frozen: bool, eq: bool, with_repr: bool):
    own = set(cls.__dict__)  # what the class defines itself (dataclasses keeps those too)
    documented = bool(cls.__dict__.get("__doc__"))
    # A class that defines __eq__ gets __hash__ = None from Python: not a hash of its own.
    own_hash = "__hash__" in own and not (cls.__dict__["__hash__"] is None and "__eq__" in own)
    if frozen and ("__setattr__" in own or "__delattr__" in own):
        raise TypeError(f"record: frozen {cls.__name__} defines __setattr__ or __delattr__")
    bases = [b for b in cls.__mro__[1:] if "__dataclass_fields__" in b.__dict__]
    if frozen and any(not b.__dataclass_params__.frozen for b in bases):
        raise TypeError("cannot inherit frozen dataclass from a non-frozen one")
    if not frozen and any(b.__dataclass_params__.frozen for b in bases):
        raise TypeError("cannot inherit non-frozen dataclass from a frozen one")
    # The fields as dataclasses reads them, and nothing written: no method to compile (but
    # for a frozen dataclass's subclass, which dataclasses makes frozen itself: it checks).
    frozen_base = any(b.__dataclass_params__.frozen for b in bases)
    dataclasses.dataclass(cls, init=False, repr=False, eq=False, frozen=frozen_base)
    params = cls.__dataclass_params__  # what the class is, as dataclasses reports it
    params.init, params.repr, params.eq, params.frozen = True, with_repr, eq, frozen
    fields = dataclasses.fields(cls)
    for f in fields:
        if f.kw_only is True or isinstance(f.type, dataclasses.InitVar):
            raise TypeError(f"record: {cls.__name__}.{f.name} is keyword-only or an InitVar")
    methods = {}
    if "__init__" not in own:
        methods["__init__"] = _init(cls, fields, frozen)
    if with_repr and "__repr__" not in own:
        methods["__repr__"] = _repr(tuple(f.name for f in fields if f.repr))
    if eq and "__eq__" not in own:
        methods["__eq__"] = _eq(tuple(f.name for f in fields if f.compare))
    if eq and not own_hash:
        if frozen:
            methods["__hash__"] = _hash(tuple(f.name for f in fields
                                              if (f.compare if f.hash is None else f.hash)))
        else:
            cls.__hash__ = None  # as dataclasses does: equal but mutable, so not hashable
    for name, method in methods.items():
        method.__qualname__ = f"{cls.__qualname__}.{name}"
        setattr(cls, name, method)
    if not documented:  # as dataclasses writes it, from the constructor now there is one
        import inspect

        cls.__doc__ = cls.__name__ + str(inspect.signature(cls)).replace(" -> None", "")
    if frozen and not frozen_base:
        field_names = frozenset(f.name for f in fields)

        def __setattr__(self, name, value):
            if type(self) is cls or name in field_names:
                raise FrozenInstanceError(f"cannot assign to field {name!r}")
            super(cls, self).__setattr__(name, value)

        def __delattr__(self, name):
            if type(self) is cls or name in field_names:
                raise FrozenInstanceError(f"cannot delete field {name!r}")
            super(cls, self).__delattr__(name)

        for method in (__setattr__, __delattr__):
            method.__qualname__ = f"{cls.__qualname__}.{method.__name__}"
            setattr(cls, method.__name__, method)
    return cls


class _Factory:
    """The default a factory field's parameter shows, as dataclasses shows it."""

    def __repr__(self) -> str:
        return "<factory>"


_FACTORY = _Factory()


def _init(cls, fields, frozen: bool):
    """The class's ``__init__``: its parameters, defaults and factories as dataclasses has them.

    A plain class's sets each field as an attribute, as dataclasses' does (through the
    class's ``__setattr__`` and any descriptor).  A frozen class's fills the instance's
    ``__dict__`` in one update, but for a field that is a data descriptor, which is given
    its value through its ``__set__``.
    """
    namespace: dict = {"_FACTORY": _FACTORY}
    params, plain, described = [], [], []
    for f in fields:
        if f.default is not MISSING:
            namespace[f"_d_{f.name}"] = f.default
        if f.default_factory is not MISSING:
            namespace[f"_f_{f.name}"] = f.default_factory
        if f.init:
            if f.default is not MISSING:
                params.append(f"{f.name}=_d_{f.name}")
            elif f.default_factory is not MISSING:
                params.append(f"{f.name}=_FACTORY")
            else:
                params.append(f.name)
            value = (f"_f_{f.name}() if {f.name} is _FACTORY else {f.name}"
                     if f.default_factory is not MISSING else f.name)
        elif f.default is not MISSING:
            value = f"_d_{f.name}"
        elif f.default_factory is not MISSING:
            value = f"_f_{f.name}()"
        else:
            continue  # set by __post_init__, or not at all (as dataclasses leaves it)
        descriptor = cls.__dict__.get(f.name)
        if hasattr(type(descriptor), "__set__"):
            namespace[f"_s_{f.name}"] = descriptor
            described.append(f"    _s_{f.name}.__set__(self, {value})\n")
        elif frozen:
            plain.append(f"{f.name!r}: {value}")
        else:
            described.append(f"    self.{f.name} = {value}\n")
    seen_default = False  # Python's own rule, as dataclasses applies it
    for p in params:
        if "=" in p:
            seen_default = True
        elif seen_default:
            raise TypeError(f"non-default argument {p!r} follows default argument")
    body = f"    self.__dict__.update({{{', '.join(plain)}}})\n" if plain else ""
    body += "".join(described)
    if hasattr(cls, "__post_init__"):
        body += "    self.__post_init__()\n"
    source = f"def __init__(self, {', '.join(params)}):\n" + (body or "    pass\n")
    exec(source, namespace)  # noqa: S102  (built from the class's own field names only)
    init = namespace["__init__"]
    init.__annotations__ = {f.name: f.type for f in fields if f.init} | {"return": None}
    return init


def _values(names: tuple[str, ...]):
    """A function of an instance: the tuple of its ``names`` values."""
    if len(names) == 1:
        name = names[0]
        return lambda obj: (getattr(obj, name),)
    return attrgetter(*names) if names else (lambda obj: ())


def _repr(names: tuple[str, ...]):
    @reprlib.recursive_repr()  # a record that holds itself shows "...", as dataclasses does
    def __repr__(self):
        inner = ", ".join(f"{name}={getattr(self, name)!r}" for name in names)
        return f"{self.__class__.__qualname__}({inner})"

    return __repr__


def _eq(names: tuple[str, ...]):
    values = _values(names)

    def __eq__(self, other):
        if other.__class__ is self.__class__:
            return values(self) == values(other)
        return NotImplemented

    return __eq__


def _hash(names: tuple[str, ...]):
    values = _values(names)

    def __hash__(self):
        return hash(values(self))

    return __hash__
