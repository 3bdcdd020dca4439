#include "tools/lib/launcher.h"

#include <array>
#include <cstdio>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace helmsman {

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path find_root() {
  for (fs::path p = self_dir(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / "tools" / "helmsman-run")) return p;
    if (p == p.root_path()) break;
  }
  return fs::current_path();
}

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

int launch(const std::string& command, std::string& run_dir) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return 1;
  std::array<char, 4096> buf{};
  std::string out;
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) out += buf.data();
  const int status = ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  const size_t nl = out.rfind('\n');
  run_dir = nl == std::string::npos ? out : out.substr(nl + 1);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace helmsman
