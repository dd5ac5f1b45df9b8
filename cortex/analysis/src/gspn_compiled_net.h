#pragma once
// Private to the GSPN analysis: a PetriNet flattened into arrays for the
// state-space explorer (inputs, inhibitors, token changes, rates, weights).

#include <cstdint>
#include <string>
#include <vector>

#include "gspn_marking_table.h"
#include "petrel/cortex/net.h"
#include "petrel/cortex/rate_expression.h"

namespace petrel::cortex::gspn_internal {

class CompiledGspn {
 public:
  struct PlaceWeight {
    int place;
    int weight;  // tokens needed (inputs), inhibitor threshold, or signed change
  };
  struct Transition {
    int id;  // TransitionId value in the net
    bool timed;
    bool infinite_server;
    int priority;
    double weight;
    double rate;             // used when expression < 0
    int expression;          // index into expressions_, or -1 for a constant rate
    int in_begin, in_end;    // inputs_
    int inh_begin, inh_end;  // inhibitors_
    int d_begin, d_end;      // deltas_ (non-zero token changes)
    int o_begin, o_end;      // word_offsets_ (the changes as packed additions)
  };

  explicit CompiledGspn(const PetriNet& net);

  const PetriNet& net() const { return *net_; }
  int num_places() const { return num_places_; }
  const std::vector<Transition>& transitions() const { return transitions_; }
  /// Timed transitions (indices into transitions()).
  const std::vector<int>& timed() const { return timed_; }
  /// Per timed() transition: the bits 1 << p of its input places p < 64. A
  /// transition can be enabled only where Marked() has all of them.
  const std::vector<std::uint64_t>& timed_inputs() const { return timed_inputs_; }
  /// The bits 1 << p of the places p < 64 that hold tokens in @p tokens.
  std::uint64_t Marked(const int* tokens) const {
    std::uint64_t marked = 0;
    const int places = num_places_ < 64 ? num_places_ : 64;
    for (int p = 0; p < places; ++p) {
      marked |= static_cast<std::uint64_t>(tokens[p] != 0) << p;
    }
    return marked;
  }
  /// Immediate transitions, highest priority first (indices into transitions()).
  const std::vector<int>& immediates() const { return immediates_; }
  /// Index into transitions() of TransitionId value @p id.
  int index_of(int id) const { return index_of_[static_cast<std::size_t>(id)]; }

  bool Enabled(const Transition& t, const int* tokens) const {
    for (int k = t.in_begin; k < t.in_end; ++k) {
      if (tokens[inputs_[k].place] < inputs_[k].weight) return false;
    }
    for (int k = t.inh_begin; k < t.inh_end; ++k) {
      if (tokens[inhibitors_[k].place] >= inhibitors_[k].weight) return false;
    }
    if (has_capacities_) {
      for (int k = t.d_begin; k < t.d_end; ++k) {
        const PlaceWeight& d = deltas_[k];
        const int cap = capacity_[static_cast<std::size_t>(d.place)];
        if (d.weight > 0 && cap > 0 && tokens[d.place] + d.weight > cap) return false;
      }
    }
    return true;
  }
  /// Whether any immediate transition is enabled in @p tokens.
  bool Vanishing(const int* tokens) const {
    for (int i : immediates_) {
      if (Enabled(transitions_[static_cast<std::size_t>(i)], tokens)) return true;
    }
    return false;
  }
  /// tokens' = tokens + change of @p t. Throws GspnError on int overflow.
  void Fire(const Transition& t, const int* tokens, int* out) const;
  /// Whether the packed successor can be formed by adding word offsets: every
  /// place the firing raises still fits in its field.
  bool FitsAfterFiring(const Transition& t, const int* tokens, const MarkingCodec& codec) const {
    for (int k = t.d_begin; k < t.d_end; ++k) {
      const PlaceWeight& d = deltas_[k];
      if (d.weight > 0 &&
          (static_cast<std::int64_t>(tokens[d.place]) + d.weight) >> codec.bits(d.place)) {
        return false;
      }
    }
    return true;
  }
  /// Adds the firing of @p t to the packed marking @p packed (in place).
  /// @pre FitsAfterFiring() and word offsets computed for the current codec.
  void AddOffsets(const Transition& t, std::uint64_t* packed) const {
    for (int k = t.o_begin; k < t.o_end; ++k) {
      packed[word_offsets_[k].first] += word_offsets_[k].second;
    }
  }
  /// Recomputes the packed offsets for @p codec.
  void SetCodec(const MarkingCodec& codec);

  /// The rate of timed @p t in @p tokens, with the enabling degree applied.
  /// @pre Enabled(t, tokens). @throws GspnError if it is negative or not finite.
  double Rate(const Transition& t, const int* tokens) const;
  /// Rate() with the common case, a constant single-server rate, inline (the
  /// explorer's and the simulator's inner loops).
  double FastRate(const Transition& t, const int* tokens) const {
    return t.expression < 0 && !t.infinite_server && t.rate > 0.0 ? t.rate : Rate(t, tokens);
  }
  /// The immediate transitions that race in @p tokens: the enabled ones of the
  /// highest priority among the enabled, written to @p out (indices into
  /// transitions(), in immediates() order; room for immediates().size()).
  /// Returns how many, with their weight sum in @p weight_sum; 0 when the
  /// marking is tangible.
  std::size_t RacingImmediates(const int* tokens, int* out, double* weight_sum) const {
    std::size_t count = 0;
    double total = 0.0;
    int priority = 0;
    for (int i : immediates_) {
      const Transition& t = transitions_[static_cast<std::size_t>(i)];
      if (count > 0 && t.priority < priority) break;
      if (!Enabled(t, tokens)) continue;
      priority = t.priority;
      out[count++] = i;
      total += t.weight;
    }
    *weight_sum = total;
    return count;
  }
  /// Text of the rate for messages.
  std::string RateText(const Transition& t) const;
  /// A marking as "name=k ..." for messages.
  std::string Format(const int* tokens) const;
  /// The transition's label for messages.
  const std::string& Name(const Transition& t) const;

 private:
  const PetriNet* net_;
  int num_places_ = 0;
  bool has_capacities_ = false;
  std::vector<int> capacity_;
  std::vector<Transition> transitions_;
  std::vector<int> timed_;
  std::vector<std::uint64_t> timed_inputs_;
  std::vector<int> immediates_;
  std::vector<int> index_of_;
  std::vector<PlaceWeight> inputs_;
  std::vector<PlaceWeight> inhibitors_;
  std::vector<PlaceWeight> deltas_;
  std::vector<std::pair<int, std::uint64_t>> word_offsets_;
  std::vector<RateExpression> expressions_;
};

}  // namespace petrel::cortex::gspn_internal
