#include "process_harness.h"

#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace helmsman::test {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& output_file) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const int rc = posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && status_ < 0) {
    terminate();
    if (wait(std::chrono::milliseconds(5000)) < 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
}

ChildProcess::ChildProcess(ChildProcess&& o) noexcept : pid_(o.pid_), status_(o.status_) { o.pid_ = -1; }

ChildProcess& ChildProcess::operator=(ChildProcess&& o) noexcept {
  std::swap(pid_, o.pid_);
  std::swap(status_, o.status_);
  return *this;
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  if (status_ >= 0) return status_;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int st = 0;
    const pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return status_;
    }
    if (std::chrono::steady_clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void ChildProcess::terminate() {
  if (pid_ > 0 && status_ < 0) kill(pid_, SIGTERM);
}

bool ChildProcess::running() { return pid_ > 0 && wait(std::chrono::milliseconds(0)) < 0; }

std::string bin(const std::string& name) { return std::string(HELMSMAN_BIN_DIR) + "/" + name; }
std::string source(const std::string& relative) { return std::string(HELMSMAN_SOURCE_DIR) + "/" + relative; }

namespace {
std::atomic<int> g_counter{0};
}

std::string fresh_run_dir(const std::string& name) {
  const std::string base = std::string(HELMSMAN_BIN_DIR) + "/../test_runs";
  mkdir(base.c_str(), 0755);
  const std::string dir = base + "/" + name + "-" + std::to_string(getpid()) + "-" + std::to_string(g_counter++);
  std::string cmd = "rm -rf '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot clear " + dir);
  if (mkdir(dir.c_str(), 0755) != 0) throw std::runtime_error("cannot create " + dir);
  return dir;
}

std::string unique_lcm_url() {
  // ctest runs each test case in its own process: the pid makes the port
  // unique among concurrent tests; the counter among runs of one test. The
  // port lies below the kernel's ephemeral range, as tools/lcm-port.bash
  // explains: inside it, a sending socket of any LCM process on the machine
  // can hold it, and the logger's bind fails ("Address already in use").
  int lo = 32768, hi = 60999;
  {
    std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
    if (!(range >> lo >> hi)) lo = 32768, hi = 60999;
  }
  const int first = lo > 21000 ? 20000 : hi + 1;
  const int count = std::max(1, lo > 21000 ? lo - 20000 : 65536 - first);
  const int port = first + (static_cast<int>(getpid()) * 13 + g_counter++ * 7919) % count;
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0&recv_buf_size=8388608";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult run_scenario(const std::string& scenario_path, const std::string& name, const RunOptions& opt) {
  RunResult r;
  r.dir = fresh_run_dir(name);
  r.log_file = r.dir + "/run.lcmlog";
  const std::string url = unique_lcm_url();
  const std::string run_id = name + "-" + std::to_string(getpid());
  const std::string ready = r.dir + "/logger_ready";

  std::vector<std::string> logger_argv{bin("helmsman_logger"), "--output", r.log_file, "--lcm-url", url,
                                       "--stop-on-run-end", "--ack-run-id", run_id, "--ready-file", ready, "--quiet"};
  logger_argv.insert(logger_argv.end(), opt.logger_args.begin(), opt.logger_args.end());
  ChildProcess logger(logger_argv, r.dir + "/logger.log");
  for (int i = 0; i < 500 && access(ready.c_str(), F_OK) != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (access(ready.c_str(), F_OK) != 0) throw std::runtime_error("logger did not start: " + r.dir + "/logger.log");

  std::vector<ChildProcess> autonomy;
  if (opt.autonomy)
    for (const std::string& ship : opt.autonomous_ships)
    {
      std::vector<std::string> argv{bin("autonomy_process"), "--ship", ship, "--run-id", run_id, "--lcm-url", url};
      argv.insert(argv.end(), opt.autonomy_args.begin(), opt.autonomy_args.end());
      autonomy.emplace_back(argv, r.dir + "/autonomy_" + ship + ".log");
    }

  std::vector<std::string> sim_argv{bin("sim_process"), "--scenario", scenario_path, "--run-id", run_id,
                                    "--lcm-url", url, "--wait-for-logger"};
  if (!opt.autonomy) sim_argv.push_back("--no-autonomy");
  sim_argv.insert(sim_argv.end(), opt.sim_args.begin(), opt.sim_args.end());
  ChildProcess sim(sim_argv, r.dir + "/sim.log");
  if (opt.during) {
    RunningProcesses live;
    live.url = url;
    live.run_id = run_id;
    live.sim_pid = sim.pid();
    for (std::size_t i = 0; i < autonomy.size(); ++i) live.autonomy_pids[opt.autonomous_ships[i]] = autonomy[i].pid();
    opt.during(live);
  }
  r.sim_exit = sim.wait(std::chrono::duration_cast<std::chrono::milliseconds>(wall_limit(opt.timeout)));
  r.timed_out = r.sim_exit < 0;
  if (r.timed_out) sim.terminate(), r.sim_exit = sim.wait(std::chrono::milliseconds(5000));
  for (ChildProcess& a : autonomy) {
    int rc = a.wait(opt.after_sim_wait);
    if (rc < 0) a.terminate(), rc = a.wait(std::chrono::milliseconds(5000));
    r.autonomy_exits.push_back(rc);
  }
  r.logger_exit = logger.wait(opt.after_sim_wait);
  if (r.logger_exit < 0) logger.terminate(), r.logger_exit = logger.wait(std::chrono::milliseconds(5000));
  return r;
}

}  // namespace helmsman::test

namespace helmsman::test {

std::chrono::seconds wall_limit(std::chrono::seconds base) {
#ifndef HELMSMAN_WALL_SCALE
#define HELMSMAN_WALL_SCALE 1
#endif
  return base * HELMSMAN_WALL_SCALE;
}

int64_t wait_for_tick(const std::string& url, const std::string& run_id, int64_t tick, std::chrono::seconds timeout) {
  lcm::LCM lcm(url);
  if (!lcm.good()) return -1;
  struct Seen {
    std::string run_id;
    int64_t tick = -1;
  } seen{run_id};
  auto handler = [](const lcm::ReceiveBuffer*, const std::string&, const world_state_t* m, Seen* s) {
    if (m->run_id == s->run_id) s->tick = std::max(s->tick, m->tick);
  };
  lcm::Subscription* sub = lcm.subscribeFunction<world_state_t, Seen*>("WORLD_STATE", handler, &seen);
  sub->setQueueCapacity(100000);
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (seen.tick < tick && std::chrono::steady_clock::now() < until) lcm.handleTimeout(50);
  lcm.unsubscribe(sub);
  return seen.tick >= tick ? seen.tick : -1;
}

}  // namespace helmsman::test
