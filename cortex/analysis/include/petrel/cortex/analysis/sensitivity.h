#pragma once
/// @file
/// Sensitivity of a GSPN measure to its action models: each action model's
/// success rates are scaled by a factor in turn and the actions are ranked
/// by how much the measure moves (the analysis the thesis recommends for
/// every behaviour, 4.2.2 and 5.3).

#include <string>
#include <vector>

#include "petrel/cortex/analysis/gspn_analysis.h"
#include "petrel/cortex/analysis/net_composition.h"

namespace petrel::cortex {

/// Transitions whose rates are scaled together. `divide[i]` scales
/// transitions[i] by 1/factor instead (a failure rate made smaller).
struct SensitivityGroup {
  std::string name;
  std::vector<TransitionId> transitions;
  std::vector<bool> divide;
};

/// Whether a transition label names a failure effect of an action model:
/// `f` followed by a digit (f1, f2, ...) or starting with `fail` (any case).
bool IsFailureLabel(const std::string& label);

/// One group per action-model instance of @p net: its timed transitions
/// except the failure effects (IsFailureLabel()), named after the action.
std::vector<SensitivityGroup> ActionModelGroups(const ComposedNet& net);

/// `NAME=T1,/T2,...`: the transitions named (a leading '/' divides).
/// @throws std::invalid_argument for an unknown or immediate transition.
SensitivityGroup ParseSensitivityGroup(const ComposedNet& net, const std::string& spec);

struct SensitivityRow {
  std::string group;
  int transitions = 0;
  double value = 0.0;     ///< the measure with the group's rates scaled
  double change = 0.0;    ///< value - base
  double relative = 0.0;  ///< change / |base| (0 when base is 0)
};

struct SensitivityResult {
  std::string measure;  ///< the measure's name, or "mean_time_to_absorption"
  double base = 0.0;
  std::vector<SensitivityRow> rows;  ///< largest |change| first
};

/// Evaluates @p request's first measure at the last transient time (or in
/// steady state, or the mean time to absorption when @p request has only
/// absorption and no measure) for @p net and for @p net with each group's
/// rates multiplied by @p factor.
/// @throws std::invalid_argument if @p factor <= 0 or nothing is measured.
SensitivityResult AnalyzeSensitivity(const ComposedNet& net, const GspnAnalysisRequest& request,
                                     const std::vector<SensitivityGroup>& groups, double factor);

}  // namespace petrel::cortex
