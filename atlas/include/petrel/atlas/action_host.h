#pragma once
/// @file
/// ActionHost: where one robot's primitive actions meet its body. The body
/// writes the ActionContext the actions read (Body::Sense), every action of
/// the robot is bound to the host when registered, and the host decides whose
/// request the body carries out (Body::Actuate).
///
/// The rule when several body actions are marked in one tick: the first one
/// to step commands the whole body (base, drum and kicker). The engine steps
/// actions in tree order (down the hierarchy, in place order within a net),
/// so that is the first marked action place in tree order. The others still
/// run (their Start, Step and Stop are called and keep their own state), but
/// their requests are not applied, and each such pair is reported once in
/// conflicts(). An action that wants to share the body with another belongs in
/// one action; the team's nets mark one body action at a time (tested by the
/// scenarios).

#include <string>
#include <string_view>
#include <vector>

#include "petrel/atlas/action.h"
#include "petrel/atlas/action_context.h"

namespace petrel::atlas {

class ActionHost {
 public:
  ActionHost() = default;
  ActionHost(const ActionHost&) = delete;
  ActionHost& operator=(const ActionHost&) = delete;

  /// What the actions read this tick. The body writes the body's part; the
  /// robot writes `team` (TeamSituationOf()).
  const ActionContext& context() const { return context_; }
  ActionContext* mutable_context() { return &context_; }

  /// A new control tick: no action has made its request yet.
  void BeginTick();
  /// Where @p action makes its request this tick: the body's command if no
  /// other action did yet this tick, else a scratch output that is not applied
  /// (the pair is noted once in conflicts()). The output is reset to a stop.
  /// @param where the net path and action name, for messages.
  ActionOutput* RequestFor(const Action& action, std::string_view where);
  /// The command of this tick; nullptr when no body action stepped.
  const ActionOutput* command() const { return commanded_ ? &command_ : nullptr; }
  /// Who commands this tick ("net path:action"; empty when nobody).
  const std::string& commander() const { return commander_; }
  /// What the commander's step returned (kSucceeded when nobody commands).
  ActionStatus commander_status() const { return commander_status_; }
  /// Notes what the step that wrote @p out returned (Action::Step calls it).
  void NoteResult(const ActionOutput* out, ActionStatus status) {
    if (out == &command_) commander_status_ = status;
  }

  /// Notes that @p where failed (`note` says why); kept in failures() once per
  /// run of the action (Action::Step calls it).
  void ReportFailure(std::string_view where, const std::string& note);
  /// "A and B wanted the body in the same tick; A commanded", once per pair.
  const std::vector<std::string>& conflicts() const { return conflicts_; }
  /// "net path:action: why", in order.
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  ActionContext context_;
  ActionOutput command_;
  ActionOutput scratch_;
  bool commanded_ = false;
  std::string commander_;
  ActionStatus commander_status_ = ActionStatus::kSucceeded;
  std::vector<std::string> conflicts_;
  std::vector<std::string> failures_;
};

}  // namespace petrel::atlas
