// Starts the real Helmsman processes for integration tests: each test gets a
// loopback-only LCM URL with a port of its own (derived from the test
// process's pid, so ctest's parallel runs never cross-talk) and a fresh run
// folder under the build tree.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace helmsman::test {

// A child process (posix_spawn); terminated with SIGTERM on destruction.
class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const std::vector<std::string>& argv, const std::string& output_file);
  ~ChildProcess();
  ChildProcess(ChildProcess&& o) noexcept;
  ChildProcess& operator=(ChildProcess&& o) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Waits for the exit; returns the exit code, 128+signal, or -1 on timeout.
  int wait(std::chrono::milliseconds timeout);
  void terminate();  // SIGTERM
  bool running();
  int pid() const { return pid_; }

 private:
  int pid_ = -1;
  int status_ = -1;
};

// Paths of the built binaries and the source tree.
std::string bin(const std::string& name);
std::string source(const std::string& relative);

// A fresh folder for one test run: <build>/test_runs/<name>-<pid>-<n>.
std::string fresh_run_dir(const std::string& name);
// udpm://239.255.76.67:<port>?ttl=0 with a port unique to this test process.
std::string unique_lcm_url();

// Everything a run leaves behind.
struct RunResult {
  std::string dir;
  std::string log_file;
  int sim_exit = -1;
  int logger_exit = -1;
  std::vector<int> autonomy_exits;
  // The simulator had not ended within RunOptions::timeout (wall) and was
  // stopped (SIGTERM: it then exits 0, so sim_exit alone does not say it).
  bool timed_out = false;
};

// The processes of a run in progress (RunOptions::during).
struct RunningProcesses {
  std::string url;
  std::string run_id;
  int sim_pid = -1;
  std::map<std::string, int> autonomy_pids;  // by ship
};

struct RunOptions {
  std::vector<std::string> sim_args;    // extra sim_process options
  std::vector<std::string> autonomy_args;  // extra autonomy_process options
  std::vector<std::string> logger_args;    // extra helmsman_logger options
  // Called once the simulator has started, on the test's thread, before
  // waiting for the simulator's exit (stop, kill or restart processes here).
  std::function<void(const RunningProcesses&)> during;
  // How long the autonomy processes and the logger get to exit after the simulator.
  std::chrono::milliseconds after_sim_wait{5000};
  bool autonomy = true;                 // start autonomy_process for autonomous ships
  std::vector<std::string> autonomous_ships;  // which ships (when autonomy)
  // Wall limit of the run at Release speed (a hang guard); run_scenario
  // waits wall_limit(timeout), longer under the sanitizers.
  std::chrono::seconds timeout{300};
};

// A wall-time limit scaled for this build: HELMSMAN_WALL_SCALE (tests/CMakeLists.txt)
// times base, as the processes run several times slower under the sanitizers.
std::chrono::seconds wall_limit(std::chrono::seconds base);

// Logger + autonomy processes + sim_process on a unique URL, until the sim ends.
RunResult run_scenario(const std::string& scenario_path, const std::string& name, const RunOptions& opt);

std::string read_file(const std::string& path);

// Listens on url until a WORLD_STATE of run_id with tick >= tick arrives;
// returns that tick, or -1 after timeout.
int64_t wait_for_tick(const std::string& url, const std::string& run_id, int64_t tick, std::chrono::seconds timeout);

}  // namespace helmsman::test
