"""The core imports no UI: textual and rich stay out of sys.modules.

The packages are imported in a fresh interpreter (a subprocess), so that nothing
another test imported can hide or cause a leak: each package alone, then every
submodule in it, naming the first one that pulls a UI package in (the package
itself when it does).  Extend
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

# argv: the UI packages, then for each package: its name and the UI packages it may load
# (comma-separated, "-" for none).  Each package, then each of its submodules, is imported
# in turn; the first import after which a UI package is loaded is named (packages import
# downward only, so a leak is seen first right after the module that pulls it in).
PROBE = """
import importlib, json, pkgutil, sys
ui, pairs = set(sys.argv[1].split(",")), sys.argv[2:]

def leaks(allowed):
    return sorted(m for m in sys.modules if m.split(".")[0] in ui - allowed)

found = {}
for name, allow in zip(pairs[::2], pairs[1::2]):
    allowed = set() if allow == "-" else set(allow.split(","))
    package = importlib.import_module(name)
    if leaks(allowed):
        found[name] = leaks(allowed)
        break
    for info in pkgutil.walk_packages(getattr(package, "__path__", []), name + "."):
        importlib.import_module(info.name)
        if leaks(allowed):
            found[info.name] = leaks(allowed)
            break
    if found:
        break
print(json.dumps(found))
"""


def test_importing_each_package_and_every_submodule_loads_no_ui():
    """One fresh interpreter (a subprocess), so nothing another test imported can hide or
    cause a leak: each package alone first (named when it leaks), then its submodules.
    The packages whose own UI package is allowed (the plots' rich) come last, so that
    what they load is not blamed on a package after them."""
    present = [m for m in CORE_MODULES if importlib.util.find_spec(m) is not None]
    order = sorted(present, key=lambda m: m in ALLOWED)
    args = []
    for module in order:
        args += [module, ",".join(ALLOWED.get(module, ())) or "-"]
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    done = subprocess.run([sys.executable, "-c", PROBE, ",".join(UI_PACKAGES), *args],
                          capture_output=True, text=True, env=env, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr
    found = json.loads(done.stdout.strip().splitlines()[-1])
    for culprit, ui in found.items():
        pytest.fail(f"importing {culprit} loads {', '.join(ui[:5])}")
    assert len(present) == len(CORE_MODULES)  # every package listed exists
