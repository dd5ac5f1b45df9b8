#pragma once
// What the team's scenario tests share (team_scenarios_test.cpp,
// message_loss_scenarios_test.cpp): the five-robot team, the set pieces they
// play, and the checks every run must pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "scenario_match.h"

namespace petrel::scenarios::team {

using wisdom::CommitmentKind;
using wisdom::CommitmentPhase;
using wisdom::CommitmentRole;
using wisdom::Pose2D;
using wisdom::RefereeCommandKind;
using wisdom::RelationalBehavior;
using wisdom::Seconds;
using For = ScenarioMatch::For;

constexpr int kKeeper = 1;
constexpr int kTaker = 2;     // nearest the ball: the attacker, R1
constexpr int kReceiver = 3;  // second nearest: the supporter, R2
constexpr int kDefenders[] = {4, 5};

// A five-robot team (keeper 1) and where its robots stand.
inline MatchConfig Team() {
  MatchConfig c;
  c.robots = {{kKeeper, {-8.6, 0.0, 0.0}, {-8.6, 0.0, 0.0}, true},
              {kTaker, {1.0, -2.5, 0.0}, {-1.0, -2.0, 0.0}},
              {kReceiver, {-0.5, 1.5, 0.0}, {-1.0, 2.0, 0.0}},
              {4, {-5.0, 1.0, 0.0}, {-5.5, 1.5, 0.0}},
              {5, {-5.0, -1.0, 0.0}, {-5.5, -1.5, 0.0}}};
  return c;
}

// The longest a robot may stay committed while its partner is not: the
// partner's COMMITTED wait (its timer ends the attempt with STOPPED) plus the
// teammate timeout (its silence ends it without one), and a few ticks.
inline wisdom::Duration OneSidedBound(const MatchConfig& c) {
  return c.timers.committed_wait + wisdom::Seconds(1.0) + wisdom::Seconds(0.1);
}

// Our free kick at (2, -3): STOP, FREEKICK, positioning, START.
inline void PlayOurFreeKick(ScenarioMatch* m, double after_start = 8.0) {
  m->world().PlaceBall({2.0, -3.0});
  m->Referee(RefereeCommandKind::kStop);
  m->RunFor(1.0);
  m->Referee(RefereeCommandKind::kFreeKick, For::kUs);
  m->RunFor(5.0);
  m->Referee(RefereeCommandKind::kStart);
  m->RunFor(after_start);
}

// A dropped ball at (0.5, 0) with the taker nearest.
inline MatchConfig DroppedBallTeam() {
  MatchConfig c = Team();
  c.robots[1].pose = {0.0, -1.5, 1.57};
  c.robots[2].pose = {-1.5, 2.0, 0.0};
  return c;
}
inline void PlayDroppedBall(ScenarioMatch* m, double after_start = 10.0) {
  m->world().PlaceBall({0.5, 0.0});
  m->Referee(RefereeCommandKind::kStop);
  m->RunFor(1.0);
  m->Referee(RefereeCommandKind::kDropBall);
  m->RunFor(3.0);
  m->Referee(RefereeCommandKind::kStart);
  m->RunFor(after_start);
}

inline int Sent(const ScenarioMatch& m, int from, CommitmentKind kind, int to = -2) {
  int n = 0;
  for (const SentMessage& s : m.sent()) {
    n += s.message.sender == from && s.message.kind == kind &&
         (to == -2 || s.message.addressee == to);
  }
  return n;
}

inline double FirstAction(const ScenarioMatch& m, int robot, const std::string& action) {
  return m.FirstTime(robot, [&](const Sample& s) {
    return std::find(s.actions.begin(), s.actions.end(), action) != s.actions.end();
  });
}

// Every REQUEST published, in order.
inline std::vector<SentMessage> Requests(const ScenarioMatch& m) {
  std::vector<SentMessage> out;
  for (const SentMessage& s : m.sent()) {
    if (s.message.kind == CommitmentKind::kRequest) out.push_back(s);
  }
  return out;
}

inline bool Committed(const Sample& s) {
  return s.phase == CommitmentPhase::kCommitted;
}

// Thesis 3.2.1: a robot's role does not change while it is in a commitment
// attempt. Returns the roles seen per attempt.
inline std::map<std::tuple<int, std::uint32_t>, std::set<std::string>> RolesPerAttempt(
    const ScenarioMatch& m, int robot) {
  std::map<std::tuple<int, std::uint32_t>, std::set<std::string>> roles;
  for (const Sample& s : m.samples(robot)) {
    if (s.commitment_role != CommitmentRole::kNone) roles[{s.requester, s.attempt}].insert(s.role);
  }
  return roles;
}

inline void ExpectRolesFixedDuringAttempts(const ScenarioMatch& m, int robot) {
  for (const auto& [attempt, roles] : RolesPerAttempt(m, robot)) {
    EXPECT_EQ(roles.size(), 1u) << "robot " << robot << " changed role during attempt "
                                << std::get<1>(attempt) << " of robot " << std::get<0>(attempt)
                                << "\n"
                                << m.Trace(robot);
  }
}

// Every run: the team actions could do their work, no behaviour marked two
// motions, and the keeper stayed out of the passes.
inline void ExpectCleanRun(const ScenarioMatch& m) {
  EXPECT_TRUE(m.ActionFailures().empty()) << m.ActionFailures().front();
  EXPECT_TRUE(m.conflicts().empty()) << m.conflicts().front();
  for (const Sample& s : m.samples(kKeeper)) {
    ASSERT_EQ(s.commitment_role, CommitmentRole::kNone) << "the keeper took part in a pass";
  }
}

}  // namespace petrel::scenarios::team
