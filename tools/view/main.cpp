// helmsman_view: the live chart and instructor console in the browser.
// Wires the bus (LCM), the state the page shows (view_state.h), the page's
// controls (page_commands.h) and the HTTP / WebSocket server (view_server.h)
// into one single-threaded event loop.
#include "common/channels.h"
#include "common/cli.h"
#include "common/lcm_guard.h"
#include "tools/lib/control_messages.h"
#include "tools/view/json_writer.h"
#include "tools/view/page_commands.h"
#include "tools/view/view_server.h"
#include "tools/view/view_state.h"

#include <lcm/lcm-cpp.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <stdexcept>

#ifndef HELMSMAN_VIEW_WEB_DIR
#define HELMSMAN_VIEW_WEB_DIR "tools/view/web"
#endif

namespace {
const char* kHelp = R"HELP(helmsman_view: live chart and instructor console of a Helmsman run, in the browser.

usage: helmsman_view (--run RUN_DIR | --lcm-url URL [--run-id ID]) [--bind ADDR] [--port P]
                     [--allow-control] [--rate-hz R] [--web-dir DIR] [--url-file FILE]

  --run RUN_DIR     a run folder made by tools/helmsman-run (reads RUN_DIR/run.env)
  --lcm-url URL     LCM URL of the run (default $LCM_DEFAULT_URL)
  --run-id ID       run to show (default: the first one seen on the bus)
  --bind ADDR       address to listen on (default 127.0.0.1: this machine only)
  --port P          TCP port (default 8080; 0 = any free one)
  --allow-control   accept controls from the page (pause, resume, step, speed, seek,
                    manual helm, handover, goals); without it the page only watches
  --rate-hz R       state updates to the page per wall second (default 10)
  --web-dir DIR     the page's files (default: tools/view/web of the source tree)
  --url-file FILE   write the page's URL to FILE once listening (launchers wait for it)
  --exit-with-parent  exit when the starting process dies

reads: SCENARIO, WORLD_STATE, ROUTE_<ship>, PLANNER_DEBUG_<ship>, EVENTS, HEARTBEAT
writes (--allow-control only, on the page's request): SIM_CONTROL, CONTROL_HANDOVER, TASK_<ship>
serves: / (the page), /state.json (what the page was last sent), /scenario.json, /ws
example: helmsman_view --run runs/default-20261213-120000 --allow-control
)HELP";

// Every channel the view reads, as one LCM regular expression.
namespace ch = helmsman::channels;
const std::string kChannels = std::string(ch::kScenario) + "|" + ch::kWorldState + "|" + ch::kRoutePrefix + ".*|" +
                              ch::kPlannerDebugPrefix + ".*|" + ch::kEvents + "|" + ch::kHeartbeat;
// Messages LCM queues between two reads; a planner debug burst of every ship
// must not push out a world state.
constexpr int kQueueCapacity = 1000;

struct Context {
  helmsman::view::ViewState* state;
};

void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string& channel, Context* ctx) {
  ctx->state->on_message(channel, rbuf->data, static_cast<int>(rbuf->data_size));
}

std::string ack_json(bool ok, const std::string& text) {
  helmsman::view::JsonWriter w;
  w.begin_object().key("type").value("ack").key("ok").value(ok).key("text").value(text).end_object();
  return w.str();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  namespace asio = boost::asio;
  try {
    CliArgs args(argc, argv,
                 {"--run", "--lcm-url", "--run-id", "--bind", "--port", "--rate-hz", "--web-dir", "--url-file"},
                 {"--help", "--allow-control", "--exit-with-parent"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    std::string url = lcm_url_from(args), run_id = args.get("--run-id", "");
    if (args.has("--run")) read_run_env(args.get("--run", ""), url, run_id);
    view::ViewConfig config;
    config.run_id = run_id;
    config.controls_allowed = args.flag("--allow-control");
    view::ServerOptions server_options;
    server_options.bind_address = args.get("--bind", server_options.bind_address);
    server_options.port = static_cast<int>(args.number_in("--port", server_options.port, 0, 65535));
    server_options.web_dir = args.get("--web-dir", HELMSMAN_VIEW_WEB_DIR);
    const double rate_hz = args.number_in("--rate-hz", 10.0, 0.1, 100.0);
    install_stop_handlers(args.flag("--exit-with-parent"));

    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("--lcm-url: cannot open LCM at '" + url + "'");
    view::ViewState state(config);
    Context ctx{&state};
    lcm::Subscription* sub = lcm.subscribeFunction(kChannels, &on_raw, &ctx);
    if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(kChannels));
    sub->setQueueCapacity(kQueueCapacity);

    asio::io_context io;
    auto on_command = [&](const std::string& text) {
      if (!config.controls_allowed)
        return ack_json(false, "controls are off: start helmsman_view with --allow-control");
      if (state.run_id().empty()) return ack_json(false, "no run seen on the bus yet");
      const view::PageCommandResult r = view::page_command(text, state.run_id());
      if (!r.ok) return ack_json(false, r.error);
      for (const view::OutgoingMessage& m : r.messages)
        lcm.publish(m.channel, m.bytes.data(), static_cast<unsigned>(m.bytes.size()));
      std::cout << "helmsman_view: " << r.summary << std::endl;
      return ack_json(true, r.summary);
    };
    view::ViewServer server(io, server_options, on_command);
    const std::string page_url = "http://" + server_options.bind_address + ":" + std::to_string(server.port()) + "/";
    std::cout << "helmsman_view: " << page_url << " (run " << (run_id.empty() ? "first seen" : run_id) << ", "
              << (config.controls_allowed ? "controls allowed" : "watch only") << ")" << std::endl;
    if (args.has("--url-file")) {
      const std::string path = args.get("--url-file", "");
      std::ofstream(path + ".tmp") << page_url << "\n";
      if (std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
        throw std::runtime_error("--url-file: cannot write " + path);
    }

    // The bus: read whenever LCM's socket is readable.
    asio::posix::stream_descriptor lcm_fd(io, lcm.getFileno());
    std::function<void()> wait_bus = [&] {
      lcm_fd.async_wait(asio::posix::stream_descriptor::wait_read, [&](const boost::system::error_code& ec) {
        if (ec) return;
        lcm.handleTimeout(0);
        wait_bus();
      });
    };
    wait_bus();

    // The page: the newest state at most rate_hz times per second, only when it changed.
    asio::steady_timer timer(io);
    const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate_hz));
    uint64_t sent_version = 0, sent_scenario = 0;
    std::function<void()> tick = [&] {
      timer.expires_after(period);
      timer.async_wait([&](const boost::system::error_code& ec) {
        if (ec) return;
        if (stop_requested()) {
          io.stop();
          return;
        }
        if (state.scenario_version() != sent_scenario) {
          sent_scenario = state.scenario_version();
          server.set_scenario(state.scenario_json());
        }
        if (state.version() != sent_version) {
          sent_version = state.version();
          server.set_state(state.state_json());
        }
        tick();
      });
    };
    tick();
    io.run();
    lcm_fd.release();  // LCM owns its socket
    lcm.unsubscribe(sub);
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_view: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_view: " << e.what() << "\n";
    return 1;
  }
}
