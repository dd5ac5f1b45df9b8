#pragma once
// Private to the GSPN analysis: what the explorer and the vanishing resolver
// share: the compiled net, the current packing and the two marking tables.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "gspn_compiled_net.h"
#include "gspn_marking_table.h"
#include "petrel/cortex/analysis/gspn_state_space.h"

namespace petrel::cortex::gspn_internal {

struct ExploreContext {
  explicit ExploreContext(CompiledGspn* compiled, const std::vector<int>& bits)
      : net(compiled), codec(bits), tangible(codec.words()), vanishing(codec.words()) {
    net->SetCodec(codec);
    scratch.resize(static_cast<std::size_t>(codec.words()));
  }

  /// Packs @p tokens into `scratch`, widening places that do not fit (which
  /// re-encodes both tables).
  void Pack(const int* tokens) {
    int p;
    while ((p = codec.Pack(tokens, scratch.data())) >= 0) Widen(p, tokens[p]);
  }
  /// The tangible index of @p tokens, inserting it if new.
  std::uint32_t TangibleIndex(const int* tokens) {
    Pack(tokens);
    return InsertTangible(scratch.data());
  }
  std::uint32_t InsertTangible(const std::uint64_t* packed) {
    return InsertTangible(packed, tangible.Hash(packed));
  }
  std::uint32_t InsertTangible(const std::uint64_t* packed, std::uint64_t hash) {
    bool inserted = false;
    const std::uint32_t i = tangible.Insert(packed, hash, &inserted);
    if (inserted && (tangible.size() >= MarkingTable::kMaxStates ||
                     (max_states > 0 && tangible.size() > max_states))) {
      throw GspnError("more than " +
                      std::to_string(max_states > 0 ? max_states : MarkingTable::kMaxStates) +
                      " tangible markings (raise --max-states, or the net is unbounded)");
    }
    return i;
  }
  std::uint32_t VanishingIndex(const int* tokens, bool* inserted) {
    Pack(tokens);
    return vanishing.Insert(scratch.data(), inserted);
  }

  void Widen(int p, int value) {
    std::vector<int> bits = codec.all_bits();
    int need = 1;
    while (need < 31 && (static_cast<std::int64_t>(value) >> need) != 0) ++need;
    bits[static_cast<std::size_t>(p)] =
        std::min(31, std::max(need, 2 * bits[static_cast<std::size_t>(p)]));
    const MarkingCodec wider(bits);
    tangible.Recode(codec, wider);
    vanishing.Recode(codec, wider);
    codec = wider;
    net->SetCodec(codec);
    scratch.assign(static_cast<std::size_t>(codec.words()), 0);
    ++generation;
  }

  CompiledGspn* net;
  MarkingCodec codec;
  MarkingTable tangible;
  MarkingTable vanishing;
  std::vector<std::uint64_t> scratch;
  std::uint64_t max_states = 0;
  int generation = 0;  // bumped by every Widen()
};

}  // namespace petrel::cortex::gspn_internal
