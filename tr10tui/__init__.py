"""tr10tui: the Estes TR-10 altitude prediction method as a terminal workbook.

The numeric core (:mod:`tr10tui.physics`), the catalogues (:mod:`tr10tui.catalog`)
and the worksheet model (:mod:`tr10tui.worksheet`) import neither textual nor rich;
only :mod:`tr10tui.app` and the command line do.
"""

__version__ = "0.1.0"
