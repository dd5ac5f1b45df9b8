#include "petrel/referee/auto_referee.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::referee {
namespace {

using wisdom::RefereeCommandKind;

wisdom::Vec2 BallXY(const comms::BallTruth& ball) {
  return {ball.position[0], ball.position[1]};
}

bool IsSetPiece(RefereeCommandKind k) {
  switch (k) {
    case RefereeCommandKind::kKickoff:
    case RefereeCommandKind::kFreeKick:
    case RefereeCommandKind::kGoalKick:
    case RefereeCommandKind::kThrowIn:
    case RefereeCommandKind::kCorner:
    case RefereeCommandKind::kPenalty:
    case RefereeCommandKind::kDropBall: return true;
    default: return false;
  }
}

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("referee: " + field + " (expected " + expected + ")");
}

}  // namespace

void Validate(const RefereeConfig& c) {
  Require(c.teams.size() == 2, "teams has " + std::to_string(c.teams.size()) + " names",
          "two team names, the first attacking +x");
  for (const std::string& t : c.teams) {
    Require(!t.empty() && t.size() <= 31 && t.find_first_of(" \t=,") == std::string::npos,
            "team name '" + t + "'", "1..31 characters without spaces, '=' or ','");
  }
  Require(c.teams[0] != c.teams[1], "both teams are named '" + c.teams[0] + "'",
          "two different names");
  Require(c.half_s > 0.0, "half_s " + std::to_string(c.half_s), "> 0 seconds");
  Require(c.halves == 1 || c.halves == 2, "halves " + std::to_string(c.halves), "1 or 2");
  Require(c.half_time_s >= 0.0, "half_time_s", ">= 0 seconds");
  Require(c.stop_s >= 0.0, "stop_s", ">= 0 seconds");
  Require(c.setup_s > 0.0, "setup_s", "> 0 seconds");
  Require(c.set_piece_s > 0.0, "set_piece_s", "> 0 seconds");
  Require(c.stuck_s > 0.0, "stuck_s", "> 0 seconds");
  Require(c.stuck_radius > 0.0 && c.played_distance > 0.0, "stuck_radius or played_distance",
          "> 0 metres");
  Require(c.robot_radius > 0.0 && c.touch_margin >= 0.0, "robot_radius or touch_margin",
          "a radius > 0 and a margin >= 0 metres");
  Require(c.first_kickoff == 0 || c.first_kickoff == 1,
          "first_kickoff " + std::to_string(c.first_kickoff), "0 or 1 (a team's index)");
  Require(c.restart_inside >= 0.0 && c.restart_inside < 0.5 * c.field.width, "restart_inside",
          "0 .. half the field's width");
}

AutoReferee::AutoReferee(RefereeConfig config)
    : config_(std::move(config)), touched_since_restart_(2) {
  Validate(config_);
  spots_.field = config_.field;
  spots_.inside = config_.restart_inside;
  second_half_kickoff_ = 1 - config_.first_kickoff;
}

std::string AutoReferee::TeamName(int team) const {
  return team < 0 ? std::string() : config_.teams.at(static_cast<std::size_t>(team));
}

void AutoReferee::Queue(double at, RefereeCommandKind kind, int team,
                        std::optional<wisdom::Vec2> ball, const std::string& reason) {
  RefereeCall c;
  c.t_s = at;
  c.command = kind;
  c.target_team = TeamName(team);
  c.place_ball = ball;
  c.reason = reason;
  queue_.push_back({at, std::move(c)});
}

void AutoReferee::StopFor(double t, RefereeCommandKind kind, int team, const wisdom::Vec2& spot,
                          const std::string& reason) {
  queue_.clear();
  spot_ = spot;
  Queue(t, RefereeCommandKind::kStop, -1, spot, reason);
  Queue(t + config_.stop_s, kind, team, std::nullopt, reason);
  Queue(t + config_.stop_s + config_.setup_s, RefereeCommandKind::kStart, -1, std::nullopt, reason);
  phase_ = Phase::kRestart;
}

std::vector<RefereeCall> AutoReferee::Begin(double t) {
  std::vector<RefereeCall> calls;
  if (phase_ != Phase::kIdle) return calls;
  half_ = 1;
  StopFor(t, RefereeCommandKind::kKickoff, config_.first_kickoff, spots_.KickOff(),
          "kick-off of the first half");
  const std::string why = "the match begins";
  queue_.insert(queue_.begin(),
                {{t, {t, RefereeCommandKind::kWelcome, "", -1, std::nullopt, why}},
                 {t, {t, RefereeCommandKind::kFirstHalf, "", -1, std::nullopt, why}}});
  comms::BallTruth ball;
  Drain(t, ball, &calls);
  return calls;
}

int AutoReferee::TeamIndex(const std::string& team) const {
  const auto it = std::find(config_.teams.begin(), config_.teams.end(), team);
  return it == config_.teams.end() ? -1 : static_cast<int>(it - config_.teams.begin());
}

void AutoReferee::Touches(const comms::GroundTruth& truth) {
  const wisdom::Vec2 ball = BallXY(truth.ball);
  int team = -1, robot = -1;
  double nearest = config_.robot_radius + config_.field.ball_radius + config_.touch_margin;
  for (const comms::BodyTruth& b : truth.robots) {
    const int index = TeamIndex(b.team);
    if (index < 0) continue;
    const double d = Distance(wisdom::Vec2{b.pose.x, b.pose.y}, ball);
    if (d <= nearest) {
      nearest = d;
      team = index;
      robot = b.robot;
    }
  }
  // The simulator says who holds it.
  if (const int holder = TeamIndex(truth.ball.held_by_team); holder >= 0) {
    team = holder;
    robot = truth.ball.held_by_robot;
  }
  if (team < 0 || robot < 0) return;
  last_team_ = team;
  last_robot_ = robot;
  auto& mine = touched_since_restart_[static_cast<std::size_t>(team)];
  if (mine.size() <= static_cast<std::size_t>(robot)) mine.resize(robot + 1, false);
  mine[static_cast<std::size_t>(robot)] = true;
}

void AutoReferee::EndHalf(double t) {
  queue_.clear();
  half_start_ = -1.0;  // the clock stops: the half cannot end twice
  phase_ = Phase::kRestart;
  if (half_ < config_.halves) {
    const std::string why = "end of the first half";
    Queue(t, RefereeCommandKind::kStop, -1, std::nullopt, why);
    Queue(t, RefereeCommandKind::kHalfTime, -1, std::nullopt, why);
    const double resume = t + config_.half_time_s;
    Queue(resume, RefereeCommandKind::kSecondHalf, -1, std::nullopt, "the second half");
    spot_ = spots_.KickOff();
    Queue(resume, RefereeCommandKind::kStop, -1, spot_, "kick-off of the second half");
    Queue(resume + config_.stop_s, RefereeCommandKind::kKickoff, second_half_kickoff_, std::nullopt,
          "kick-off of the second half");
    Queue(resume + config_.stop_s + config_.setup_s, RefereeCommandKind::kStart, -1, std::nullopt,
          "kick-off of the second half");
  } else {
    const std::string why = "end of the match";
    Queue(t, RefereeCommandKind::kStop, -1, std::nullopt, why);
    Queue(t, RefereeCommandKind::kEndGame, -1, std::nullopt, why);
  }
}

bool AutoReferee::Watch(const comms::GroundTruth& truth, double t) {
  const comms::BallTruth& ball = truth.ball;
  if (const auto scorer = ScoringTeam(config_.field, ball)) {
    const int s = *scorer, other = 1 - s;
    GoalRecord g{t, s, last_team_, last_robot_, true};
    if (config_.pass_before_goal_after_dropped_ball && after_dropped_ball_ && last_team_ == s) {
      const auto& mine = touched_since_restart_[static_cast<std::size_t>(s)];
      if (std::count(mine.begin(), mine.end(), true) < 2) g.given = false;
    }
    record_.goal_log.push_back(g);
    if (!g.given) {
      BallOut out;
      out.over_goal_line = true;
      out.end = s == 0 ? 1 : -1;
      out.crossed = {out.end * config_.field.half_length(), ball.position[1]};
      StopFor(t, RefereeCommandKind::kGoalKick, other, spots_.GoalKick(out),
              "goal of " + TeamName(s) + " not given: no pass after the dropped ball");
      return true;
    }
    ++record_.goals[static_cast<std::size_t>(s)];
    const std::string why = "goal of " + TeamName(s);
    StopFor(t, RefereeCommandKind::kKickoff, other, spots_.KickOff(), why);
    queue_.insert(queue_.begin() + 1,
                  {t, {t, RefereeCommandKind::kGoal, TeamName(s), -1, std::nullopt, why}});
    return true;
  }
  const auto out = BallLeftField(config_.field, ball);
  if (!out) return false;
  ++record_.outs;
  const std::string by = last_team_ < 0 ? std::string("nobody")
                                        : TeamName(last_team_) + " " + std::to_string(last_robot_);
  if (last_team_ < 0) {
    StopFor(t, RefereeCommandKind::kDropBall, -1, spots_.DroppedBall(out->crossed),
            "ball out, nobody touched it since the restart");
  } else if (!out->over_goal_line) {
    StopFor(t, RefereeCommandKind::kThrowIn, 1 - last_team_, spots_.ThrowIn(*out),
            "ball over the touch line, last touched by " + by);
  } else if (last_team_ == DefenderOf(out->end)) {
    StopFor(t, RefereeCommandKind::kCorner, 1 - last_team_, spots_.Corner(*out),
            "ball over the goal line, last touched by the defender " + by);
  } else {
    StopFor(t, RefereeCommandKind::kGoalKick, DefenderOf(out->end), spots_.GoalKick(*out),
            "ball over the goal line, last touched by the attacker " + by);
  }
  return true;
}

void AutoReferee::Drain(double t, const comms::BallTruth& ball, std::vector<RefereeCall>* out) {
  while (!queue_.empty() && queue_.front().at_s <= t + 1e-9) {
    RefereeCall c = std::move(queue_.front().call);
    queue_.erase(queue_.begin());
    c.t_s = t;
    if (c.command == RefereeCommandKind::kStart) {
      if (!c.place_ball && Distance(BallXY(ball), spot_) > 0.1) {
        c.place_ball = spot_;  // pushed during the set-up: the referee puts it back
        ++record_.ball_replaced;
      }
      taking_since_ = t;
      if (half_start_ < 0.0) half_start_ = t;
      phase_ = after_dropped_ball_ ? Phase::kPlaying : Phase::kTaking;
      stuck_anchor_ = spot_;
      stuck_since_ = t;
    } else if (c.command == RefereeCommandKind::kEndGame) {
      phase_ = Phase::kOver;
    } else if (c.command == RefereeCommandKind::kSecondHalf) {
      half_ = 2;
    } else if (IsSetPiece(c.command)) {
      ++record_.set_pieces[{wisdom::RefereeCommandName(c.command), c.target_team}];
      after_dropped_ball_ = c.command == RefereeCommandKind::kDropBall;
      for (auto& team : touched_since_restart_) team.clear();
      last_team_ = last_robot_ = -1;
    }
    out->push_back(std::move(c));
  }
}

std::vector<RefereeCall> AutoReferee::Observe(const comms::GroundTruth& truth) {
  std::vector<RefereeCall> calls;
  const double t = std::chrono::duration<double>(truth.sim_time).count();
  Touches(truth);
  if (phase_ == Phase::kIdle || phase_ == Phase::kOver) return calls;
  const bool half_over = half_start_ >= 0.0 && t - half_start_ >= config_.half_s;
  const wisdom::Vec2 ball = BallXY(truth.ball);
  if (half_over) {
    EndHalf(t);
  } else if (phase_ == Phase::kTaking) {
    if (!Watch(truth, t)) {
      const bool played = Distance(ball, spot_) >= config_.played_distance;
      if (played || t - taking_since_ >= config_.set_piece_s) {
        ++(played ? record_.played_in_time : record_.timer_expired);
        phase_ = Phase::kPlaying;
        stuck_anchor_ = ball;
        stuck_since_ = t;
      }
    }
  } else if (phase_ == Phase::kPlaying) {
    if (!Watch(truth, t)) {
      if (Distance(ball, stuck_anchor_) > config_.stuck_radius) {
        stuck_anchor_ = ball;
        stuck_since_ = t;
      } else if (t - stuck_since_ >= config_.stuck_s) {
        ++record_.stuck;
        StopFor(t, RefereeCommandKind::kDropBall, -1, spots_.DroppedBall(ball),
                "the ball is stuck (within " + std::to_string(config_.stuck_radius).substr(0, 4) +
                    " m for " + std::to_string(static_cast<int>(config_.stuck_s)) + " s)");
      }
    }
  }
  Drain(t, truth.ball, &calls);
  return calls;
}

}  // namespace petrel::referee
