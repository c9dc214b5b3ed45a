// The up axis of the words (include/grasp/model/assembly.h, docs/cli.md "Words and the up
// axis"): its names, its parser and its unit vector.
#include "grasp/model/assembly.h"

#include <gtest/gtest.h>

#include <string>

#include "grasp/model/error.h"

namespace grasp {
namespace {

TEST(UpAxis, SignedNamesRoundTrip) {
  const struct {
    const char* name;
    UpAxis up;
  } cases[] = {{"+x", UpAxis::plus_x},  {"-x", UpAxis::minus_x}, {"+y", UpAxis::plus_y},
               {"-y", UpAxis::minus_y}, {"+z", UpAxis::plus_z},  {"-z", UpAxis::minus_z}};
  for (const auto& c : cases) {
    EXPECT_EQ(parse_up_axis(c.name), c.up) << c.name;
    EXPECT_EQ(to_string(c.up), c.name);
  }
}

TEST(UpAxis, BareLetterIsThePositiveAxis) {
  EXPECT_EQ(parse_up_axis("x"), UpAxis::plus_x);
  EXPECT_EQ(parse_up_axis("y"), UpAxis::plus_y);
  EXPECT_EQ(parse_up_axis("z"), UpAxis::plus_z);
}

TEST(UpAxis, BadNamesThrowListingTheChoices) {
  for (const char* bad : {"", "up", "Y", "+Y", "++y", "y+", "+w", " +y", "+y ", "1", "-"}) {
    try {
      (void)parse_up_axis(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'" + std::string(bad) + "'"), std::string::npos) << m;
      for (const char* choice : {"'+x'", "'-x'", "'+y'", "'-y'", "'+z'", "'-z'"})
        EXPECT_NE(m.find(choice), std::string::npos) << m;
    }
  }
}

TEST(UpAxis, UnitVectors) {
  EXPECT_EQ(up_vector(UpAxis::plus_x), Vec3(1, 0, 0));
  EXPECT_EQ(up_vector(UpAxis::minus_x), Vec3(-1, 0, 0));
  EXPECT_EQ(up_vector(UpAxis::plus_y), Vec3(0, 1, 0));
  EXPECT_EQ(up_vector(UpAxis::minus_y), Vec3(0, -1, 0));
  EXPECT_EQ(up_vector(UpAxis::plus_z), Vec3(0, 0, 1));
  EXPECT_EQ(up_vector(UpAxis::minus_z), Vec3(0, 0, -1));
}

TEST(UpAxis, AnAssemblyDeclaresNoneByDefault) { EXPECT_FALSE(Assembly{}.up.has_value()); }

}  // namespace
}  // namespace grasp
