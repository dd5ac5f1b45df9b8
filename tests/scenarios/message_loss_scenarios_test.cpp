// The commitment protocol under seeded message loss (thesis 2.5.1's timers):
// whole robots exchanging commitment messages and WorldInfo through the
// in-memory team network (tests/scenarios/scenario_match.h).
#include <gtest/gtest.h>

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "team_scenarios.h"

namespace petrel::scenarios {
namespace {

using namespace team;  // NOLINT(google-build-using-namespace): the shared team and checks

//---------------------------------------------------------------------------------------------
// Message loss
//---------------------------------------------------------------------------------------------

// One protocol run under loss; returns whether the relational behaviour ran.
bool RunUnderLoss(bool free_kick, std::uint64_t seed, double loss) {
  MatchConfig c = free_kick ? Team() : DroppedBallTeam();
  c.channel.seed = seed;
  c.channel.commitment_loss = loss;
  c.channel.world_info_loss = loss;
  ScenarioMatch m(c);
  if (free_kick) {
    PlayOurFreeKick(&m, 10.0);
  } else {
    PlayDroppedBall(&m, 12.0);
  }
  EXPECT_LE(m.LongestOneSidedCommitment(), OneSidedBound(c)) << m.Trace(kTaker) << "---\n"
                                                             << m.Trace(kReceiver);
  ExpectRolesFixedDuringAttempts(m, kTaker);
  ExpectRolesFixedDuringAttempts(m, kReceiver);
  ExpectCleanRun(m);
  // Nobody is left in an attempt at the end longer than the timers allow: an
  // attempt may have begun just before the run ends (after a failed short
  // pass the dropped ball's pass is asked for again), not before that.
  for (int r : {kTaker, kReceiver}) {
    const std::vector<Sample>& samples = m.samples(r);
    auto first = samples.end();
    while (first != samples.begin() && std::prev(first)->commitment_role != CommitmentRole::kNone) {
      --first;
    }
    if (first == samples.end()) continue;
    EXPECT_LE(samples.back().t - first->t, OneSidedBound(c))
        << "robot " << r << " in an attempt since " << wisdom::ToSeconds(first->t) << " s\n"
        << m.Trace(kTaker) << "---\n"
        << m.Trace(kReceiver);
  }
  EXPECT_GT(m.channel().world_info_counts().dropped, 0);
  if (!free_kick) return m.RanBehavior(kTaker, "BehaviorDynamicPassTaker");
  // Whatever was lost, the set piece was taken: passed or alone.
  const bool pass = m.RanBehavior(kTaker, "BehaviorFoulTaker") && m.Ran(kTaker, "Kick2Foul");
  const bool alone = m.RanBehavior(kTaker, "BehaviorFoulTakerAlone");
  EXPECT_TRUE(pass || alone) << m.Trace(kTaker);
  EXPECT_GT(m.world().body(kTaker).kicks, 0) << m.Trace(kTaker);
  return pass;
}

TEST(MessageLoss, NoRunLeavesOneRobotCommittedWithoutItsPartnerLongerThanTheTimers) {
  constexpr int kSeeds = 16;
  for (const double loss : {0.1, 0.3}) {
    int static_passes = 0, short_passes = 0;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      SCOPED_TRACE("loss " + std::to_string(loss) + ", seed " + std::to_string(seed));
      static_passes += RunUnderLoss(true, seed, loss);
      short_passes += RunUnderLoss(false, seed, loss);
    }
    std::cout << "loss " << loss << ": " << static_passes << "/" << kSeeds
              << " static passes (the others taken alone), " << short_passes << "/" << kSeeds
              << " short passes\n";
    // Every message of the protocol must arrive (no retries: a lost one ends
    // the attempt cleanly), so at 10 % loss most attempts succeed (five
    // messages: 0.9^5 = 59 %; four: 66 %) and at 30 % some still do.
    EXPECT_GE(static_passes, loss < 0.2 ? 6 : 1);
    EXPECT_GE(short_passes, loss < 0.2 ? 6 : 1);
  }
}

TEST(MessageLoss, ASeedGivesTheSameMatchEveryTime) {
  auto run = [] {
    MatchConfig c = Team();
    c.channel.seed = 7;
    c.channel.commitment_loss = 0.3;
    c.channel.world_info_loss = 0.2;
    ScenarioMatch m(c);
    PlayOurFreeKick(&m);
    std::string all;
    for (int r : {kKeeper, kTaker, kReceiver, 4, 5}) all += m.Trace(r);
    return all;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace petrel::scenarios
