// A set of parts of an assembly, as a bitset of any size with value semantics and hashing.
//
//   grasp::PartSet s(5);  s.insert(0);  s.insert(3);
//   grasp::PartSet rest = s.complement();   // {1, 2, 4}
//   std::unordered_set<grasp::PartSet, grasp::PartSetHash> seen;
#pragma once

#include <cstddef>
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace grasp {

class PartSet {
 public:
  PartSet() = default;
  explicit PartSet(int universe) : n_(universe), words_((universe + 63) / 64, 0) {}
  static PartSet all(int universe);
  // The set of the listed parts, e.g. PartSet::of(5, {0, 3}).
  static PartSet of(int universe, std::initializer_list<int> members);

  [[nodiscard]] int universe() const { return n_; }
  [[nodiscard]] bool contains(int i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
  void insert(int i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void erase(int i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  [[nodiscard]] int size() const;
  [[nodiscard]] bool empty() const;
  [[nodiscard]] PartSet complement() const;
  [[nodiscard]] bool is_subset_of(const PartSet& o) const;
  // Whether the two sets share a member (same universe), word by word without allocating.
  [[nodiscard]] bool intersects(const PartSet& o) const {
    for (std::size_t k = 0; k < words_.size(); ++k)
      if ((words_[k] & o.words_[k]) != 0) return true;
    return false;
  }
  [[nodiscard]] std::vector<int> members() const;  // increasing
  [[nodiscard]] int first() const;                 // the lowest member; −1 when empty
  // Calls f(i) for each member i, increasing, without building a vector.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t k = 0; k < words_.size(); ++k)
      for (std::uint64_t w = words_[k]; w != 0; w &= w - 1)
        f(static_cast<int>(k * 64) + std::countr_zero(w));
  }
  PartSet& operator|=(const PartSet& o);
  PartSet& operator&=(const PartSet& o);
  PartSet& operator-=(const PartSet& o);
  friend bool operator==(const PartSet& a, const PartSet& b) = default;
  // Orders by universe, then as binary numbers with part 0 least significant.
  friend bool operator<(const PartSet& a, const PartSet& b);
  [[nodiscard]] std::size_t hash() const;

 private:
  int n_ = 0;
  std::vector<std::uint64_t> words_;
};

struct PartSetHash {
  std::size_t operator()(const PartSet& s) const { return s.hash(); }
};

}  // namespace grasp
