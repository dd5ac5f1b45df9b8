#include "petrel/cortex/analysis/gspn_state_space.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "ctmc_kernels.h"
#include "gspn_compiled_net.h"
#include "gspn_explore_context.h"
#include "gspn_vanishing.h"

namespace petrel::cortex {
namespace {

using gspn_internal::CompiledGspn;
using gspn_internal::ExploreContext;
using gspn_internal::MarkingCodec;
using gspn_internal::MarkingTable;
using gspn_internal::VanishingResolver;

// Forward edges, row by row, in chunks that can be freed one by one while
// the column-major matrix is assembled. A rate is kept as a one-byte code
// (RateDictionary) while there are at most 256 distinct rates, then as a
// 16-bit code up to 65 536, else as itself; the matrix is coded the same way.
// 5 bytes per edge instead of 12, in the exploration's edges and in the
// matrix, which coexist at the peak of memory (Kanban N = 6: 111 M edges).
class EdgeStore {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;

  void Push(std::uint32_t target, double rate) {
    if (targets_.empty() || targets_.back().size() == kChunk) {
      targets_.emplace_back();
      targets_.back().reserve(kChunk);
      rates_.emplace_back();
      rates_.back().reserve(kChunk * static_cast<std::size_t>(width_));
    }
    targets_.back().push_back(target);
    std::uint64_t word = 0;
    if (width_ < 8) {
      const std::optional<std::uint16_t> code = dictionary_.Code(rate);
      if (!code) {
        Widen(8);
      } else {
        if (*code >= 256 && width_ == 1) Widen(2);
        word = *code;
      }
    }
    if (width_ == 8) std::memcpy(&word, &rate, sizeof word);
    std::vector<std::uint8_t>& chunk = rates_.back();
    if (width_ == 1) {
      chunk.push_back(static_cast<std::uint8_t>(word));
    } else {
      const std::size_t at = chunk.size();
      chunk.resize(at + static_cast<std::size_t>(width_));
      std::memcpy(chunk.data() + at, &word, static_cast<std::size_t>(width_));  // little-endian
    }
    if (++size_ > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      throw GspnError("more than 2^31 - 1 CTMC edges");
    }
  }
  std::uint64_t size() const { return size_; }

  /// Column-major rates(i, j) from rows whose entries end at row_end[i].
  RateMatrix Assemble(int n, const std::vector<std::uint32_t>& row_end) {
    RateMatrix m;
    // next[j]: where column j's next entry goes; once filled, the start of
    // column j + 1, so that shifting it by one gives the column starts.
    std::vector<int>& next = m.col_starts;
    next.assign(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& chunk : targets_) {
      for (std::uint32_t j : chunk) ++next[j + 1];
    }
    for (int j = 0; j < n; ++j) next[static_cast<std::size_t>(j) + 1] += next[j];
    const auto edges = static_cast<std::size_t>(size_);
    m.row_index.resize(edges);
    if (width_ == 1) {
      m.code8.resize(edges);
    } else if (width_ == 2) {
      m.code16.resize(edges);
    } else {
      m.value.resize(edges);
    }
    if (width_ < 8) m.table = dictionary_.table();
    int* inner = m.row_index.data();
    std::uint32_t e = 0;
    int row = 0;
    for (std::size_t c = 0; c < targets_.size(); ++c) {
      const std::uint8_t* bytes = rates_[c].data();
      for (std::size_t k = 0; k < targets_[c].size(); ++k, ++e) {
        while (row_end[static_cast<std::size_t>(row)] <= e) ++row;
        const auto pos = static_cast<std::size_t>(next[targets_[c][k]]++);
        inner[pos] = row;
        if (width_ == 1) {
          m.code8[pos] = bytes[k];
        } else if (width_ == 2) {
          std::memcpy(&m.code16[pos], bytes + 2 * k, 2);
        } else {
          std::memcpy(&m.value[pos], bytes + 8 * k, 8);
        }
      }
      std::vector<std::uint32_t>().swap(targets_[c]);
      std::vector<std::uint8_t>().swap(rates_[c]);
    }
    for (int j = n; j > 0; --j)
      next[static_cast<std::size_t>(j)] = next[static_cast<std::size_t>(j) - 1];
    next[0] = 0;
    return m;
  }

 private:
  // Re-encodes every rate so far in @p width bytes: 2 (a 16-bit code) or 8
  // (the rate itself, when a code no longer fits in 16 bits).
  void Widen(int width) {
    for (std::vector<std::uint8_t>& chunk : rates_) {
      const std::size_t count = chunk.size() / static_cast<std::size_t>(width_);
      std::vector<std::uint8_t> wider;
      wider.reserve(kChunk * static_cast<std::size_t>(width));
      wider.resize(count * static_cast<std::size_t>(width));
      for (std::size_t k = 0; k < count; ++k) {
        std::uint64_t code = 0;
        std::memcpy(&code, chunk.data() + k * static_cast<std::size_t>(width_),
                    static_cast<std::size_t>(width_));
        std::uint64_t word = code;
        if (width == 8) std::memcpy(&word, &dictionary_.table()[code], sizeof word);
        std::memcpy(wider.data() + k * static_cast<std::size_t>(width), &word,
                    static_cast<std::size_t>(width));
      }
      chunk.swap(wider);
    }
    width_ = width;
  }

  std::vector<std::vector<std::uint32_t>> targets_;
  std::vector<std::vector<std::uint8_t>> rates_;  // width_ bytes per edge
  gspn_internal::RateDictionary dictionary_;
  int width_ = 1;
  std::uint64_t size_ = 0;
};

int BitsFor(int value) {
  int bits = 1;
  while (bits < 31 && (static_cast<std::int64_t>(value) >> bits) != 0) ++bits;
  return bits;
}

}  // namespace

struct GspnStateSpace::Impl {
  explicit Impl(const PetriNet& source) : net(source), compiled(net) {}

  PetriNet net;
  CompiledGspn compiled;
  MarkingCodec codec;
  std::vector<std::uint64_t> states;  // packed tangible markings
  int words = 1;
  Ctmc ctmc;
  std::uint64_t vanishing = 0;
};

GspnStateSpace::GspnStateSpace(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GspnStateSpace::GspnStateSpace(GspnStateSpace&&) noexcept = default;
GspnStateSpace& GspnStateSpace::operator=(GspnStateSpace&&) noexcept = default;
GspnStateSpace::~GspnStateSpace() = default;

GspnStateSpace GspnStateSpace::Build(const PetriNet& net, const StateSpaceOptions& options) {
  auto impl = std::make_unique<Impl>(net);
  CompiledGspn& compiled = impl->compiled;
  const int places = compiled.num_places();

  // Start every place with the bits its initial count needs, at least the
  // bits of the largest initial count (token-conserving nets then rarely widen).
  const Marking initial = impl->net.initial_marking();
  int largest = 1;
  for (int k : initial.tokens()) largest = std::max(largest, k);
  std::vector<int> bits(static_cast<std::size_t>(places), BitsFor(largest));
  ExploreContext context(&compiled, bits);
  context.max_states = options.max_states;
  VanishingResolver resolver(&context);

  // The initial distribution (a vanishing initial marking spreads over several).
  std::vector<std::pair<std::uint32_t, double>> start;
  if (compiled.Vanishing(initial.tokens().data())) {
    const auto [first, last] = resolver.Resolve(initial.tokens().data());
    for (auto e = first; e != last; ++e) start.emplace_back(e->state, e->probability);
  } else {
    start.emplace_back(context.TangibleIndex(initial.tokens().data()), 1.0);
  }

  EdgeStore edges;
  std::vector<std::uint32_t> row_end;  // edges are at most 2^31 - 1 (EdgeStore::Push())
  std::vector<double> exit;
  std::vector<int> tokens(static_cast<std::size_t>(places));
  std::vector<int> next(static_cast<std::size_t>(places));
  std::vector<std::uint64_t> packed;
  std::vector<std::pair<std::uint32_t, double>> out;
  const auto t0 = std::chrono::steady_clock::now();
  auto last_report = t0;

  const bool has_immediates = !compiled.immediates().empty();
  const std::vector<int>& timed = compiled.timed();
  const std::vector<std::uint64_t>& timed_inputs = compiled.timed_inputs();
  std::vector<std::uint64_t> keys;  // successors found by adding offsets, words each
  std::vector<std::uint64_t> hashes;
  std::vector<double> key_rates;
  std::vector<int> key_transitions;
  for (std::uint32_t s = 0; s < context.tangible.size(); ++s) {
    auto load = [&] {
      packed.assign(context.tangible.state(s), context.tangible.state(s) + context.codec.words());
      return context.generation;
    };
    int generation = load();
    context.codec.Unpack(packed.data(), tokens.data());
    out.clear();
    keys.clear();
    hashes.clear();
    key_rates.clear();
    key_transitions.clear();
    const std::uint64_t marked = compiled.Marked(tokens.data());
    for (std::size_t u = 0; u < timed.size(); ++u) {
      if ((timed_inputs[u] & ~marked) != 0) continue;  // an input place is empty
      const int i = timed[u];
      const CompiledGspn::Transition& t = compiled.transitions()[static_cast<std::size_t>(i)];
      if (!compiled.Enabled(t, tokens.data())) continue;
      const double rate = compiled.FastRate(t, tokens.data());
      if (rate == 0.0) continue;
      if (has_immediates) {
        compiled.Fire(t, tokens.data(), next.data());
        if (compiled.Vanishing(next.data())) {
          const auto [first, last] = resolver.Resolve(next.data());
          for (auto e = first; e != last; ++e) out.emplace_back(e->state, rate * e->probability);
          continue;
        }
      }
      if (generation != context.generation) {
        // The packing changed: the keys computed so far are stale.
        generation = load();
        for (std::size_t k = 0; k < key_rates.size(); ++k) {
          const CompiledGspn::Transition& pending =
              compiled.transitions()[static_cast<std::size_t>(key_transitions[k])];
          compiled.Fire(pending, tokens.data(), next.data());
          out.emplace_back(context.TangibleIndex(next.data()), key_rates[k]);
        }
        generation = load();
        keys.clear();
        key_transitions.clear();
        hashes.clear();
        key_rates.clear();
      }
      if (compiled.FitsAfterFiring(t, tokens.data(), context.codec)) {
        const std::size_t at = keys.size();
        keys.insert(keys.end(), packed.begin(), packed.end());
        compiled.AddOffsets(t, keys.data() + at);
        hashes.push_back(context.tangible.Hash(keys.data() + at));
        context.tangible.Prefetch(hashes.back());
        key_rates.push_back(rate);
        key_transitions.push_back(i);
      } else {
        if (!has_immediates) compiled.Fire(t, tokens.data(), next.data());
        out.emplace_back(context.TangibleIndex(next.data()), rate);
      }
    }
    const std::size_t words = packed.size();
    for (std::size_t k = 0; k < key_rates.size(); ++k) {
      out.emplace_back(context.InsertTangible(keys.data() + k * words, hashes[k]), key_rates[k]);
    }
    std::sort(out.begin(), out.end());
    double sum = 0.0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].first == s) continue;  // a self-loop does not change the state
      double rate = out[k].second;
      while (k + 1 < out.size() && out[k + 1].first == out[k].first) rate += out[++k].second;
      edges.Push(out[k].first, rate);
      sum += rate;
    }
    row_end.push_back(static_cast<std::uint32_t>(edges.size()));
    exit.push_back(sum);
    if (options.progress && (s & 1023u) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_report >= std::chrono::milliseconds(options.progress_period_ms)) {
        last_report = now;
        options.progress({context.tangible.size(), s + 1ull, resolver.num_vanishing(), edges.size(),
                          std::chrono::duration<double>(now - t0).count()});
      }
    }
  }

  const int n = static_cast<int>(context.tangible.size());
  impl->vanishing = resolver.num_vanishing();
  impl->codec = context.codec;
  impl->words = context.codec.words();
  context.vanishing = MarkingTable(1);
  context.tangible.DropIndex();
  impl->states.assign(context.tangible.state(0),
                      context.tangible.state(0) + static_cast<std::size_t>(n) * impl->words);
  context.tangible = MarkingTable(1);
  exit.shrink_to_fit();  // before the peak of memory, the assembly
  row_end.shrink_to_fit();
  impl->ctmc.rates = edges.Assemble(n, row_end);
  impl->ctmc.exit_rates = std::move(exit);
  impl->ctmc.initial.assign(static_cast<std::size_t>(n), 0.0);
  for (const auto& [state, p] : start) impl->ctmc.initial[state] += p;
  return GspnStateSpace(std::move(impl));
}

const Ctmc& GspnStateSpace::ctmc() const {
  return impl_->ctmc;
}
int GspnStateSpace::num_tangible() const {
  return impl_->ctmc.num_states();
}
std::uint64_t GspnStateSpace::num_vanishing() const {
  return impl_->vanishing;
}
int GspnStateSpace::num_places() const {
  return impl_->compiled.num_places();
}

void GspnStateSpace::Tokens(int s, int* tokens) const {
  impl_->codec.Unpack(impl_->states.data() + static_cast<std::size_t>(s) * impl_->words, tokens);
}

Marking GspnStateSpace::marking(int s) const {
  Marking m(num_places());
  Tokens(s, m.mutable_tokens().data());
  return m;
}

std::vector<double> GspnStateSpace::TransitionRates(TransitionId id) const {
  const CompiledGspn& compiled = impl_->compiled;
  if (!id.is_valid() || id.value() >= impl_->net.num_transitions()) {
    throw std::invalid_argument("no transition " + std::to_string(id.value()));
  }
  const CompiledGspn::Transition& t =
      compiled.transitions()[static_cast<std::size_t>(compiled.index_of(id.value()))];
  if (!t.timed) {
    throw std::invalid_argument("transition [" + compiled.Name(t) +
                                "] is immediate: it has no firing rate in a tangible marking");
  }
  const int n = num_tangible();
  std::vector<double> rates(static_cast<std::size_t>(n));
  std::vector<int> tokens(static_cast<std::size_t>(num_places()));
  for (int s = 0; s < n; ++s) {
    Tokens(s, tokens.data());
    rates[static_cast<std::size_t>(s)] =
        compiled.Enabled(t, tokens.data()) ? compiled.Rate(t, tokens.data()) : 0.0;
  }
  return rates;
}

std::vector<int> GspnStateSpace::SweepOrder(bool always) const {
  const Ctmc& c = impl_->ctmc;
  const int n = c.num_states();
  if (n < 2) return {};
  // The packed markings compared word by word are in the marking order
  // (MarkingCodec): larger counts first.
  const auto words = static_cast<std::size_t>(impl_->words);
  const std::uint64_t* packed = impl_->states.data();
  auto before = [&](int a, int b) {
    const std::uint64_t* x = packed + static_cast<std::size_t>(a) * words;
    const std::uint64_t* y = packed + static_cast<std::size_t>(b) * words;
    for (std::size_t w = 0; w < words; ++w) {
      if (x[w] != y[w]) return x[w] > y[w];
    }
    return false;
  };
  if (!always) {
    const double against_explored =
        gspn_internal::FlowAgainst(c, [](int i, int j) { return i > j; });
    const double against_marking =
        gspn_internal::FlowAgainst(c, [&](int i, int j) { return before(j, i); });
    if (!(against_marking < 0.5 * against_explored)) return {};
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) order[static_cast<std::size_t>(s)] = s;
  std::sort(order.begin(), order.end(), before);
  return order;
}

std::size_t GspnStateSpace::memory_bytes() const {
  const Ctmc& c = impl_->ctmc;
  return impl_->states.capacity() * sizeof(std::uint64_t) +
         static_cast<std::size_t>(c.rates.non_zeros()) *
             ((!c.rates.code8.empty()    ? sizeof(std::uint8_t)
               : !c.rates.code16.empty() ? sizeof(std::uint16_t)
                                         : sizeof(double)) +
              sizeof(int)) +
         static_cast<std::size_t>(c.num_states()) * (3 * sizeof(double) + sizeof(int));
}

}  // namespace petrel::cortex
