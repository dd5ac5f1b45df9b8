#include "petrel/cortex/label.h"

#include <cctype>

#include "petrel/cortex/action_args.h"

namespace petrel::cortex {
namespace {

constexpr std::string_view kGoalReached = "GOAL_REACHED";
constexpr std::string_view kGoalNotReached = "GOAL_NOT_REACHED";
constexpr std::string_view kNot = "NOT_";

bool IsLower(char c) {
  return c >= 'a' && c <= 'z';
}
bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

struct Prefixed {
  std::string_view prefix;
  std::string_view rest;
};

// A prefix is [a-z]+ followed by '.'; "t10.2" has none (a digit before the dot).
std::optional<Prefixed> SplitPrefix(std::string_view label) {
  std::size_t i = 0;
  while (i < label.size() && IsLower(label[i])) ++i;
  if (i == 0 || i >= label.size() || label[i] != '.') return std::nullopt;
  return Prefixed{label.substr(0, i), label.substr(i + 1)};
}

bool IsName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!IsNameChar(c)) return false;
  }
  return true;
}

// Splits "Name#suffix" (the suffix tells apart several places running the
// same thing). Returns false when either part is not a name.
bool SplitInstanceSuffix(std::string_view rest, std::string_view* name) {
  const std::size_t hash = rest.find('#');
  *name = rest.substr(0, hash);
  if (!IsName(*name)) return false;
  return hash == std::string_view::npos || IsName(rest.substr(hash + 1));
}

// "GOAL_REACHED", "GOAL_REACHED_2", "GOAL_REACHED#TakeFoul", "GOAL_REACHED1".
bool MatchesGoal(std::string_view label, std::string_view goal) {
  if (label.substr(0, goal.size()) != goal) return false;
  if (label.size() == goal.size()) return true;
  const char next = label[goal.size()];
  return next == '_' || next == '#' || IsDigit(next);
}

constexpr const char* kNameRule = "letters, digits and _, optionally followed by #suffix";

}  // namespace

LabelClass<PlaceKind> ClassifyPlaceLabel(std::string_view label) {
  LabelClass<PlaceKind> out;
  if (label == kGoalReached) {
    out.kind = PlaceKind::kGoalReached;
    out.base_name = std::string(label);
    return out;
  }
  if (label == kGoalNotReached) {
    out.kind = PlaceKind::kGoalNotReached;
    out.base_name = std::string(label);
    return out;
  }
  const std::optional<Prefixed> split = SplitPrefix(label);
  if (!split) {
    out.kind = PlaceKind::kMemory;
    out.base_name = std::string(label);
    return out;
  }
  std::string_view name;
  if (split->prefix == "action" || split->prefix == "macro" || split->prefix == "role" ||
      split->prefix == "behavior") {
    out.kind = split->prefix == "action"  ? PlaceKind::kAction
               : split->prefix == "macro" ? PlaceKind::kMacro
               : split->prefix == "role"  ? PlaceKind::kRole
                                          : PlaceKind::kBehavior;
    std::string_view rest = split->rest;
    const std::size_t open = rest.find('(');
    if (open != std::string_view::npos) {
      if (rest.back() != ')') {
        out.error = "arguments without a closing ')' in place label '" + std::string(label) + "'";
        out.expected = "action.<Name>(key=value, ...)";
      } else if (out.kind != PlaceKind::kAction) {
        out.error = std::string(PlaceKindName(out.kind)) + " place '" + std::string(label) +
                    "' has arguments";
        out.expected = "arguments on action places of primitive actions only";
      } else {
        out.arguments = std::string(rest.substr(open + 1, rest.size() - open - 2));
        try {
          (void)ParseArgList(out.arguments);
        } catch (const ArgSyntaxError& e) {
          out.error = "bad arguments in place label '" + std::string(label) + "': " + e.what();
          out.expected =
              "action.<Name>(key=value, ...) with numbers, true/false, words or "
              "\"strings\"";
        }
      }
      rest = rest.substr(0, open);
    }
    if (!SplitInstanceSuffix(rest, &name) && out.error.empty()) {
      out.error = "invalid name '" + std::string(split->rest) + "' in place label '" +
                  std::string(label) + "'";
      out.expected = kNameRule;
    }
    out.base_name = std::string(name);
    return out;
  }
  if (split->prefix == "predicate") {
    std::string_view rest = split->rest;
    out.kind = PlaceKind::kPredicate;
    if (rest.substr(0, kNot.size()) == kNot) {
      out.kind = PlaceKind::kNegatedPredicate;
      rest.remove_prefix(kNot.size());
    }
    if (!IsName(rest)) {
      out.error = "invalid predicate name '" + std::string(rest) + "' in place label '" +
                  std::string(label) + "'";
      out.expected = "predicate.<Name> or predicate.NOT_<Name> with letters, digits and _";
    }
    out.base_name = std::string(rest);
    return out;
  }
  out.kind = PlaceKind::kMemory;
  out.base_name = std::string(label);
  out.error = "unknown place prefix '" + std::string(split->prefix) + ".' in label '" +
              std::string(label) + "'";
  out.expected =
      "action.<Name>, role.<Name>, behavior.<Name>, macro.<Name>, predicate.<Name>, "
      "predicate.NOT_<Name>, or a label "
      "without prefix for a memory place";
  return out;
}

LabelClass<TransitionKind> ClassifyTransitionLabel(std::string_view label) {
  LabelClass<TransitionKind> out;
  out.base_name = std::string(label);
  if (MatchesGoal(label, kGoalReached)) {
    out.kind = TransitionKind::kGoalReached;
    return out;
  }
  if (MatchesGoal(label, kGoalNotReached)) {
    out.kind = TransitionKind::kGoalNotReached;
    return out;
  }
  const std::optional<Prefixed> split = SplitPrefix(label);
  if (!split) {
    out.kind = TransitionKind::kImmediate;
    return out;
  }
  if (split->prefix == "event") {
    out.kind = TransitionKind::kEvent;
    std::string_view name;
    if (!SplitInstanceSuffix(split->rest, &name)) {
      out.error = "invalid event name '" + std::string(split->rest) + "' in transition label '" +
                  std::string(label) + "'";
      out.expected = kNameRule;
    }
    out.base_name = std::string(name);
    return out;
  }
  out.kind = TransitionKind::kImmediate;
  out.error = "unknown transition prefix '" + std::string(split->prefix) + ".' in label '" +
              std::string(label) + "'";
  out.expected =
      "event.<Name>, GOAL_REACHED, GOAL_NOT_REACHED, or a label without prefix for an "
      "immediate transition";
  return out;
}

bool NaturalLess(std::string_view a, std::string_view b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      std::size_t i_end = i;
      std::size_t j_end = j;
      while (i_end < a.size() && IsDigit(a[i_end])) ++i_end;
      while (j_end < b.size() && IsDigit(b[j_end])) ++j_end;
      std::size_t i_start = i;
      std::size_t j_start = j;
      while (i_start + 1 < i_end && a[i_start] == '0') ++i_start;
      while (j_start + 1 < j_end && b[j_start] == '0') ++j_start;
      const std::size_t a_len = i_end - i_start;
      const std::size_t b_len = j_end - j_start;
      if (a_len != b_len) return a_len < b_len;
      const int cmp = a.substr(i_start, a_len).compare(b.substr(j_start, b_len));
      if (cmp != 0) return cmp < 0;
      i = i_end;
      j = j_end;
      continue;
    }
    if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  if (i < a.size() || j < b.size()) return j < b.size() && i >= a.size();
  return a < b;  // equal up to leading zeros: plain order keeps it strict
}

bool FiresBefore(const Transition& a, const Transition& b) {
  if (a.priority != b.priority) return a.priority > b.priority;
  if (a.name != b.name) return NaturalLess(a.name, b.name);
  return NaturalLess(a.id, b.id);
}

std::string_view PlaceKindName(PlaceKind kind) {
  switch (kind) {
    case PlaceKind::kMemory: return "memory";
    case PlaceKind::kAction: return "action";
    case PlaceKind::kRole: return "role";
    case PlaceKind::kBehavior: return "behavior";
    case PlaceKind::kPredicate: return "predicate";
    case PlaceKind::kNegatedPredicate: return "negated_predicate";
    case PlaceKind::kMacro: return "macro";
    case PlaceKind::kGoalReached: return "goal_reached";
    case PlaceKind::kGoalNotReached: return "goal_not_reached";
  }
  return "?";
}

std::string_view TransitionKindName(TransitionKind kind) {
  switch (kind) {
    case TransitionKind::kImmediate: return "immediate";
    case TransitionKind::kEvent: return "event";
    case TransitionKind::kGoalReached: return "goal_reached";
    case TransitionKind::kGoalNotReached: return "goal_not_reached";
  }
  return "?";
}

}  // namespace petrel::cortex
