// Small command-line and process helpers shared by every process and tool:
// `--key value` options with one clear error per mistake, stop on SIGINT /
// SIGTERM, and the LCM URL convention.
#pragma once

#include <atomic>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

// A bad command line. main() prints what() and exits with code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  // `valued`: options that take a value ("--scenario"); `flags`: options without.
  // Throws UsageError for unknown options and missing values.
  CliArgs(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags);

  bool has(const std::string& opt) const { return values_.count(opt) > 0; }
  bool flag(const std::string& opt) const { return flags_.count(opt) > 0; }
  std::string get(const std::string& opt, const std::string& dflt) const;
  std::string require(const std::string& opt) const;
  double number(const std::string& opt, double dflt) const;
  // Throws unless min <= value <= max.
  double number_in(const std::string& opt, double dflt, double min, double max) const;
  long integer(const std::string& opt, long dflt) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// The LCM URL: --lcm-url, else $LCM_DEFAULT_URL, else LCM's default.
std::string lcm_url_from(const CliArgs& args);

// Sets a flag on SIGINT / SIGTERM (and SIGHUP); also asks the kernel to send
// SIGTERM when the parent process dies, so a killed launcher stops everything.
void install_stop_handlers(bool exit_with_parent);
bool stop_requested();

}  // namespace helmsman
