#include "grasp/model/part_set.h"

#include <gtest/gtest.h>

#include "grasp/model/assembly.h"

namespace grasp {
namespace {

TEST(PartSet, BasicsAcrossWordBoundaries) {
  PartSet s(130);
  s.insert(0);
  s.insert(64);
  s.insert(129);
  EXPECT_EQ(s.size(), 3);
  EXPECT_EQ(s.members(), (std::vector<int>{0, 64, 129}));
  const PartSet c = s.complement();
  EXPECT_EQ(c.size(), 127);
  EXPECT_FALSE(c.contains(64));
  PartSet u = s;
  u |= c;
  EXPECT_EQ(u, PartSet::all(130));
  EXPECT_TRUE(s.is_subset_of(u));
  EXPECT_FALSE(u.is_subset_of(s));
  EXPECT_NE(s.hash(), c.hash());
  PartSet d = u;
  d -= s;
  EXPECT_EQ(d, c);
}

TEST(PartSet, OfListsItsMembers) {
  const PartSet s = PartSet::of(70, {69, 3, 3});
  EXPECT_EQ(s.universe(), 70);
  EXPECT_EQ(s.members(), (std::vector<int>{3, 69}));
  EXPECT_TRUE(PartSet::of(4, {}).empty());
}

TEST(Names, DuplicatesGetSuffixes) {
  std::vector<Part> parts(4);
  parts[0].name = "bolt";
  parts[1].name = "bolt";
  parts[2].name = "bolt-2";
  parts[3].name = "bolt";
  const auto renamed = make_names_unique(parts);
  EXPECT_EQ(parts[0].name, "bolt");
  EXPECT_EQ(parts[1].name, "bolt-3");
  EXPECT_EQ(parts[2].name, "bolt-2");
  EXPECT_EQ(parts[3].name, "bolt-4");
  EXPECT_EQ(renamed.size(), 2u);
}

}  // namespace
}  // namespace grasp

namespace grasp {
namespace {

// first() and for_each() against members(), across word boundaries.
TEST(PartSetFirst, LowestMemberAndOrderedVisitAgreeWithMembers) {
  PartSet s(200);
  EXPECT_EQ(s.first(), -1);
  for (int i : {130, 64, 199, 63, 70}) s.insert(i);
  EXPECT_EQ(s.first(), 63);
  std::vector<int> seen;
  s.for_each([&](int i) { seen.push_back(i); });
  EXPECT_EQ(seen, s.members());
  EXPECT_EQ(seen, (std::vector<int>{63, 64, 70, 130, 199}));
  s.erase(63);
  s.erase(64);
  EXPECT_EQ(s.first(), 70);
}

}  // namespace
}  // namespace grasp
