"""The core imports no UI: textual and rich stay out of sys.modules.

Each package is imported in a fresh interpreter (a subprocess), so that nothing
another test imported can hide or cause a leak: first the package alone, then
every submodule in it, naming the first one that pulls a UI package in (the
package itself when it does).  Extend
CORE_MODULES as the headless packages grow.
"""

import importlib.util
import json
import os
import subprocess
import sys

import pytest

from tests.helpers.paths import ROOT

CORE_MODULES = [
    "tr10tui.physics",
    "tr10tui.catalog",
    "tr10tui.worksheet",
    "tr10tui.studies",
    "tr10tui.figures",
    "tr10tui.plots",
    "tr10tui.flightlog",
    "tr10tui.openrocket",
    "tr10tui.pages",
]
UI_PACKAGES = ("textual", "rich")
#: UI packages a core package may load: the plots' legends are rich.text.Text.
ALLOWED = {"tr10tui.plots": ("rich",)}
REPO = ROOT

# argv: the package, "all" or "package", then the UI package names.
PROBE = """
import importlib, json, pkgutil, sys
name, scope, ui = sys.argv[1], sys.argv[2], set(sys.argv[3:])

def leaks():
    return sorted(m for m in sys.modules if m.split(".")[0] in ui)

found = {}
package = importlib.import_module(name)
if leaks():
    found[name] = leaks()
if scope == "all" and not found:
    for info in pkgutil.walk_packages(getattr(package, "__path__", []), name + "."):
        importlib.import_module(info.name)
        if leaks():
            found[info.name] = leaks()
            break
print(json.dumps(found))
"""


def _exists(module):
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:  # a parent package is missing
        return False


def _probe(module, scope):
    if not _exists(module):
        pytest.skip(f"{module} does not exist yet")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    ui = [p for p in UI_PACKAGES if p not in ALLOWED.get(module, ())]
    done = subprocess.run([sys.executable, "-c", PROBE, module, scope, *ui],
                          capture_output=True, text=True, env=env, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("module", CORE_MODULES)
def test_importing_the_package_and_every_submodule_loads_no_ui(module):
    """The package alone first (named when it leaks), then each submodule in turn."""
    found = _probe(module, "all")
    for culprit, ui in found.items():
        pytest.fail(f"importing {culprit} loads {', '.join(ui[:5])}")
