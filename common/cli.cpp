#include "common/cli.h"

#include <csignal>
#include <cstdlib>
#include <sys/prctl.h>

namespace helmsman {

CliArgs::CliArgs(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string key = a, value;
      const size_t eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        key = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      if (flags.count(key)) {
        if (inline_value) throw UsageError(key + ": takes no value");
        flags_.insert(key);
      } else if (valued.count(key)) {
        if (!inline_value) {
          if (i + 1 >= argc) throw UsageError(key + ": missing value");
          value = argv[++i];
        }
        values_[key] = value;
      } else {
        throw UsageError(key + ": unknown option (see --help)");
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::string CliArgs::get(const std::string& opt, const std::string& dflt) const {
  const auto it = values_.find(opt);
  return it == values_.end() ? dflt : it->second;
}

std::string CliArgs::require(const std::string& opt) const {
  const auto it = values_.find(opt);
  if (it == values_.end() || it->second.empty()) throw UsageError(opt + ": required option missing");
  return it->second;
}

double CliArgs::number(const std::string& opt, double dflt) const {
  const auto it = values_.find(opt);
  if (it == values_.end()) return dflt;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0') throw UsageError(opt + ": expected a number, got '" + it->second + "'");
  return v;
}

double CliArgs::number_in(const std::string& opt, double dflt, double min, double max) const {
  const double v = number(opt, dflt);
  if (!(v >= min && v <= max))
    throw UsageError(opt + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                     get(opt, ""));
  return v;
}

long CliArgs::integer(const std::string& opt, long dflt) const {
  const auto it = values_.find(opt);
  if (it == values_.end()) return dflt;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0') throw UsageError(opt + ": expected an integer, got '" + it->second + "'");
  return v;
}

std::string lcm_url_from(const CliArgs& args) {
  if (args.has("--lcm-url")) return args.get("--lcm-url", "");
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env ? env : "";
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }
}  // namespace

void install_stop_handlers(bool exit_with_parent) {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  if (exit_with_parent) prctl(PR_SET_PDEATHSIG, SIGTERM);
}

bool stop_requested() { return g_stop.load(); }

}  // namespace helmsman
