// The README's pictures: scripts/render-examples renders every bundled example into a temporary
// directory with this build's grasp, and each image must match the committed one in docs/images/
// (the rasteriser is deterministic; the tolerance only absorbs a different OpenCASCADE mesh).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "grasp/model/error.h"
#include "grasp/render/png.h"
#include "support/run_program.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;

constexpr int kChannelTolerance = 24;      // a pixel differs when a channel is off by more
constexpr double kPixelTolerance = 0.005;  // of the image's pixels may differ

std::set<std::string> pngs_in(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png") names.insert(e.path().filename().string());
  }
  return names;
}

TEST(RenderExamples, CommittedPicturesMatchAFreshRendering) {
  const grasp::test::TempDir dir("grasp_render_examples");
  const fs::path source(GRASP_SOURCE_DIR);
  const fs::path fresh = dir.path() / "images";
  const grasp::test::ProgramRun r =
      grasp::test::run_program({(source / "scripts" / "render-examples").string(), "--grasp",
                                GRASP_CLI, "--out", fresh.string()},
                               dir.path());
  ASSERT_EQ(r.status, 0) << "scripts/render-examples failed:\n" << r.out << r.err;

  const fs::path committed = source / "docs" / "images";
  const std::set<std::string> made = pngs_in(fresh), kept = pngs_in(committed);
  // Other pictures may live in docs/images too: only those the script makes are checked.
  ASSERT_FALSE(made.empty());
  for (const std::string& name : made) {
    if (!kept.contains(name)) {
      ADD_FAILURE() << "docs/images/" << name << " is missing: run scripts/render-examples";
      continue;
    }
    try {
      const double differing = grasp::render::compare(
          grasp::render::read_png((fresh / name).string()),
          grasp::render::read_png((committed / name).string()), kChannelTolerance);
      EXPECT_LE(differing, kPixelTolerance)
          << "docs/images/" << name << " differs from a fresh rendering in " << differing * 100
          << "% of its pixels: run scripts/render-examples";
    } catch (const grasp::Error& e) {
      ADD_FAILURE() << e.what() << ": run scripts/render-examples";
    }
  }
}

}  // namespace
