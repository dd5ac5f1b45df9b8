#pragma once
/// @file
/// Which dynamic pass to ask for (the thesis' future work: more than one
/// behaviour per situation, chosen at run time, informed by the analysis). The
/// GSPN of Case 2 (thesis 4.2.2; cortex/nets/analysis/case2) tells situations
/// apart by 6 m squares: 2 across the width (X1, X2) by 3 along the length (Y1
/// our third, Y3 theirs). cortex/nets/analysis/pass_choice.py solves it for
/// every square of the taker and of the receiver, for a short and a long pass,
/// ahead of time (a solve takes 0.3-3.5 s, too long for a tick); a robot looks
/// the answer up when its pass starts. docs/gspn.md, "The pass choice at run time".

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::wisdom {

/// Case 2's squares, in the order X1Y1 X2Y1 X1Y2 X2Y2 X1Y3 X2Y3.
inline constexpr int kPassCells = 6;
/// "X1Y1" .. "X2Y3"; "none" outside 0..5.
const char* PassCellName(int cell);
/// The inverse of PassCellName: 0..5 for "X1Y1" .. "X2Y3", -1 for "none",
/// nullopt for any other name.
std::optional<int> ParsePassCell(std::string_view name);

/// The square of @p p: the length split in thirds from our goal line (Y1..Y3),
/// the width in halves with X2 on the taker's side: @p taker_left says the
/// taker is in the left half (y >= 0), so that the model's taker, on X2 in the
/// thesis' markings, is on X2 wherever it is. Positions off the field count
/// for the nearest square.
int PassCell(const FieldGeometry& field, const Vec2& p, bool taker_left);

/// P(the receiver has had the ball within the table's horizon after the request).
struct PassOdds {
  double short_pass = 0.0;
  double long_pass = 0.0;
};

/// The table pass_choice.py writes, read (robot::ReadPassChoiceTable).
struct PassChoiceTable {
  std::string source;      ///< the file it was read from
  double horizon_s = 0.0;  ///< the measure's horizon
  /// odds[taker cell][receiver cell].
  std::array<std::array<PassOdds, kPassCells>, kPassCells> odds{};
};

/// How a robot chooses: from the table, or always the same pass (the
/// measurements' baselines, and the thesis' tests of one pass).
enum class PassChoicePolicy : std::uint8_t { kModel, kAlwaysShort, kAlwaysLong };
/// "model", "short", "long".
const char* PassChoicePolicyName(PassChoicePolicy policy);
/// The inverse of PassChoicePolicyName(); nullopt for anything else.
std::optional<PassChoicePolicy> ParsePassChoicePolicy(std::string_view name);

/// One choice and what it was made from.
struct PassOutlook {
  bool valid = false;                                          ///< false until a choice was made
  RelationalBehavior choice = RelationalBehavior::kShortPass;  ///< kShortPass or kLongPass
  PassChoicePolicy policy = PassChoicePolicy::kModel;
  /// The table's odds of the situation; -1 when the policy did not read it
  /// (always short or long) or there is no receiver.
  double p_short = -1.0;
  double p_long = -1.0;
  int taker_cell = -1;     ///< PassCell() of the taker
  int receiver_cell = -1;  ///< PassCell() of the receiver; -1 without one
  int receiver = -1;       ///< the receiver's robot number; -1 without one
  Time at{};               ///< when it was made

  friend bool operator==(const PassOutlook& a, const PassOutlook& b) {
    return a.valid == b.valid && a.choice == b.choice && a.policy == b.policy &&
           a.p_short == b.p_short && a.p_long == b.p_long && a.taker_cell == b.taker_cell &&
           a.receiver_cell == b.receiver_cell && a.receiver == b.receiver && a.at == b.at;
  }
  friend bool operator!=(const PassOutlook& a, const PassOutlook& b) { return !(a == b); }
};

/// The choice of a taker at @p taker passing to a receiver at @p receiver (none:
/// no teammate to pass to). kModel without a table, or without a receiver, is
/// the thesis' choice, the short pass (p_short and p_long -1). A tie goes to
/// the short pass. @p table may be null.
PassOutlook ChoosePass(const PassChoiceTable* table, PassChoicePolicy policy,
                       const FieldGeometry& field, const Vec2& taker,
                       const std::optional<std::pair<int, Vec2>>& receiver, Time now);

}  // namespace petrel::wisdom
