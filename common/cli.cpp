#include "common/cli.h"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sys/prctl.h>

namespace helmsman {

namespace {
std::vector<std::string> words_of(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) out.emplace_back(argv[i]);
  return out;
}
}  // namespace

CliArgs::CliArgs(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags)
    : CliArgs(words_of(argc, argv), CliSpec{std::move(valued), std::move(flags), {}, false, false}) {}

CliArgs::CliArgs(int argc, char** argv, const CliSpec& spec) : CliArgs(words_of(argc, argv), spec) {}

CliArgs::CliArgs(const std::vector<std::string>& args, const CliSpec& spec) {
  for (size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    const auto alias = spec.aliases.find(a);
    if (alias != spec.aliases.end()) a = alias->second;
    const bool long_option = a.size() > 2 && a.compare(0, 2, "--") == 0;
    if (!long_option && spec.dash_words_are_options && a.size() > 1 && a[0] == '-')
      throw UsageError(a + ": unknown option (see --help)");
    if (!long_option) {
      positional_.push_back(a);
      continue;
    }
    std::string key = a, value;
    const size_t eq = a.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      key = a.substr(0, eq);
      value = a.substr(eq + 1);
    }
    const bool is_flag = spec.flags.count(key) > 0;
    if (!is_flag && !spec.valued.count(key)) throw UsageError(key + ": unknown option (see --help)");
    if (spec.once && std::find(given_.begin(), given_.end(), key) != given_.end())
      throw UsageError(key + ": given more than once");
    given_.push_back(key);
    if (is_flag) {
      if (inline_value) throw UsageError(key + ": takes no value, got '" + value + "'");
      flags_.insert(key);
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) throw UsageError(key + ": missing value");
      value = args[++i];
    }
    values_[key] = value;
    all_values_[key].push_back(value);
  }
}

std::vector<std::string> CliArgs::all(const std::string& opt) const {
  const auto it = all_values_.find(opt);
  return it == all_values_.end() ? std::vector<std::string>{} : it->second;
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

bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return true;
  return false;
}

int usage_error(const std::string& program, const char* usage, const std::string& message) {
  const char* eol = std::strchr(usage, '\n');
  std::cerr << program << ": " << message << "\n"
            << (eol ? std::string(usage, eol + 1) : std::string(usage) + "\n") << "(--help for more)\n";
  return 2;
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
