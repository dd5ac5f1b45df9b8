#pragma once
// Private to the GSPN analysis: the dictionary of distinct rates that codes a
// chain's rates in 8 or 16 bits (RateDictionary, used by the state space's
// edges and matrix), and the inner loops over a Ctmc's columns (RateCodes),
// which read the matrix's codes, or codes of their own for a matrix of values
// with few distinct rates, else the values. The codes cut the bytes read per
// edge from 12 to 5 (or 6), and the sweeps are limited by memory traffic.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"

namespace petrel::cortex::gspn_internal {

/// Distinct rates (by bit pattern) numbered 0, 1, ... up to 65 535.
class RateDictionary {
 public:
  RateDictionary() : keys_(kSlots), ids_(kSlots, -1) {}

  /// The code of @p rate, added if new; nullopt when 65 536 rates are known.
  std::optional<std::uint16_t> Code(double rate) {
    std::uint64_t bits;
    std::memcpy(&bits, &rate, sizeof bits);
    if (have_last_ && bits == last_bits_) return last_code_;
    std::size_t pos = static_cast<std::size_t>((bits * 0x9E3779B97F4A7C15ull) >> 47);
    while (ids_[pos] >= 0 && keys_[pos] != bits) pos = (pos + 1) & (kSlots - 1);
    if (ids_[pos] < 0) {
      if (table_.size() == 65536) return std::nullopt;
      keys_[pos] = bits;
      ids_[pos] = static_cast<std::int32_t>(table_.size());
      table_.push_back(rate);
    }
    last_bits_ = bits;
    last_code_ = static_cast<std::uint16_t>(ids_[pos]);
    have_last_ = true;
    return last_code_;
  }
  /// The rates by code.
  const std::vector<double>& table() const { return table_; }
  std::vector<double> TakeTable() { return std::move(table_); }

 private:
  static constexpr std::size_t kSlots = 1 << 17;  // open addressing, half full at most
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> ids_;
  std::vector<double> table_;
  std::uint64_t last_bits_ = 0;
  std::uint16_t last_code_ = 0;
  bool have_last_ = false;
};

/// How much of the jump chain's probability leads against an order of the
/// states, per state, estimated from every (n / 65 536)-th column: the mean
/// over those columns j of the sum of rate(i, j) / exit(i) over the edges
/// i -> j with @p after(i, j) (i comes after j). Gauss-Seidel reads the
/// previous sweep's values along those edges: the less, the fewer sweeps.
template <class After>
double FlowAgainst(const Ctmc& ctmc, After&& after) {
  const int n = ctmc.num_states();
  const int stride = std::max(1, n / 65536);
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  double against = 0.0;
  int columns = 0;
  for (int j = 0; j < n; j += stride, ++columns) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (after(i, j)) against += ctmc.rates.rate(k) / ctmc.exit_rates[static_cast<std::size_t>(i)];
    }
  }
  return columns > 0 ? against / columns : 0.0;
}

class RateCodes {
 public:
  /// Reads @p ctmc's rates as stored; a matrix of values (with @p compress)
  /// coded here when it has at most 65 536 distinct rates, in one byte for at
  /// most 256. @p ctmc must outlive this.
  explicit RateCodes(const Ctmc& ctmc, bool compress = true) {
    const RateMatrix& q = ctmc.rates;
    const auto nnz = static_cast<std::size_t>(q.non_zeros());
    if (q.coded()) {
      table_ = q.table;
      codes8_ = q.code8.empty() ? nullptr : q.code8.data();
      codes16_ = q.code16.empty() ? nullptr : q.code16.data();
      return;
    }
    if (!compress) return;
    RateDictionary dictionary;
    std::vector<std::uint16_t> codes(nnz);
    for (std::size_t k = 0; k < nnz; ++k) {
      const std::optional<std::uint16_t> code = dictionary.Code(q.value[k]);
      if (!code) return;  // too many distinct rates: read the values
      codes[k] = *code;
    }
    table_ = dictionary.TakeTable();
    if (table_.size() <= 256) {
      owned8_.assign(codes.begin(), codes.end());
      codes8_ = owned8_.data();
    } else {
      owned16_ = std::move(codes);
      codes16_ = owned16_.data();
    }
  }

  /// ||x Q||_inf over columns [first, last) (all by default): the largest
  /// |sum_i x[i] rate(i, j) - x[j] exit[j]|.
  double Residual(const Ctmc& ctmc, const double* x, int first = 0, int last = -1) const {
    const double* exit = ctmc.exit_rates.data();
    double worst = 0.0;
    Columns(
        ctmc, x,
        [&](int j, double flow) {
          const double r = flow - x[j] * exit[j];
          worst = std::max(worst, r < 0 ? -r : r);
        },
        first, last);
    return worst;
  }

  /// Calls body(j, flow) for every column j of [first, last) (all by default)
  /// in order, where flow is sum_i x[i] * rate(i, j).
  template <class Body>
  void Columns(const Ctmc& ctmc, const double* x, Body&& body, int first = 0, int last = -1) const {
    if (last < 0) last = ctmc.num_states();
    const int* outer = ctmc.rates.col_starts.data();
    const int* inner = ctmc.rates.row_index.data();
    WithRates(ctmc, [&](auto rate) {
      for (int j = first; j < last; ++j) {
        body(j, Flow<false>(outer, inner, rate, x, x, 0, 0, j));
      }
    });
  }

  /// What Sweep() did: the largest relative change |new - old| / |new| of a
  /// value (0 where the new value is 0) and the sum of the new values.
  struct SweepResult {
    double change = 0.0;
    double sum = 0.0;
  };

  /// One Gauss-Seidel pass (SOR with @p omega) over columns [first, last):
  /// x[j] = (1 - omega) x[j] + omega flow(j) / exit(j) in order, in place,
  /// where flow(j) reads x[i] for the rows i in [first, last) (the values of
  /// this pass where i < j) and @p outside[i] for the others (@p outside may
  /// be x: the plain Gauss-Seidel sweep of the whole chain).
  SweepResult Sweep(const Ctmc& ctmc, double* x, const double* outside, double omega, int first,
                    int last) const {
    const int* outer = ctmc.rates.col_starts.data();
    const int* inner = ctmc.rates.row_index.data();
    const double* exit = ctmc.exit_rates.data();
    SweepResult r;
    WithRates(ctmc, [&](auto rate) {
      r = outside == x ? SweepWith<false>(outer, inner, rate, exit, x, outside, omega, first, last)
                       : SweepWith<true>(outer, inner, rate, exit, x, outside, omega, first, last);
    });
    return r;
  }

 private:
  /// sum_i x[i] * rate(i, j), with kSplit x[i] read from @p outside for the
  /// rows i outside [first, last).
  template <bool kSplit, class Rate>
  static double Flow(const int* outer, const int* inner, const Rate& rate, const double* x,
                     const double* outside, int first, int last, int j) {
    double flow = 0.0;
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      flow += (!kSplit || (i >= first && i < last) ? x[i] : outside[i]) * rate(k);
    }
    return flow;
  }

  template <bool kSplit, class Rate>
  static SweepResult SweepWith(const int* outer, const int* inner, const Rate& rate,
                               const double* exit, double* x, const double* outside, double omega,
                               int first, int last) {
    // Locals, not the caller's: they stay in registers.
    double change = 0.0;
    double sum = 0.0;
    for (int j = first; j < last; ++j) {
      double v = Flow<kSplit>(outer, inner, rate, x, outside, first, last, j) / exit[j];
      if (omega != 1.0) v = (1.0 - omega) * x[j] + omega * v;
      // Relative to the new value; over-relaxation can make it negative for a
      // sweep, which must count as a change (not as none).
      if (v != 0.0) change = std::max(change, std::abs(v - x[j]) / std::abs(v));
      x[j] = v;
      sum += v;
    }
    return {change, sum};
  }

  /// Calls f(rate) with rate(k) the rate of edge k, read as stored here.
  template <class F>
  void WithRates(const Ctmc& ctmc, F&& f) const {
    const double* t = table_.data();
    if (codes8_ != nullptr) {
      const std::uint8_t* c = codes8_;
      f([t, c](int k) { return t[c[k]]; });
    } else if (codes16_ != nullptr) {
      const std::uint16_t* c = codes16_;
      f([t, c](int k) { return t[c[k]]; });
    } else {
      const double* v = ctmc.rates.value.data();
      f([v](int k) { return v[k]; });
    }
  }

  std::vector<double> table_;
  // The matrix's codes or the owned ones; neither: read the matrix's values.
  const std::uint8_t* codes8_ = nullptr;
  const std::uint16_t* codes16_ = nullptr;
  std::vector<std::uint8_t> owned8_;
  std::vector<std::uint16_t> owned16_;
};

}  // namespace petrel::cortex::gspn_internal
