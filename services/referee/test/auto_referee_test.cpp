// Tests for services/referee/src/auto_referee.cpp: a match refereed from
// hand-made ground truth, sample by sample, as simworld would send it.
#include "petrel/referee/auto_referee.h"

#include <gtest/gtest.h>

#include <cmath>

namespace petrel::referee {
namespace {

using K = wisdom::RefereeCommandKind;

class RefereeTest : public ::testing::Test {
 protected:
  RefereeTest() : ref_(Config()) {}
  static RefereeConfig Config() {
    RefereeConfig c;
    c.half_s = 60.0;
    c.half_time_s = 5.0;
    c.stuck_s = 10.0;
    return c;
  }

  // Ground truth at t with the ball at (x, y) and robots as given.
  comms::GroundTruth Truth(double t, double x, double y,
                           const std::vector<comms::BodyTruth>& robots = {}) {
    comms::GroundTruth g;
    g.sim_time = wisdom::Time(static_cast<std::int64_t>(std::llround(t * 1e9)));
    g.ball.position = {x, y, 0.11};
    g.robots = robots;
    return g;
  }
  static comms::BodyTruth Robot(const std::string& team, int n, double x, double y) {
    return {team, n, {x, y, 0.0}, {}, 0.0};
  }
  // Feeds samples every 20 ms from now_ to t with the ball at (x, y); returns every call.
  std::vector<RefereeCall> Until(double t, double x, double y,
                                 const std::vector<comms::BodyTruth>& robots = {}) {
    std::vector<RefereeCall> calls;
    for (; now_ <= t + 1e-9; now_ += 0.02) {
      for (RefereeCall& c : ref_.Observe(Truth(now_, x, y, robots))) calls.push_back(c);
    }
    return calls;
  }
  static std::vector<K> Commands(const std::vector<RefereeCall>& calls) {
    std::vector<K> out;
    for (const auto& c : calls) out.push_back(c.command);
    return out;
  }
  // Starts the match and plays the kick-off's set-up: returns when START came.
  void KickOff() {
    const auto begin = ref_.Begin(0.0);
    ASSERT_EQ(Commands(begin), (std::vector<K>{K::kWelcome, K::kFirstHalf, K::kStop}));
    ASSERT_TRUE(begin[2].place_ball);
    EXPECT_DOUBLE_EQ(begin[2].place_ball->x, 0.0);
    const auto setup = Until(6.0, 0.0, 0.0);
    ASSERT_EQ(Commands(setup), (std::vector<K>{K::kKickoff, K::kStart}));
    EXPECT_EQ(setup[0].target_team, "cyan");
    EXPECT_DOUBLE_EQ(setup[0].t_s, 1.0);
    EXPECT_NEAR(setup[1].t_s, 6.0, 0.021);
  }

  AutoReferee ref_;
  double now_ = 0.02;
};

TEST_F(RefereeTest, AGoalIsGivenAndTheOtherTeamKicksOff) {
  KickOff();
  // cyan 2 dribbles the ball into the +x goal.
  Until(8.0, 2.0, 0.0, {Robot("cyan", 2, 1.7, 0.0)});
  const auto calls = Until(8.1, 9.4, 0.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop, K::kGoal}));
  EXPECT_EQ(calls[1].target_team, "cyan");
  ASSERT_TRUE(calls[0].place_ball);
  EXPECT_EQ(ref_.record().goals, (std::vector<int>{1, 0}));
  const auto restart = Until(15.0, 0.0, 0.0);
  ASSERT_EQ(Commands(restart), (std::vector<K>{K::kKickoff, K::kStart}));
  EXPECT_EQ(restart[0].target_team, "magenta");
  EXPECT_EQ(ref_.record().played_in_time, 1);
}

TEST_F(RefereeTest, OutsGoToTheTeamThatDidNotTouchTheBallLast) {
  KickOff();
  // magenta 1 touches it last; it leaves over the touch line: cyan's throw-in.
  Until(8.0, 3.0, 5.0, {Robot("magenta", 1, 3.0, 4.65)});
  auto calls = Until(8.1, 3.0, 6.4);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop}));
  ASSERT_TRUE(calls[0].place_ball);
  EXPECT_DOUBLE_EQ(calls[0].place_ball->y, 5.5);
  calls = Until(9.2, 3.0, 5.5);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kThrowIn}));
  EXPECT_EQ(calls[0].target_team, "cyan");
  Until(14.2, 3.0, 5.5);  // START
  // cyan 3 plays it, over magenta's goal line (+x) wide of the post: a goal kick for magenta.
  Until(15.0, 6.0, 3.0, {Robot("cyan", 3, 6.0, 2.65)});
  calls = Until(15.1, 9.4, 3.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop}));
  calls = Until(16.2, 8.25, 1.75);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kGoalKick}));
  EXPECT_EQ(calls[0].target_team, "magenta");
  Until(21.2, 8.25, 1.75);
  // magenta 0 clears it over its own goal line: a corner for cyan.
  Until(22.0, 8.5, -2.0, {Robot("magenta", 0, 8.2, -2.0)});
  calls = Until(23.2, 9.5, -2.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop, K::kCorner}));
  EXPECT_EQ(calls[1].target_team, "cyan");
  EXPECT_DOUBLE_EQ(calls[0].place_ball->x, 8.5);
  EXPECT_DOUBLE_EQ(calls[0].place_ball->y, -5.5);
  EXPECT_EQ(ref_.record().outs, 3);
}

TEST_F(RefereeTest, TheSetPieceTimerPutsTheBallInPlayAndAStuckBallIsDropped) {
  KickOff();
  Until(12.9, 0.0, 0.0);  // nobody plays the kick-off for 7 s
  EXPECT_EQ(ref_.record().timer_expired, 0);
  Until(13.1, 0.0, 0.0);
  EXPECT_EQ(ref_.record().timer_expired, 1);
  // The ball stays within 0.5 m for 10 s: a dropped ball where it is.
  auto calls = Until(22.9, 0.2, 0.1);
  EXPECT_TRUE(calls.empty());
  calls = Until(23.1, 0.2, 0.1);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop}));
  calls = Until(30.0, 0.2, 0.1);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kDropBall, K::kStart}));
  EXPECT_EQ(calls[0].target_team, "");
  EXPECT_EQ(ref_.record().stuck, 1);
}

TEST_F(RefereeTest, AfterADroppedBallAGoalNeedsAPass) {
  KickOff();
  Until(13.1, 0.0, 0.0);
  Until(23.2, 0.2, 0.1);  // stuck: dropped ball, START at ~29.2
  Until(30.0, 0.2, 0.1);
  // cyan 1 alone takes it into the goal: not given, a goal kick for magenta.
  Until(31.0, 1.0, 0.0, {Robot("cyan", 1, 0.7, 0.0)});
  auto calls = Until(31.1, 9.4, 0.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop}));
  calls = Until(32.2, 8.25, 1.75);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kGoalKick}));
  EXPECT_EQ(calls[0].target_team, "magenta");
  ASSERT_EQ(ref_.record().goal_log.size(), 1u);
  EXPECT_FALSE(ref_.record().goal_log[0].given);
  EXPECT_EQ(ref_.record().goals, (std::vector<int>{0, 0}));
}

TEST_F(RefereeTest, APassAfterADroppedBallLetsTheGoalCount) {
  KickOff();
  Until(13.1, 0.0, 0.0);
  Until(23.2, 0.2, 0.1);
  Until(30.0, 0.2, 0.1);
  Until(31.0, 1.0, 0.0, {Robot("cyan", 1, 0.7, 0.0)});
  Until(32.0, 4.0, 1.0, {Robot("cyan", 4, 4.3, 1.0)});  // the pass reached cyan 4
  const auto calls = Until(32.1, 9.4, 0.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop, K::kGoal}));
  EXPECT_EQ(ref_.record().goals, (std::vector<int>{1, 0}));
}

TEST_F(RefereeTest, HalfTimeSecondHalfKickOffByTheOtherTeamAndTheEnd) {
  KickOff();  // START at 6 s: the half runs to 66 s
  Until(13.1, 0.0, 0.0);
  // Keep the ball moving so it is never stuck.
  std::vector<RefereeCall> calls;
  for (double t = 13.2; t < 67.5; t += 2.0) {
    for (const auto& c : Until(t, (static_cast<int>(t) % 4 == 1 ? 1.0 : -1.0), 0.0)) {
      calls.push_back(c);
    }
  }
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop, K::kHalfTime}));
  EXPECT_NEAR(calls[0].t_s, 66.0, 0.03);
  calls = Until(77.5, 0.0, 0.0);
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kSecondHalf, K::kStop, K::kKickoff, K::kStart}));
  EXPECT_EQ(calls[2].target_team, "magenta");
  for (double t = 78.0; t < 138.5; t += 2.0) {
    calls = Until(t, (static_cast<int>(t) % 4 == 2 ? 1.0 : -1.0), 0.0);
    if (!calls.empty()) break;
  }
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStop, K::kEndGame}));
  EXPECT_TRUE(ref_.over());
  EXPECT_TRUE(Until(140.0, 0.0, 0.0).empty());
}

TEST_F(RefereeTest, ABallPushedDuringTheSetUpIsPutBackAtStart) {
  ref_.Begin(0.0);
  Until(5.0, 0.0, 0.0);
  const auto calls = Until(6.1, 0.8, 0.0);  // a robot pushed it 0.8 m before START
  ASSERT_EQ(Commands(calls), (std::vector<K>{K::kStart}));
  ASSERT_TRUE(calls[0].place_ball);
  EXPECT_DOUBLE_EQ(calls[0].place_ball->x, 0.0);
  EXPECT_EQ(ref_.record().ball_replaced, 1);
}

TEST(RefereeConfigTest, BadRulesAreRefusedWithTheField) {
  RefereeConfig c;
  c.teams = {"cyan", "cyan"};
  EXPECT_THROW(AutoReferee{c}, std::invalid_argument);
  c.teams = {"cyan"};
  EXPECT_THROW(AutoReferee{c}, std::invalid_argument);
  c = RefereeConfig{};
  c.halves = 3;
  try {
    AutoReferee r(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("halves 3 (expected 1 or 2)"), std::string::npos);
  }
}

}  // namespace
}  // namespace petrel::referee
