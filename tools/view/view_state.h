// What helmsman_view knows of a run, learned from the bus alone, and the
// compact JSON it sends to the page. Every message arrives as raw bytes and is
// decoded here inside a try/catch: a message that does not decode is counted
// and dropped, never trusted.
//
// Channels read:
//   SCENARIO              scenario_t       the static world (land, navmesh, TSAs, ships)
//   WORLD_STATE           world_state_t    ships, tick, paused flag, trails
//   ROUTE_<ship>          route_t          latest route per ship
//   PLANNER_DEBUG_<ship>  planner_debug_t  chosen local plan and active situations
//   EVENTS                event_t          the event list; situations of ships without debug
//   HEARTBEAT             heartbeat_t      a helmsman_replay process marks the run as replayed
#pragma once

#include "helmsman/event_t.hpp"
#include "helmsman/planner_debug_t.hpp"
#include "helmsman/route_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace helmsman::view {

struct ViewConfig {
  // Run to show; empty: the run id of the first SCENARIO or WORLD_STATE seen.
  std::string run_id;
  // [s] sim time between two trail points [> 0]
  double trail_spacing_s = 2.0;
  // trail points kept per ship [>= 1] (2 s x 300 = the last 10 minutes)
  int trail_points = 300;
  // events kept for the page's list [>= 1]
  int events_kept = 60;
  // [s] sim time a planner debug message counts as current for the situations
  // shown; older: the SITUATION_START/END events are used instead
  double debug_fresh_s = 2.0;
  // whether the page may send controls (helmsman_view --allow-control)
  bool controls_allowed = false;
};

struct TrailPoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

class ViewState {
 public:
  explicit ViewState(ViewConfig config) : config_(std::move(config)) {}

  // Decodes and applies one message; false when it did not decode (counted
  // in bad_messages), belongs to another run or comes on an unknown channel.
  bool on_message(const std::string& channel, const void* data, int size);

  const std::string& run_id() const { return run_id_; }
  bool has_scenario() const { return has_scenario_; }
  bool has_world() const { return has_world_; }
  int64_t tick() const { return world_.tick; }
  // Grows whenever something the page shows changed.
  uint64_t version() const { return version_; }
  // Grows when a new scenario (another run id) arrived.
  uint64_t scenario_version() const { return scenario_version_; }
  int64_t bad_messages() const { return bad_messages_; }

  // {"type":"scenario", ...}: land, navmesh (scenario and per class), TSAs,
  // classes and ships. Empty object fields until a SCENARIO arrived.
  std::string scenario_json() const;
  // {"type":"state", ...}: tick, time, clock, ships with trails, routes,
  // plans, situations, events. See tools/view/README.md for the fields.
  std::string state_json() const;

 private:
  bool adopt_run(const std::string& run_id);
  void on_scenario(const scenario_t& m);
  void on_world(const world_state_t& m);
  void on_route(const route_t& m);
  void on_debug(const planner_debug_t& m);
  void on_event(const event_t& m);

  struct Situation {
    std::string rule, other;
    int role = 0;
  };
  struct ShipExtras {
    std::deque<TrailPoint> trail;
    double last_trail_t_s = -1e300;
    bool has_route = false;
    route_t route;
    std::vector<TrailPoint> plan;  // chosen local plan, root first
    bool plan_valid = true;
    int64_t debug_utime = -1;
    std::vector<Situation> debug_situations;
    std::map<std::string, Situation> event_situations;  // key rule + "/" + other
  };

  ViewConfig config_;
  std::string run_id_;
  bool has_scenario_ = false;
  bool has_world_ = false;
  bool replay_ = false;
  scenario_t scenario_;
  world_state_t world_;
  int64_t world_states_received_ = 0;
  std::map<std::string, ShipExtras> extras_;
  std::deque<event_t> events_;
  int64_t events_total_ = 0;
  uint64_t version_ = 0;
  uint64_t scenario_version_ = 0;
  int64_t bad_messages_ = 0;
};

}  // namespace helmsman::view
