#pragma once
// Private to the GSPN analysis: the inner loops over a Ctmc's columns, with
// the rates read either from the matrix or, when the chain has at most 256
// (or 65536) distinct rates, from one- or two-byte codes into a table. The
// codes cut the bytes read per edge from 12 to 5 (or 6), and the sweeps are
// limited by memory traffic.

#include <cstdint>
#include <cstring>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"

namespace petrel::cortex::gspn_internal {

class RateCodes {
 public:
  explicit RateCodes(const Ctmc& ctmc) {
    const auto nnz = static_cast<std::size_t>(ctmc.rates.non_zeros());
    const double* values = ctmc.rates.value.data();
    // A small open-addressing dictionary of bit patterns.
    constexpr std::size_t kSlots = 1 << 17;
    std::vector<std::uint64_t> keys(kSlots);
    std::vector<std::int32_t> ids(kSlots, -1);
    std::vector<std::uint16_t> codes(nnz);
    std::uint64_t last_bits = 0;
    std::uint16_t last_code = 0;
    bool have_last = false;
    for (std::size_t k = 0; k < nnz; ++k) {
      std::uint64_t bits;
      std::memcpy(&bits, &values[k], sizeof bits);
      if (have_last && bits == last_bits) {
        codes[k] = last_code;
        continue;
      }
      std::size_t pos = static_cast<std::size_t>((bits * 0x9E3779B97F4A7C15ull) >> 47);
      while (ids[pos] >= 0 && keys[pos] != bits) pos = (pos + 1) & (kSlots - 1);
      if (ids[pos] < 0) {
        if (table_.size() == 65536) return;  // too many distinct rates: no codes
        keys[pos] = bits;
        ids[pos] = static_cast<std::int32_t>(table_.size());
        table_.push_back(values[k]);
      }
      codes[k] = static_cast<std::uint16_t>(ids[pos]);
      last_bits = bits;
      last_code = codes[k];
      have_last = true;
    }
    if (table_.size() <= 256) {
      codes8_.assign(codes.begin(), codes.end());
      width_ = 1;
    } else {
      codes16_ = std::move(codes);
      width_ = 2;
    }
  }

  /// Calls body(column_flow) for every column j in order, where column_flow
  /// is sum_i x[i] * rate(i, j) computed by @p flow(j).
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
      const std::uint16_t* c = codes16_.data();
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
  std::vector<std::uint16_t> codes16_;
  int width_ = 0;  // 0: read the matrix's values
};

}  // namespace petrel::cortex::gspn_internal
