// helmsman_bench_pingpong, the scale benchmark's bus limit: a few real round
// trips between two processes over loopback LCM, with a world state of the
// size the scale scenarios publish.
#include "process_harness.h"

#include "tools/lib/pingpong.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("ping-pong: round trips between two processes, world state of N ships out, command back",
          "[integration][pingpong]") {
  const std::string dir = fresh_run_dir("pingpong");
  ChildProcess p({bin("helmsman_bench_pingpong"), "--ships", "50", "--round-trips", "20", "--warmup", "2",
                  "--lcm-url", unique_lcm_url()},
                 dir + "/out.txt");
  REQUIRE(p.wait(std::chrono::milliseconds(60000)) == 0);
  const std::string out = read_file(dir + "/out.txt");
  INFO(out);
  CHECK(out.find("ships=50 pongs=1 round_trips=20 ") == 0);
  const size_t at = out.find("world_state_bytes=");
  REQUIRE(at != std::string::npos);
  const long bytes = std::stol(out.substr(at + 18));
  // the encoded 50-ship world state (the run id differs only in its pid digits)
  const long expected = pingpong_world_state(50, "pingpong-12345").getEncodedSize();
  CHECK(std::labs(bytes - expected) <= 10);
  const size_t cat = out.find("command_bytes=");
  REQUIRE(cat != std::string::npos);
  CHECK(std::labs(std::stol(out.substr(cat + 14)) - pingpong_command("s01", 0, "pingpong-12345").getEncodedSize()) <= 10);
}

TEST_CASE("ping-pong with several answering processes and bad options", "[integration][pingpong]") {
  const std::string dir = fresh_run_dir("pingpong3");
  ChildProcess p({bin("helmsman_bench_pingpong"), "--ships", "3", "--pongs", "3", "--round-trips", "10", "--lcm-url",
                  unique_lcm_url()},
                 dir + "/out.txt");
  REQUIRE(p.wait(std::chrono::milliseconds(60000)) == 0);
  CHECK(read_file(dir + "/out.txt").find("ships=3 pongs=3 round_trips=10 ") == 0);
  ChildProcess bad({bin("helmsman_bench_pingpong"), "--ships", "0"}, dir + "/bad.txt");
  CHECK(bad.wait(std::chrono::milliseconds(10000)) == 2);
  CHECK(read_file(dir + "/bad.txt").find("--ships: expected 1..100000") != std::string::npos);
}
