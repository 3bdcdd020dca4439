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

// What a program accepts. Options are `--key value` or `--key=value`; every
// other word is positional, in order.
struct CliSpec {
  std::set<std::string> valued;  // options that take a value ("--scenario")
  std::set<std::string> flags;   // options without ("--help")
  // Short spellings of long options ("-o" -> "--output", "-h" -> "--help").
  std::map<std::string, std::string> aliases;
  // An option given twice is an error (else the last value counts).
  bool once = false;
  // A word "-x" that is no alias is an unknown option (else it is positional,
  // as a negative number must be for helmsman_ctl).
  bool dash_words_are_options = false;
};

class CliArgs {
 public:
  // `valued`: options that take a value ("--scenario"); `flags`: options without.
  // Throws UsageError for unknown options and missing values.
  CliArgs(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags);
  CliArgs(int argc, char** argv, const CliSpec& spec);
  // args: the words after the program name.
  CliArgs(const std::vector<std::string>& args, const CliSpec& spec);

  bool has(const std::string& opt) const { return values_.count(opt) > 0; }
  bool flag(const std::string& opt) const { return flags_.count(opt) > 0; }
  // The value given (the last one, when given more than once).
  std::string get(const std::string& opt, const std::string& dflt) const;
  // Every value given for opt, in order (empty when not given).
  std::vector<std::string> all(const std::string& opt) const;
  std::string require(const std::string& opt) const;
  double number(const std::string& opt, double dflt) const;
  // Throws unless min <= value <= max.
  double number_in(const std::string& opt, double dflt, double min, double max) const;
  long integer(const std::string& opt, long dflt) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // The options given (long spelling), flags included, in command-line order.
  const std::vector<std::string>& given() const { return given_; }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
  std::vector<std::string> given_;
};

// --help or -h anywhere among the arguments (checked before parsing, so that
// help works beside options that are missing or wrong).
bool asks_for_help(int argc, char** argv);

// Prints "program: message", the first line of `usage` (the synopsis) and
// "(--help for more)" to standard error; returns 2, the exit code of a bad
// command line.
int usage_error(const std::string& program, const char* usage, const std::string& message);

// The LCM URL: --lcm-url, else $LCM_DEFAULT_URL, else LCM's default.
std::string lcm_url_from(const CliArgs& args);

// Sets a flag on SIGINT / SIGTERM (and SIGHUP); also asks the kernel to send
// SIGTERM when the parent process dies, so a killed launcher stops everything.
void install_stop_handlers(bool exit_with_parent);
bool stop_requested();

}  // namespace helmsman
