// view_write_recording FILE: a 10 s recording for tests/view's recording test,
// with JSON channels named by the DDS topics (the JSON of message_json.h):
// two robots (cyan 1 and magenta 1) driving circles, the true ball rolling,
// the referee's STOP, KICKOFF cyan, START and a GOAL for cyan at 5 s, and
// cyan 1's NetState, its marking moving from place to place every second.
#include <cmath>
#include <cstdio>
#include <string>

#include "petrel/comms/topics.h"
#include "petrel/mcap/writer.h"
#include "petrel/services/message_json.h"

namespace {

using petrel::comms::GetTopicInfo;
using petrel::comms::TopicId;
namespace wisdom = petrel::wisdom;

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kStart = 1'000 * kSecond;  // log times start here
constexpr std::int64_t kDuration = 10 * kSecond;

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  auto writer = petrel::mcap::Writer::Open(argv[1], {});
  auto channel = [&](TopicId id) { return writer->AddChannel(0, GetTopicInfo(id).name, "json"); };
  const auto world_info = channel(TopicId::kWorldInfo);
  const auto truth = channel(TopicId::kGroundTruth);
  const auto referee = channel(TopicId::kRefereeCommand);
  const auto net_state = channel(TopicId::kNetState);
  std::uint32_t sequence = 0;
  auto write = [&](std::uint16_t c, std::int64_t t, const nlohmann::json& j) {
    const std::string text = j.dump();
    writer->Write(c, ++sequence, static_cast<std::uint64_t>(t), static_cast<std::uint64_t>(t),
                  reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  };

  const std::pair<double, wisdom::RefereeCommandKind> commands[] = {
      {0.0, wisdom::RefereeCommandKind::kStop},
      {0.5, wisdom::RefereeCommandKind::kKickoff},
      {1.0, wisdom::RefereeCommandKind::kStart},
      {5.0, wisdom::RefereeCommandKind::kGoal}};
  for (const auto& [at, kind] : commands) {
    wisdom::RefereeCommand c;
    c.command = kind;
    c.target_team = kind == wisdom::RefereeCommandKind::kStop ? "" : "cyan";
    c.sequence = static_cast<std::uint64_t>(&at - &commands[0].first) + 1;
    write(referee, kStart + static_cast<std::int64_t>(at * kSecond), c);
  }
  for (std::int64_t t = 0; t <= kDuration; t += kSecond / 50) {
    const double s = static_cast<double>(t) / kSecond;
    petrel::comms::GroundTruth g;
    g.step = static_cast<std::uint64_t>(t / (kSecond / 50));
    g.sim_time = wisdom::Time(t);
    g.ball.position = {-4.0 + 0.8 * s, 0.5 * std::sin(s), 0.11};
    for (const auto& [team, sign] :
         {std::pair<std::string, double>{"cyan", 1.0}, {"magenta", -1.0}}) {
      // Each robot in its own team's field frame; magenta's is turned by pi.
      const wisdom::Pose2D world{sign * (-3.0 + 2.0 * std::cos(s)), 2.0 * std::sin(s), s};
      petrel::comms::BodyTruth body;
      body.team = team;
      body.robot = 1;
      body.pose = world;
      g.robots.push_back(body);
      wisdom::WorldInfo w;
      w.team = team;
      w.robot = 1;
      w.sequence = g.step;
      w.stamp = wisdom::Time(t);
      w.pose = sign > 0 ? world : wisdom::Pose2D{-world.x, -world.y, world.theta + M_PI};
      w.role = "RoleAttacker";
      w.behavior = "BehaviorBaseAttack";
      w.ball.visible = true;
      w.ball.position = sign > 0 ? wisdom::Vec2{g.ball.position[0], g.ball.position[1]}
                                 : wisdom::Vec2{-g.ball.position[0], -g.ball.position[1]};
      write(world_info, kStart + t, w);
    }
    write(truth, kStart + t, g);
    if (t % kSecond == 0) {
      wisdom::NetStateMessage n;
      n.team = "cyan";
      n.robot = 1;
      n.sequence_number = static_cast<std::uint64_t>(t / kSecond);
      n.stamp = wisdom::Time(t);
      n.tick = static_cast<std::uint64_t>(t / (kSecond / 50));
      const bool see = (t / kSecond) % 2 == 0;
      n.nets = {{"TacticBase", "TacticBase", {{"role.RoleAttacker", 1}}, 0, {}, 0},
                {"TacticBase/RoleAttacker",
                 "RoleAttacker",
                 {{"behavior.BehaviorBaseAttack", 1}},
                 0,
                 {},
                 0},
                {"TacticBase/RoleAttacker/BehaviorBaseAttack",
                 "BehaviorBaseAttack",
                 {{see ? "predicate.SeeBall" : "predicate.NOT_SeeBall", 1}},
                 0,
                 {"T1"},
                 0}};
      write(net_state, kStart + t, n);
    }
  }
  writer->Close();
  return 0;
}
