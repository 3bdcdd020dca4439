"""Finds and imports the Python message types that the build generates.

`lcm-gen --python` runs at build time (lcmtypes/CMakeLists.txt) and writes
<build>/python/helmsman_lcmtypes/helmsman/<type>.py. The folder holding
`helmsman_lcmtypes` is looked for, first found wins:

1. $HELMSMAN_LCMTYPES_PYTHON (that folder itself, e.g. build/python);
2. $HELMSMAN_BUILD_DIR/python;
3. `helmsman_lcmtypes` already importable (on sys.path / PYTHONPATH);
4. build/python of the checkout this package lives in (python/../build).
"""

import importlib
import os
import sys

ENV_TYPES = "HELMSMAN_LCMTYPES_PYTHON"
ENV_BUILD = "HELMSMAN_BUILD_DIR"


class TypesNotFound(ImportError):
    """The generated message types are not where they are looked for."""


def _candidates():
    if os.environ.get(ENV_TYPES):
        yield os.environ[ENV_TYPES], "$" + ENV_TYPES
    if os.environ.get(ENV_BUILD):
        yield os.path.join(os.environ[ENV_BUILD], "python"), "$" + ENV_BUILD + "/python"
    yield None, "sys.path"
    checkout = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    yield os.path.join(checkout, "build", "python"), "the checkout's build/python"


_module = None


def types():
    """The module helmsman_lcmtypes.helmsman (world_state_t, event_t, ...)."""
    global _module
    if _module is not None:
        return _module
    tried = []
    for folder, what in _candidates():
        if folder is None:
            try:
                _module = importlib.import_module("helmsman_lcmtypes.helmsman")
                return _module
            except ImportError:
                tried.append(what)
                continue
        if os.path.isfile(os.path.join(folder, "helmsman_lcmtypes", "helmsman", "__init__.py")):
            if folder not in sys.path:
                sys.path.insert(0, folder)
            _module = importlib.import_module("helmsman_lcmtypes.helmsman")
            return _module
        tried.append("%s (%s)" % (folder, what))
        if what.startswith("$"):
            # An explicit setting that is wrong is an error, not a hint.
            raise TypesNotFound(
                "%s: no helmsman_lcmtypes/helmsman/__init__.py in %s; build the project "
                "(tools/bootstrap or cmake --build build) or fix the variable" % (what, folder))
    raise TypesNotFound(
        "the generated LCM Python types (helmsman_lcmtypes) were not found; looked in: "
        + "; ".join(tried)
        + ". Build the project (tools/bootstrap), or set %s to <build>/python" % ENV_TYPES)


def constant_names(cls, prefix):
    """{value: word} of the class constants PREFIX_*: KIND_GOAL_REACHED -> 'goal_reached'."""
    out = {}
    for name in dir(cls):
        if name.startswith(prefix) and isinstance(getattr(cls, name), int):
            out[getattr(cls, name)] = name[len(prefix):].lower()
    return out
