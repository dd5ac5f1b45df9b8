#include "petrel/atlas/action_context.h"

#include "petrel/atlas/team_situation.h"
#include "petrel/wisdom/predicates_pass.h"

namespace petrel::atlas {

const wisdom::WorldInfo* TeamSituation::Teammate(int robot) const {
  for (const wisdom::WorldInfo& t : teammates) {
    if (t.robot == robot) return &t;
  }
  return nullptr;
}

std::optional<wisdom::Pose2D> TeamSituation::PartnerPose() const {
  if (!partner) return std::nullopt;
  const wisdom::WorldInfo* t = Teammate(*partner);
  if (t == nullptr) return std::nullopt;
  return t->pose;
}

void FillTeammates(const wisdom::WorldModel& world, std::vector<wisdom::WorldInfo>* out) {
  std::size_t n = 0;
  for (const auto& [number, record] : world.teammates()) {
    if (!world.IsFresh(record)) continue;
    if (n < out->size()) {
      (*out)[n] = record.info;
    } else {
      out->push_back(record.info);
    }
    ++n;
  }
  out->resize(n);
}

void FillTeamSituation(const wisdom::WorldModel& world, wisdom::PredicateMemory* memory,
                       TeamSituation* out) {
  out->goalkeeper = world.IsGoalkeeper(world.robot());
  out->role = out->goalkeeper ? wisdom::Role::kNone : wisdom::RoleOfNet(world.own().role);
  const wisdom::RefereeState& referee = world.referee();
  out->set_piece = referee.set_piece();
  out->set_piece_side = referee.set_piece_side();
  const wisdom::Commitment& c = world.commitment();
  out->partner.reset();
  if (c.active() && c.partner() >= 0) out->partner = c.partner();
  out->pass.reset();
  if (wisdom::predicates::DoingShortPass(world, memory)) {
    out->pass = wisdom::RelationalBehavior::kShortPass;
  } else if (wisdom::predicates::DoingLongPass(world, memory)) {
    out->pass = wisdom::RelationalBehavior::kLongPass;
  }
  out->thresholds = world.thresholds();
  out->postures = wisdom::PosturesOf(world, memory);
}

}  // namespace petrel::atlas
