#pragma once
// Private to the GSPN analysis: eliminates vanishing markings. A vanishing
// marking is replaced by the probability distribution over the tangible
// markings its immediate transitions lead to, computed once per marking (and
// cached) over the strongly connected components of the vanishing graph, so
// loops of immediates that can be left are solved exactly and loops that
// cannot are reported.

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gspn_explore_context.h"

namespace petrel::cortex::gspn_internal {

class VanishingResolver {
 public:
  struct Entry {
    std::uint32_t state;  // tangible index
    double probability;
  };

  explicit VanishingResolver(ExploreContext* context) : context_(context) {}

  /// The distribution over tangible indices reached from the vanishing
  /// marking @p tokens, as [first, last) into an internal pool (valid until
  /// the next call). @throws GspnError on an inescapable loop of immediates.
  std::pair<const Entry*, const Entry*> Resolve(const int* tokens);

  std::uint64_t num_vanishing() const { return context_->vanishing.size(); }

 private:
  struct Successor {
    bool tangible;
    std::uint32_t index;  // tangible or vanishing index
    double probability;
  };
  static constexpr std::uint64_t kUnresolved = ~std::uint64_t{0};

  std::vector<Successor> Successors(std::uint32_t v);
  void Grow();
  bool resolved(std::uint32_t v) const { return begin_[v] != kUnresolved; }
  void ResolveComponent(const std::vector<std::uint32_t>& members);
  void ResolveSingle(std::uint32_t v, const std::vector<Successor>& successors);
  [[noreturn]] void ThrowInescapable(const std::vector<std::uint32_t>& members);

  ExploreContext* context_;
  std::vector<std::uint64_t> begin_;  // per vanishing index: into pool_, or kUnresolved
  std::vector<std::uint64_t> end_;
  std::vector<Entry> pool_;
  // Tarjan's bookkeeping, per vanishing index.
  std::vector<std::int64_t> order_;
  std::vector<std::int64_t> low_;
  std::vector<char> on_stack_;
  std::unordered_map<std::uint32_t, std::vector<Successor>> successors_;
  std::vector<Entry> scratch_;
  std::vector<int> tokens_;
  std::vector<int> next_;
};

}  // namespace petrel::cortex::gspn_internal
