#pragma once
/// @file
/// An automatic referee for simulated matches: it watches the simulator's
/// ground truth and referees by the MSL rules of 2010 as far as a simulator
/// can decide them. Goals (and the kick-off after one), balls out (throw-in,
/// corner or goal kick by who touched the ball last), a stuck ball (dropped
/// ball), the set-piece timer, half time and the end. It does not judge
/// fouls of contact (no free kicks or penalties of its own).
///
/// Plain data: fed with ground truth (Observe), it answers with the calls a
/// referee makes, in order; the petrel-referee executable sends them as MSL
/// RefBox frames and has the simulator place the ball. Time is the
/// simulator's (GroundTruth::sim_time), so a match is refereed alike at any
/// real-time factor.

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "petrel/comms/sim_messages.h"
#include "petrel/referee/match_rules.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/referee_command.h"

namespace petrel::referee {

/// The rules' numbers. Times in sim seconds.
struct RefereeConfig {
  /// The two teams in world order: the first attacks +x (ground truth's frame).
  std::vector<std::string> teams{"cyan", "magenta"};
  wisdom::FieldGeometry field;
  double robot_radius = 0.24;    ///< a robot's body radius, for touches [m]
  double touch_margin = 0.04;    ///< a robot this near the ball's surface touches it [m]
  double half_s = 300.0;         ///< length of a half, from its kick-off's START
  int halves = 2;                ///< 1 or 2
  double half_time_s = 10.0;     ///< the break between the halves
  double stop_s = 1.0;           ///< from STOP to the set piece's command
  double setup_s = 5.0;          ///< from the set piece's command to START
  double set_piece_s = 7.0;      ///< after START, the ball is in play when played or after this
  double played_distance = 0.3;  ///< the ball moved this far from its spot: it was played [m]
  double stuck_s = 15.0;         ///< the ball stays within stuck_radius this long: a dropped ball
  double stuck_radius = 0.5;     ///< [m]
  /// After a dropped ball, a goal counts only if two robots of the scoring
  /// team touched the ball since (the rules ask for a pass, thesis 3.5).
  bool pass_before_goal_after_dropped_ball = true;
  int first_kickoff = 0;        ///< the team (index) that kicks off the first half
  double restart_inside = 0.5;  ///< RestartSpots::inside [m]
};

/// @throws std::invalid_argument naming the bad field and what was expected.
void Validate(const RefereeConfig& config);

/// One call of the referee: a command for the teams, with the ball to be put
/// on a spot first when the command needs it.
struct RefereeCall {
  double t_s = 0.0;  ///< sim time of the call
  wisdom::RefereeCommandKind command = wisdom::RefereeCommandKind::kStop;
  std::string target_team;  ///< "" for both teams
  int robot = -1;           ///< the robot a command names (cards, substitution), or -1
  std::optional<wisdom::Vec2> place_ball;  ///< have the ball put here, at rest (world frame)
  std::string reason;                      ///< why, for the log: "goal of cyan", ...
};

/// A goal as the referee gave it (or not).
struct GoalRecord {
  double t_s = 0.0;
  int team = 0;              ///< the scoring team's index
  int last_touch_team = -1;  ///< -1: nobody touched the ball since the restart
  int last_touch_robot = -1;
  bool given = true;  ///< false: not given (no pass after a dropped ball)
};

/// Counts of a match, for the summary.
struct MatchRecord {
  std::vector<int> goals{0, 0};  ///< per team index
  std::vector<GoalRecord> goal_log;
  /// Set pieces by kind name ("KICKOFF", ...) and team ("" for a dropped ball).
  std::map<std::pair<std::string, std::string>, int> set_pieces;
  int played_in_time = 0;  ///< set pieces whose ball was played before the timer ran out
  int timer_expired = 0;   ///< set pieces released by the timer
  int outs = 0;
  int stuck = 0;          ///< dropped balls for a stuck ball
  int ball_replaced = 0;  ///< balls put back on their spot before START (pushed during set-up)
};

/// The referee. Not thread-safe.
class AutoReferee {
 public:
  /// @throws std::invalid_argument if @p config is invalid (Validate).
  explicit AutoReferee(RefereeConfig config);

  /// Starts the match at @p t_s: WELCOME, FIRST_HALF, then the first kick-off
  /// (STOP, ball on the centre spot, KICKOFF after stop_s, START after setup_s).
  /// @return the calls due now. Calling it twice has no effect.
  std::vector<RefereeCall> Begin(double t_s);

  /// Watches one ground-truth sample (sim times never decrease) and returns
  /// the calls due by its time, in order. Before Begin and after the end it
  /// only follows touches.
  std::vector<RefereeCall> Observe(const comms::GroundTruth& truth);

  /// END_GAME was called.
  bool over() const { return phase_ == Phase::kOver; }
  const MatchRecord& record() const { return record_; }
  const RefereeConfig& config() const { return config_; }
  /// The team that touched the ball last (index, robot); -1 if nobody did
  /// since the last restart.
  std::pair<int, int> last_touch() const { return {last_team_, last_robot_}; }

 private:
  enum class Phase {
    kIdle,     // before Begin
    kRestart,  // calls queued (a stoppage, set-up, half time); then kTaking or kOver
    kTaking,   // START of a set piece came: the ball is not yet in play
    kPlaying,  // the ball is in play
    kOver,
  };
  struct Queued {
    double at_s;
    RefereeCall call;
  };

  int TeamIndex(const std::string& team) const;  // -1: not one of config_.teams
  void Touches(const comms::GroundTruth& truth);
  // Stops play at t and queues a set piece of `kind` for `team` (-1: both) with
  // the ball on `spot`; the ball is placed at once.
  void StopFor(double t, wisdom::RefereeCommandKind kind, int team, const wisdom::Vec2& spot,
               const std::string& reason);
  void Queue(double at, wisdom::RefereeCommandKind kind, int team, std::optional<wisdom::Vec2> ball,
             const std::string& reason);
  void EndHalf(double t);
  bool Watch(const comms::GroundTruth& truth, double t);  // goal or out; true if it stopped play
  void Drain(double t, const comms::BallTruth& ball, std::vector<RefereeCall>* out);
  std::string TeamName(int team) const;

  RefereeConfig config_;
  RestartSpots spots_;
  Phase phase_ = Phase::kIdle;
  std::vector<Queued> queue_;
  MatchRecord record_;

  int half_ = 0;              // 1 or 2 once begun
  double half_start_ = -1.0;  // sim time of the half's kick-off START; -1 before it
  int second_half_kickoff_ = 1;
  wisdom::Vec2 spot_;          // where the current set piece's ball was put
  double taking_since_ = 0.0;  // START of the set piece being taken
  bool after_dropped_ball_ = false;
  std::vector<std::vector<bool>> touched_since_restart_;  // [team][robot]
  int last_team_ = -1, last_robot_ = -1;
  wisdom::Vec2 stuck_anchor_;
  double stuck_since_ = 0.0;
};

}  // namespace petrel::referee
