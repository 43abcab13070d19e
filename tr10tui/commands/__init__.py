"""Sub-commands of the ``tr10tui`` command line.

Each module here is one sub-command and defines::

    NAME = "solve"                 # what the user types
    HELP = "one line for --help"
    def add_arguments(parser): ... # an argparse.ArgumentParser
    def run(args) -> int: ...      # 0 on success; raise tr10tui.errors.Tr10Error for bad input

Modules are found automatically, so adding a command touches no other file.
"""

import importlib
import pkgutil


def load_commands():
    """Return ``{name: module}`` for every sub-command module in this package."""
    found = {}
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        found[module.NAME] = module
    return dict(sorted(found.items()))
