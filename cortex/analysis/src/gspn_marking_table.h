#pragma once
// Private to the GSPN analysis: markings packed into 64-bit words (each place
// gets as many bits as its largest count so far needs, widened on demand) and
// an open-addressing hash set of them that hands out dense indices.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace petrel::cortex::gspn_internal {

/// Where each place's count lives in a packed marking: the places in order,
/// from the top bits of word 0 down, a place that does not fit in the rest of
/// a word starting the next one. Packed markings compared word by word (word 0
/// first, unsigned) are thus in the order of their counts, place 0 most
/// significant (GspnStateSpace::SweepOrder()).
class MarkingCodec {
 public:
  MarkingCodec() = default;
  /// @p bits[p] bits for place p (each in [1, 31]).
  explicit MarkingCodec(const std::vector<int>& bits) { Layout(bits); }

  int num_places() const { return static_cast<int>(bits_.size()); }
  int words() const { return words_; }
  int bits(int p) const { return bits_[static_cast<std::size_t>(p)]; }
  const std::vector<int>& all_bits() const { return bits_; }
  void Locate(int p, int* word, int* shift) const {
    *word = word_[static_cast<std::size_t>(p)];
    *shift = shift_[static_cast<std::size_t>(p)];
  }

  /// Packs @p tokens into @p out (words() words, zeroed here). Returns the
  /// first place whose count does not fit, or -1 when all fit.
  int Pack(const int* tokens, std::uint64_t* out) const {
    std::memset(out, 0, sizeof(std::uint64_t) * static_cast<std::size_t>(words_));
    for (std::size_t p = 0; p < bits_.size(); ++p) {
      const auto v = static_cast<std::uint64_t>(tokens[p]);
      if (v >> bits_[p]) return static_cast<int>(p);
      out[word_[p]] |= v << shift_[p];
    }
    return -1;
  }

  void Unpack(const std::uint64_t* in, int* tokens) const {
    for (std::size_t p = 0; p < bits_.size(); ++p) {
      tokens[p] = static_cast<int>((in[word_[p]] >> shift_[p]) & mask_[p]);
    }
  }

 private:
  void Layout(const std::vector<int>& bits) {
    bits_ = bits;
    word_.assign(bits.size(), 0);
    shift_.assign(bits.size(), 0);
    mask_.assign(bits.size(), 0);
    int word = 0;
    int used = 0;
    for (std::size_t p = 0; p < bits.size(); ++p) {
      if (used + bits[p] > 64) {
        ++word;
        used = 0;
      }
      word_[p] = word;
      shift_[p] = 64 - used - bits[p];
      mask_[p] = (std::uint64_t{1} << bits[p]) - 1;
      used += bits[p];
    }
    words_ = bits.empty() ? 1 : word + 1;
  }

  std::vector<int> bits_;
  std::vector<int> word_;
  std::vector<int> shift_;
  std::vector<std::uint64_t> mask_;
  int words_ = 1;
};

/// Allocates blocks of 4 MB and more on 2 MB boundaries and asks Linux to
/// back them with huge pages: the marking table's slots are read at random,
/// and with 4 kB pages nearly every lookup in a table of tens of MB also
/// misses the TLB.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < 2 * kHuge) return static_cast<T*>(::operator new(bytes));
    void* p = std::aligned_alloc(kHuge, (bytes + kHuge - 1) / kHuge * kHuge);
    if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(p, (bytes + kHuge - 1) / kHuge * kHuge, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < 2 * kHuge) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

/// A set of packed markings with dense indices 0, 1, 2, ... in insertion order.
/// A slot keeps the marking itself when it fits in one word (one memory
/// access per lookup), else its hash.
class MarkingTable {
 public:
  static constexpr std::uint32_t kMaxStates = 0xFFFFFFFEu;

  explicit MarkingTable(int words) : words_(words) { slots_.assign(1024, Slot{0, kEmpty}); }

  std::uint32_t size() const { return size_; }
  int words() const { return words_; }
  const std::uint64_t* state(std::uint32_t i) const {
    return states_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(words_);
  }
  std::size_t memory_bytes() const {
    return states_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(Slot);
  }

  std::uint64_t Hash(const std::uint64_t* key) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int w = 0; w < words_; ++w) {
      std::uint64_t x = key[w] + h;
      x ^= x >> 30;
      x *= 0xBF58476D1CE4E5B9ull;
      x ^= x >> 27;
      x *= 0x94D049BB133111EBull;
      x ^= x >> 31;
      h = x;
    }
    return h;
  }
  /// Hints that @p hash will be looked up soon.
  void Prefetch(std::uint64_t hash) const {
    __builtin_prefetch(&slots_[static_cast<std::size_t>(hash) & (slots_.size() - 1)]);
  }

  /// The index of @p key, inserting it if new. @p inserted tells which.
  std::uint32_t Insert(const std::uint64_t* key, bool* inserted) {
    return Insert(key, Hash(key), inserted);
  }
  /// As above with @p hash == Hash(key).
  std::uint32_t Insert(const std::uint64_t* key, std::uint64_t hash, bool* inserted) {
    const std::size_t mask = slots_.size() - 1;
    const std::uint64_t tag = words_ == 1 ? key[0] : hash;
    std::size_t pos = static_cast<std::size_t>(hash) & mask;
    while (true) {
      const Slot& slot = slots_[pos];
      if (slot.index == kEmpty) break;
      if (slot.tag == tag && (words_ == 1 || Equal(state(slot.index), key))) {
        *inserted = false;
        return slot.index;
      }
      pos = (pos + 1) & mask;
    }
    const std::uint32_t index = size_++;
    states_.insert(states_.end(), key, key + words_);
    slots_[pos] = Slot{tag, index};
    // At most 3/4 full: linear probing then looks at 2.5 slots per hit on
    // average, mostly in the same cache line, and Kanban N = 6's 11.3 M
    // markings fit in 2^24 slots (268 MB) instead of 2^25.
    if (static_cast<std::size_t>(size_) * 4 > slots_.size() * 3) Rehash(slots_.size() * 2);
    *inserted = true;
    return index;
  }

  /// The index of @p key, or -1.
  std::int64_t Find(const std::uint64_t* key) const {
    const std::uint64_t hash = Hash(key);
    const std::uint64_t tag = words_ == 1 ? key[0] : hash;
    const std::size_t mask = slots_.size() - 1;
    std::size_t pos = static_cast<std::size_t>(hash) & mask;
    while (true) {
      const Slot& slot = slots_[pos];
      if (slot.index == kEmpty) return -1;
      if (slot.tag == tag && (words_ == 1 || Equal(state(slot.index), key))) return slot.index;
      pos = (pos + 1) & mask;
    }
  }

  /// Re-encodes every stored marking from @p from to @p to (same places).
  void Recode(const MarkingCodec& from, const MarkingCodec& to) {
    std::vector<std::uint64_t> old;
    old.swap(states_);
    const int old_words = words_;
    words_ = to.words();
    states_.reserve(static_cast<std::size_t>(size_) * static_cast<std::size_t>(words_));
    std::vector<int> tokens(static_cast<std::size_t>(from.num_places()));
    std::vector<std::uint64_t> packed(static_cast<std::size_t>(words_));
    for (std::uint32_t i = 0; i < size_; ++i) {
      from.Unpack(old.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(old_words),
                  tokens.data());
      to.Pack(tokens.data(), packed.data());
      states_.insert(states_.end(), packed.begin(), packed.end());
    }
    Rehash(slots_.size());
  }

  /// Frees the hash index (lookups are no longer possible; states stay).
  void DropIndex() {
    std::vector<Slot, HugePageAllocator<Slot>>().swap(slots_);
    states_.shrink_to_fit();
  }

 private:
  static constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
  struct Slot {
    std::uint64_t tag;  // the marking (one word) or its hash
    std::uint32_t index;
  };

  bool Equal(const std::uint64_t* a, const std::uint64_t* b) const {
    for (int w = 0; w < words_; ++w) {
      if (a[w] != b[w]) return false;
    }
    return true;
  }
  void Rehash(std::size_t capacity) {
    // The slots are rebuilt from the states: free the old ones first (the
    // largest rehash comes at the peak of the exploration's memory).
    std::vector<Slot, HugePageAllocator<Slot>>().swap(slots_);
    slots_.assign(capacity, Slot{0, kEmpty});
    const std::size_t mask = capacity - 1;
    for (std::uint32_t i = 0; i < size_; ++i) {
      const std::uint64_t h = Hash(state(i));
      std::size_t pos = static_cast<std::size_t>(h) & mask;
      while (slots_[pos].index != kEmpty) pos = (pos + 1) & mask;
      slots_[pos] = Slot{words_ == 1 ? state(i)[0] : h, i};
    }
  }

  int words_;
  std::uint32_t size_ = 0;
  std::vector<std::uint64_t> states_;
  std::vector<Slot, HugePageAllocator<Slot>> slots_;
};

}  // namespace petrel::cortex::gspn_internal
