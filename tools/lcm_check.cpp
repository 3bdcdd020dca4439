// helmsman_lcm_check: publish a message and receive it back on an LCM URL.
// Exit 0 when the bus works (used by tools/bootstrap on loopback multicast).
#include "common/cli.h"
#include "common/lcm_guard.h"

#include <lcm/lcm-cpp.hpp>

#include <iostream>
#include <stdexcept>

namespace {
struct Echo {
  int received = 0;
};
// A free function (subscribeFunction): LCM 1.3's member-pointer trampoline
// misbehaves under GCC's -fsanitize=vptr.
void on_echo(const lcm::ReceiveBuffer*, const std::string&, Echo* echo) { ++echo->received; }
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--lcm-url"}, {"--help"});
    if (args.flag("--help")) {
      std::cout << "usage: helmsman_lcm_check [--lcm-url URL]: exit 0 when a message published on URL comes back\n";
      return 0;
    }
    lcm::LCM lcm(lcm_url_from(args));
    if (!lcm.good()) {
      std::cerr << "helmsman_lcm_check: cannot open LCM at '" << lcm_url_from(args) << "'\n";
      return 1;
    }
    Echo echo;
    if (!lcm_subscribed(lcm.subscribeFunction("HELMSMAN_LCM_CHECK", &on_echo, &echo)))
      throw std::runtime_error(lcm_subscribe_error("HELMSMAN_LCM_CHECK"));
    const char payload[8] = {'h', 'e', 'l', 'm', 's', 'm', 'a', 'n'};
    for (int attempt = 0; attempt < 10 && echo.received == 0; ++attempt) {
      lcm.publish("HELMSMAN_LCM_CHECK", payload, sizeof payload);
      lcm.handleTimeout(100);
    }
    if (echo.received == 0) {
      std::cerr << "helmsman_lcm_check: nothing came back on '" << lcm_url_from(args) << "'\n";
      return 1;
    }
    std::cout << "LCM ok: " << lcm_url_from(args) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_lcm_check: " << e.what() << "\n";
    return 2;
  }
}
