#include "grasp/model/part_set.h"

#include <bit>

namespace grasp {

PartSet PartSet::all(int universe) {
  PartSet s(universe);
  for (auto& w : s.words_) w = ~std::uint64_t{0};
  if (universe % 64 != 0) s.words_.back() = (std::uint64_t{1} << (universe % 64)) - 1;
  return s;
}

PartSet PartSet::of(int universe, std::initializer_list<int> members) {
  PartSet s(universe);
  for (int i : members) s.insert(i);
  return s;
}

int PartSet::size() const {
  int n = 0;
  for (auto w : words_) n += std::popcount(w);
  return n;
}

bool PartSet::empty() const {
  for (auto w : words_) {
    if (w != 0) return false;
  }
  return true;
}

PartSet PartSet::complement() const {
  PartSet s = all(n_);
  for (std::size_t i = 0; i < words_.size(); ++i) s.words_[i] &= ~words_[i];
  return s;
}

bool PartSet::is_subset_of(const PartSet& o) const {
  for (std::size_t i = 0; i < words_.size(); ++i) {
    if ((words_[i] & ~o.words_[i]) != 0) return false;
  }
  return true;
}

int PartSet::first() const {
  for (std::size_t i = 0; i < words_.size(); ++i)
    if (words_[i] != 0) return static_cast<int>(i * 64) + std::countr_zero(words_[i]);
  return -1;
}

std::vector<int> PartSet::members() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < words_.size(); ++i) {
    std::uint64_t w = words_[i];
    while (w != 0) {
      out.push_back(static_cast<int>(i * 64) + std::countr_zero(w));
      w &= w - 1;
    }
  }
  return out;
}

PartSet& PartSet::operator|=(const PartSet& o) {
  for (std::size_t i = 0; i < words_.size(); ++i) words_[i] |= o.words_[i];
  return *this;
}
PartSet& PartSet::operator&=(const PartSet& o) {
  for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= o.words_[i];
  return *this;
}
PartSet& PartSet::operator-=(const PartSet& o) {
  for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= ~o.words_[i];
  return *this;
}

bool operator<(const PartSet& a, const PartSet& b) {
  if (a.n_ != b.n_) return a.n_ < b.n_;
  for (std::size_t i = a.words_.size(); i-- > 0;) {
    if (a.words_[i] != b.words_[i]) return a.words_[i] < b.words_[i];
  }
  return false;
}

std::size_t PartSet::hash() const {
  // splitmix64-style mixing of every word; deterministic across platforms.
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(n_);
  for (auto w : words_) {
    std::uint64_t z = w + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    h ^= z ^ (z >> 31);
  }
  return static_cast<std::size_t>(h);
}

}  // namespace grasp
