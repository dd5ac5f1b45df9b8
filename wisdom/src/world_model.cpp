#include "petrel/wisdom/world_model.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace petrel::wisdom {

Pose2D DefaultStartPosition(const WorldModelConfig& config, int robot) {
  const double hl = config.field.half_length();
  const double hw = config.field.half_width();
  if (robot == config.goalkeeper) return {-hl + 0.5, 0.0, 0.0};
  // Field robots in number order take these places (fractions of the half
  // length and half width): one near the centre for the kickoff, two wide,
  // one in front of our penalty area, then the flanks.
  static constexpr std::array<std::array<double, 2>, 6> kPlaces = {
      {{-0.15, 0.0}, {-0.40, 0.40}, {-0.40, -0.40}, {-0.70, 0.0}, {-0.60, 0.70}, {-0.60, -0.70}}};
  int k = robot - 1;
  if (config.goalkeeper >= 1 && config.goalkeeper < robot) --k;
  if (k < 0) k = 0;
  const auto& p = kPlaces[static_cast<std::size_t>(k) % kPlaces.size()];
  return {p[0] * hl, p[1] * hw, 0.0};
}

WorldModel::WorldModel(WorldModelConfig config, const Clock* clock)
    : config_(std::move(config)),
      clock_(clock),
      referee_(config_.team, Seconds(config_.rules.set_piece_time)),
      commitment_(config_.team, config_.robot, config_.commitment) {
  if (clock_ == nullptr) throw std::invalid_argument("WorldModel: clock must not be null");
  own_.team = config_.team;
  own_.robot = config_.robot;
  own_.is_goalkeeper = config_.robot == config_.goalkeeper;
  own_persistent_flags_.set(SyncFlag::kWeWantLongPass, config_.we_want_long_pass);
}

//---- inputs ---------------------------------------------------------------------

void WorldModel::OnWorldInfo(const WorldInfo& info) {
  if (info.team != config_.team || info.robot == config_.robot) return;
  const Time t = now();
  auto it = teammates_.find(info.robot);
  if (it == teammates_.end()) {
    TeammateRecord record;
    record.info = info;
    record.received = t;
    record.first_seen = t;
    record.flag_rise.fill(kNoRise);
    teammates_.emplace(info.robot, std::move(record));
    return;
  }
  TeammateRecord& record = it->second;
  // Reordered delivery: an older sample must not replace a newer one. A much
  // lower sequence, or one after a silence, means the sender restarted.
  constexpr std::uint64_t kReorderWindow = 100;
  if (info.sequence != 0 && info.sequence <= record.info.sequence && IsFresh(record) &&
      record.info.sequence - info.sequence < kReorderWindow) {
    return;
  }
  for (int i = 0; i < kNumSyncFlags; ++i) {
    const auto flag = static_cast<SyncFlag>(i);
    const bool was = record.info.sync.test(flag);
    const bool is = info.sync.test(flag);
    if (!is) {
      record.flag_rise[static_cast<std::size_t>(i)] = kNoRise;
    } else if (!was) {
      record.flag_rise[static_cast<std::size_t>(i)] = t;
    }
  }
  record.info = info;
  record.received = t;

  const Time episode_start = referee_.episode_start();
  if (TeammateFlagRaisedSince(record, SyncFlag::kFoulTaken, episode_start)) {
    foul_taken_episode_ = referee_.episode();
  }
  if (TeammateFlagRaisedSince(record, SyncFlag::kPenaltyTaken, episode_start)) {
    penalty_taken_episode_ = referee_.episode();
  }
  // The partner's flags can settle protocol facts the messages missed.
  if (commitment_.active() && info.robot == commitment_.partner()) {
    const Time since = commitment_.attempt_start();
    if (TeammateFlagRaisedSince(record, SyncFlag::kCommitted, since)) {
      commitment_.NotePartnerCommittedFlag(t);
    }
    if (IsDynamicPass(commitment_.behavior()) &&
        TeammateFlagRaisedSince(record, SyncFlag::kDynamicPassEnded, since)) {
      NoteShortPassEnded();
    }
  }
}

void WorldModel::OnRefereeCommand(const RefereeCommand& command) {
  const Time t = now();
  const std::uint64_t episode = referee_.episode();
  referee_.Apply(command, t);
  if (referee_.episode() != episode) set_piece_ball_.reset();
  if (command.command == RefereeCommandKind::kStart && referee_.set_piece_started() &&
      referee_.set_piece_start_time() == t) {
    const auto ball = BallOfTeam();
    if (ball) set_piece_ball_ = ball->position;
  }
}

void WorldModel::OnCommitmentMessage(const CommitmentMessage& message) {
  commitment_.Receive(message, now());
}

WorldInfo WorldModel::NextWorldInfo() {
  WorldInfo out = own_;
  out.team = config_.team;
  out.robot = config_.robot;
  out.sequence = ++sequence_;
  out.stamp = now();
  out.is_goalkeeper = IsGoalkeeper(config_.robot);
  out.sync = OwnSyncFlags();
  return out;
}

//---- teammates ------------------------------------------------------------------

bool WorldModel::IsFresh(const TeammateRecord& record) const {
  return now() - record.received <= config_.teammate_timeout;
}

bool WorldModel::IsActive(const TeammateRecord& record) const {
  return IsFresh(record) && record.info.running;
}

const TeammateRecord* WorldModel::FreshTeammate(int robot) const {
  const auto it = teammates_.find(robot);
  if (it == teammates_.end() || !IsFresh(it->second)) return nullptr;
  return &it->second;
}

std::vector<const TeammateRecord*> WorldModel::ActiveTeammates() const {
  std::vector<const TeammateRecord*> out;
  for (const auto& [robot, record] : teammates_) {
    if (IsActive(record)) out.push_back(&record);
  }
  return out;
}

bool WorldModel::IsGoalkeeper(int robot) const {
  if (robot == config_.goalkeeper) return true;
  if (robot == config_.robot) return own_.is_goalkeeper;
  const auto it = teammates_.find(robot);
  return it != teammates_.end() && it->second.info.is_goalkeeper;
}

const TeammateRecord* WorldModel::Partner() const {
  return commitment_.partner() >= 0 ? FreshTeammate(commitment_.partner()) : nullptr;
}

//---- the ball ---------------------------------------------------------------------

bool WorldModel::KnowsBall(const BallEstimate& ball, Duration extra_age) const {
  return ball.confidence >= thresholds().ball_min_confidence &&
         ball.age + extra_age <= thresholds().ball_max_age;
}

bool WorldModel::TeammateKnowsBall(const TeammateRecord& record) const {
  return KnowsBall(record.info.ball, now() - record.received);
}

std::optional<TeamBall> WorldModel::BallOfTeam() const {
  if (OwnKnowsBall()) {
    return TeamBall{own_.ball.position, own_.ball.velocity, config_.robot, own_.ball.confidence,
                    own_.ball.age};
  }
  std::optional<TeamBall> best;
  for (const TeammateRecord* r : ActiveTeammates()) {
    if (!TeammateKnowsBall(*r)) continue;
    const Duration age = r->info.ball.age + (now() - r->received);
    const double conf = r->info.ball.confidence;
    if (!best || conf > best->confidence || (conf == best->confidence && age < best->age)) {
      best = TeamBall{r->info.ball.position, r->info.ball.velocity, r->info.robot, conf, age};
    }
  }
  return best;
}

//---- synchronism flags ---------------------------------------------------------------

void WorldModel::RaiseSyncFlag(SyncFlag flag) {
  switch (flag) {
    case SyncFlag::kCommitted:
      throw std::invalid_argument("RaiseSyncFlag: Committed follows the commitment state");
    case SyncFlag::kWeWantLongPass: own_persistent_flags_.set(flag); return;
    default: break;
  }
  RaisedFlag& r = raised_[static_cast<std::size_t>(flag)];
  const bool set_piece_flag = flag == SyncFlag::kFoulTaken || flag == SyncFlag::kPenaltyTaken ||
                              (flag == SyncFlag::kReady2Receive && !commitment_.active());
  r.raised = true;
  r.scope = set_piece_flag ? FlagScope::kSetPiece : FlagScope::kCommitment;
  r.epoch = set_piece_flag ? referee_.episode() : commitment_.epoch();
  if (flag == SyncFlag::kFoulTaken) foul_taken_episode_ = referee_.episode();
  if (flag == SyncFlag::kPenaltyTaken) penalty_taken_episode_ = referee_.episode();
  if (flag == SyncFlag::kDynamicPassEnded && commitment_.active() &&
      IsDynamicPass(commitment_.behavior())) {
    NoteShortPassEnded();
  }
}

void WorldModel::LowerSyncFlag(SyncFlag flag) {
  if (flag == SyncFlag::kCommitted) return;
  if (flag == SyncFlag::kWeWantLongPass) {
    own_persistent_flags_.reset(flag);
    return;
  }
  raised_[static_cast<std::size_t>(flag)].raised = false;
}

SyncFlags WorldModel::OwnSyncFlags() const {
  SyncFlags out = own_persistent_flags_;
  for (int i = 0; i < kNumSyncFlags; ++i) {
    const RaisedFlag& r = raised_[static_cast<std::size_t>(i)];
    if (!r.raised) continue;
    const std::uint64_t current =
        r.scope == FlagScope::kSetPiece ? referee_.episode() : commitment_.epoch();
    if (r.epoch == current) out.set(static_cast<SyncFlag>(i));
  }
  out.set(SyncFlag::kCommitted, commitment_.active() && commitment_.sent_committed());
  return out;
}

bool WorldModel::TeammateFlagRaisedSince(const TeammateRecord& record, SyncFlag flag, Time since) {
  const Time rise = record.flag_rise[static_cast<std::size_t>(flag)];
  return record.info.sync.test(flag) && rise != kNoRise && rise >= since;
}

void WorldModel::set_we_want_long_pass(bool value) {
  own_persistent_flags_.set(SyncFlag::kWeWantLongPass, value);
}

void WorldModel::NoteShortPassEnded() {
  short_pass_done_episode_ = referee_.episode();
}

}  // namespace petrel::wisdom
