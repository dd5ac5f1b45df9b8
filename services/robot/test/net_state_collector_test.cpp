// robot::NetStateCollector: running nets' markings and firings into a
// NetStateMessage within the wire's bounds.
#include "petrel/robot/net_state_collector.h"

#include <gtest/gtest.h>

#include <string>

namespace petrel::robot {
namespace {

cortex::NetEventContext Where(const std::string& path, const cortex::PetriNet& net) {
  cortex::NetEventContext c;
  c.net_path = path;
  c.net = &net;
  return c;
}

TEST(NetStateCollectorTest, KeepsTheMarkingAndTheFiringsOfEveryRunningNet) {
  cortex::PetriNet net("Role");
  const cortex::PlaceId idle = net.AddPlace("idle", 1);
  const cortex::PlaceId busy = net.AddPlace("busy");
  const cortex::TransitionId go = net.AddTransition("go");
  NetStateCollector c;
  EXPECT_FALSE(c.changed());
  c.OnNetStarted({Where("Tactic/Role", net)});
  cortex::Marking m(net.num_places());
  m[busy] = 2;
  c.OnTransitionFired({Where("Tactic/Role", net), go, m});
  EXPECT_TRUE(c.changed());
  wisdom::NetStateMessage out;
  c.Fill(&out);
  EXPECT_FALSE(c.changed());
  ASSERT_EQ(out.nets.size(), 1u);
  EXPECT_EQ(out.nets[0].path, "Tactic/Role");
  EXPECT_EQ(out.nets[0].net, "Role");
  ASSERT_EQ(out.nets[0].marked.size(), 1u);
  EXPECT_EQ(out.nets[0].marked[0], (wisdom::MarkedPlace{"busy", 2}));
  EXPECT_EQ(out.nets[0].fired, (std::vector<std::string>{"go"}));
  c.Fill(&out);  // the firings went with the previous message
  EXPECT_TRUE(out.nets[0].fired.empty());
  c.OnNetStopped({Where("Tactic/Role", net)});
  c.Fill(&out);
  EXPECT_TRUE(out.nets.empty());
  (void)idle;
}

// Macro nets nest deep: their paths pass the wire's bound. A robot's nets
// with such a path once made every NetState throw, and the robot exit.
TEST(NetStateCollectorTest, PathsAndNamesBeyondTheWiresBoundsKeepTheirEnd) {
  cortex::PetriNet net("BehaviorSendStopped");
  net.AddPlace(std::string(200, 'p') + "_end", 1);
  for (int i = 0; i < 40; ++i) net.AddTransition("t" + std::to_string(i));
  std::string path = "TacticBase";
  while (path.size() < 400) path += "/CommitmentBreakingBC#macro.CommitmentBreakingBC#2";
  path += "/BehaviorSendStopped";
  NetStateCollector c;
  cortex::Marking m(net.num_places());
  m[cortex::PlaceId(0)] = 1;
  for (int i = 0; i < 40; ++i) c.OnTransitionFired({Where(path, net), cortex::TransitionId(i), m});
  wisdom::NetStateMessage out;
  c.Fill(&out);
  ASSERT_EQ(out.nets.size(), 1u);
  const wisdom::RunningNetState& n = out.nets[0];
  EXPECT_EQ(n.path.size(), wisdom::kMaxNetStatePath);
  EXPECT_EQ(n.path.rfind("...", 0), 0u);
  EXPECT_EQ(n.path.substr(n.path.size() - 20), "/BehaviorSendStopped");
  ASSERT_EQ(n.marked.size(), 1u);
  EXPECT_EQ(n.marked[0].place.size(), wisdom::kMaxNetStateName);
  EXPECT_EQ(n.marked[0].place.substr(n.marked[0].place.size() - 4), "_end");
  EXPECT_EQ(n.fired.size(), wisdom::kMaxFiredTransitions);
  EXPECT_EQ(n.fired_dropped, 40u - wisdom::kMaxFiredTransitions);
}

}  // namespace
}  // namespace petrel::robot
