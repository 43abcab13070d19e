"""The worksheet model: inputs, the report's eight steps, and TOML files.

No textual and no rich here: the workbook and the command line are layers over it.

The file functions (:func:`load`, :func:`save`, ...) are imported when first used: they
bring the file schema and msgspec, which the workbook's start (a new worksheet, the
report's sample problem in memory) does not need.
"""

from tr10tui.worksheet.model import REPORT_KEYS, Stage, Worksheet, sample_problem
from tr10tui.worksheet.solve import Problem, Quantity, Solution, Step, Verdict, solve

__all__ = [
    "FORMAT",
    "REPORT_KEYS",
    "VERSION",
    "Problem",
    "Quantity",
    "Solution",
    "Stage",
    "Step",
    "Verdict",
    "Worksheet",
    "dumps",
    "load",
    "loads",
    "results_table",
    "sample_problem",
    "save",
    "solve",
]

#: The names :mod:`tr10tui.worksheet.file` gives this package, imported when first used.
_FILE_NAMES = frozenset({"FORMAT", "VERSION", "dumps", "load", "loads", "results_table", "save"})


def __getattr__(name: str):
    if name in _FILE_NAMES:
        from tr10tui.worksheet import file

        value = getattr(file, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'tr10tui.worksheet' has no attribute {name!r}")
