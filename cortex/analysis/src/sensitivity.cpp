#include "petrel/cortex/analysis/sensitivity.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace petrel::cortex {

bool IsFailureLabel(const std::string& label) {
  if (label.size() >= 2 && label[0] == 'f' && std::isdigit(static_cast<unsigned char>(label[1]))) {
    return true;
  }
  std::string lower = label.substr(0, 4);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "fail";
}

std::vector<SensitivityGroup> ActionModelGroups(const ComposedNet& net) {
  std::vector<SensitivityGroup> out;
  for (const NetInstance& inst : net.instances) {
    if (inst.action.empty()) continue;
    SensitivityGroup g;
    g.name = inst.name == inst.action ? inst.action : inst.action + " (" + inst.name + ")";
    for (TransitionId t : inst.transitions) {
      const Transition& tr = net.net.transition(t);
      if (tr.timed && !IsFailureLabel(tr.name)) {
        g.transitions.push_back(t);
        g.divide.push_back(false);
      }
    }
    if (!g.transitions.empty()) out.push_back(std::move(g));
  }
  return out;
}

SensitivityGroup ParseSensitivityGroup(const ComposedNet& net, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--group '" + spec + "' is not NAME=T1,T2,...");
  }
  SensitivityGroup g;
  g.name = spec.substr(0, eq);
  std::stringstream in(spec.substr(eq + 1));
  for (std::string item; std::getline(in, item, ',');) {
    const bool divide = !item.empty() && item[0] == '/';
    const std::string name = divide ? item.substr(1) : item;
    const TransitionId t = net.FindTransition(name);
    if (!net.net.transition(t).timed) {
      throw std::invalid_argument("--group '" + g.name + "': transition '" + name +
                                  "' is immediate (only rates are scaled)");
    }
    g.transitions.push_back(t);
    g.divide.push_back(divide);
  }
  if (g.transitions.empty())
    throw std::invalid_argument("--group '" + spec + "' names no transition");
  return g;
}

namespace {

double Evaluate(const ComposedNet& net, const GspnAnalysisRequest& request) {
  const GspnAnalysisReport r = AnalyzeGspn(net, request);
  if (request.measures.empty()) return r.mean_time_to_absorption;
  if (!request.times.empty()) return r.transient.back().values.front();
  return r.steady.front();
}

std::string Decimal(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

}  // namespace

SensitivityResult AnalyzeSensitivity(const ComposedNet& net, const GspnAnalysisRequest& request,
                                     const std::vector<SensitivityGroup>& groups, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument("the scaling factor must be > 0");
  }
  if (request.measures.empty() && !request.absorption) {
    throw std::invalid_argument("nothing to rank: give a measure (or --absorption)");
  }
  GspnAnalysisRequest one = request;
  if (!one.measures.empty()) one.measures.resize(1);
  if (!one.times.empty()) one.times = {one.times.back()};
  one.steady = one.times.empty() && !one.measures.empty();
  one.absorption = one.measures.empty();
  SensitivityResult out;
  out.measure = one.measures.empty()
                    ? "mean_time_to_absorption"
                    : one.measures.front().substr(0, one.measures.front().find('='));
  out.base = Evaluate(net, one);
  for (const SensitivityGroup& g : groups) {
    ComposedNet scaled = net;
    for (std::size_t i = 0; i < g.transitions.size(); ++i) {
      const TransitionId t = g.transitions[i];
      const double f = g.divide[i] ? 1.0 / factor : factor;
      const std::string text = "(" + scaled.net.transition(t).rate.text() + ")*" + Decimal(f);
      scaled.SetRate(t, scaled.ParseRate(t, text));
    }
    SensitivityRow row;
    row.group = g.name;
    row.transitions = static_cast<int>(g.transitions.size());
    row.value = Evaluate(scaled, one);
    row.change = row.value - out.base;
    row.relative = out.base != 0.0 ? row.change / std::abs(out.base) : 0.0;
    out.rows.push_back(row);
  }
  std::stable_sort(out.rows.begin(), out.rows.end(),
                   [](const SensitivityRow& a, const SensitivityRow& b) {
                     return std::abs(a.change) > std::abs(b.change);
                   });
  return out;
}

}  // namespace petrel::cortex
