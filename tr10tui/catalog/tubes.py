"""The body-tube catalogue: Estes tube names, outside and inside diameters; clusters.

The numbers live in ``tubes.toml`` beside this module (package data, read with
:mod:`tomllib` once and cached).  TR-10 takes the reference area of the drag
form factor C_DA as the body tube's cross-section (Figure 2 plots it for
C_D = 1), so :attr:`BodyTube.area_in2` is the number step 2 of the work area
multiplies by C_D.  The inside diameter (where Estes publishes one) is what a
motor, or a cluster of them (:data:`CLUSTER_PACKING`, :func:`cluster_width`),
must fit in.
"""

from __future__ import annotations

import functools
import math
import re
import tomllib
from pathlib import Path

from tr10tui.errors import CatalogError
from tr10tui.records import record

__all__ = ["CLUSTER_PACKING", "BodyTube", "all_tubes", "cluster_width", "get_tube"]

#: The smallest circle holding n equal circles, in circle diameters (D/d), n = 1 to 12:
#: the optimal packings of equal circles in a circle (S. Kravitz, "Packing cylinders into
#: cylindrical containers", Math. Mag. 40 (1967) 65-70; proved optimal for n ≤ 10 by
#: U. Pirl, Math. Nachr. 40 (1969) 111-124, for 11 by H. Melissen, Geom. Dedicata 50
#: (1994) 15-25, for 12 by F. Fodor, Beitr. Algebra Geom. 41 (2000)), as E. Specht's
#: "The best known packings of equal circles in a circle" (packomania.com) lists them.
#: Closed forms where there is one: 2: 2; 3: 1 + 2/√3; 4: 1 + √2; 5: 1 + √(2(1 + 1/√5));
#: 6, 7: 3; 8: 1 + 1/sin(π/7); 9: 1 + √(2(2 + √2)); 11: 1 + 1/sin(π/9); 10 (3.81302563,
#: OEIS A281115) and 12 (4.029609) are roots of high-degree polynomials.
CLUSTER_PACKING: dict[int, float] = {
    1: 1.0,
    2: 2.0,
    3: 1.0 + 2.0 / math.sqrt(3.0),
    4: 1.0 + math.sqrt(2.0),
    5: 1.0 + math.sqrt(2.0 * (1.0 + 1.0 / math.sqrt(5.0))),
    6: 3.0,
    7: 3.0,
    8: 1.0 + 1.0 / math.sin(math.pi / 7.0),
    9: 1.0 + math.sqrt(2.0 * (2.0 + math.sqrt(2.0))),
    10: 3.81302563,
    11: 1.0 + 1.0 / math.sin(math.pi / 9.0),
    12: 4.029609,
}


def cluster_width(count: int, motor_diameter: float) -> float:
    """The least inside diameter that holds ``count`` motors side by side [the motor's unit].

    ``CLUSTER_PACKING[count] × motor_diameter``.

    Raises
    ------
    KeyError
        For a count outside 1-12 (the worksheet allows up to 12 motors per stage).
    """
    return CLUSTER_PACKING[int(count)] * float(motor_diameter)


@record(frozen=True)
class BodyTube:
    """One Estes body tube.

    Parameters
    ----------
    name : str
        The Estes name, ``"BT-50"``.
    diameter_in : float
        Outside diameter [in].
    source : str
        Where the diameter comes from.
    inside_diameter_in : float or None
        Inside diameter [in], where Estes publishes one; None where it is not known.
    inside_source : str
        Where the inside diameter comes from ("" when there is none).
    """

    name: str
    diameter_in: float
    source: str = ""
    inside_diameter_in: float | None = None
    inside_source: str = ""

    @property
    def area_in2(self) -> float:
        """Cross-section π d²/4, the reference area A of C_DA [in²]."""
        return math.pi * self.diameter_in**2 / 4.0


@functools.cache
def _catalogue() -> tuple[BodyTube, ...]:
    """The tubes of tubes.toml, in order of increasing diameter, read once."""
    text = Path(__file__).with_name("tubes.toml").read_text(encoding="utf-8")
    tubes = []
    required = {"name", "diameter_in", "source"}
    inside = {"inside_diameter_in", "inside_source"}
    for position, table in enumerate(tomllib.loads(text)["tube"]):
        if set(table) not in (required, required | inside):
            raise ValueError(
                f"tubes.toml entry {position + 1}: keys must be name, diameter_in, source "
                "(and inside_diameter_in with inside_source)"
            )
        inner = table.get("inside_diameter_in")
        if inner is not None and not 0 < inner < table["diameter_in"]:
            raise ValueError(f"tubes.toml entry {position + 1}: the inside diameter must be "
                             "less than the outside diameter")
        tubes.append(BodyTube(table["name"], float(table["diameter_in"]), table["source"],
                              None if inner is None else float(inner),
                              table.get("inside_source", "")))
    return tuple(sorted(tubes, key=lambda t: t.diameter_in))


@functools.lru_cache(maxsize=256)  # the work area asks again on every keystroke
def _key(name: str) -> str:
    """``"BT-50"``, ``"bt50"``, ``"BT 50"`` and ``"50"`` all give ``"BT50"``."""
    key = re.sub(r"[\s_\-]+", "", name).upper()
    return f"BT{key}" if key.isdigit() else key


@functools.cache
def _index() -> dict[str, BodyTube]:
    return {_key(t.name): t for t in _catalogue()}


def all_tubes() -> list[BodyTube]:
    """Every body tube of the catalogue, narrowest first.

    Returns
    -------
    list of BodyTube
        A new list each call (the tubes themselves are immutable).
    """
    return list(_catalogue())


def get_tube(name: str) -> BodyTube:
    """The catalogue body tube with this name.

    Parameters
    ----------
    name : str
        ``"BT-50"``; case, dashes and spaces do not matter (``"bt50"``,
        ``"BT 50"``), and a bare number means the BT of that number.

    Returns
    -------
    BodyTube

    Raises
    ------
    tr10tui.errors.CatalogError
        If no tube has this name; the message lists the tubes there are.
    """
    if not isinstance(name, str):
        raise CatalogError(
            f"a body tube must be given as text, such as 'BT-50', not {name!r}", "body_tube"
        )
    tube = _index().get(_key(name))
    if tube is None:
        choices = ", ".join(t.name for t in _catalogue())
        raise CatalogError(
            f"unknown body tube '{name.strip()}': choose one of {choices}", "body_tube"
        )
    return tube
