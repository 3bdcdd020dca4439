// tools/helmsman-run as a user runs it: its exit code and summary.txt when a
// process of the run crashes or is killed, and on Ctrl-C.
#include "process_harness.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <dirent.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

using namespace helmsman::test;

namespace {

const std::string kCase = "scenarios/evaluation/case_5_1_09_rule14.yaml";

// Pids of the children of ppid whose command name (/proc/PID/comm, at most
// 15 characters) starts with prefix.
std::vector<int> children_named(int ppid, const std::string& prefix) {
  std::vector<int> out;
  DIR* d = opendir("/proc");
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    const int pid = std::atoi(e->d_name);
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string comm = line.substr(open + 1, close - open - 1);
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    int parent = 0;
    rest >> state >> parent;
    if (parent == ppid && comm.rfind(prefix, 0) == 0) out.push_back(pid);
  }
  closedir(d);
  return out;
}

struct Launch {
  std::string dir;      // runs dir
  std::string out;      // launcher stdout + stderr
  std::string url;
  std::string run_id;   // from run.env once started
  ChildProcess process;
};

// Starts tools/helmsman-run on the 5.1.9 case with extra options.
Launch launch(const std::string& name, const std::vector<std::string>& extra) {
  Launch l;
  l.dir = fresh_run_dir(name);
  l.out = l.dir + "/launcher.out";
  const std::string url = unique_lcm_url();
  std::smatch m;
  REQUIRE(std::regex_search(url, m, std::regex(":([0-9]+)\\?")));
  l.url = "udpm://239.255.76.67:" + m[1].str() + "?ttl=0&recv_buf_size=8388608";
  std::vector<std::string> argv{"/bin/bash", source("tools/helmsman-run"), source(kCase), "--build-dir",
                                bin(".."), "--runs-dir", l.dir, "--lcm-port", m[1].str(), "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  l.process = ChildProcess(argv, l.out);
  return l;
}

// Waits for the launcher's autonomy process and tick `tick`; returns the autonomy pid.
int running_autonomy(Launch& l, int64_t tick) {
  std::vector<int> pids;
  for (int i = 0; i < 600 && pids.empty(); ++i) {
    pids = children_named(l.process.pid(), "autonomy_proces");
    if (pids.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  REQUIRE(pids.size() == 1);
  // The run id is the scenario name and a time stamp: read it from run.env.
  std::string run_id;
  for (int i = 0; i < 600 && run_id.empty(); ++i) {
    DIR* d = opendir(l.dir.c_str());
    while (d && run_id.empty())
      if (dirent* e = readdir(d)) {
        const std::string n = e->d_name;
        if (n.rfind("case_5_1_09", 0) == 0) run_id = n;
      } else {
        break;
      }
    if (d) closedir(d);
    if (run_id.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  REQUIRE_FALSE(run_id.empty());
  l.run_id = run_id;
  REQUIRE(wait_for_tick(l.url, run_id, tick, std::chrono::seconds(120)) >= tick);
  return pids[0];
}

std::string summary_of(const Launch& l) { return read_file(l.dir + "/" + l.run_id + "/summary.txt"); }

}  // namespace

TEST_CASE("helmsman-run: an undisturbed run exits 0", "[integration][launcher]") {
  Launch l = launch("launcher_ok", {"--duration-s", "20"});
  CHECK(l.process.wait(std::chrono::seconds(300)) == 0);
  const std::string out = read_file(l.out);
  INFO(out);
  CHECK(out.find("helmsman-run:") == std::string::npos);
}

TEST_CASE("helmsman-run: an autonomy process that segfaults makes the run fail", "[integration][launcher]") {
  Launch l = launch("launcher_segv", {"--duration-s", "200", "--autonomy-lost-s", "3"});
  kill(running_autonomy(l, 50), SIGSEGV);
  CHECK(l.process.wait(std::chrono::seconds(300)) == 1);
  const std::string out = read_file(l.out);
  INFO(out);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer catches the SEGV itself, reports it and exits with 1.
  CHECK(out.find("autonomy_process own (see autonomy_own.log): exited with 1") != std::string::npos);
#else
  CHECK(out.find("autonomy_process own (see autonomy_own.log): killed by signal 11 (SEGV)") != std::string::npos);
#endif
  CHECK(out.find("an autonomy process was lost") != std::string::npos);
  const std::string summary = summary_of(l);
  CHECK(summary.find("ERROR at ") != std::string::npos);
  CHECK(summary.find("process failures:") != std::string::npos);
}

TEST_CASE("helmsman-run: kill -9 of an autonomy process or the logger makes the run fail", "[integration][launcher]") {
  SECTION("autonomy") {
    Launch l = launch("launcher_kill_autonomy", {"--duration-s", "200", "--autonomy-lost-s", "3"});
    kill(running_autonomy(l, 50), SIGKILL);
    CHECK(l.process.wait(std::chrono::seconds(300)) == 1);
    CHECK(read_file(l.out).find("autonomy_process own (see autonomy_own.log): killed by signal 9 (KILL)") !=
          std::string::npos);
  }
  SECTION("logger") {
    Launch l = launch("launcher_kill_logger", {"--duration-s", "60"});
    running_autonomy(l, 50);
    const std::vector<int> loggers = children_named(l.process.pid(), "helmsman_logger");
    REQUIRE(loggers.size() == 1);
    kill(loggers[0], SIGKILL);
    CHECK(l.process.wait(std::chrono::seconds(300)) == 1);
    const std::string out = read_file(l.out);
    INFO(out);
    CHECK(out.find("helmsman_logger: killed by signal 9 (KILL)") != std::string::npos);
    CHECK(out.find("the log holds no RUN_END") != std::string::npos);
  }
}

TEST_CASE("helmsman-run: Ctrl-C stops the run, says so and exits 130", "[integration][launcher]") {
  Launch l = launch("launcher_sigint", {"--duration-s", "200"});
  running_autonomy(l, 50);
  kill(l.process.pid(), SIGINT);
  CHECK(l.process.wait(std::chrono::seconds(120)) == 130);
  const std::string out = read_file(l.out);
  INFO(out);
  CHECK(out.find("stopped by signal (Ctrl-C or SIGTERM)") != std::string::npos);
  CHECK(summary_of(l).find("no run-end event") == std::string::npos);  // the simulator ended the run
}
