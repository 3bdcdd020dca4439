// The channel table (common/channels.h) is the wire format: its names must
// never change, and lcmtypes/README.md's channel table must list each one.
#include "common/channels.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace helmsman;

TEST_CASE("channels: the names on the wire", "[channels]") {
  std::vector<std::string> names;
  for (const channels::Channel& c : channels::kAll) names.push_back(c.name);
  CHECK(names == std::vector<std::string>{"SCENARIO", "WORLD_STATE", "EVENTS", "HEARTBEAT", "SIM_CONTROL",
                                          "CONTROL_HANDOVER", "SIM_STATUS", "COMMAND_", "ROUTE_", "TASK_", "PLANNER_DEBUG_"});
  CHECK(channels::command("alpha") == "COMMAND_alpha");
  CHECK(channels::route("alpha") == "ROUTE_alpha");
  CHECK(channels::task("alpha") == "TASK_alpha");
  CHECK(channels::planner_debug("alpha") == "PLANNER_DEBUG_alpha");
  CHECK(channels::has_prefix("ROUTE_alpha", channels::kRoutePrefix));
  CHECK_FALSE(channels::has_prefix("ROUTE", channels::kRoutePrefix));
}

TEST_CASE("channels: lcmtypes/README.md's table lists every channel with its type", "[channels]") {
  std::ifstream in(std::string(HELMSMAN_SOURCE_DIR) + "/lcmtypes/README.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  for (const channels::Channel& c : channels::kAll) {
    const std::string row = std::string("| `") + c.name + (c.per_ship ? "<ship>" : "") + "` | `" + c.type + "` |";
    INFO(row);
    CHECK(text.str().find(row) != std::string::npos);
  }
}
