// Running tools/helmsman-run from a tool (helmsman_evaluate, helmsman_sweep):
// where the checkout and build are, and one run of the launcher.
#pragma once

#include <filesystem>
#include <string>

namespace helmsman {

// The folder of the running executable (<root>/<build>/bin); the current
// folder when /proc/self/exe cannot be read.
std::filesystem::path self_dir();
// The checkout the executable belongs to: the first parent holding
// tools/helmsman-run (else the current folder).
std::filesystem::path find_root();
// s in single quotes for /bin/sh.
std::string shell_quote(const std::string& s);
// Runs `command` (the launcher with --quiet) through /bin/sh; returns its exit
// code (1 when it could not start or was killed) and the run folder it
// printed as its last line.
int launch(const std::string& command, std::string& run_dir);

}  // namespace helmsman
