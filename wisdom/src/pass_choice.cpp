#include "petrel/wisdom/pass_choice.h"

#include <algorithm>
#include <cmath>

namespace petrel::wisdom {

const char* PassCellName(int cell) {
  static constexpr std::array<const char*, kPassCells> kNames = {"X1Y1", "X2Y1", "X1Y2",
                                                                 "X2Y2", "X1Y3", "X2Y3"};
  return cell >= 0 && cell < kPassCells ? kNames[static_cast<std::size_t>(cell)] : "none";
}

std::optional<int> ParsePassCell(std::string_view name) {
  for (int c = -1; c < kPassCells; ++c) {
    if (name == PassCellName(c)) return c;
  }
  return std::nullopt;
}

int PassCell(const FieldGeometry& field, const Vec2& p, bool taker_left) {
  const double along = (p.x + field.half_length()) / field.length;  // 0 at our goal line
  const int row = std::clamp(static_cast<int>(std::floor(along * 3.0)), 0, 2);
  const bool left = p.y >= 0.0;
  const int column = left == taker_left ? 1 : 0;  // X2 is the taker's half
  return 2 * row + column;
}

const char* PassChoicePolicyName(PassChoicePolicy policy) {
  switch (policy) {
    case PassChoicePolicy::kModel: return "model";
    case PassChoicePolicy::kAlwaysShort: return "short";
    case PassChoicePolicy::kAlwaysLong: return "long";
  }
  return "?";
}

std::optional<PassChoicePolicy> ParsePassChoicePolicy(std::string_view name) {
  for (PassChoicePolicy p :
       {PassChoicePolicy::kModel, PassChoicePolicy::kAlwaysShort, PassChoicePolicy::kAlwaysLong}) {
    if (name == PassChoicePolicyName(p)) return p;
  }
  return std::nullopt;
}

PassOutlook ChoosePass(const PassChoiceTable* table, PassChoicePolicy policy,
                       const FieldGeometry& field, const Vec2& taker,
                       const std::optional<std::pair<int, Vec2>>& receiver, Time now) {
  PassOutlook out;
  out.valid = true;
  out.policy = policy;
  out.at = now;
  const bool taker_left = taker.y >= 0.0;
  out.taker_cell = PassCell(field, taker, taker_left);
  if (receiver) {
    out.receiver = receiver->first;
    out.receiver_cell = PassCell(field, receiver->second, taker_left);
  }
  switch (policy) {
    case PassChoicePolicy::kAlwaysShort: out.choice = RelationalBehavior::kShortPass; return out;
    case PassChoicePolicy::kAlwaysLong: out.choice = RelationalBehavior::kLongPass; return out;
    case PassChoicePolicy::kModel: break;
  }
  out.choice = RelationalBehavior::kShortPass;
  if (table == nullptr || !receiver) return out;
  const PassOdds& odds = table->odds[static_cast<std::size_t>(out.taker_cell)]
                                    [static_cast<std::size_t>(out.receiver_cell)];
  out.p_short = odds.short_pass;
  out.p_long = odds.long_pass;
  if (odds.long_pass > odds.short_pass) out.choice = RelationalBehavior::kLongPass;
  return out;
}

}  // namespace petrel::wisdom
