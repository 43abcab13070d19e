"""What the workbook loads to start: the heavy rooms and the dialogs wait until they are opened."""

import json
import subprocess
import sys

from tests.helpers.paths import ROOT

#: Loaded when their screen opens (F7, F8, F9, a dialog), never to start the workbook; and
#: the file schema (msgspec) and writers, when a file is opened or saved: a new worksheet is
#: the sample problem in memory (tr10tui.app.session.new_worksheet).
LATER = ("tr10tui.studies", "tr10tui.figures", "tr10tui.plots", "tr10tui.app.figures",
         "tr10tui.app.studies", "tr10tui.app.dialogs", "textual_plotext", "plotext",
         "markdown_it", "scipy", "msgspec", "tomli_w", "tomlkit", "tr10tui.worksheet.schema",
         "tr10tui.worksheet.file", "html", "tr10tui.app.work_area.tube_list",
         "tr10tui.app.work_area.motor_picker")

PROBE = """
import json, sys
from tr10tui.app import make_app
app = make_app()
later = sys.argv[1:]
print(json.dumps(sorted(m for m in sys.modules if any(m == p or m.startswith(p + ".") for p in later))))
"""


def test_starting_the_workbook_loads_no_study_figure_plot_or_dialog():
    out = subprocess.run([sys.executable, "-c", PROBE, *LATER], cwd=ROOT, capture_output=True,
                         text=True, check=True, timeout=60)
    assert json.loads(out.stdout) == []
