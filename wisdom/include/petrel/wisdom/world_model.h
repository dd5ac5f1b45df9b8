#pragma once
/// @file
/// WorldModel: everything one robot decides from (MeRMaID's "wisdom", thesis
/// 3.1.1). A constant part, WorldModelConfig, and the mutable state: the
/// robot's own state, its teammates' latest WorldInfo with the time each came,
/// the referee state, the commitment state and the synchronism flags this
/// robot raised. The predicates (predicates.h) are functions of it.
///
/// Not thread-safe: the robot service feeds it (OnWorldInfo, OnRefereeCommand,
/// OnCommitmentMessage, mutable_own()) and evaluates the predicates from one
/// thread, e.g. by draining its receive queues at the start of a control tick.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/pass_choice.h"
#include "petrel/wisdom/predicate_thresholds.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/referee_state.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::wisdom {

/// The constant part of a robot's world model.
struct WorldModelConfig {
  std::string team = "petrel";  ///< our team name, as the box and WorldInfo spell it
  int robot = 1;                ///< this robot's number
  int team_size = 5;            ///< robots in the team, goalkeeper included
  int goalkeeper = 1;           ///< robot number of the goalkeeper; -1 for none
  FieldGeometry field;
  RuleDistances rules;
  /// Start posture per robot number (thesis 3.3: "defined in WorldInfo"):
  /// where BehaviorFoulDefend sends a robot that does not see the ball, and
  /// every robot at a kickoff. Robots missing here get DefaultStartPosition().
  std::map<int, Pose2D> start_positions;
  /// Move2DefenderPosition's "predefined position in front of his goal", one
  /// per defender, indexed by the rank of the robot's distance to our goal.
  std::vector<Pose2D> defender_positions = {{-7.0, 1.0, 0.0}, {-7.0, -1.0, 0.0}};
  double robot_radius = 0.25;  ///< [m]
  /// A teammate's WorldInfo older than this is not used (thesis 3.2.1: 1 s).
  Duration teammate_timeout = Seconds(1.0);
  /// WeWantLongPass at start (thesis 3.3: a WorldInfo variable; see set_we_want_long_pass()).
  bool we_want_long_pass = false;
  PredicateThresholds thresholds;
  CommitmentTimers commitment;
  /// Receivers a taker confirms in our static pass: 1 is the thesis' pass of
  /// two robots; 2 adds a fallback receiver (issue 16: three robots, the
  /// defender that does not guard the goal), which the pass turns to when the
  /// first one's lane is blocked (FallbackPassLaneClear).
  int static_pass_receivers = 1;
  /// How ShortPassMoreLikely chooses the dynamic pass an Attacker asks for.
  PassChoicePolicy pass_choice = PassChoicePolicy::kModel;
  /// The GSPN's odds by situation (pass_choice.h); null: the short pass, the
  /// thesis' choice, under kModel.
  std::shared_ptr<const PassChoiceTable> pass_choice_table;
};

/// The start posture of robot @p robot when the configuration names none: the
/// goalkeeper on the goal line, the others spread over our half, facing the
/// opponent goal.
Pose2D DefaultStartPosition(const WorldModelConfig& config, int robot);

/// The latest information of one teammate.
struct TeammateRecord {
  WorldInfo info;    ///< the newest WorldInfo received
  Time received{0};  ///< our clock when it was received
  Time first_seen{0};
  /// Per SyncFlag: when a rise (low then high) of the flag was received; kNoRise
  /// while the flag is low, or high without a low sample seen before it.
  std::array<Time, kNumSyncFlags> flag_rise;
};

/// "No observed rise" in TeammateRecord::flag_rise.
inline constexpr Time kNoRise = Time::max();

/// A ball position the team knows, and who knows it.
struct TeamBall {
  Vec2 position;
  Vec2 velocity;
  int robot = -1;  ///< whose estimate (this robot's own number if its own)
  double confidence = 0.0;
  Duration age{0};  ///< age of the estimate now
};

/// One robot's world model.
class WorldModel {
 public:
  /// @param clock the time source; must outlive this. @pre clock != nullptr.
  WorldModel(WorldModelConfig config, const Clock* clock);

  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  const WorldModelConfig& config() const { return config_; }
  const PredicateThresholds& thresholds() const { return config_.thresholds; }
  const FieldGeometry& field() const { return config_.field; }
  int robot() const { return config_.robot; }
  Time now() const { return clock_->Now(); }

  //---- inputs --------------------------------------------------------------------
  /// A teammate's WorldInfo, received now. Ignored: our own, other teams', and
  /// a sample older (by sequence) than the one held, unless the held one is
  /// stale or the sequence restarted (the sender rebooted).
  void OnWorldInfo(const WorldInfo& info);
  /// A referee command, received now. Also notes where the ball lies when a
  /// set piece starts (OppFoulTaken).
  void OnRefereeCommand(const RefereeCommand& command);
  /// A commitment message, received now (see Commitment::Receive()).
  void OnCommitmentMessage(const CommitmentMessage& message);

  //---- own state --------------------------------------------------------------------
  /// The robot's own state, in the form it publishes: pose and covariance,
  /// velocity, ball estimate, has_ball, kicker, motors_on/running, role and
  /// behaviour, obstacles. Written by atlas (fusion) and the cortex (role,
  /// behaviour). team, robot, sequence, stamp, is_goalkeeper and sync are
  /// filled in by NextWorldInfo(): raise flags with RaiseSyncFlag().
  const WorldInfo& own() const { return own_; }
  WorldInfo* mutable_own() { return &own_; }
  /// The WorldInfo to publish now: own() with the identity, the next sequence
  /// number, the stamp and the synchronism flags of the current situation.
  WorldInfo NextWorldInfo();

  //---- teammates ----------------------------------------------------------------------
  /// Every teammate ever heard of, stale ones included.
  const std::map<int, TeammateRecord>& teammates() const { return teammates_; }
  /// Received at most config().teammate_timeout ago.
  bool IsFresh(const TeammateRecord& record) const;
  /// Fresh and running: counts for ClosestToBall and the like. A robot that
  /// does not run (its tactic stops it, thesis 3.2.1) is heard but not used.
  bool IsActive(const TeammateRecord& record) const;
  /// The fresh record of robot @p robot; nullptr if unknown or stale.
  const TeammateRecord* FreshTeammate(int robot) const;
  /// The active teammates, in robot-number order.
  std::vector<const TeammateRecord*> ActiveTeammates() const;
  /// Robot @p robot (this one or a teammate) is the goalkeeper: configured as
  /// such, or says so in its WorldInfo.
  bool IsGoalkeeper(int robot) const;

  //---- the ball ---------------------------------------------------------------------------
  /// @p ball, published @p extra_age ago, is a usable estimate (confidence
  /// and age within PredicateThresholds::ball_min_confidence / ball_max_age).
  bool KnowsBall(const BallEstimate& ball, Duration extra_age = Duration{0}) const;
  /// This robot's own estimate is usable.
  bool OwnKnowsBall() const { return KnowsBall(own_.ball); }
  /// The teammate's published estimate is usable, counting its transit age.
  bool TeammateKnowsBall(const TeammateRecord& record) const;
  /// The ball as the team knows it: our own estimate if usable, else the most
  /// confident usable estimate of an active teammate; nullopt if nobody knows.
  std::optional<TeamBall> BallOfTeam() const;

  //---- referee ---------------------------------------------------------------------------
  const RefereeState& referee() const { return referee_; }
  /// Where the team saw the ball when the current set piece started (START),
  /// if it knew; cleared by the next episode.
  const std::optional<Vec2>& set_piece_ball() const { return set_piece_ball_; }
  /// This robot raised FoulTaken, or a fresh teammate's rise of it was
  /// received, in the current referee episode; stays true for the episode
  /// even if that teammate falls silent (the foul was taken).
  bool foul_taken_noted() const { return NotedInEpisode(foul_taken_episode_); }
  /// The same for PenaltyTaken.
  bool penalty_taken_noted() const { return NotedInEpisode(penalty_taken_episode_); }
  /// A dynamic pass (short, or long as the Attacker may choose) completed
  /// since the last dropped ball: the restart's pass is made, no second one.
  bool short_pass_done() const { return NotedInEpisode(short_pass_done_episode_); }

  //---- commitment ---------------------------------------------------------------------------
  const Commitment& commitment() const { return commitment_; }
  /// For the commitment actions (SendRequest, ...). Read outgoing messages
  /// with TakeOutgoingCommitmentMessages().
  Commitment* mutable_commitment() { return &commitment_; }
  /// The commitment messages to send now, oldest first: what the actions
  /// produced since the last call, and the protocol's timed repeats
  /// (Commitment::Update). Call once per tick, after the actions.
  std::vector<CommitmentMessage> TakeOutgoingCommitmentMessages() {
    commitment_.Update(now());
    return commitment_.TakeOutgoing();
  }
  /// The partner's fresh record; nullptr without a partner or if stale.
  const TeammateRecord* Partner() const;

  //---- synchronism flags (thesis 2.5.4, 3.4.1) ---------------------------------------------
  /// A Send* action: raises @p flag for the current situation. Flags of a set
  /// piece (FoulTaken, PenaltyTaken, and Ready2Receive outside a commitment)
  /// drop by themselves at the next referee episode; flags of a relational
  /// behaviour (PassDone, DynamicPassEnded, DoingShortPass, DoingLongPass,
  /// Ready2Receive inside a commitment) when the attempt ends; WeWantLongPass
  /// stays until lowered. kCommitted is computed and cannot be raised.
  void RaiseSyncFlag(SyncFlag flag);
  void LowerSyncFlag(SyncFlag flag);
  /// The flags this robot raises now (what NextWorldInfo() publishes).
  SyncFlags OwnSyncFlags() const;
  bool OwnFlag(SyncFlag flag) const { return OwnSyncFlags().test(flag); }
  /// @p record's latest WorldInfo raises @p flag, and the rise of it was
  /// received at or after @p since: a flag still high from an earlier
  /// situation, or high in the first sample, does not count.
  static bool TeammateFlagRaisedSince(const TeammateRecord& record, SyncFlag flag, Time since);
  /// WeWantLongPass for this robot (published as SyncFlag::kWeWantLongPass).
  bool we_want_long_pass() const { return own_persistent_flags_.test(SyncFlag::kWeWantLongPass); }
  void set_we_want_long_pass(bool value);

 private:
  enum class FlagScope : std::uint8_t { kSetPiece, kCommitment };
  struct RaisedFlag {
    bool raised = false;
    FlagScope scope = FlagScope::kSetPiece;
    std::uint64_t epoch = 0;
  };

  void NoteShortPassEnded();
  bool NotedInEpisode(const std::optional<std::uint64_t>& episode) const {
    return episode.has_value() && *episode == referee_.episode();
  }

  WorldModelConfig config_;
  const Clock* clock_;
  WorldInfo own_;
  std::uint64_t sequence_ = 0;
  std::map<int, TeammateRecord> teammates_;
  RefereeState referee_;
  Commitment commitment_;
  std::optional<Vec2> set_piece_ball_;
  std::optional<std::uint64_t> short_pass_done_episode_;
  std::optional<std::uint64_t> foul_taken_episode_;
  std::optional<std::uint64_t> penalty_taken_episode_;
  std::array<RaisedFlag, kNumSyncFlags> raised_{};
  SyncFlags own_persistent_flags_;
};

}  // namespace petrel::wisdom
