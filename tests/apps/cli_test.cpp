// The command-line program as a user meets it: exit statuses, one-line error messages that name
// the file and the problem, warnings, and the `contacts --json` contract of docs/design.md on the
// three-part "simple assembly" of the thesis (App. A, figs. A.1 and A.4).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/cad_files.h"
#include "support/files.h"
#include "support/soup.h"
#include "support/voxels.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int status = -1;  // exit status, or -1 when the program did not exit normally (a crash)
  std::string out, err;
};

// Runs the CLI with `args`, capturing standard output and standard error separately; standard
// input is a pipe holding `input` (then closed), or /dev/null.
RunResult run_cli(const std::vector<std::string>& args, const std::string& input = {}) {
  int out_pipe[2], err_pipe[2], in_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0 || pipe(in_pipe) != 0)
    throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1], in_pipe[0], in_pipe[1]}) {
    posix_spawn_file_actions_addclose(&actions, fd);
  }
  std::vector<std::string> argv_strings = {GRASP_CLI};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, GRASP_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  close(in_pipe[0]);
  // The answers fit in the pipe's buffer (a few lines), so writing them first cannot stall.
  if (spawned == 0 && !input.empty() &&
      write(in_pipe[1], input.data(), input.size()) != static_cast<ssize_t>(input.size())) {
    close(in_pipe[1]);
    throw std::runtime_error("cannot write the child's standard input");
  }
  close(in_pipe[1]);
  if (spawned != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    throw std::runtime_error(std::string("cannot start ") + GRASP_CLI);
  }
  RunResult r;
  // Read both pipes as data comes, so that neither can fill up and stall the child.
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      char buf[4096];
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      result.push_back(text.substr(start));
      break;
    }
    result.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return result;
}

std::string cli_data(const std::string& name) {
  return (fs::path(GRASP_TEST_DATA_DIR) / "cli" / name).string();
}

std::string simple_assembly() {
  return (fs::path(GRASP_DATA_DIR) / "assemblies" / "simple.grasp.json").string();
}

using grasp::test::read_bytes;
using grasp::test::TempDir;

// Bytes that are no file format: a fixed linear congruential sequence, so the test is the same
// on every run. 1000 bytes is no whole number of binary-STL records (84 + 50 n).
std::string garbage(std::size_t size) {
  std::string s(size, '\0');
  std::uint32_t x = 12345;
  for (char& c : s) {
    x = x * 1664525U + 1013904223U;
    c = static_cast<char>(x >> 24);
  }
  s[0] = '\x7f';  // not "solid" (ASCII STL) nor "ply"
  return s;
}

// Exit status `status` and exactly one line "grasp: error: ..." on standard error that contains
// the given fragments; nothing on standard output.
void expect_error(const RunResult& r, int status, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.status, status) << "stderr: " << r.err;
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(err.size(), 1U) << "stderr: " << r.err;
  EXPECT_EQ(err[0].rfind("grasp: error: ", 0), 0U) << err[0];
  EXPECT_EQ(r.err.back(), '\n');
  for (const std::string& f : fragments) EXPECT_NE(err[0].find(f), std::string::npos) << err[0];
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
}

// Bad input: exit status 2 and the one line.
void expect_bad_input(const RunResult& r, const std::vector<std::string>& fragments) {
  expect_error(r, 2, fragments);
}

void expect_matches(const std::string& text, const std::string& pattern) {
  EXPECT_TRUE(std::regex_search(text, std::regex(pattern, std::regex::icase)))
      << "'" << text << "' does not match /" << pattern << "/";
}

// ---- bad input --------------------------------------------------------------------------------

TEST(CliBadInput, MissingFile) {
  const std::string file = cli_data("no_such_model.obj");
  for (const char* cmd : {"info", "contacts"}) {
    const RunResult r = run_cli({cmd, file});
    expect_bad_input(r, {file});
    expect_matches(r.err, "no such file");
  }
}

TEST(CliBadInput, UnknownExtension) {
  const std::string file = cli_data("notes.xyz");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file, ".xyz"});
  expect_matches(r.err, "unknown file type");
}

TEST(CliBadInput, MalformedJsonNamesLineAndColumn) {
  // The missing comma is on line 4 of the file.
  const std::string file = cli_data("malformed.grasp.json");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file});
  expect_matches(r.err, "(line 4, column [0-9]+|:4:[0-9]+)");
}

TEST(CliBadInput, UnknownPrimitive) {
  const std::string file = cli_data("unknown_primitive.grasp.json");
  const RunResult r = run_cli({"info", file});
  expect_bad_input(r, {file, "pyramid", "lid"});
}

TEST(CliBadInput, DuplicatePartNamesInAssemblyDescription) {
  const std::string file = cli_data("duplicate_names.grasp.json");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file, "block"});
  expect_matches(r.err, "duplicate|twice|more than once|already");
}

TEST(CliBadInput, EmptyMesh) {
  const std::string file = cli_data("empty.obj");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file});
  expect_matches(r.err, "empty|no (triangles|faces|mesh|geometry)");
}

TEST(CliBadInput, NanCoordinates) {
  const std::string file = cli_data("nan.obj");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file});
  expect_matches(r.err, "NaN|non-finite|not a number");
}

TEST(CliBadInput, SolidWithoutFaces) {
  const std::string file = cli_data("empty_solid.brep");
  const RunResult r = run_cli({"contacts", file});
  expect_bad_input(r, {file});
  expect_matches(r.err, "no face|empty|no solid|no geometry|no triangles");
}

TEST(CliBadInput, BinaryGarbageWithMeshExtension) {
  const TempDir dir("grasp_cli_test");
  for (const char* name : {"garbage.stl", "garbage.ply", "garbage.obj"}) {
    const std::string file = dir.file(name, garbage(1000));
    const RunResult r = run_cli({"contacts", file});
    SCOPED_TRACE(name);
    expect_bad_input(r, {file});
  }
}

TEST(CliBadInput, NegativeTolerance) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"contacts", simple_assembly(), "--tolerance=-1"},
        std::vector<std::string>{"contacts", simple_assembly(), "--tolerance", "-1"},
        std::vector<std::string>{"contacts", simple_assembly(), "--tolerance", "0"}}) {
    const RunResult r = run_cli(args);
    SCOPED_TRACE(args.back());
    expect_bad_input(r, {"--tolerance"});
  }
}

TEST(CliBadInput, NotANumberTolerance) {
  const RunResult r = run_cli({"contacts", simple_assembly(), "--tolerance", "small"});
  expect_bad_input(r, {"--tolerance"});
}

TEST(CliBadInput, UsageErrorsExitTwo) {
  expect_bad_input(run_cli({}), {});                          // no command
  expect_bad_input(run_cli({"frobnicate"}), {"frobnicate"});  // unknown command
  expect_bad_input(run_cli({"contacts"}), {"FILE"});          // missing FILE
  expect_bad_input(run_cli({"contacts", simple_assembly(), "--no-such-option"}),
                   {"--no-such-option"});
  expect_bad_input(run_cli({"contacts", simple_assembly(), "--threads", "-3"}), {"--threads"});
}

TEST(CliBadInput, UnknownPartsPolicy) {
  for (const char* cmd : {"info", "contacts", "plan"}) {
    SCOPED_TRACE(cmd);
    expect_bad_input(run_cli({cmd, simple_assembly(), "--parts", "solids"}), {"--parts", "solids"});
  }
}

// --parts on a BREP file of loose solids: [0,10]^3 and [5,15]x[0,10]^2 overlap, a third box is
// apart. auto: the overlapping two are one part (2 parts); bodies: 3; components: 1.
TEST(CliParts, PolicyChoosesWhatAPartIs) {
  const TempDir dir("grasp_cli_parts");
  const fs::path file = dir.path() / "loose.brep";
  grasp::test::write_brep_boxes(file, {{"", {0, 0, 0}, {10, 10, 10}},
                                       {"", {5, 0, 0}, {15, 10, 10}},
                                       {"", {30, 0, 0}, {40, 10, 10}}});
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, ": 2 parts"},
      {{"--parts", "auto"}, ": 2 parts"},
      {{"--parts", "bodies"}, ": 3 parts"},
      {{"--parts=components"}, ": 1 part\n"}};
  for (const auto& [extra, expected] : cases) {
    std::vector<std::string> args = {"info", file.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_cli(args);
    SCOPED_TRACE(extra.empty() ? std::string("(default)") : extra.back());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  }
}

TEST(CliBadInput, UnwritableJsonOutput) {
  const std::string out = (fs::path(GRASP_TEST_DATA_DIR) / "cli" / "no_dir" / "out.json").string();
  const RunResult r = run_cli({"contacts", simple_assembly(), "--json", out});
  EXPECT_EQ(r.status, 2);
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(err.size(), 1U) << r.err;
  EXPECT_NE(err[0].find(out), std::string::npos) << err[0];
}

// ---- warnings ---------------------------------------------------------------------------------

TEST(CliWarnings, OpenMeshWarnsAndSucceeds) {
  const std::string file = cli_data("open_box.obj");
  const RunResult r = run_cli({"contacts", file});
  EXPECT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(err.size(), 1U) << r.err;
  EXPECT_EQ(err[0].rfind("grasp: warning: ", 0), 0U) << err[0];
  EXPECT_NE(err[0].find("open_box"), std::string::npos) << err[0];
  expect_matches(err[0], "open");
  // One part, so no links; the report still appears.
  EXPECT_NE(r.out.find("1 part, 0 links"), std::string::npos) << r.out;
}

TEST(CliWarnings, RepairedMeshIsOneWarningPerPart) {
  // A unit box written as a surface modeller writes it: every triangle front and back. The
  // loader drops the 12 backs and says so, once, for the part.
  const TempDir dir("grasp_cli_test");
  const fs::path file = dir.path() / "double.obj";
  std::ofstream(file) << grasp::test::soup_obj(
      {{"box", grasp::test::soup(grasp::test::box_quads({0, 0, 0}, {1, 1, 1}))}});
  const RunResult r = run_cli({"contacts", file.string(), "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(err.size(), 1U) << r.err;
  EXPECT_EQ(err[0], "grasp: warning: " + file.string() +
                        ": part 'box' repaired: 12 back-to-back duplicate faces dropped");
}

TEST(CliWarnings, InterferingPartsAreNamedWithDepth) {
  // Two boxes overlapping by 0.25 along x: interference, reported; the contacts still print.
  const TempDir dir("grasp_cli_test");
  const std::string box_a =
      "o left\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
      "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  std::string box_b = box_a;
  box_b.replace(box_b.find("left"), 4, "right");
  // The second box is 1 × 0.5 × 0.5, moved to x in [0.75, 1.75], y and z in [0.25, 0.75]: it
  // enters the first by 0.25 along x, and its corners inside the first are 0.25 from every face.
  std::string shifted;
  for (const std::string& line : lines(box_b)) {
    if (line.rfind("v ", 0) == 0) {
      double x = 0, y = 0, z = 0;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
      shifted += "v " + std::to_string(x + 0.75) + " " + std::to_string(0.25 + 0.5 * y) + " " +
                 std::to_string(0.25 + 0.5 * z) + "\n";
    } else {
      shifted += line + "\n";
    }
  }
  fs::create_directory(dir.path() / "pair");
  std::ofstream(dir.path() / "pair" / "left.obj") << box_a;
  std::ofstream(dir.path() / "pair" / "right.obj") << shifted;
  // --quiet keeps a slow build's progress line out; warnings are printed regardless.
  const RunResult r = run_cli({"contacts", (dir.path() / "pair").string(), "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(err.size(), 1U) << r.err;
  EXPECT_EQ(err[0].rfind("grasp: warning: ", 0), 0U) << err[0];
  EXPECT_NE(err[0].find("'left'"), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("'right'"), std::string::npos) << err[0];
  // The depth is an estimate from the meshes: within (0, 0.25] plus rounding of the print.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err[0], m, std::regex("by about ([0-9.eE+-]+)"))) << err[0];
  const double depth = std::stod(m[1].str());
  EXPECT_GT(depth, 0.0);
  EXPECT_LE(depth, 0.25 + 1e-3);
  EXPECT_NE(r.out.find("2 parts"), std::string::npos) << r.out;
}

// ---- the simple assembly (thesis fig. A.4) ---------------------------------------------------

nlohmann::json contacts_json(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"contacts", simple_assembly(), "--json", "-", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);  // throws (failing the test) unless stdout is only JSON
}

bool near(const nlohmann::json& v, std::initializer_list<double> expected, double eps) {
  if (!v.is_array() || v.size() != expected.size()) return false;
  std::size_t k = 0;
  for (double e : expected) {
    if (std::abs(v[k++].get<double>() - e) > eps) return false;
  }
  return true;
}

TEST(CliContacts, JsonOnStdoutWordsOnStderr) {
  const RunResult r = run_cli({"contacts", simple_assembly(), "--json", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.err.find("threaded contact"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("block2 (part 1)"), std::string::npos) << r.err;
}

TEST(CliContacts, SimpleAssemblyMatchesThesisFigureA4) {
  const nlohmann::json j = contacts_json();
  EXPECT_EQ(j["parts"], nlohmann::json::array({"block1", "block2", "peg"}));
  EXPECT_GT(j["tolerance"].get<double>(), 0.0);
  const nlohmann::json& links = j["links"];
  // block1–block2 and block2–peg; block1 and the peg are 30 apart (peg top z = 20, block1 z = 50).
  ASSERT_EQ(links.size(), 2U) << links.dump();

  // block1 sits on block2: one planar contact, the 100 × 100 square z = 50, seen from block1
  // (the link's first part) with the outward normal of its bottom face, −z.
  const nlohmann::json& top = links[0];
  EXPECT_EQ(top["parts"], nlohmann::json::array({0, 1}));
  ASSERT_EQ(top["contacts"].size(), 1U) << top.dump();
  const nlohmann::json& face = top["contacts"][0];
  EXPECT_EQ(face["type"], "planar");
  EXPECT_TRUE(near(face["normal"], {0, 0, -1}, 1e-9)) << face["normal"];
  EXPECT_NEAR(face["area"].get<double>(), 100.0 * 100.0, 1e-6);
  // The hull is the square's four corners (±50, ±50, 50).
  ASSERT_EQ(face["points"].size(), 4U) << face.dump();
  for (const nlohmann::json& p : face["points"]) {
    EXPECT_NEAR(std::abs(p[0].get<double>()), 50.0, 1e-9);
    EXPECT_NEAR(std::abs(p[1].get<double>()), 50.0, 1e-9);
    EXPECT_NEAR(p[2].get<double>(), 50.0, 1e-9);
  }
  // Two point-plane constraints (one per part moving) at each hull vertex (thesis §3.1.2).
  EXPECT_EQ(top["constraints"], 8);

  // The peg in block2's blind hole: the threaded side (declared at (20, 0, 20), pitch 0.2) and
  // the peg's end against the bottom of the hole at x = 0.
  const nlohmann::json& peg = links[1];
  EXPECT_EQ(peg["parts"], nlohmann::json::array({1, 2}));
  ASSERT_EQ(peg["contacts"].size(), 2U) << peg.dump();
  const nlohmann::json* thread = nullptr;
  const nlohmann::json* end = nullptr;
  for (const nlohmann::json& c : peg["contacts"]) {
    if (c["type"] == "threaded") thread = &c;
    if (c["type"] == "planar") end = &c;
  }
  ASSERT_NE(thread, nullptr) << peg.dump();
  ASSERT_NE(end, nullptr) << peg.dump();
  const nlohmann::json& axis = (*thread)["axis"];
  EXPECT_TRUE(near(axis, {1, 0, 0}, 1e-9) || near(axis, {-1, 0, 0}, 1e-9)) << axis;
  EXPECT_NEAR((*thread)["axis_point"][1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR((*thread)["axis_point"][2].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR((*thread)["radius"].get<double>(), 20.0, 1e-6);
  EXPECT_NEAR((*thread)["pitch"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ((*thread)["hand"], "right");
  EXPECT_EQ((*thread)["shaft"], 2);
  // The shared axial interval is the depth of the hole, x in [0, 50], on the axis.
  ASSERT_EQ((*thread)["points"].size(), 2U);
  std::vector<double> xs;
  for (const nlohmann::json& p : (*thread)["points"]) {
    xs.push_back(p[0].get<double>());
    EXPECT_NEAR(p[1].get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(p[2].get<double>(), 0.0, 1e-9);
  }
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 0.0, 1e-6);
  EXPECT_NEAR(xs[1], 50.0, 1e-6);
  // The bottom of the hole faces +x out of block2's material (x < 0 there).
  EXPECT_TRUE(near((*end)["normal"], {1, 0, 0}, 1e-9)) << (*end)["normal"];
  for (const nlohmann::json& p : (*end)["points"]) {
    EXPECT_NEAR(p[0].get<double>(), 0.0, 1e-9);
    EXPECT_LE(std::hypot(p[1].get<double>(), p[2].get<double>()), 20.0 + 1e-6);
  }
  // A disc of radius 20, as a polygon inscribed in the circle: a little under π·20².
  const double disc = 3.141592653589793 * 400.0;
  EXPECT_LE((*end)["area"].get<double>(), disc + 1e-6);
  EXPECT_GE((*end)["area"].get<double>(), 0.95 * disc);
}

TEST(CliContacts, TextListsEachLinkUnderBothParts) {
  const RunResult r = run_cli({"contacts", simple_assembly()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> out = lines(r.out);
  ASSERT_FALSE(out.empty());
  expect_matches(out[0], "^[^:]+: 3 parts, 2 links, [0-9]+ point-plane constraints \\(tolerance ");
  const auto at = [&](const std::string& s) {
    return std::find(out.begin(), out.end(), s) - out.begin();
  };
  const auto block1 = at("block1 (part 0)"), block2 = at("block2 (part 1)"),
             peg = at("peg (part 2)");
  ASSERT_LT(block1, block2);
  ASSERT_LT(block2, peg);
  ASSERT_LT(peg, static_cast<long>(out.size()));
  // Under block1 the face normal is block1's (−z); under block2 it is block2's (+z).
  EXPECT_EQ(out[block1 + 1].rfind("  block2: planar contact, normal (0, 0, -1)", 0), 0U) << r.out;
  std::string under_block2, under_peg;
  for (auto k = block2 + 1; k < peg; ++k) under_block2 += out[k] + "\n";
  for (auto k = peg + 1; k < static_cast<long>(out.size()); ++k) under_peg += out[k] + "\n";
  EXPECT_NE(under_block2.find("block1: planar contact, normal (0, 0, 1)"), std::string::npos)
      << under_block2;
  EXPECT_NE(under_block2.find("threaded contact"), std::string::npos) << under_block2;
  EXPECT_NE(under_block2.find("pitch 0.2 right-hand"), std::string::npos) << under_block2;
  EXPECT_NE(under_block2.find("peg inside"), std::string::npos) << under_block2;
  EXPECT_NE(under_block2.find("normal (1, 0, 0)"), std::string::npos) << under_block2;
  EXPECT_NE(under_peg.find("block2: "), std::string::npos) << under_peg;
  EXPECT_NE(under_peg.find("normal (-1, 0, 0)"), std::string::npos) << under_peg;
  EXPECT_NE(under_peg.find("shaft"), std::string::npos) << under_peg;
  EXPECT_EQ(under_peg.find("block1"), std::string::npos) << under_peg;
}

// The crate's connection graph as a picture: 5 parts, its 6 links (tests/contact/examples_test),
// the screws' links labelled threaded.
TEST(CliContacts, DotPictureOfTheConnectionGraph) {
  const TempDir dir("grasp_cli_test");
  const std::string dot = (dir.path() / "crate.dot").string();
  const std::string crate_file =
      (fs::path(GRASP_DATA_DIR) / "assemblies" / "crate.grasp.json").string();
  const RunResult r = run_cli({"contacts", crate_file, "--dot", dot, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_bytes(dot);
  EXPECT_EQ(text.rfind("graph \"crate\" {", 0), 0U) << text;
  std::size_t edges = 0;
  for (std::size_t at = 0; (at = text.find(" -- ", at)) != std::string::npos; ++at) ++edges;
  EXPECT_EQ(edges, 6U) << text;
  EXPECT_NE(text.find("p0 -- p3 [label=\"threaded, planar\"]"), std::string::npos) << text;
  EXPECT_NE(text.find("p4 [label=\"screw2\"]"), std::string::npos) << text;
}

TEST(CliContacts, JsonToFileAndWordsToStdout) {
  const TempDir dir("grasp_cli_test");
  const std::string file = (dir.path() / "graph.json").string();
  const RunResult r = run_cli({"contacts", simple_assembly(), "--json", file});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("threaded contact"), std::string::npos) << r.out;
  const std::string text = read_bytes(file);
  const RunResult to_stdout = run_cli({"contacts", simple_assembly(), "--json", "-", "-q"});
  EXPECT_EQ(text, to_stdout.out);
}

TEST(CliContacts, DeterministicJson) {
  const std::vector<std::string> base = {"contacts", simple_assembly(), "--json", "-", "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args);
  };
  const RunResult first = with({});
  const RunResult second = with({});
  const RunResult one = with({"--threads", "1"});
  const RunResult two = with({"--threads", "2"});
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_FALSE(first.out.empty());
  EXPECT_EQ(first.out, second.out);
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(first.out, one.out);
  // Tidy numbers: no negative zero, no floating-point dust like 1e-17.
  EXPECT_EQ(first.out.find("-0,"), std::string::npos) << first.out;
  EXPECT_EQ(first.out.find("-0]"), std::string::npos) << first.out;
  EXPECT_FALSE(std::regex_search(first.out, std::regex("e-1[0-9]"))) << first.out;
}

TEST(CliContacts, ToleranceIsUsedAndReported) {
  const nlohmann::json j = contacts_json({"--tolerance", "0.01"});
  EXPECT_DOUBLE_EQ(j["tolerance"].get<double>(), 0.01);
}

// ---- info, help, version ---------------------------------------------------------------------

TEST(CliInfo, SimpleAssembly) {
  const RunResult r = run_cli({"info", simple_assembly()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("3 parts"), std::string::npos) << r.out;
  for (const char* name : {"block1 (part 0)", "block2 (part 1)", "peg (part 2)"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
  }
  // block1 is an exact box: six planar faces; block2 and the peg have a cylindrical face each.
  EXPECT_NE(r.out.find("6 faces: 6 planar"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 cylindrical"), std::string::npos) << r.out;
  // Assembly box: block2 from −50, the peg out to x = 100, block1 up to z = 100.
  EXPECT_NE(r.out.find("assembly box: (-50, -50, -50) to (100, 50, 100)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("threaded contact through (20, 0, 20), pitch 0.2, right-hand"),
            std::string::npos)
      << r.out;
  // Only the peg is symmetric (App. A.2): its cylinder and both end discs share the x axis;
  // the blocks have planar faces of three directions.
  EXPECT_NE(r.out.find("symmetric about the axis (1, 0, 0) through (0, 0, 0)"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("symmetric"), r.out.rfind("symmetric")) << r.out;
}

TEST(CliInfo, MeshFacesComeFromFacets) {
  const RunResult r = run_cli({"info", cli_data("open_box.obj")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("10 triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 faces: 5 planar, all from facets"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("box (0, 0, 0) to (1, 1, 1)"), std::string::npos) << r.out;
}

TEST(CliHelp, EveryCommandHasHelp) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, std::vector<std::string>{"info", "--help"},
        std::vector<std::string>{"contacts", "--help"}}) {
    const RunResult r = run_cli(args);
    SCOPED_TRACE(args.front());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  const RunResult contacts = run_cli({"contacts", "--help"});
  for (const char* option : {"--json", "--tolerance", "--threads", "--quiet"}) {
    EXPECT_NE(contacts.out.find(option), std::string::npos) << contacts.out;
  }
}

TEST(CliHelp, Version) {
  const RunResult r = run_cli({"--version"});
  EXPECT_EQ(r.status, 0);
  expect_matches(r.out, "^grasp [0-9]+\\.[0-9]+\\.[0-9]+\n$");
}

// ---- grasp plan (thesis ch. 3; docs/design.md "plan --json") ------------------------------------

std::string crate() {
  return (fs::path(GRASP_DATA_DIR) / "assemblies" / "crate.grasp.json").string();
}

nlohmann::json plan_json(const std::vector<std::string>& args, const std::string& input = {}) {
  std::vector<std::string> all = {"plan"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--json", "-", "--quiet"});
  const RunResult r = run_cli(all, input);
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);  // throws (failing the test) unless stdout is only JSON
}

std::vector<int> sorted_union(const nlohmann::json& a, const nlohmann::json& b) {
  std::vector<int> out;
  for (const auto& v : a) out.push_back(v.get<int>());
  for (const auto& v : b) out.push_back(v.get<int>());
  std::sort(out.begin(), out.end());
  return out;
}

// The contract, field by field, on the crate (10 nodes, 6 arcs, 2 trees: derived by hand in
// tests/plan/geometric_plan_test.cpp).
TEST(CliPlan, CrateJsonFollowsTheContract) {
  const nlohmann::json j = plan_json({crate()});
  EXPECT_EQ(j["assembly"], "crate");
  EXPECT_EQ(j["parts"], nlohmann::json({"box", "cargo", "lid", "screw1", "screw2"}));
  EXPECT_EQ(j["method"], "generate-test");
  const nlohmann::json& nodes = j["graph"]["nodes"];
  ASSERT_EQ(nodes.size(), 10U);
  EXPECT_EQ(nodes[0], nlohmann::json({0, 1, 2, 3, 4}));  // node 0 is the whole assembly
  for (const auto& n : nodes) EXPECT_TRUE(std::is_sorted(n.begin(), n.end())) << n;
  const nlohmann::json& arcs = j["graph"]["arcs"];
  ASSERT_EQ(arcs.size(), 6U);
  for (const auto& a : arcs) {
    // moving ∪ still is the arc's node, disjointly.
    EXPECT_EQ(sorted_union(a["moving"], a["still"]),
              nodes[a["node"].get<std::size_t>()].get<std::vector<int>>())
        << a;
    const std::string type = a["motion"]["type"];
    if (type == "translation") {
      EXPECT_EQ(a["motion"]["direction"].size(), 3U);
    } else {
      EXPECT_EQ(type, "twist") << a;
      EXPECT_EQ(a["motion"]["axis"], nlohmann::json({-1, 0, 0}));
      EXPECT_EQ(a["motion"]["pitch"], 1);
      EXPECT_EQ(a["motion"]["axis_point"].size(), 3U);
    }
  }
  EXPECT_EQ(j["counts"], nlohmann::json({{"nodes", 10}, {"arcs", 6}, {"trees", "2"}}));
  // The sequence: first removal first; screw2, screw1, lid, cargo (§1.2 read backwards).
  const nlohmann::json& seq = j["sequence"];
  ASSERT_EQ(seq.size(), 4U);
  EXPECT_EQ(seq[0]["moving"], nlohmann::json::array({4}));
  EXPECT_EQ(seq[1]["moving"], nlohmann::json::array({3}));
  EXPECT_EQ(seq[2]["moving"], nlohmann::json::array({2}));
  EXPECT_EQ(seq[3]["moving"], nlohmann::json::array({1}));
  EXPECT_EQ(seq[3]["still"], nlohmann::json::array({0}));
  EXPECT_FALSE(j.contains("reason"));
  for (const char* k : {"seconds", "geometric_calls", "sweeps", "sweep_cache_hits",
                        "separable_calls", "path_queries", "candidates"}) {
    EXPECT_TRUE(j["stats"].contains(k)) << k;
  }
  EXPECT_EQ(j["stats"]["separable_calls"], j["stats"]["candidates"]);
  EXPECT_EQ(j["stats"]["path_queries"], 0);
}

TEST(CliPlan, WordsInAssemblyOrder) {
  // --quiet: a slow (sanitizer) build would otherwise show the progress line of a long load.
  const RunResult r = run_cli({"plan", crate(), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> out = lines(r.out);
  ASSERT_GE(out.size(), 7U) << r.out;
  EXPECT_EQ(out[0], "Assembly sequence for crate (5 parts, 4 steps):");
  // Each step names the parts of the still side it touches (README: the cargo sits in the box;
  // the lid's top plate lies on the box's walls and its left plate against the box's open
  // end, clear of the cargo; each screw's head bears on the lid's left plate and its shank
  // passes through it into the box floor).
  expect_matches(out[1],
                 "^  1\\. Add cargo to box \\(1 part assembled so far\\), from (the left|above)");
  expect_matches(out[2], "^  2\\. Add lid to box \\(2 parts assembled so far\\), from ");
  EXPECT_EQ(out[3],
            "  3. Screw screw1 into box and lid (3 parts assembled so far), from the left (-x) "
            "(twist about x through (0, 15, 5), pitch 1).");
  expect_matches(
      out[4],
      "^  4\\. Screw screw2 into box and lid \\(4 parts assembled so far\\), from the left");
  // Both trees (the screws' two orders) cost the same: no turn, no subassembly, depth 4.
  EXPECT_EQ(out[5],
            "Chosen for fewest reorientations (--prefer reorientations): 0 reorientations, 0 "
            "subassembly operations, depth 4.");
  expect_matches(out[6],
                 "^AND/OR graph: 10 nodes, 6 AND-arcs, 2 AND-trees\\. [0-9]+ SEPARABLE calls");
}

// --stable: a column of three blocks (part0 at the bottom) stands only while it is built from the
// bottom up: taking part0 away would leave the other two without support (refused once, at the
// root), so the one sequence takes part2 off first. Upside down (--up -z) the order turns round.
TEST(CliPlan, StableKeepsOnlySubassembliesThatStand) {
  const TempDir dir("grasp_cli_stable");
  grasp::test::VoxelAssembly v;
  v.dims = {1, 1, 3};
  v.owner = {0, 1, 2};
  v.parts = 3;
  const std::string column = dir.file("column.obj", grasp::test::to_obj(v));
  const RunResult r = run_cli({"plan", column, "--stable", "--json", "-", "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["stability"]["base"], nlohmann::json::array({0}));
  EXPECT_EQ(j["stability"]["gravity"], nlohmann::json::array({0, 0, -1}));
  EXPECT_EQ(j["stability"]["refused"], 1);
  ASSERT_EQ(j["sequence"].size(), 2U);
  EXPECT_EQ(j["sequence"][0]["moving"], nlohmann::json::array({2}));
  EXPECT_EQ(j["counts"]["trees"], "1");
  const RunResult w = run_cli({"plan", column, "--stable", "--method", "linear", "-q"});
  ASSERT_EQ(w.status, 0) << w.err;
  expect_matches(w.out, "\nStability \\(--stable, gravity along -z\\): held by part0; 1 feasible "
                        "operation refused because a side would not stand\\.\n");
  const RunResult down = run_cli({"plan", column, "--stable", "--up", "-z", "--json", "-", "-q"});
  ASSERT_EQ(down.status, 0) << down.err;
  const nlohmann::json d = nlohmann::json::parse(down.out);
  EXPECT_EQ(d["stability"]["base"], nlohmann::json::array({2}));
  ASSERT_EQ(d["sequence"].size(), 2U);
  // The first split takes part0 (now on top) from the other two, whichever side moves.
  const nlohmann::json first = d["sequence"][0];
  EXPECT_TRUE((first["moving"] == nlohmann::json::array({0}) &&
               first["still"] == nlohmann::json::array({1, 2})) ||
              (first["moving"] == nlohmann::json::array({1, 2}) &&
               first["still"] == nlohmann::json::array({0})))
      << first;
  // Held by the top block alone nothing stands: the product is reported, and why no sequence.
  const RunResult top = run_cli({"plan", column, "--stable", "--base", "part2", "--json", "-"});
  ASSERT_EQ(top.status, 0) << top.err;
  const nlohmann::json t = nlohmann::json::parse(top.out);
  EXPECT_TRUE(t["sequence"].empty());
  EXPECT_NE(t["reason"].get<std::string>().find(
                "cannot be taken apart so that both sides stand (--stable): taking part"),
            std::string::npos)
      << t["reason"];
  EXPECT_NE(top.err.find("the assembled product itself does not stand: part0 and part1"),
            std::string::npos)
      << top.err;
  expect_bad_input(run_cli({"plan", column, "--stable", "--base", "part9"}),
                   {"--base: no part 'part9'", "'part1'"});
  expect_bad_input(run_cli({"plan", column, "--base", "part0"}), {"--stable"});
}

// --prefer picks the cost; the JSON's "cost" reports the chosen tree's. The simple assembly's
// two trees: block1 up then the peg unscrewed along +x, or the peg first; both a chain of two
// single-part steps (no turn: only one step is vertical), so the cost is the same.
TEST(CliPlan, PreferSelectsTheCostAndTheJsonReportsIt) {
  for (const char* prefer : {"reorientations", "depth", "file-order"}) {
    const nlohmann::json j = plan_json({simple_assembly(), "--prefer", prefer});
    EXPECT_EQ(j["cost"], nlohmann::json({{"prefer", prefer},
                                         {"reorientations", 0},
                                         {"subassembly_operations", 0},
                                         {"depth", 2}}))
        << prefer;
  }
  const RunResult bad = run_cli({"plan", simple_assembly(), "--prefer", "fastest"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--prefer"), std::string::npos) << bad.err;
  // No sequence, no cost.
  const nlohmann::json none = plan_json({simple_assembly(), "--motions", "translations"});
  EXPECT_FALSE(none.contains("cost"));
}

TEST(CliPlan, ThreadedPegNeedsTwists) {
  const nlohmann::json hybrid = plan_json({simple_assembly(), "--motions", "hybrid"});
  bool twist = false;
  for (const auto& op : hybrid["sequence"]) twist = twist || op["motion"]["type"] == "twist";
  EXPECT_TRUE(twist);
  const nlohmann::json translations = plan_json({simple_assembly(), "--motions", "translations"});
  EXPECT_TRUE(translations["sequence"].empty());
  EXPECT_EQ(translations["counts"]["trees"], "0");
  EXPECT_FALSE(translations["reason"].get<std::string>().empty());
  const RunResult words = run_cli({"plan", simple_assembly(), "--motions", "translations"});
  EXPECT_EQ(words.status, 0);
  expect_matches(words.out,
                 "^No assembly sequence for simple: block2 and peg cannot be taken apart");
}

TEST(CliPlan, GraphOneStopsAtTheFirstTree) {
  const nlohmann::json j = plan_json({crate(), "--graph", "one"});
  EXPECT_EQ(j["counts"]["trees"], "1");
  EXPECT_EQ(j["sequence"].size(), 4U);
  EXPECT_LE(j["counts"]["arcs"].get<int>(), 4);
}

TEST(CliPlan, DotPictureHasABoxPerNodeAndADotPerArc) {
  const TempDir dir("grasp_cli_test");
  const std::string dot = (dir.path() / "crate.dot").string();
  const RunResult r = run_cli({"plan", crate(), "--dot", dot, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_bytes(dot);
  EXPECT_EQ(text.rfind("digraph \"crate\" {", 0), 0U) << text;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; ++at) ++n;
    return n;
  };
  EXPECT_EQ(count("shape=point"), 6U);
  EXPECT_EQ(count("[label=\"box\\ncargo\\nlid\\nscrew1\\nscrew2\"]"), 1U);
  EXPECT_EQ(count("arrowhead=none"), 6U);
  EXPECT_EQ(text.back(), '\n');
}

// The data element of an HTML report, parsed ("<\/" is JSON's "\/").
nlohmann::json report_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"grasp-data\">";
  const std::size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  if (begin == std::string::npos) return {};
  const std::size_t from = begin + open.size();
  const std::size_t end = page.find("</script>", from);
  return nlohmann::json::parse(page.substr(from, end - from));
}

// --html writes one page holding the same plan as --json, the crate's four steps in assembly
// order (the reverse of the JSON's sequence) with their words, and the script; no network
// address appears in it (it must open offline).
TEST(CliPlan, HtmlReportHoldsThePlanAndTheSteps) {
  const TempDir dir("grasp_cli_test");
  const std::string html = (dir.path() / "crate.html").string();
  const std::string json = (dir.path() / "crate.json").string();
  const RunResult r = run_cli({"plan", crate(), "--html", html, "--json", json, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = read_bytes(html);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0U);
  // No address to load from: only the XML namespace names of the DOM (w3.org) look like one.
  const std::string addresses =
      std::regex_replace(page, std::regex("http://www\\.w3\\.org/[0-9]{4}/[a-z]+"), "");
  EXPECT_EQ(addresses.find("https://"), std::string::npos);
  EXPECT_EQ(addresses.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  const nlohmann::json d = report_data(page);
  nlohmann::json plan = nlohmann::json::parse(read_bytes(json));
  EXPECT_EQ(d["kind"], "plan");
  EXPECT_EQ(d["inputs"]["command"].get<std::string>().rfind("grasp plan ", 0), 0U);
  nlohmann::json embedded = d["plan"];
  embedded.erase("stats");
  plan.erase("stats");
  EXPECT_EQ(embedded, plan);
  const auto& steps = d["animation"]["steps"];
  ASSERT_EQ(steps.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(steps[k]["moving"], plan["sequence"][3 - k]["moving"]) << k;
    EXPECT_EQ(steps[k]["operation"], 3 - k);
  }
  // The words of README's crate sequence, step by step.
  EXPECT_EQ(steps[0]["words"].get<std::string>().rfind("Add cargo to box", 0), 0U);
  EXPECT_EQ(steps[3]["words"].get<std::string>().rfind("Screw screw2 into box and lid", 0), 0U);
  EXPECT_EQ(d["parts"].size(), 5U);
}

TEST(CliContacts, HtmlReportHoldsTheConnectionGraph) {
  const TempDir dir("grasp_cli_test");
  const std::string html = (dir.path() / "crate.html").string();
  const RunResult r = run_cli({"contacts", crate(), "--html", html, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json d = report_data(read_bytes(html));
  EXPECT_EQ(d["kind"], "contacts");
  EXPECT_TRUE(d["plan"].is_null());
  EXPECT_EQ(d["contacts"]["parts"].size(), 5U);
  EXPECT_FALSE(d["contacts"]["links"].empty());
}

TEST(CliPlan, HtmlNeedsAWritableFile) {
  expect_bad_input(run_cli({"plan", crate(), "--html", "-"}), {"--html"});
  expect_bad_input(run_cli({"contacts", crate(), "--html", "-"}), {"--html"});
  expect_bad_input(run_cli({"plan", crate(), "--html", "/nonexistent-dir/r.html"}),
                   {"/nonexistent-dir/r.html"});
}

// Recorded answers: the cargo, locally free in {box, cargo, lid} but swept into the lid, is
// declared movable: one node ({box, lid}) and two arcs more, 4 trees (see
// tests/plan/geometric_plan_test.cpp for the derivation).
TEST(CliPlan, AnswersFileChangesTheGraph) {
  const TempDir dir("grasp_cli_test");
  const std::string answers = dir.file(
      "answers.json", R"([{"first": ["cargo"], "second": ["box", "lid"], "answer": "movable"}])");
  const nlohmann::json j = plan_json({crate(), "--path-planner", "answers=" + answers});
  EXPECT_EQ(j["counts"], nlohmann::json({{"nodes", 11}, {"arcs", 8}, {"trees", "4"}}));
  int unspecified = 0;
  for (const auto& a : j["graph"]["arcs"]) unspecified += a["motion"]["type"] == "unspecified";
  EXPECT_EQ(unspecified, 1);
  EXPECT_GE(j["stats"]["path_queries"].get<int>(), 1);
  // A bad answers file is bad input, named.
  const std::string bad =
      dir.file("bad.json", R"([{"first": ["hat"], "second": ["box"], "answer": "movable"}])");
  expect_bad_input(run_cli({"plan", crate(), "--path-planner", "answers=" + bad, "--quiet"}),
                   {"bad.json", "hat"});
}

// A person answers through a pipe: a typo is asked again, "movable" is taken, and at the end of
// input the remaining questions are answered "not known" without asking. The first question
// is the whole crate's first locally free, swept-blocked candidate: the cargo against the rest.
TEST(CliPlan, AskReadsAnswersFromAPipe) {
  std::vector<std::string> args = {"plan", crate(), "--path-planner", "ask", "--json", "-"};
  const RunResult r = run_cli(args, "mvable\nmovable\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NE(r.err.find("first:  cargo\n  second: box, lid, screw1, screw2"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("Please answer"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("end of input"), std::string::npos) << r.err;
  // One answer "movable": the cargo leaves the whole crate by an unspecified path.
  int unspecified = 0;
  for (const auto& a : j["graph"]["arcs"]) {
    if (a["motion"]["type"] != "unspecified") continue;
    ++unspecified;
    EXPECT_EQ(a["node"], 0);
    EXPECT_EQ(a["moving"], nlohmann::json::array({1}));
  }
  EXPECT_EQ(unspecified, 1);
}

TEST(CliPlan, RefusesInterferingPartsByName) {
  const TempDir dir("grasp_cli_test");
  fs::create_directory(dir.path() / "pair");
  const std::string cube =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
      "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  std::string shifted;
  for (const std::string& line : lines(cube)) {
    double x = 0, y = 0, z = 0;
    if (std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3) {
      shifted +=
          "v " + std::to_string(x + 0.5) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    } else {
      shifted += line + "\n";
    }
  }
  std::ofstream(dir.path() / "pair" / "left.obj") << "o left\n" << cube;
  std::ofstream(dir.path() / "pair" / "right.obj") << "o right\n" << shifted;
  const std::string pair = (dir.path() / "pair").string();
  // Refused as invalid, not unreadable: exit status 3, the one line naming the pair.
  expect_error(run_cli({"plan", pair, "--quiet"}), 3,
               {"grasp: error: " + pair + ": 'left' and 'right' interpenetrate by about 0.5",
                "--allow-interference"});
  const RunResult allowed = run_cli({"plan", pair, "--allow-interference"});
  EXPECT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_NE(allowed.err.find("grasp: warning: "), std::string::npos) << allowed.err;
  EXPECT_NE(allowed.err.find("'left' and 'right'"), std::string::npos) << allowed.err;
}

// A face OpenCASCADE's mesher cannot mesh (support/broken_faces.h) no longer refuses the file:
// box [0,10]^3 has its side y = 0 on a surface collapsed to a point; it is meshed from its
// boundary, with a warning naming the file, the part and the face, and the box [0,10]x[-10,0]x
// [0,10] standing against that side is in planar contact with it. The boxes are loose solids
// sharing a face, so --parts bodies keeps them apart.
TEST(CliWarnings, FaceTheMesherCannotMeshIsRecoveredWithAWarning) {
  const TempDir dir("grasp_cli_test");
  const fs::path file = dir.path() / "broken.brep";
  grasp::test::write_brep_boxes_with_broken_face(
      file, {{"", {0, 0, 0}, {10, 10, 10}}, {"", {0, -10, 0}, {10, 0, 10}}}, 0, 3);
  const RunResult r = run_cli({"contacts", file.string(), "--parts", "bodies", "--json", "-"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> err = lines(r.err);
  const std::string warning =
      "grasp: warning: " + file.string() + ": part 'broken': BRepMesh left faces without "
      "triangles; face 3 of 6 (a B-spline surface) meshed flat from its boundary";
  ASSERT_TRUE(std::any_of(err.begin(), err.end(),
                          [&](const std::string& l) { return l.rfind(warning, 0) == 0; }))
      << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["links"].size(), 1U) << r.out;
  EXPECT_EQ(j["links"][0]["parts"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["links"][0]["contacts"][0]["type"], "planar");
  EXPECT_NEAR(j["links"][0]["contacts"][0]["area"].get<double>(), 100.0, 1e-6);

  const RunResult planned = run_cli({"plan", file.string(), "--parts", "bodies", "--quiet"});
  EXPECT_EQ(planned.status, 0) << planned.err;
  EXPECT_NE(planned.out.find("Assembly sequence"), std::string::npos) << planned.out;
}

// A thread declared where no cylindrical contact is: warned by number and point, then ignored.
TEST(CliPlan, MisplacedThreadIsWarned) {
  const TempDir dir("grasp_cli_test");
  std::string text = read_bytes(simple_assembly());
  const std::string good = "\"point\": [20, 0, 20]";
  ASSERT_NE(text.find(good), std::string::npos);
  text.replace(text.find(good), good.size(), "\"point\": [20, 0, 35]");
  const std::string file = dir.file("moved.grasp.json", text);
  const RunResult r = run_cli({"plan", file, "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("grasp: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("thread declaration 1 at (20, 0, 35) lies on no cylindrical contact"),
            std::string::npos)
      << r.err;
  // Without its thread the peg is a smooth pin and slides out.
  EXPECT_NE(r.out.find("Add peg"), std::string::npos) << r.out;
}

TEST(CliPlan, BadOptionsAreUsageErrors) {
  expect_bad_input(run_cli({"plan", crate(), "--motions", "wiggle"}), {"--motions"});
  expect_bad_input(run_cli({"plan", crate(), "--graph", "some"}), {"--graph"});
  expect_bad_input(run_cli({"plan", crate(), "--method", "sweepline"}),
                   {"sweepline", "partition", "generate-test"});
  expect_bad_input(run_cli({"plan", crate(), "--method", "partition", "--motions", "rigid"}),
                   {"--method partition", "--motions rigid", "generate-test"});
  expect_bad_input(run_cli({"plan", crate(), "--path-planner", "oracle", "--quiet"}),
                   {"oracle", "ask"});
  expect_bad_input(run_cli({"plan", crate(), "--tolerance", "-1"}), {"--tolerance"});
  const RunResult help = run_cli({"plan", "--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"--method", "--motions", "--connected", "--no-connected", "--graph",
                             "--path-planner", "--json", "--dot", "--allow-interference"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

TEST(CliPlan, DeterministicJsonApartFromTimes) {
  nlohmann::json a = plan_json({crate()});
  nlohmann::json b = plan_json({crate(), "--threads", "1"});
  a.erase("stats");
  b.erase("stats");
  EXPECT_EQ(a.dump(), b.dump());
}

// ---- grasp plan --up (docs/cli.md "Words and the up axis") -------------------------------------

std::string stacked_y() {
  return (fs::path(GRASP_TEST_DATA_DIR) / "mesh" / "stacked_y.gltf").string();
}

// The words without the summary line's time ("..., 0.005 s.").
std::vector<std::string> words_without_time(const RunResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<std::string> out = lines(r.out);
  if (!out.empty())
    out.back() = std::regex_replace(out.back(), std::regex("[^ ]+ m?s\\.$"), "T s.");
  return out;
}

// The crate's four removals are all along -x (README): with +y up, +x is still "right", so the
// words stay; with -x up the open left side is the top, and every part comes from above.
TEST(CliPlan, UpChangesTheCratesWords) {
  const std::vector<std::string> plain = words_without_time(run_cli({"plan", crate(), "--quiet"}));
  ASSERT_EQ(plain.size(), 7U);
  EXPECT_EQ(plain[1],
            "  1. Add cargo to box (1 part assembled so far), from the left (-x) (translation "
            "along +x).");
  EXPECT_EQ(words_without_time(run_cli({"plan", crate(), "--up", "+z", "--quiet"})), plain);
  EXPECT_EQ(words_without_time(run_cli({"plan", crate(), "--up", "z", "--quiet"})), plain);
  EXPECT_EQ(words_without_time(run_cli({"plan", crate(), "--up", "+y", "--quiet"})), plain);
  const std::vector<std::string> minus_x =
      words_without_time(run_cli({"plan", crate(), "--up", "-x", "--quiet"}));
  const std::vector<std::string> want = {
      plain[0],
      "  1. Add cargo to box (1 part assembled so far), from above (-x) (translation along +x).",
      "  2. Add lid to box (2 parts assembled so far), from above (-x) (translation along +x).",
      "  3. Screw screw1 into box and lid (3 parts assembled so far), from above (-x) (twist "
      "about x through (0, 15, 5), pitch 1).",
      "  4. Screw screw2 into box and lid (4 parts assembled so far), from above (-x) (twist "
      "about x through (0, 45, 5), pitch 1).",
      plain[5],
      plain[6]};
  EXPECT_EQ(minus_x, want);
  // +x up turns the same side into the bottom.
  const std::vector<std::string> plus_x =
      words_without_time(run_cli({"plan", crate(), "--up", "+x", "--quiet"}));
  ASSERT_EQ(plus_x.size(), 7U);
  EXPECT_EQ(plus_x[1],
            "  1. Add cargo to box (1 part assembled so far), from below (-x) (translation along "
            "+x).");
}

// --up changes the words and "up"; it also says which steps are vertical, so under --prefer
// reorientations it may change the sequence chosen. The crate's steps all run along x: with
// any up axis both its trees cost the same (no turn), so graph, counts, sequence and cost stay.
TEST(CliPlan, UpChangesOnlyTheUpKeyOfTheJson) {
  nlohmann::json plain = plan_json({crate()});
  EXPECT_EQ(plain["up"], "+z");  // a .grasp.json that declares nothing: +z
  plain.erase("stats");
  plain.erase("up");
  for (const char* up : {"+z", "+y", "-x", "-z"}) {
    nlohmann::json j = plan_json({crate(), "--up", up});
    EXPECT_EQ(j["up"], up);
    j.erase("stats");
    j.erase("up");
    EXPECT_EQ(j.dump(), plain.dump()) << up;
  }
}

// Two unit cubes stacked along +y in a glTF file, which is y-up: "top" comes off along +y, so it
// is added from above; with --up +z, +y is the back.
TEST(CliPlan, GltfIsYUpUnlessUpSaysOtherwise) {
  const std::vector<std::string> plain =
      words_without_time(run_cli({"plan", stacked_y(), "--quiet"}));
  ASSERT_EQ(plain.size(), 4U);
  EXPECT_EQ(plain[0], "Assembly sequence for stacked_y (2 parts, 1 step):");
  EXPECT_EQ(plain[1],
            "  1. Add top to bottom (1 part assembled so far), from above (+y) (translation along "
            "-y).");
  EXPECT_EQ(words_without_time(run_cli({"plan", stacked_y(), "--up", "y", "--quiet"})), plain);
  const std::vector<std::string> z_up =
      words_without_time(run_cli({"plan", stacked_y(), "--up", "+z", "--quiet"}));
  ASSERT_EQ(z_up.size(), 4U);
  EXPECT_EQ(z_up[1],
            "  1. Add top to bottom (1 part assembled so far), from the back (+y) (translation "
            "along -y).");
  EXPECT_EQ(z_up[2], plain[2]);
  EXPECT_EQ(z_up[3], plain[3]);
  nlohmann::json y = plan_json({stacked_y()});
  nlohmann::json z = plan_json({stacked_y(), "--up", "+z"});
  EXPECT_EQ(y["up"], "+y");
  EXPECT_EQ(z["up"], "+z");
  ASSERT_EQ(y["sequence"].size(), 1U);
  EXPECT_EQ(y["sequence"][0]["moving"], nlohmann::json::array({1}));
  EXPECT_EQ(y["sequence"][0]["motion"]["direction"], nlohmann::json({0, 1, 0}));
  for (nlohmann::json* j : {&y, &z}) {
    j->erase("stats");
    j->erase("up");
  }
  EXPECT_EQ(y.dump(), z.dump());
}

TEST(CliPlan, BadUpIsAUsageError) {
  for (const char* bad : {"north", "Y", "+w", ""}) {
    expect_bad_input(
        run_cli({"plan", crate(), "--up", bad, "--quiet"}),
        {"--up", "'" + std::string(bad) + "'", "'+x'", "'-x'", "'+y'", "'-y'", "'+z'", "'-z'"});
  }
  const RunResult help = run_cli({"plan", "--help"});
  EXPECT_NE(help.out.find("--up"), std::string::npos) << help.out;
}

}  // namespace

namespace grasp {
namespace {

// --clearance on the clevis (data/assemblies/README.md): one clearance link by default, reported
// as type "clearance" with its gap (0.2 of play, up to the facets) and no constraint; 0 turns it
// off and `plan` then says the product falls into two islands; a bad value is a usage error.
// A peg drawn 0.2 too fat for its blind hole (tests/data/cli/tight-peg.grasp.json): refused by
// default; with --allow-interference it leaves upwards through the overlap, and the operation and
// the link say so.
TEST(CliInterference, PlannedAnywayThroughTheOverlap) {
  const std::string file = std::string(GRASP_TEST_DATA_DIR) + "/cli/tight-peg.grasp.json";
  const RunResult refused = run_cli({"plan", file, "--quiet"});
  EXPECT_EQ(refused.status, 3);  // a refused model, not unreadable input
  EXPECT_NE(refused.err.find("'block' and 'peg' interpenetrate"), std::string::npos) << refused.err;
  const RunResult r = run_cli({"plan", file, "--allow-interference", "--json", "-", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["sequence"].size(), 1u);
  const nlohmann::json& op = j["sequence"][0];
  EXPECT_EQ(op["through_interference"], nlohmann::json::parse("[[0, 1]]"));
  ASSERT_EQ(op["motion"]["type"], "translation");
  // The peg (part 1) goes up relative to the block, whichever of them moves.
  const double z = op["motion"]["direction"][2].get<double>();
  EXPECT_NEAR(op["moving"] == nlohmann::json::parse("[1]") ? z : -z, 1.0, 1e-9) << op;
  const RunResult words = run_cli({"plan", file, "--allow-interference", "--quiet"});
  ASSERT_EQ(words.status, 0) << words.err;
  EXPECT_NE(words.out.find("block and peg overlap by about"), std::string::npos) << words.out;
  const RunResult c = run_cli({"contacts", file, "--json", "-", "--quiet"});
  ASSERT_EQ(c.status, 0) << c.err;
  const nlohmann::json g = nlohmann::json::parse(c.out);
  ASSERT_EQ(g["links"].size(), 1u);
  bool recorded = false;
  for (const auto& k : g["links"][0]["contacts"]) {
    if (k["type"] != "interference") continue;
    recorded = true;
    EXPECT_GT(k["depth"].get<double>(), 0.15);
    EXPECT_LT(k["depth"].get<double>(), 0.3);
  }
  EXPECT_TRUE(recorded) << c.out;
}

TEST(CliClearance, ClevisLinksAndIslands) {
  const std::string file = std::string(GRASP_DATA_DIR) + "/assemblies/clevis.grasp.json";
  const RunResult c = run_cli({"contacts", file, "--json", "-", "--quiet"});
  ASSERT_EQ(c.status, 0) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  int clearance = 0;
  for (const auto& l : j["links"]) {
    if (l["contacts"][0]["type"] != "clearance") continue;
    ++clearance;
    EXPECT_EQ(l["constraints"], 0);
    EXPECT_GT(l["contacts"][0]["gap"].get<double>(), 0.1);
    EXPECT_LE(l["contacts"][0]["gap"].get<double>(), 0.2 + 1e-9);
  }
  EXPECT_EQ(clearance, 1);
  const RunResult off = run_cli({"contacts", file, "--json", "-", "--quiet", "--clearance", "0"});
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_EQ(off.out.find("\"clearance\""), std::string::npos);
  const RunResult plan = run_cli({"plan", file, "--graph", "one", "--clearance", "0", "--quiet"});
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("falls into 2 islands"), std::string::npos) << plan.out;
  const RunResult planned = run_cli({"plan", file, "--graph", "one", "--quiet"});
  ASSERT_EQ(planned.status, 0) << planned.err;
  EXPECT_NE(planned.out.find("Assembly sequence for clevis (10 parts, 9 steps)"),
            std::string::npos)
      << planned.out;
  for (const char* bad : {"-1", "abc", "", "nan"}) {
    const RunResult r = run_cli({"contacts", file, "--clearance", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--clearance"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace grasp

// ---- linear plans, precedence expressions and `grasp sequences` --------------------------------

TEST(CliSequences, EmittedExpressionsAnswerWithoutGeometry) {
  const TempDir dir("grasp_cli_pes");
  const std::string pes = (fs::path(dir.path()) / "crate.json").string();
  const std::string text = (fs::path(dir.path()) / "crate.txt").string();
  const RunResult p = run_cli({"plan", crate(), "--method", "linear", "--emit-pes", pes,
                               "--json", "-", "-q"});
  ASSERT_EQ(p.status, 0) << p.err;
  const nlohmann::json plan = nlohmann::json::parse(p.out);
  EXPECT_EQ(plan["stats"]["linear"]["pe"], "descriptive");
  EXPECT_EQ(plan["stats"]["linear"]["pe_scope"], "global");
  const RunResult w = run_cli({"plan", crate(), "--method", "linear", "--emit-pes", text, "-q"});
  ASSERT_EQ(w.status, 0) << w.err;
  // The words end with what the expressions saved: 13 questions on the crate, 5 to the geometry
  // (the rest decided by expressions), as the JSON's counts say.
  expect_matches(w.out,
                 "\nLinear sequences: precedence expressions \\(descriptive, global\\) decided 8 "
                 "of 13 questions; 5 asked the geometry\\.\n$");
  EXPECT_EQ(plan["stats"]["linear"]["movable_calls"], 13);
  EXPECT_EQ(plan["stats"]["linear"]["geometric_calls"], 5);
  // One readable line per expression, each for a part of the crate.
  std::ifstream in(text);
  const std::string words((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expect_matches(words, "^Precedence expressions of .*crate\\.grasp\\.json \\(descriptive, global\\)");
  expect_matches(words, "\\nlid: \\(\\? ∧ ¬\\(P\\[box\\] ∧ \\(P\\[screw1\\] ∨ P\\[screw2\\]\\)\\)\\)");

  // The crate's two linear sequences (screw1 and screw2 in either order, after the lid): the lid
  // always joins before screw1, screw2 is last in one of them, the cargo never last.
  const RunResult s = run_cli({"sequences", "--pes", pes, "--before", "lid,screw1", "--last",
                               "screw2", "--last", "cargo", "--json", "-", "-q"});
  ASSERT_EQ(s.status, 0) << s.err;
  const nlohmann::json j = nlohmann::json::parse(s.out);
  EXPECT_EQ(j["sequences"], plan["counts"]["trees"]);
  EXPECT_EQ(j["sequences"], "2");
  EXPECT_EQ(j["graph"]["nodes"].size(), plan["graph"]["nodes"].size());
  EXPECT_EQ(j["graph"]["arcs"].size(), plan["graph"]["arcs"].size());
  ASSERT_EQ(j["queries"].size(), 3U);
  EXPECT_EQ(j["queries"][0]["sequences"], "2");
  EXPECT_EQ(j["queries"][0]["ever"], true);
  EXPECT_EQ(j["queries"][1]["sequences"], "1");
  EXPECT_EQ(j["queries"][2]["sequences"], "0");
}

TEST(CliSequences, BadUseAndBadFiles) {
  // --emit-pes needs the linear method's global expressions: refused before the load.
  expect_bad_input(run_cli({"plan", crate(), "--emit-pes", "x.json"}), {"--emit-pes"});
  expect_bad_input(run_cli({"plan", crate(), "--method", "linear", "--pe-scope", "local",
                            "--emit-pes", "x.json"}),
                   {"--pe-scope global"});
  const TempDir dir("grasp_cli_pes_bad");
  const std::string bad = dir.file("bad.json", "{\"format\": \"something else\"}");
  expect_bad_input(run_cli({"sequences", "--pes", bad}), {bad, "not a precedence-expression file"});
  expect_bad_input(run_cli({"sequences", "--pes", (fs::path(dir.path()) / "none.json").string()}),
                   {"cannot open"});
  const std::string pes = (fs::path(dir.path()) / "crate.json").string();
  ASSERT_EQ(run_cli({"plan", crate(), "--method", "linear", "--emit-pes", pes, "-q"}).status,
            0);
  expect_bad_input(run_cli({"sequences", "--pes", pes, "--before", "lid,wheel"}),
                   {"no part 'wheel'", "'screw1'"});
  expect_bad_input(run_cli({"sequences", "--pes", pes, "--before", "lid"}), {"P,Q"});
}

// ---------------------------------------------------------------------------------------------
// `grasp directions` (docs/cli.md, docs/extended.md): tests/data/cli/square-pin.grasp.json is a
// block with a square through hole along z, a pin of the hole's size in it, flush with the block
// (touching all four walls), and a plate resting on the block's top beside it. By hand: the pin leaves along +z or
// −z and no other direction (two single directions); the plate through the closed upper half of
// the directions, bounded by the circle z = 0, which belongs to it (sliding on the block).

TEST(CliDirections, ThePinLeavesAlongItsHoleOnlyAndThePlateThroughTheUpperHalf) {
  const std::string file = (fs::path(GRASP_TEST_DATA_DIR) / "cli" / "square-pin.grasp.json").string();
  const RunResult pin = run_cli({"directions", file, "--moving", "pin", "--json", "-", "-q"});
  ASSERT_EQ(pin.status, 0) << pin.err;
  const nlohmann::json p = nlohmann::json::parse(pin.out);
  EXPECT_EQ(p["moving"], nlohmann::json::array({"pin"}));
  EXPECT_EQ(p["still"], nlohmann::json::array({"block", "plate"}));
  EXPECT_TRUE(p["separable"].get<bool>());
  ASSERT_EQ(p["regions"].size(), 2U);
  std::set<double> zs;
  for (const auto& r : p["regions"]) {
    EXPECT_EQ(r["dimension"], 0);
    EXPECT_TRUE(r["checked"].get<bool>());
    EXPECT_EQ(r["direction"][0], 0.0);
    EXPECT_EQ(r["direction"][1], 0.0);
    zs.insert(r["direction"][2].get<double>());
  }
  EXPECT_EQ(zs, (std::set<double>{-1.0, 1.0}));

  const RunResult plate = run_cli({"directions", file, "--moving", "plate", "--json", "-", "-q"});
  ASSERT_EQ(plate.status, 0) << plate.err;
  const nlohmann::json q = nlohmann::json::parse(plate.out);
  ASSERT_EQ(q["regions"].size(), 1U);
  const auto& region = q["regions"][0];
  EXPECT_EQ(region["dimension"], 2);
  EXPECT_EQ(region["direction"], nlohmann::json::array({0.0, 0.0, 1.0}));
  ASSERT_FALSE(region["boundary"].empty());
  for (const auto& arc : region["boundary"]) {
    EXPECT_TRUE(arc["included"].get<bool>());
    EXPECT_LT(std::abs(arc["from"][2].get<double>()), 1e-9) << arc.dump();
    EXPECT_LT(std::abs(arc["to"][2].get<double>()), 1e-9) << arc.dump();
    EXPECT_GT(arc["normal"][2].get<double>(), 0.999) << arc.dump();  // the region on its left
  }

  // In words.
  const RunResult words = run_cli({"directions", file, "--moving", "pin", "-q"});
  ASSERT_EQ(words.status, 0) << words.err;
  EXPECT_NE(words.out.find("pin can leave block, plate by one translation:"), std::string::npos)
      << words.out;
  EXPECT_NE(words.out.find("along +z exactly"), std::string::npos) << words.out;
  EXPECT_NE(words.out.find("along -z exactly"), std::string::npos) << words.out;
}

// tests/data/cli/tight-peg.grasp.json: a peg drawn 0.2 wider than its blind hole (a press fit
// drawn with overlap). The two interpenetrate: no direction separates them, and the warning
// names both, so that the answer is not read as the design's.
TEST(CliDirections, InterpenetratingPartsAreNamed) {
  const RunResult r = run_cli({"directions", cli_data("tight-peg.grasp.json"), "--moving", "peg"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("peg cannot leave block by any single translation"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("parts 'block' and 'peg' interpenetrate by about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("they block each other along every direction"), std::string::npos) << r.err;
}

TEST(CliDirections, BadUse) {
  const std::string file = (fs::path(GRASP_TEST_DATA_DIR) / "cli" / "square-pin.grasp.json").string();
  expect_bad_input(run_cli({"directions", file, "--moving", "wheel"}), {"no part 'wheel'", "'pin'"});
  expect_bad_input(run_cli({"directions", file, "--moving", "pin", "--still", "pin"}),
                   {"share a part"});
  expect_bad_input(run_cli({"directions", file, "--moving", "pin,block,plate"}), {"nothing stays"});
  expect_bad_input(run_cli({"directions", file}), {"--moving"});
}
