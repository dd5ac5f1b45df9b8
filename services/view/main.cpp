// petrel-view: a live view of a match in the browser. Serves a page that draws
// the field, every robot (pose, role, behaviour, its belief of the ball), the
// true ball, the referee's state and score, and a selected robot's running
// nets with their marking, from the bus (--domain) or a recording (--mcap).
//   petrel-view --port P [--host 127.0.0.1] (--domain N [--transport ...] | --mcap FILE)
//               [--nets DIR] [--web DIR] [--rate HZ]
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "feed.h"
#include "live_feed.h"
#include "net_drawings.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/field_markings.h"
#include "recording_feed.h"
#include "view_server.h"

namespace petrel::view {
namespace {

// The field the page draws: the world model's geometry and its markings
// (wisdom::MarkingsOf), the one source of both.
nlohmann::json FieldJson(const wisdom::FieldGeometry& f) {
  const wisdom::FieldMarkings m = wisdom::MarkingsOf(f);
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : m.segments) segments.push_back({s.a.x, s.a.y, s.b.x, s.b.y});
  nlohmann::json arcs = nlohmann::json::array();
  for (const auto& a : m.arcs) {
    arcs.push_back({a.centre.x, a.centre.y, a.radius, a.start_angle, a.end_angle});
  }
  nlohmann::json spots = nlohmann::json::array();
  for (const auto& p : m.spots) spots.push_back({p.x, p.y});
  return {{"length", f.length},
          {"width", f.width},
          {"run_off", f.run_off},
          {"goal_width", f.goal_width},
          {"goal_depth", f.goal_depth},
          {"ball_radius", f.ball_radius},
          {"line_width", m.line_width},
          {"segments", segments},
          {"arcs", arcs},
          {"spots", spots}};
}

// The page's folder: --web, else the source folder compiled in, else
// <prefix>/share/petrel/view beside the installed binary.
std::string ResolveWebDir(const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!option.empty()) {
    if (!fs::is_regular_file(fs::path(option) / "index.html", ec)) {
      throw std::invalid_argument("--web: '" + option + "' holds no index.html");
    }
    return option;
  }
  if (fs::is_regular_file(fs::path(PETREL_VIEW_WEB_DIR) / "index.html", ec)) {
    return PETREL_VIEW_WEB_DIR;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = exe.parent_path().parent_path() / "share" / "petrel" / "view";
  if (!ec && fs::is_regular_file(installed / "index.html", ec)) return installed.string();
  throw std::invalid_argument(std::string("no web folder: neither ") + PETREL_VIEW_WEB_DIR +
                              " nor " + installed.string() + " holds index.html (give --web)");
}

}  // namespace
}  // namespace petrel::view

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  services::InitLogging("petrel-view");
  CLI::App app{"petrel-view: a live view of a match in the browser"};
  services::AddLogOptions(&app);
  services::BusOptions bus;
  services::AddBusOptions(&app, &bus, "tools");
  view::ViewServerOptions server_options;
  app.add_option("--port", server_options.port, "HTTP port to serve on (0: any free port)")
      ->required()
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", server_options.host, "address to serve on");
  std::string mcap;
  auto* mcap_option =
      app.add_option("--mcap", mcap, "play this recording instead of joining the bus")
          ->check(CLI::ExistingFile);
  mcap_option->excludes(app.get_option("--domain"));
  std::string nets_dir = PETREL_TEAM_NETS_DIR;
  app.add_option("--nets", nets_dir, "folder of the nets to draw (PNML)");
  std::string web_option;
  app.add_option("--web", web_option, "folder of the page's files");
  view::LiveFeedOptions live;
  app.add_option("--rate", live.rate_hz,
                 "most world-info and ground-truth samples a second per robot to send");
  CLI11_PARSE(app, argc, argv);

  try {
    server_options.web_dir = view::ResolveWebDir(web_option);
    view::NetDrawings nets(nets_dir);
    std::unique_ptr<view::Feed> feed;
    nlohmann::json listening = {{"event", "listening"}};
    if (!mcap.empty()) {
      auto recording =
          std::make_unique<view::RecordingFeed>(mcap, &services::SampleJsonFromCdr, live.rate_hz);
      listening["samples"] = recording->size();
      feed = std::move(recording);
    } else {
      live.bus = bus;
      feed = std::make_unique<view::LiveFeed>(live);
    }
    view::ViewServer server(server_options, feed.get(), &nets,
                            view::FieldJson(wisdom::FieldGeometry{}));
    listening["url"] = "http://" + server_options.host + ":" + std::to_string(server.port()) + "/";
    listening["port"] = server.port();
    listening["mode"] = mcap.empty() ? "live" : "recording";
    listening["nets"] = nets.Names().size();
    std::cout << listening.dump() << std::endl;
    std::atomic<bool> stop_drawing{false};
    std::thread drawer([&] { nets.DrawAll(stop_drawing); });
    while (!shutdown.WaitFor(std::chrono::milliseconds(500))) {
    }
    stop_drawing = true;
    drawer.join();
    server.Stop();
    feed->Stop();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
