// petrel-refbox: the referee on the bus. Plays a referee script, relays a real
// MSL referee box (TCP, NUL-terminated JSON) or sends one command; stays up so
// robots that join late get the current command (the topic is transient local).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "petrel/comms/participant.h"
#include "petrel/refbox/protocol.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"
#include "referee_script.h"

namespace petrel::services {
namespace {

using nlohmann::json;

class RefereePublisher {
 public:
  explicit RefereePublisher(comms::Participant* p)
      : writer_(p->CreateWriter<wisdom::RefereeCommand>()) {}
  void Send(wisdom::RefereeCommand c) {
    c.sequence = ++sequence_;
    c.stamp = wisdom::SteadyClock::Instance().Now();
    writer_->Write(c);
    std::cout << json{{"event", "sent"}, {"command", c}}.dump() << std::endl;
  }
  bool WaitForReaders(int count, std::chrono::milliseconds timeout) {
    return writer_->WaitForReaders(count, timeout);
  }

 private:
  std::unique_ptr<comms::Writer<wisdom::RefereeCommand>> writer_;
  std::uint64_t sequence_ = 0;
};

int PlayScript(const std::vector<ScriptedCommand>& script, RefereePublisher* out,
               ShutdownSignal* shutdown) {
  const auto start = std::chrono::steady_clock::now();
  for (const ScriptedCommand& c : script) {
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(c.at_s));
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(
        due - std::chrono::steady_clock::now());
    if (wait.count() > 0 && shutdown->WaitFor(wait)) return 0;
    out->Send(c.command);
  }
  std::cout << json{{"event", "script-done"}, {"commands", script.size()}}.dump() << std::endl;
  return 0;
}

int Bridge(const std::string& address, const refbox::TeamAddresses& teams, RefereePublisher* out,
           ShutdownSignal* shutdown) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument("--bridge " + address + ": expected host:port");
  }
  sockaddr_in server{};
  server.sin_family = AF_INET;
  server.sin_port = htons(static_cast<std::uint16_t>(std::stoi(address.substr(colon + 1))));
  if (inet_pton(AF_INET, address.substr(0, colon).c_str(), &server.sin_addr) != 1) {
    throw std::invalid_argument("--bridge " + address + ": not an IPv4 address");
  }
  while (!shutdown->Requested()) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (connect(fd, reinterpret_cast<sockaddr*>(&server), sizeof server) != 0) {
      close(fd);
      std::cerr << "petrel-refbox: cannot reach the referee box at " << address
                << "; retrying in 1 s\n";
      if (shutdown->WaitFor(std::chrono::seconds(1))) return 0;
      continue;
    }
    std::cout << json{{"event", "connected"}, {"box", address}}.dump() << std::endl;
    refbox::NulFramer framer;
    for (;;) {
      if (shutdown->Requested()) {
        close(fd);
        return 0;
      }
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char buffer[4096];
      const ssize_t n = read(fd, buffer, sizeof buffer);
      if (n <= 0) break;  // the box went away: reconnect
      for (const std::string& frame :
           framer.Feed(std::string(buffer, static_cast<std::size_t>(n)))) {
        try {
          out->Send(refbox::ParseRefBoxFrame(frame, teams));
        } catch (const std::invalid_argument& e) {
          std::cerr << "petrel-refbox: ignoring a frame: " << e.what() << "\n";
        }
      }
    }
    close(fd);
    std::cerr << "petrel-refbox: the referee box closed the connection; reconnecting\n";
  }
  return 0;
}

}  // namespace
}  // namespace petrel::services

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  CLI::App app{"petrel-refbox: the referee's commands on the team bus"};
  services::BusOptions bus;
  bus.team = "refbox";
  services::AddBusOptions(&app, &bus);
  std::string script_file, bridge, one_command, target;
  std::vector<std::string> team_addresses;
  bool exit_after = false;
  int wait_for = 0;
  double wait_s = 30.0;
  auto* script_opt =
      app.add_option("--script", script_file, "play this referee script")->check(CLI::ExistingFile);
  auto* bridge_opt = app.add_option("--bridge", bridge, "relay the MSL referee box at host:port");
  auto* command_opt = app.add_option("--command", one_command, "send one command, e.g. START");
  app.add_option("--target", target, "target team of --command (default both)");
  app.add_option("--team-address", team_addresses,
                 "name=address: the RefBox's targetTeam address of a team (repeatable)");
  app.add_flag("--exit-when-done", exit_after, "exit after the script or command");
  app.add_option("--wait-for", wait_for,
                 "start the script or command once this many robots (referee readers) are "
                 "matched")
      ->check(CLI::Range(0, 1000));
  app.add_option("--wait-s", wait_s, "give up waiting for them after this many seconds")
      ->check(CLI::PositiveNumber);
  script_opt->excludes(bridge_opt)->excludes(command_opt);
  bridge_opt->excludes(command_opt);
  CLI11_PARSE(app, argc, argv);
  if (script_file.empty() && bridge.empty() && one_command.empty()) {
    std::cerr << "petrel-refbox: error: give --script, --bridge or --command\n";
    return 2;
  }
  try {
    std::vector<services::ScriptedCommand> script;
    if (!script_file.empty()) script = services::LoadRefereeScript(script_file);
    if (!one_command.empty()) {
      script = services::ParseRefereeScript("0 " + one_command + " " + target, "--command");
    }
    refbox::TeamAddresses teams;
    for (const auto& entry : team_addresses) teams.Add(entry);
    auto participant =
        comms::Participant::Create(services::ToParticipantConfig(bus, "petrel-refbox"));
    services::RefereePublisher out(participant.get());
    if (wait_for > 0 &&
        !out.WaitForReaders(wait_for, std::chrono::milliseconds(static_cast<int>(wait_s * 1e3)))) {
      std::cerr << "petrel-refbox: error: fewer than " << wait_for
                << " robots listen to the referee after " << wait_s << " s (domain " << bus.domain
                << ")\n";
      return 3;
    }
    if (!bridge.empty()) return services::Bridge(bridge, teams, &out, &shutdown);
    services::PlayScript(script, &out, &shutdown);
    if (!exit_after) {
      while (!shutdown.WaitFor(std::chrono::seconds(1))) {
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "petrel-refbox: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
