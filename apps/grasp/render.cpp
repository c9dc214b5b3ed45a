// `grasp render FILE --png OUT`: a still image of the assembled product, or of the state after
// assembly step K with what moves in it highlighted and its trajectory drawn (docs/cli.md,
// docs/render.md). Without --step nothing is planned.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "commands.h"
#include "grasp/model/error.h"
#include "grasp/render/png.h"
#include "grasp/render/raster.h"
#include "grasp/report/animation.h"

namespace grasp::cli {
namespace {

struct ImageSize {
  int width = 0, height = 0;
};

ImageSize parse_size(const std::string& text) {
  static const std::regex pattern("([0-9]{1,5})x([0-9]{1,5})");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw UsageError("--size must be WIDTHxHEIGHT in pixels (e.g. 800x600), got '" + text + "'");
  const ImageSize size{std::stoi(m[1].str()), std::stoi(m[2].str())};
  // render() keeps about 200 bytes per pixel (3 × 3 samples): at most some 400 MB.
  if (size.width < 16 || size.height < 16 || size.width > 4096 || size.height > 4096 ||
      static_cast<long long>(size.width) * size.height > 2'100'000)
    throw UsageError(
        "--size must be 16 to 4096 pixels on a side and at most 2.1 million pixels "
        "(1920x1080 fits), got " +
        text);
  return size;
}

// Lines drawn about as thick on any image: 3 pixels at 800x600.
double line_width(const ImageSize& size) {
  return std::max(2.0, std::min(size.width, size.height) / 200.0);
}

// The lines that show step k's motion: the trajectory of its marker (animation.h), with an arrow
// head at the assembled end. A screw that turns more than one and a half times would draw a dense
// coil, so it shows as an arrow along its axis (the marker's advance) and, where it starts, one
// turn of the coil with its own arrow head: the sense of turning.
std::vector<render::Polyline> motion_lines(const SequenceAnimation& animation, int k, double width,
                                           render::Rgb colour) {
  constexpr double kShowThrough = 0.45;  // the part of a line hidden by parts, faintly
  const AnimationStep& step = animation.steps[static_cast<std::size_t>(k)];
  const Motion& m = step.motion;
  const double turns = m.type == MotionType::twist ? std::abs(step.travel / m.pitch) : 0.0;
  if (!(turns > 1.5)) {
    // Enough samples for a smooth arc or helix.
    return {{marker_trajectory(animation, k, 256), colour, width, true, kShowThrough}};
  }
  constexpr int kPerTurn = 96;
  const int samples = static_cast<int>(std::min(std::ceil(turns * kPerTurn), 1e5));
  const std::vector<Vec3> coil = marker_trajectory(animation, k, samples);
  // The axis where the step's moving side is drawn: moved by the later steps as the parts are.
  const Eigen::Isometry3d outer = part_placement(animation, step.moving.first(), k + 1.0);
  const Vec3 point = outer * m.axis_point, axis = outer.linear() * m.axis;
  auto on_axis = [&](const Vec3& p) { return Vec3(point + (p - point).dot(axis) * axis); };
  const auto one_turn = static_cast<std::ptrdiff_t>(std::lround(samples / turns)) + 1;
  return {{{on_axis(coil.front()), on_axis(coil.back())}, colour, width, true, kShowThrough},
          {std::vector<Vec3>(coil.begin(), coil.begin() + one_turn), colour, 0.7 * width, true,
           kShowThrough}};
}

}  // namespace

void add_render_command(CLI::App& app, RenderArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw the assembly, or the state after an assembly step, as a PNG image");
  add_input_file_option(*cmd, args.plan.input);
  cmd->add_option("--png", args.png, "Write the image to OUT (PNG)")->type_name("OUT")->required();
  cmd->add_option("--step", args.step,
                  "Draw the state after assembly step K (1 = the first step of the plan in "
                  "words), its moving side highlighted and its motion as an arrow; plans first. "
                  "Default: the whole product, unplanned")
      ->type_name("K");
  cmd->add_option("--view", args.view,
                  "Where the camera is, in the product's frame (--up): iso (front-right-above), "
                  "front, back, left, right, top, bottom")
      ->check(CLI::IsMember({"iso", "front", "back", "left", "right", "top", "bottom"}))
      ->capture_default_str();
  cmd->add_option("--size", args.size, "Image size in pixels")
      ->type_name("WxH")
      ->capture_default_str();
  cmd->add_option("--method", args.plan.method,
                  "With --step: how subassemblies are split (generate-test, partition or linear)")
      ->type_name("M")
      ->capture_default_str();
  cmd->add_option("--motions", args.plan.motions,
                  "With --step: the motions tried (translations, hybrid, rigid)")
      ->check(CLI::IsMember({"translations", "hybrid", "rigid"}))
      ->capture_default_str();
  cmd->add_option("--prefer", args.plan.prefer,
                  "With --step: which sequence is drawn (reorientations, depth, file-order), as "
                  "grasp plan shows it")
      ->check(CLI::IsMember({"reorientations", "depth", "file-order"}))
      ->capture_default_str();
  cmd->add_option("--up", args.plan.up,
                  "The world axis that points up: the views' frame and, with --step, the "
                  "planner's turns (default: the file's, +y for glTF/GLB, else +z)")
      ->type_name("AXIS");
  cmd->add_flag("--stable", args.plan.stable,
                "With --step: only subassemblies that stand under gravity, as grasp plan --stable");
  cmd->add_option("--base", args.plan.base, "With --step --stable: the parts a fixture holds")
      ->type_name("P,Q")
      ->delimiter(',');
  add_contact_options(*cmd, args.plan.contact);
  cmd->add_flag("--allow-interference", args.plan.allow_interference,
                "With --step: plan even when parts interpenetrate");
  cmd->add_flag("-q,--quiet", args.plan.input.quiet, "No progress line");
}

int run_render(const RenderArgs& args, const Console& console) {
  // Bad option values fail before the long load.
  const PlanRequest request = plan_request(args.plan);
  (void)contact_options(args.plan.contact);
  const ImageSize size = parse_size(args.size);
  const render::View view = render::parse_view(args.view);
  if (args.step && *args.step < 1)
    throw UsageError("--step must be an assembly step, 1 or more, got " +
                     std::to_string(*args.step));
  if (args.png.empty()) throw UsageError("--png needs a file name");
  std::ofstream out(args.png, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(args.png, "cannot open the PNG output file for writing");

  render::Scene scene;
  std::unique_ptr<PlanRun> run;
  LoadResult loaded;
  const Assembly* assembly = nullptr;
  UpAxis up = UpAxis::plus_z;
  if (!args.step) {
    loaded = load_with_progress(args.plan.input, console);
    assembly = &loaded.assembly;
    up = request.up ? *request.up : assembly->up.value_or(UpAxis::plus_z);
    for (std::size_t p = 0; p < assembly->parts.size(); ++p)
      scene.meshes.push_back({&assembly->parts[p].mesh, Eigen::Isometry3d::Identity(),
                              render::part_colour(static_cast<int>(p))});
  } else {
    run = run_planner(args.plan, request, console);
    assembly = &run->loaded.assembly;
    up = report_up_axis(*assembly, run->context);
    const int k = *args.step;
    if (run->result.sequence.empty())
      throw Error(args.plan.input.file,
                  "no assembly sequence, so no step " + std::to_string(k) + " to draw" +
                      (run->result.reason.empty() ? "" : ": " + run->result.reason));
    const SequenceAnimation animation = animate_sequence(*assembly, run->result.sequence);
    const int n = static_cast<int>(animation.steps.size());
    if (k > n)
      throw UsageError("--step " + std::to_string(k) + " is past the last step: the sequence has " +
                       std::to_string(n) + (n == 1 ? " step" : " steps"));
    const AnimationStep& step = animation.steps[static_cast<std::size_t>(k - 1)];
    for (std::size_t p = 0; p < assembly->parts.size(); ++p) {
      const int part = static_cast<int>(p);
      if (!(animation.first_step[p] < k)) continue;  // not yet brought in
      const bool moving = step.moving.contains(part);
      // What stays still is faded a little, so that the highlighted side stands out.
      scene.meshes.push_back({&assembly->parts[p].mesh, part_placement(animation, part, k),
                              render::part_colour(part), moving, moving ? 0.0 : 0.3});
    }
    scene.lines = motion_lines(animation, k - 1, line_width(size), scene.highlight);
  }

  const render::Camera camera = render::fit_camera(render::scene_points(scene), view,
                                                   view_frame(up), size.width, size.height);
  const std::vector<std::uint8_t> png =
      render::encode_png(render::render(scene, camera, size.width, size.height));
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) throw Error(args.png, "cannot write the PNG file");
  return 0;
}

}  // namespace grasp::cli
