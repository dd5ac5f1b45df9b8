#pragma once
// Private to the GSPN analysis: the dictionary of distinct rates that codes a
// chain's rates in 16 bits (RateDictionary, used by the state space's edges
// and matrix), and the inner loops over a Ctmc's columns (RateCodes), which
// read one-byte codes when the chain has at most 256 distinct rates, else the
// matrix's own codes or values. The codes cut the bytes read per edge from 12
// to 5 (or 6), and the sweeps are limited by memory traffic.

#include <algorithm>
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

class RateCodes {
 public:
  /// Reads @p ctmc's rates as stored, after coding them when it pays: one-byte
  /// codes for at most 256 distinct rates, and (with @p compress) 16-bit codes
  /// for a matrix stored as values with at most 65 536. @p ctmc must outlive this.
  explicit RateCodes(const Ctmc& ctmc, bool compress = true) {
    const RateMatrix& q = ctmc.rates;
    const auto nnz = static_cast<std::size_t>(q.non_zeros());
    if (q.coded()) {
      table_ = q.table;
      if (table_.size() <= 256) {
        codes8_.assign(q.code.begin(), q.code.end());
        width_ = 1;
      } else {
        codes16_ = q.code.data();
        width_ = 2;
      }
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
      codes8_.assign(codes.begin(), codes.end());
      width_ = 1;
    } else {
      owned16_ = std::move(codes);
      codes16_ = owned16_.data();
      width_ = 2;
    }
  }

  /// ||x Q||_inf: the largest |sum_i x[i] rate(i, j) - x[j] exit[j]|.
  double Residual(const Ctmc& ctmc, const double* x) const {
    const double* exit = ctmc.exit_rates.data();
    double worst = 0.0;
    Columns(ctmc, x, [&](int j, double flow) {
      const double r = flow - x[j] * exit[j];
      worst = std::max(worst, r < 0 ? -r : r);
    });
    return worst;
  }

  /// Calls body(j, flow) for every column j in order, where flow is
  /// sum_i x[i] * rate(i, j).
  template <class Body>
  void Columns(const Ctmc& ctmc, const double* x, Body&& body) const {
    const auto& q = ctmc.rates;
    const int n = q.size();
    const int* outer = q.col_starts.data();
    const int* inner = q.row_index.data();
    if (width_ == 1) {
      const std::uint8_t* c = codes8_.data();
      const double* t = table_.data();
      for (int j = 0; j < n; ++j) {
        double flow = 0.0;
        for (int k = outer[j]; k < outer[j + 1]; ++k) flow += x[inner[k]] * t[c[k]];
        body(j, flow);
      }
    } else if (width_ == 2) {
      const std::uint16_t* c = codes16_;
      const double* t = table_.data();
      for (int j = 0; j < n; ++j) {
        double flow = 0.0;
        for (int k = outer[j]; k < outer[j + 1]; ++k) flow += x[inner[k]] * t[c[k]];
        body(j, flow);
      }
    } else {
      const double* v = q.value.data();
      for (int j = 0; j < n; ++j) {
        double flow = 0.0;
        for (int k = outer[j]; k < outer[j + 1]; ++k) flow += x[inner[k]] * v[k];
        body(j, flow);
      }
    }
  }

 private:
  std::vector<double> table_;
  std::vector<std::uint8_t> codes8_;
  const std::uint16_t* codes16_ = nullptr;  // the matrix's codes or owned16_
  std::vector<std::uint16_t> owned16_;
  int width_ = 0;  // 0: read the matrix's values
};

}  // namespace petrel::cortex::gspn_internal
