// common/cli.h: the one command-line parser of every process and tool.
#include "common/cli.h"

#include <catch2/catch.hpp>

using namespace helmsman;

namespace {
std::string error_of(const std::vector<std::string>& args, const CliSpec& spec) {
  try {
    CliArgs a(args, spec);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("cli: options, values and positionals", "[cli]") {
  CliSpec spec;
  spec.valued = {"--output", "--run-id"};
  spec.flags = {"--help", "--events"};
  spec.aliases = {{"-o", "--output"}, {"-h", "--help"}};
  SECTION("both value forms, aliases, positionals in order") {
    const CliArgs a({"LOG", "-o", "out.csv", "--run-id=r1", "--events", "-100", "--"}, spec);
    CHECK(a.get("--output", "") == "out.csv");
    CHECK(a.get("--run-id", "") == "r1");
    CHECK(a.flag("--events"));
    CHECK_FALSE(a.flag("--help"));
    CHECK(a.positional() == std::vector<std::string>{"LOG", "-100", "--"});
    CHECK(a.given() == std::vector<std::string>{"--output", "--run-id", "--events"});
  }
  SECTION("the last value counts unless `once`") {
    const CliArgs twice({"--run-id", "a", "--run-id", "b"}, spec);
    CHECK(twice.get("--run-id", "") == "b");
    CHECK(twice.all("--run-id") == std::vector<std::string>{"a", "b"});
    CHECK(twice.all("--output").empty());
    spec.once = true;
    CHECK(error_of({"--run-id", "a", "--run-id", "b"}, spec) == "--run-id: given more than once");
  }
  SECTION("one clear error per mistake") {
    CHECK(error_of({"--bogus"}, spec) == "--bogus: unknown option (see --help)");
    CHECK(error_of({"--output"}, spec) == "--output: missing value");
    CHECK(error_of({"--events=1"}, spec) == "--events: takes no value, got '1'");
    CHECK(error_of({"-x"}, spec).empty());  // a positional, e.g. a negative number
    spec.dash_words_are_options = true;
    CHECK(error_of({"-x"}, spec) == "-x: unknown option (see --help)");
    CHECK(error_of({"-"}, spec).empty());  // "-" stays a positional
    CHECK(error_of({"-o", "f"}, spec).empty());
  }
}

TEST_CASE("cli: numbers", "[cli]") {
  const CliArgs a({"--n", "2.5", "--i", "7", "--bad", "2x"}, CliSpec{{"--n", "--i", "--bad"}, {}, {}, false, false});
  CHECK(a.number("--n", 0.0) == 2.5);
  CHECK(a.number("--missing", 1.5) == 1.5);
  CHECK(a.integer("--i", 0) == 7);
  CHECK_THROWS_AS(a.number("--bad", 0.0), UsageError);
  CHECK_THROWS_AS(a.number_in("--n", 0.0, 3.0, 4.0), UsageError);
}
