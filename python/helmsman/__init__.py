"""Helmsman run data for researchers: a run.lcmlog read into pandas DataFrames.

    import helmsman
    run = helmsman.read_run("runs/<scenario>-<stamp>")   # a run folder or a .lcmlog
    run.states, run.commands, run.events, run.situations, run.debug, run.plans, run.routes

The message types come from the build (lcm-gen --python, see helmsman.lcmtypes
for where they are looked for). The columns are documented in the top-level
README, section "Data for researchers".
"""

from .lcmtypes import TypesNotFound, types
from .logfile import LogError
from .run import Run, read_run, t_s

__all__ = ["read_run", "Run", "LogError", "TypesNotFound", "types", "t_s"]
__version__ = "0.1.0"
