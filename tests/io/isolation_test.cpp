// The isolated loader (src/io/isolated_load.cpp) and its messages (src/io/serialise.cpp): a load
// in a child gives what the same load gives in process; a crash, a time-out or an error in the
// child comes back as the grasp::Error the user sees; the serialised result, cut or damaged, is
// refused with an error and never read past its end.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "grasp/io/load.h"
#include "grasp/model/error.h"
#include "io/detail/serialise.h"

namespace grasp {
namespace {

namespace fs = std::filesystem;

fs::path example(const std::string& name) { return fs::path(GRASP_DATA_DIR) / "assemblies" / name; }

LoadOptions isolated(double seconds = 0.0) {
  LoadOptions o;
  o.isolation.enabled = true;
  o.isolation.seconds = seconds;
  return o;
}

std::string message_of(const fs::path& path, const LoadOptions& options) {
  try {
    (void)load_assembly(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

// The serialisation is checked against the in-process load field by field where a field is a
// plain value, and as a whole by serialising the isolated result again: the same bytes.
TEST(IsolatedLoad, GivesWhatTheInProcessLoadGives) {
  for (const char* name : {"crate.step", "crate.grasp.json", "bearing.step"}) {
    SCOPED_TRACE(name);
    const LoadResult here = load_assembly(example(name));
    const LoadResult there = load_assembly(example(name), isolated());
    EXPECT_EQ(there.assembly.name, here.assembly.name);
    EXPECT_EQ(there.assembly.source, here.assembly.source);
    EXPECT_EQ(there.assembly.up, here.assembly.up);
    EXPECT_EQ(there.warnings, here.warnings);
    ASSERT_EQ(there.assembly.parts.size(), here.assembly.parts.size());
    for (std::size_t i = 0; i < here.assembly.parts.size(); ++i) {
      const Part& a = here.assembly.parts[i];
      const Part& b = there.assembly.parts[i];
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.mesh.vertices, a.mesh.vertices);
      EXPECT_EQ(b.mesh.triangles, a.mesh.triangles);
      ASSERT_EQ(b.faces.size(), a.faces.size());
      for (std::size_t f = 0; f < a.faces.size(); ++f) {
        EXPECT_EQ(b.faces[f].surface.index(), a.faces[f].surface.index());
        EXPECT_EQ(b.faces[f].triangles, a.faces[f].triangles);
      }
      EXPECT_EQ(b.mesh_deflection, a.mesh_deflection);
      EXPECT_EQ(b.from_cad, a.from_cad);
    }
    EXPECT_EQ(there.assembly.threads.size(), here.assembly.threads.size());
    EXPECT_EQ(there.assembly.fixed.size(), here.assembly.fixed.size());
    EXPECT_EQ(detail::serialise(there), detail::serialise(here));
  }
}

TEST(IsolatedLoad, PassesTheReadersErrorOnUnchanged) {
  const fs::path bad = fs::path(GRASP_TEST_DATA_DIR) / "json" / "unknown_primitive.grasp.json";
  const std::string here = message_of(bad, LoadOptions{});
  ASSERT_FALSE(here.empty());
  EXPECT_EQ(message_of(bad, isolated()), here);
}

TEST(IsolatedLoad, ACrashInTheReaderIsAnErrorNamingFileAndReader) {
  // A STEP file with changed bytes on which OpenCASCADE's translator dereferences a null handle.
  const fs::path bad = fs::path(GRASP_TEST_DATA_DIR) / "damaged" / "crate-bytes-flipped-segv.step";
  const std::string msg = message_of(bad, isolated());
  EXPECT_EQ(msg.rfind(bad.string() + ": the STEP reader (OpenCASCADE) crashed (", 0), 0u) << msg;
  EXPECT_NE(msg.find("the file is probably damaged"), std::string::npos) << msg;
}

TEST(IsolatedLoad, AReaderOverItsTimeIsStopped) {
  // model-engine-42.step takes a few hundred milliseconds to read and mesh.
  const fs::path step = example("model-engine-42.step");
  const std::string msg = message_of(step, isolated(0.01));
  EXPECT_EQ(msg, step.string() +
                     ": the STEP reader (OpenCASCADE) did not finish within 0.01 s; the file may "
                     "be damaged (--timeout sets the limit)");
}

TEST(IsolatedLoad, OurOwnReaderIsNotIsolated) {
  EXPECT_EQ(isolated_reader_name(example("blocks.obj")), "");
  EXPECT_EQ(isolated_reader_name(example("crate.step")), "the STEP reader (OpenCASCADE)");
  EXPECT_EQ(isolated_reader_name("x.PLY"), "");  // our own PLY reader (io/detail/ply.h)
  EXPECT_EQ(isolated_reader_name("x.stl"), "the STL reader (Assimp)");
}

// Every cut of a serialised result is refused; so is every damaged copy that does not happen to
// stay a well-formed message, and none is read past its end (AddressSanitizer would see it).
TEST(Serialise, ACutOrDamagedMessageIsAnErrorNeverAnOverread) {
  const LoadResult r = load_assembly(example("crate.grasp.json"));
  const std::string bytes = detail::serialise(r);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(detail::serialise(detail::deserialise(bytes, "m")), bytes);
  const auto refused = [](std::string_view b) {
    try {
      (void)detail::deserialise(b, "m");
    } catch (const Error& e) {
      return std::string(e.what()).rfind("m: ", 0) == 0;
    }
    return false;
  };
  // Every cut within the first 600 bytes (the header and the first part's name and counts), then
  // 400 spread over the rest.
  for (std::size_t n = 0; n < 600; ++n)
    EXPECT_TRUE(refused(std::string_view(bytes).substr(0, n))) << n;
  for (std::size_t k = 0; k < 400; ++k) {
    const std::size_t n = 600 + k * (bytes.size() - 601) / 400;
    EXPECT_TRUE(refused(std::string_view(bytes).substr(0, n))) << n;
  }
  EXPECT_TRUE(refused(bytes + "x")) << "trailing bytes";
  std::mt19937_64 rng(14);
  std::uniform_int_distribution<std::size_t> at(0, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  for (int k = 0; k < 300; ++k) {
    std::string damaged = bytes;
    damaged[at(rng)] = static_cast<char>(value(rng));
    try {
      (void)detail::deserialise(damaged, "m");  // a changed coordinate is still a message
    } catch (const Error&) {
    }
  }
}

}  // namespace
}  // namespace grasp
