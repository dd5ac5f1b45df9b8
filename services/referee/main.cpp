// petrel-referee: the automatic referee of a simulated match. Watches the
// simulator's ground truth over DDS, referees by the MSL rules of 2010 as far
// as a simulator can decide them (referee::AutoReferee), has simworld put the
// ball on each set piece's spot (BallPlacement), and speaks the MSL RefBox
// protocol as a TCP server, so the teams' bridges (petrel-refbox --bridge)
// connect to it exactly as they would to the box at a tournament.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "petrel/comms/participant.h"
#include "petrel/refbox/protocol.h"
#include "petrel/referee/auto_referee.h"
#include "petrel/referee/refbox_server.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/shutdown_signal.h"
#include "referee_script.h"

namespace petrel {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Options {
  services::BusOptions bus;
  std::string bind = "0.0.0.0";
  int port = refbox::kDefaultPort;
  std::vector<std::string> teams{"cyan", "magenta"};
  std::vector<std::string> team_addresses;
  std::string first_kickoff;
  int wait_clients = 1;
  double wait_s = 60.0;
  double world_timeout_s = 10.0;
  double linger_s = 1.0;
  referee::RefereeConfig rules;
  std::string script_file;  // a box operator's script instead of the automatic referee
};

class Match {
 public:
  Match(const Options& o, referee::AutoReferee* ref, referee::RefBoxServer* server,
        comms::Participant* p, const refbox::TeamAddresses* addresses,
        std::vector<services::ScriptedCommand> script)
      : o_(o),
        script_(std::move(script)),
        ref_(ref),
        server_(server),
        addresses_(addresses),
        truth_(p->CreateReader<comms::GroundTruth>()),
        placement_(p->CreateWriter<comms::BallPlacement>()) {}

  /// Referees until END_GAME (0), a signal (0), or a world that is gone (1)
  /// or never came (3).
  int Run(services::ShutdownSignal* shutdown) {
    const auto wait_until = Clock::now() + Seconds(o_.wait_s);
    auto last_truth = Clock::now();
    std::vector<comms::GroundTruth> truths;
    std::vector<std::string> messages;
    std::optional<comms::GroundTruth> latest;
    std::optional<Clock::time_point> over_at;
    bool begun = false;
    while (!shutdown->Requested()) {
      messages.clear();
      server_->Poll(5, &messages);
      for (const std::string& m : messages) Print({{"event", "client"}, {"message", m}});
      truths.clear();
      truth_->Take(&truths);
      const auto now = Clock::now();
      if (!truths.empty()) {
        last_truth = now;
        latest = truths.back();
      }
      if (!begun) {
        const bool world = latest && placement_->matched_readers() >= 1;
        const bool clients = server_->clients() >= o_.wait_clients;
        if (world && clients) {
          begun = true;
          script_start_ = SimSeconds(*latest);
          if (script_.empty()) Perform(ref_->Begin(script_start_), *latest);
        } else if (now > wait_until) {
          spdlog::error("after {} s {}{}{}", o_.wait_s,
                        world ? ""
                              : "no simulator (no ground truth, or nobody reads "
                                "BallPlacement) on domain " +
                                    std::to_string(o_.bus.domain),
                        !world && !clients ? " and " : "",
                        clients
                            ? ""
                            : std::to_string(server_->clients()) + " of " +
                                  std::to_string(o_.wait_clients) + " bridges connected to port " +
                                  std::to_string(server_->port()));
          return 3;
        }
      }
      for (const comms::GroundTruth& t : truths) {
        if (!script_.empty()) {
          if (begun) PlayScript(t);
        } else {
          const auto calls = ref_->Observe(t);
          if (begun) Perform(calls, t);
        }
      }
      if (begun && Over()) {
        if (!over_at) over_at = now;
        if (now - *over_at > Seconds(o_.linger_s)) break;  // the last frames are out
      }
      if (begun && !Over() && now - last_truth > Seconds(o_.world_timeout_s)) {
        spdlog::error("no ground truth for {} s: the simulator is gone; the match ends unfinished",
                      o_.world_timeout_s);
        Summary(false);
        return 1;
      }
    }
    Summary(Over());
    return 0;
  }

 private:
  bool Over() const { return script_.empty() ? ref_->over() : next_line_ >= script_.size(); }

  // The script's commands due by @p t (sim seconds from the kick-off's start).
  void PlayScript(const comms::GroundTruth& t) {
    while (next_line_ < script_.size() &&
           script_[next_line_].at_s <= SimSeconds(t) - script_start_ + 1e-9) {
      const services::ScriptedCommand& line = script_[next_line_++];
      referee::RefereeCall call;
      call.t_s = SimSeconds(t);
      call.command = line.command.command;
      call.target_team = line.command.target_team;
      call.robot = line.command.robot;
      call.place_ball = line.ball_at;
      call.reason = o_.script_file + ":" + std::to_string(line.line);
      Perform({call}, t);
    }
  }

  static Clock::duration Seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  static double SimSeconds(const comms::GroundTruth& t) {
    return std::chrono::duration<double>(t.sim_time).count();
  }
  static void Print(const json& j) { std::cout << j.dump() << std::endl; }

  json Score() const {
    json j = json::object();
    for (std::size_t i = 0; i < o_.rules.teams.size(); ++i) {
      j[o_.rules.teams[i]] = ref_->record().goals[i];
    }
    return j;
  }

  void Perform(const std::vector<referee::RefereeCall>& calls, const comms::GroundTruth& t) {
    for (const referee::RefereeCall& c : calls) {
      json ball = nullptr;
      if (c.place_ball) {
        comms::BallPlacement p;
        p.sequence_number = ++placements_;
        p.stamp = t.sim_time;
        p.position = *c.place_ball;
        placement_->Write(p);
        ball = json::array({c.place_ball->x, c.place_ball->y});
      }
      wisdom::RefereeCommand command;
      command.command = c.command;
      command.target_team = c.target_team;
      command.robot = c.robot;
      const std::string address = c.target_team.empty() ? "" : addresses_->AddressOf(c.target_team);
      const int reached = server_->Broadcast(refbox::FormatRefBoxFrame(command, address));
      Print({{"event", "call"},
             {"t_s", c.t_s},
             {"command", wisdom::RefereeCommandName(c.command)},
             {"target", c.target_team},
             {"ball_at", ball},
             {"reason", c.reason},
             {"clients", reached}});
      if (c.command == wisdom::RefereeCommandKind::kGoal) {
        Print({{"event", "goal"}, {"team", c.target_team}, {"t_s", c.t_s}, {"score", Score()}});
      }
    }
  }

  void Summary(bool finished) {
    const referee::MatchRecord& r = ref_->record();
    json goals = json::array();
    for (const referee::GoalRecord& g : r.goal_log) {
      goals.push_back(
          {{"t_s", g.t_s},
           {"team", o_.rules.teams[static_cast<std::size_t>(g.team)]},
           {"given", g.given},
           {"last_touch",
            g.last_touch_team < 0
                ? json(nullptr)
                : json({{"team", o_.rules.teams[static_cast<std::size_t>(g.last_touch_team)]},
                        {"robot", g.last_touch_robot}})}});
    }
    json set_pieces = json::array();
    for (const auto& [key, n] : r.set_pieces) {
      set_pieces.push_back({{"command", key.first}, {"team", key.second}, {"count", n}});
    }
    json clients = json::array();
    for (const referee::RefBoxClientStats& s : server_->client_stats()) {
      clients.push_back({{"peer", s.peer},
                         {"team", s.team},
                         {"worldstates", s.worldstates},
                         {"bad_frames", s.bad_frames}});
    }
    Print({{"event", "summary"},
           {"finished", finished},
           {"refereed", script_.empty() ? "automatic" : "script " + o_.script_file},
           {"score", Score()},
           {"goals", goals},
           {"set_pieces", set_pieces},
           {"played_in_time", r.played_in_time},
           {"timer_expired", r.timer_expired},
           {"outs", r.outs},
           {"stuck", r.stuck},
           {"ball_replaced", r.ball_replaced},
           {"placements", placements_},
           {"clients", clients}});
  }

  const Options& o_;
  std::vector<services::ScriptedCommand> script_;  // empty: the automatic referee
  std::size_t next_line_ = 0;
  double script_start_ = 0.0;
  referee::AutoReferee* ref_;
  referee::RefBoxServer* server_;
  const refbox::TeamAddresses* addresses_;
  std::unique_ptr<comms::Reader<comms::GroundTruth>> truth_;
  std::unique_ptr<comms::Writer<comms::BallPlacement>> placement_;
  std::uint64_t placements_ = 0;
};

}  // namespace
}  // namespace petrel

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;  // first: before any DDS thread
  services::InitLogging("petrel-referee");
  CLI::App app{
      "petrel-referee: the automatic referee of a simulated match, an MSL RefBox (TCP) that the "
      "teams' bridges connect to"};
  services::AddLogOptions(&app);
  Options o;
  o.bus.team = "referee";
  services::AddBusOptions(&app, &o.bus, "referee");
  referee::RefereeConfig& r = o.rules;
  app.add_option("--listen", o.port, "TCP port of the box (0: any free port, printed)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--bind", o.bind, "IPv4 address to listen on (0.0.0.0: every interface)");
  app.add_option("--teams", o.teams,
                 "the two teams in the world's order (the first attacks +x): A,B")
      ->delimiter(',')
      ->expected(2);
  app.add_option("--team-address", o.team_addresses,
                 "name=address: the targetTeam the box writes for a team (repeatable; default "
                 "the team's name)");
  app.add_option("--first-kickoff", o.first_kickoff, "the team that kicks off (default the first)");
  app.add_option("--half-s", r.half_s, "length of a half [sim s]")->check(CLI::PositiveNumber);
  app.add_option("--halves", r.halves, "1 or 2")->check(CLI::Range(1, 2));
  app.add_option("--half-time-s", r.half_time_s, "the break between halves [sim s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--stop-s", r.stop_s, "from STOP to the set piece's command [sim s]")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--setup-s", r.setup_s, "from the set piece's command to START [sim s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--set-piece-s", r.set_piece_s,
                 "after START the ball is in play when played or after this [sim s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--stuck-s", r.stuck_s,
                 "a ball within --stuck-radius this long is stuck: dropped ball [sim s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--stuck-radius", r.stuck_radius, "[m]")->check(CLI::PositiveNumber);
  app.add_option("--robot-radius", r.robot_radius, "robots' body radius, for touches [m]")
      ->check(CLI::PositiveNumber);
  bool no_pass_rule = false;
  app.add_flag("--no-pass-rule", no_pass_rule,
               "give a goal after a dropped ball without a pass of the scoring team");
  app.add_option("--wait-clients", o.wait_clients,
                 "kick off once this many bridges are connected (and the world is up)")
      ->check(CLI::Range(0, 16));
  app.add_option("--wait-s", o.wait_s, "give up waiting for them after this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--world-timeout-s", o.world_timeout_s,
                 "end (exit 1) when no ground truth came for this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--script", o.script_file,
                 "play this referee script over the protocol instead of refereeing (as a box "
                 "operator would; sim seconds from the start; no score is kept)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<services::ScriptedCommand> script;
    if (!o.script_file.empty()) {
      script = services::LoadRefereeScript(o.script_file);
      if (script.empty()) throw std::invalid_argument(o.script_file + ": the script is empty");
    }
    r.teams = o.teams;
    r.pass_before_goal_after_dropped_ball = !no_pass_rule;
    if (!o.first_kickoff.empty()) {
      if (o.first_kickoff == r.teams.at(0)) {
        r.first_kickoff = 0;
      } else if (o.first_kickoff == r.teams.at(1)) {
        r.first_kickoff = 1;
      } else {
        throw std::invalid_argument("--first-kickoff " + o.first_kickoff + ": expected " +
                                    r.teams[0] + " or " + r.teams[1]);
      }
    }
    refbox::TeamAddresses addresses;
    for (const std::string& e : o.team_addresses) addresses.Add(e);
    referee::AutoReferee ref(r);
    auto participant =
        comms::Participant::Create(services::ToParticipantConfig(o.bus, "petrel-referee"));
    referee::RefBoxServer server(o.bind, o.port);
    Match match(o, &ref, &server, participant.get(), &addresses, std::move(script));
    std::cout << json{{"event", "listening"}, {"bind", o.bind}, {"port", server.port()}}.dump()
              << std::endl;
    return match.Run(&shutdown);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
