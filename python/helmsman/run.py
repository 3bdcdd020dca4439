"""A recorded run read into pandas DataFrames (see read_run)."""

import os
from collections import Counter

import pandas as pd

from . import logfile
from .lcmtypes import constant_names, types

# Columns of every table, in order (also the order of an empty table).
STATE_COLUMNS = ["tick", "t_s", "ship", "x_m", "y_m", "heading_rad", "speed_mps", "turn_rate_radps",
                 "control_mode", "collided", "vessel_class", "type", "length_m", "beam_m", "paused"]
COMMAND_COLUMNS = ["tick", "t_s", "ship", "v_target_mps", "a_mps2", "psi_target_rad", "omega_radps"]
EVENT_COLUMNS = ["t_s", "kind", "ship", "other", "rule", "source", "text", "x_m", "y_m"]
SITUATION_COLUMNS = ["tick", "t_s", "ship", "rule", "other_ship", "role", "t_cpa_s", "d_cpa_m"]
DEBUG_COLUMNS = ["tick", "t_s", "ship", "combiner", "plan_valid", "v_lower_mps", "v_upper_mps",
                 "num_sources", "num_nodes", "num_situations", "num_chosen_nodes"]
PLAN_COLUMNS = ["tick", "t_s", "ship", "node_t_s", "x_m", "y_m", "heading_rad", "speed_mps"]
ROUTE_COLUMNS = ["t_s", "ship", "valid", "reason", "goal_x_m", "goal_y_m", "num_polygons", "path_x_m", "path_y_m"]


def t_s(utime):
    """Sim time [s] of a utime [us]: utime / 1e6, correctly rounded as in the C++ tools,
    so t_s compares equal to the t_s column of trajectories.csv."""
    return utime / 1e6


class Run:
    """One run of a log. Tables (pandas DataFrames, sim-time order within a ship):

    states      one row per ship per tick (WORLD_STATE; a republished tick counted once)
    commands    one row per ship per answered tick (COMMAND_<ship>; the first copy)
    events      one row per event (EVENTS), log order
    situations  one row per ship per tick per active situation (PLANNER_DEBUG_<ship>)
    debug       one row per ship per tick (PLANNER_DEBUG_<ship>): the planner's figures
    plans       one row per node of the chosen local plan per ship per tick
    routes      one row per ROUTE_<ship> message, log order

    Also: path, run_id, scenario (the first scenario_t message of the run or None),
    run_ids_seen, channel_counts (events per channel, all runs), num_undecodable
    and undecodable (per channel: messages on a known channel that did not
    decode, skipped), num_republished_ticks, trailing_bytes (cut-off last event),
    reader (which log reader ran).
    """

    def __repr__(self):
        return "<helmsman.Run %r of %s: %d ticks, %d ships, %d events>" % (
            self.run_id, self.path, self.states["tick"].nunique(), self.states["ship"].nunique(), len(self.events))


def _channel_type(channel, T, with_debug):
    if channel == "SCENARIO":
        return "scenario", T.scenario_t
    if channel == "WORLD_STATE":
        return "world_state", T.world_state_t
    if channel == "EVENTS":
        return "event", T.event_t
    if channel.startswith("COMMAND_"):
        return "command", T.command_t
    if channel.startswith("ROUTE_"):
        return "route", T.route_t
    if with_debug and channel.startswith("PLANNER_DEBUG_"):
        return "debug", T.planner_debug_t
    return None, None


def read_run(path, run_id=None, debug=True, reader="auto"):
    """Reads a run from an LCM log (a run folder: its run.lcmlog).

    run_id: the run to read; default the run_id of the first SCENARIO (or,
    without one, of the first WORLD_STATE). debug=False skips PLANNER_DEBUG_*
    (the largest messages): situations, debug and plans are then empty.
    reader: "auto", "lcm" or "builtin" (helmsman.logfile).

    Messages that do not decode with the current types (a log of another
    version) are skipped and counted in num_undecodable / undecodable.
    Raises helmsman.logfile.LogError for a missing or non-LCM file and
    ValueError when no message of the run is in it.
    """
    if os.path.isdir(path) and os.path.isfile(os.path.join(path, "run.lcmlog")):
        path = os.path.join(path, "run.lcmlog")
    T = types()
    log = logfile.LogReader(path, reader)
    run = Run()
    run.path = path
    run.reader = log.backend
    run.channel_counts = Counter()
    run.undecodable = Counter()
    msgs = []  # (what, msg) of every run, log order
    for ev in log:
        run.channel_counts[ev.channel] += 1
        what, cls = _channel_type(ev.channel, T, debug)
        if cls is None:
            continue
        try:
            msg = cls.decode(ev.data)
        except Exception:  # wrong fingerprint (ValueError), short data (struct.error), bad text
            run.undecodable[ev.channel] += 1
            continue
        msgs.append((what, msg))
    run.trailing_bytes = log.trailing_bytes
    run.num_undecodable = sum(run.undecodable.values())

    run.run_ids_seen = list(dict.fromkeys(m.run_id for _, m in msgs))
    if run_id is None:
        first = [m.run_id for w, m in msgs if w == "scenario"][:1] or [m.run_id for w, m in msgs if w == "world_state"][:1]
        if not first:
            raise ValueError("%s: no SCENARIO or WORLD_STATE message in the file" % path)
        run_id = first[0]
    run.run_id = run_id
    mine = [(w, m) for w, m in msgs if m.run_id == run_id]
    if not any(w in ("scenario", "world_state") for w, _ in mine):
        raise ValueError("%s: no SCENARIO or WORLD_STATE message of run %r (runs in the file: %s)"
                         % (path, run_id, ", ".join(run.run_ids_seen) or "none"))
    run.scenario = next((m for w, m in mine if w == "scenario"), None)
    _tables(run, mine, T)
    return run


def _tables(run, mine, T):
    modes = constant_names(T.ship_state_t, "CONTROL_")
    vtypes = constant_names(T.vessel_class_t, "TYPE_")
    kinds = constant_names(T.event_t, "KIND_")
    roles = constant_names(T.situation_t, "ROLE_")

    states, seen_ticks, republished = [], set(), 0
    commands, seen_commands = [], set()
    events, situations, debug, plans, routes = [], [], [], [], []
    seen_debug = set()
    for what, m in mine:
        if what == "world_state":
            if m.tick in seen_ticks:
                republished += 1
                continue
            seen_ticks.add(m.tick)
            t = t_s(m.utime)
            for s in m.ships:
                states.append((m.tick, t, s.name, s.x_m, s.y_m, s.heading_rad, s.speed_mps, s.turn_rate_radps,
                               modes.get(s.control_mode, str(s.control_mode)), bool(s.collided), s.vessel_class,
                               vtypes.get(s.type, str(s.type)), s.length_m, s.beam_m, bool(m.paused)))
        elif what == "command":
            if (m.ship, m.tick) in seen_commands:
                continue
            seen_commands.add((m.ship, m.tick))
            commands.append((m.tick, t_s(m.utime), m.ship, m.v_target_mps, m.a_mps2, m.psi_target_rad,
                             m.omega_radps))
        elif what == "event":
            events.append((t_s(m.utime), kinds.get(m.kind, str(m.kind)), m.ship, m.other, m.rule, m.source,
                           m.text, m.x_m, m.y_m))
        elif what == "route":
            routes.append((t_s(m.utime), m.ship, bool(m.valid), m.reason, m.goal_x_m, m.goal_y_m,
                           m.num_polygons, list(m.path_x_m), list(m.path_y_m)))
        elif what == "debug":
            if (m.ship, m.tick) in seen_debug:
                continue
            seen_debug.add((m.ship, m.tick))
            t = t_s(m.utime)
            chosen = sorted((n for n in m.nodes if n.chosen), key=lambda n: n.t_s)
            debug.append((m.tick, t, m.ship, m.combiner, bool(m.plan_valid), m.v_lower_mps, m.v_upper_mps,
                          m.num_sources, m.num_nodes, m.num_situations, len(chosen)))
            for sit in m.situations:
                situations.append((m.tick, t, m.ship, sit.rule, sit.other_ship, roles.get(sit.role, str(sit.role)),
                                   sit.t_cpa_s, sit.d_cpa_m))
            for n in chosen:
                plans.append((m.tick, t, m.ship, n.t_s, n.x_m, n.y_m, n.heading_rad, n.speed_mps))
    run.num_republished_ticks = republished

    def frame(rows, columns, sort=True):
        df = pd.DataFrame.from_records(rows, columns=columns)
        if sort and len(df):
            df = df.sort_values(["tick", "ship"] if "tick" in columns else ["t_s"], kind="stable")
            df = df.reset_index(drop=True)
        return df

    # states keep the world-state order of ships within a tick (as trajectories.csv)
    run.states = frame(states, STATE_COLUMNS, sort=False).sort_values("tick", kind="stable").reset_index(drop=True)
    run.commands = frame(commands, COMMAND_COLUMNS)
    run.events = frame(events, EVENT_COLUMNS, sort=False)
    run.situations = frame(situations, SITUATION_COLUMNS)
    run.debug = frame(debug, DEBUG_COLUMNS)
    run.plans = frame(plans, PLAN_COLUMNS, sort=False)
    run.routes = frame(routes, ROUTE_COLUMNS, sort=False)
