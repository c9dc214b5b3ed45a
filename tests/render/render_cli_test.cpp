// `grasp render` as a user meets it: the PNG it writes, the highlighted step, and the one-line
// errors of docs/cli.md (exit status 2) for bad options, a step past the end and no sequence.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "grasp/render/png.h"
#include "grasp/render/raster.h"
#include "support/run_program.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using grasp::render::Image;
using grasp::render::Rgb;
using grasp::test::ProgramRun;
using grasp::test::TempDir;

std::string crate() {
  return (fs::path(GRASP_DATA_DIR) / "assemblies" / "crate.grasp.json").string();
}

ProgramRun grasp_cli(const std::vector<std::string>& args, const TempDir& dir) {
  std::vector<std::string> all = {GRASP_CLI};
  all.insert(all.end(), args.begin(), args.end());
  return grasp::test::run_program(all, dir.path());
}

int count(const Image& image, Rgb colour) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == colour ? 1 : 0;
  }
  return n;
}

// One line "grasp: error: <message>" containing `part`, and exit status 2.
void expect_usage_error(const ProgramRun& r, const std::string& part) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("grasp: error: ", 0), 0U) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

TEST(RenderCli, DrawsTheAssembledProduct) {
  const TempDir dir("grasp_render_cli");
  const std::string png = (dir.path() / "crate.png").string();
  const ProgramRun r =
      grasp_cli({"render", crate(), "--png", png, "--size", "160x120", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
  const Image image = grasp::render::read_png(png);
  ASSERT_EQ(image.width, 160);
  ASSERT_EQ(image.height, 120);
  const Rgb white{255, 255, 255};
  EXPECT_EQ(image.at(0, 0), white);  // the margin
  EXPECT_EQ(image.at(159, 119), white);
  EXPECT_NE(image.at(80, 60), white);  // the product in the middle
  EXPECT_EQ(count(image, grasp::render::kHighlightColour), 0);
  // The default size, and another view of the same product.
  const ProgramRun d = grasp_cli({"render", crate(), "--png", png, "--view", "top"}, dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const Image top = grasp::render::read_png(png);
  EXPECT_EQ(top.width, 800);
  EXPECT_EQ(top.height, 600);
}

TEST(RenderCli, HighlightsTheMovingSideOfAStep) {
  const TempDir dir("grasp_render_cli");
  std::vector<Image> steps;
  for (const char* k : {"1", "2"}) {
    const std::string png = (dir.path() / (std::string("step") + k + ".png")).string();
    const ProgramRun r =
        grasp_cli({"render", crate(), "--png", png, "--size", "200x150", "--step", k}, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    steps.push_back(grasp::render::read_png(png));
    // The rim and the trajectory are in the highlight colour.
    EXPECT_GT(count(steps.back(), grasp::render::kHighlightColour), 50) << "step " << k;
  }
  EXPECT_GT(grasp::render::compare(steps[0], steps[1], 8), 0.01);
}

TEST(RenderCli, BadOptionsAreOneLineErrors) {
  const TempDir dir("grasp_render_cli");
  const std::string png = (dir.path() / "x.png").string();
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--step", "0"}, dir),
                     "--step must be an assembly step, 1 or more, got 0");
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--step", "9"}, dir),
                     "--step 9 is past the last step: the sequence has 4 steps");
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--size", "10x10"}, dir),
                     "--size must be 16 to 4096 pixels");
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--size", "wide"}, dir),
                     "--size must be WIDTHxHEIGHT");
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--view", "sideways"}, dir),
                     "--view");
  expect_usage_error(grasp_cli({"render", crate()}, dir), "--png");
  expect_usage_error(grasp_cli({"render", crate(), "--png", png, "--up", "sideways"}, dir), "--up");
  const std::string nowhere = (dir.path() / "no" / "such" / "dir.png").string();
  expect_usage_error(grasp_cli({"render", crate(), "--png", nowhere}, dir),
                     nowhere + ": cannot open the PNG output file");
}

TEST(RenderCli, AStepNeedsASequence) {
  const TempDir dir("grasp_render_cli");
  // One part: nothing to assemble.
  const std::string obj = dir.file("one.obj",
                                   "o cube\n"
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                   "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                   "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                                   "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::string png = (dir.path() / "one.png").string();
  expect_usage_error(grasp_cli({"render", obj, "--png", png, "--step", "1"}, dir),
                     obj + ": no assembly sequence, so no step 1 to draw");
  const ProgramRun whole = grasp_cli({"render", obj, "--png", png, "--size", "64x48"}, dir);
  EXPECT_EQ(whole.status, 0) << whole.err;
}

}  // namespace
