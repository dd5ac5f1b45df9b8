#include "gspn_compiled_net.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "petrel/cortex/analysis/gspn_state_space.h"

namespace petrel::cortex::gspn_internal {

CompiledGspn::CompiledGspn(const PetriNet& net) : net_(&net), num_places_(net.num_places()) {
  capacity_.resize(static_cast<std::size_t>(num_places_));
  for (int p = 0; p < num_places_; ++p) {
    capacity_[static_cast<std::size_t>(p)] = net.place(PlaceId(p)).capacity;
    has_capacities_ = has_capacities_ || capacity_[static_cast<std::size_t>(p)] > 0;
  }
  index_of_.assign(static_cast<std::size_t>(net.num_transitions()), -1);
  for (int id = 0; id < net.num_transitions(); ++id) {
    const cortex::Transition& source = net.transition(TransitionId(id));
    Transition t{};
    t.id = id;
    t.timed = source.timed;
    t.infinite_server = source.infinite_server;
    t.priority = source.priority;
    t.weight = source.weight;
    t.expression = -1;
    t.rate = 0.0;
    if (source.timed) {
      if (source.rate.is_constant()) {
        // A constant program reads no tokens.
        t.rate = source.rate.Evaluate(static_cast<const int*>(nullptr));
      } else {
        t.expression = static_cast<int>(expressions_.size());
        expressions_.push_back(source.rate);
      }
    } else if (!(source.weight >= 0.0) || !std::isfinite(source.weight)) {
      throw GspnError("immediate transition [" + source.name + "] has weight " +
                      std::to_string(source.weight) + " (expected a finite number >= 0)");
    }
    std::map<int, int> change;
    t.in_begin = static_cast<int>(inputs_.size());
    for (ArcId a : net.arcs_of(TransitionId(id))) {
      const Arc& arc = net.arc(a);
      if (arc.kind == ArcKind::kNormal && arc.direction == ArcDirection::kPlaceToTransition) {
        inputs_.push_back({arc.place.value(), arc.weight});
        change[arc.place.value()] -= arc.weight;
      }
    }
    t.in_end = static_cast<int>(inputs_.size());
    t.inh_begin = static_cast<int>(inhibitors_.size());
    for (ArcId a : net.arcs_of(TransitionId(id))) {
      const Arc& arc = net.arc(a);
      if (arc.kind == ArcKind::kInhibitor) inhibitors_.push_back({arc.place.value(), arc.weight});
      if (arc.kind == ArcKind::kNormal && arc.direction == ArcDirection::kTransitionToPlace) {
        change[arc.place.value()] += arc.weight;
      }
    }
    t.inh_end = static_cast<int>(inhibitors_.size());
    t.d_begin = static_cast<int>(deltas_.size());
    for (const auto& [place, d] : change) {
      if (d != 0) deltas_.push_back({place, d});
    }
    t.d_end = static_cast<int>(deltas_.size());
    t.o_begin = t.o_end = 0;
    index_of_[static_cast<std::size_t>(id)] = static_cast<int>(transitions_.size());
    transitions_.push_back(t);
  }
  for (std::size_t i = 0; i < transitions_.size(); ++i) {
    (transitions_[i].timed ? timed_ : immediates_).push_back(static_cast<int>(i));
  }
  for (int i : timed_) {
    const Transition& t = transitions_[static_cast<std::size_t>(i)];
    std::uint64_t inputs = 0;
    for (int k = t.in_begin; k < t.in_end; ++k) {
      const PlaceWeight& in = inputs_[static_cast<std::size_t>(k)];
      if (in.place < 64 && in.weight > 0) inputs |= std::uint64_t{1} << in.place;
    }
    timed_inputs_.push_back(inputs);
  }
  std::stable_sort(immediates_.begin(), immediates_.end(), [this](int a, int b) {
    return transitions_[static_cast<std::size_t>(a)].priority >
           transitions_[static_cast<std::size_t>(b)].priority;
  });
}

void CompiledGspn::Fire(const Transition& t, const int* tokens, int* out) const {
  std::copy(tokens, tokens + num_places_, out);
  for (int k = t.d_begin; k < t.d_end; ++k) {
    const PlaceWeight& d = deltas_[k];
    const std::int64_t v = static_cast<std::int64_t>(out[d.place]) + d.weight;
    if (v > std::numeric_limits<int>::max()) {
      throw GspnError("place [" + net_->place(PlaceId(d.place)).name +
                      "] would exceed 2^31 - 1 tokens (the net is unbounded)");
    }
    out[d.place] = static_cast<int>(v);
  }
}

void CompiledGspn::SetCodec(const MarkingCodec& codec) {
  word_offsets_.clear();
  for (Transition& t : transitions_) {
    std::map<int, std::uint64_t> words;
    for (int k = t.d_begin; k < t.d_end; ++k) {
      const PlaceWeight& d = deltas_[k];
      int word = 0;
      int shift = 0;
      codec.Locate(d.place, &word, &shift);
      // Two's complement: adding (2^64 - |d| << shift) subtracts |d| << shift.
      const auto magnitude = static_cast<std::uint64_t>(d.weight < 0 ? -d.weight : d.weight);
      const std::uint64_t add = magnitude << shift;
      words[word] += d.weight < 0 ? ~add + 1 : add;
    }
    t.o_begin = static_cast<int>(word_offsets_.size());
    for (const auto& [word, offset] : words) word_offsets_.emplace_back(word, offset);
    t.o_end = static_cast<int>(word_offsets_.size());
  }
}

double CompiledGspn::Rate(const Transition& t, const int* tokens) const {
  double rate = t.expression < 0
                    ? t.rate
                    : expressions_[static_cast<std::size_t>(t.expression)].Evaluate(tokens);
  if (t.infinite_server) {
    int degree = std::numeric_limits<int>::max();
    for (int k = t.in_begin; k < t.in_end; ++k) {
      degree = std::min(degree, tokens[inputs_[k].place] / inputs_[k].weight);
    }
    if (t.in_begin == t.in_end) degree = 1;  // a source transition has one server
    rate *= degree;
  }
  if (!(rate >= 0.0) || !std::isfinite(rate)) {
    throw GspnError("timed transition [" + Name(t) + "] has rate " + std::to_string(rate) +
                    " (from '" + RateText(t) + "') in marking " + Format(tokens) +
                    " (expected a finite rate >= 0)");
  }
  return rate;
}

std::string CompiledGspn::RateText(const Transition& t) const {
  return net_->transition(TransitionId(t.id)).rate.text();
}

const std::string& CompiledGspn::Name(const Transition& t) const {
  return net_->transition(TransitionId(t.id)).name;
}

std::string CompiledGspn::Format(const int* tokens) const {
  Marking m(std::vector<int>(tokens, tokens + num_places_));
  return "{" + FormatMarking(*net_, m) + "}";
}

}  // namespace petrel::cortex::gspn_internal
