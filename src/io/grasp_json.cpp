// GRASP's assembly description (.grasp.json, docs/grasp-json.md), the JSON counterpart of the
// thesis' assembly description file (thesis App. A.1, fig. A.1): parts in CSG or from files,
// poses, and declarations (threaded contacts, fixed pairs).
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/model/error.h"
#include "io/detail/csg.h"
#include "io/detail/occt_shape.h"
#include "io/detail/readers.h"

namespace grasp::detail {
namespace {

using nlohmann::json;

// Nesting depth of .grasp.json files referring to .grasp.json files, to stop cycles.
thread_local int json_depth = 0;
constexpr int kMaxJsonDepth = 16;

std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string type_name(const json& v) {
  if (v.is_number()) return "number";
  return v.type_name();
}

// Where a value sits, for messages: the file, who it belongs to ("part 'peg'", "thread 0") and
// the JSON pointer.
struct Where {
  const std::string* file;
  std::string who;
  std::string pointer;

  [[nodiscard]] Where at(const std::string& key) const { return {file, who, pointer + "/" + key}; }
  [[nodiscard]] Where at(std::size_t i) const { return at(std::to_string(i)); }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(*file, (who.empty() ? "" : who + ": ") + what + " at " +
                           (pointer.empty() ? std::string("/") : pointer));
  }
};

void expect_object(const json& v, const Where& w, const std::set<std::string>& allowed) {
  if (!v.is_object()) w.fail("expected an object, got " + type_name(v));
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (allowed.count(it.key()) == 0) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
      w.fail("unknown field '" + it.key() + "' (expected " + list + ")");
    }
  }
}

const json& required(const json& obj, const std::string& key, const Where& w) {
  const auto it = obj.find(key);
  if (it == obj.end()) w.fail("missing field '" + key + "'");
  return *it;
}

const json* optional(const json& obj, const std::string& key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double number(const json& v, const Where& w) {
  if (!v.is_number()) w.fail("expected a number, got " + type_name(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) w.fail("number out of range");
  return x;
}

double positive(const json& v, const Where& w) {
  const double x = number(v, w);
  if (!(x > 0.0)) w.fail("expected a positive number, got " + num(x));
  return x;
}

std::string string(const json& v, const Where& w) {
  if (!v.is_string()) w.fail("expected a string, got " + type_name(v));
  return v.get<std::string>();
}

bool boolean(const json& v, const Where& w) {
  if (!v.is_boolean()) w.fail("expected true or false, got " + type_name(v));
  return v.get<bool>();
}

const json& array(const json& v, const Where& w) {
  if (!v.is_array()) w.fail("expected an array, got " + type_name(v));
  return v;
}

Vec3 vec3(const json& v, const Where& w) {
  if (!v.is_array() || v.size() != 3) w.fail("expected an array of 3 numbers");
  return {number(v[0], w.at(0)), number(v[1], w.at(1)), number(v[2], w.at(2))};
}

Vec2 vec2(const json& v, const Where& w) {
  if (!v.is_array() || v.size() != 2) w.fail("expected a point [x, y]");
  return {number(v[0], w.at(0)), number(v[1], w.at(1))};
}

Polygon2 polygon(const json& v, const Where& w) {
  Polygon2 poly;
  for (std::size_t i = 0; i < array(v, w).size(); ++i) poly.push_back(vec2(v[i], w.at(i)));
  return poly;
}

// {"translation": [x, y, z], "rotation": {"euler_deg": [rx, ry, rz]} | {"axis": [..],
// "angle_deg": a}}, the keys read from `obj` (a node or a "pose" object).
Pose placement(const json& obj, const Where& w) {
  Vec3 t = Vec3::Zero();
  if (const json* tr = optional(obj, "translation")) t = vec3(*tr, w.at("translation"));
  const json* rot = optional(obj, "rotation");
  if (rot == nullptr) return Pose{Mat3::Identity(), t};
  const Where wr = w.at("rotation");
  expect_object(*rot, wr, {"euler_deg", "axis", "angle_deg"});
  if (const json* e = optional(*rot, "euler_deg")) {
    if (rot->size() != 1) wr.fail("give either 'euler_deg' or 'axis' with 'angle_deg'");
    return Pose::from_translation_euler(t, vec3(*e, wr.at("euler_deg")));
  }
  const Vec3 axis = vec3(required(*rot, "axis", wr), wr.at("axis"));
  const double angle = number(required(*rot, "angle_deg", wr), wr.at("angle_deg"));
  if (!(axis.norm() > 0.0)) wr.at("axis").fail("the rotation axis must not be zero");
  return Pose::from_translation_axis_angle(t, axis.normalized(), angle);
}

// Booleans nest at most this deep: the tree is built, meshed and freed recursively, and a
// damaged or generated file must not exhaust the stack (docs/robustness.md).
constexpr int kMaxCsgDepth = 200;

CsgNode csg_node(const json& v, const Where& w, int depth = 0) {
  if (depth > kMaxCsgDepth) {
    w.fail("the shape's unions, differences and intersections nest more than " +
           std::to_string(kMaxCsgDepth) + " deep");
  }
  if (!v.is_object()) w.fail("expected a shape object, got " + type_name(v));
  const std::string type = string(required(v, "type", w), w.at("type"));
  CsgNode node;
  node.where = w.pointer;
  const std::set<std::string> placed = {"type", "translation", "rotation"};
  const auto fields = [&](std::initializer_list<std::string> extra) {
    std::set<std::string> allowed = placed;
    allowed.insert(extra.begin(), extra.end());
    expect_object(v, w, allowed);
  };
  const auto center = [&]() {
    const json* c = optional(v, "center");
    return c != nullptr && boolean(*c, w.at("center"));
  };
  if (type == "box") {
    fields({"size", "center"});
    node.kind = CsgKind::box;
    node.size = vec3(required(v, "size", w), w.at("size"));
    for (int k = 0; k < 3; ++k) positive(v["size"][k], w.at("size").at(k));
    node.center = center();
  } else if (type == "cylinder") {
    fields({"radius", "height", "center"});
    node.kind = CsgKind::cylinder;
    node.radius = positive(required(v, "radius", w), w.at("radius"));
    node.height = positive(required(v, "height", w), w.at("height"));
    node.center = center();
  } else if (type == "cone") {
    fields({"radius1", "radius2", "height", "center"});
    node.kind = CsgKind::cone;
    node.radius1 = number(required(v, "radius1", w), w.at("radius1"));
    node.radius2 = number(required(v, "radius2", w), w.at("radius2"));
    if (node.radius1 < 0.0) w.at("radius1").fail("expected a non-negative number");
    if (node.radius2 < 0.0) w.at("radius2").fail("expected a non-negative number");
    if (node.radius1 == node.radius2) w.fail("a cone needs radius1 != radius2");
    node.height = positive(required(v, "height", w), w.at("height"));
    node.center = center();
  } else if (type == "sphere") {
    fields({"radius"});
    node.kind = CsgKind::sphere;
    node.radius = positive(required(v, "radius", w), w.at("radius"));
  } else if (type == "torus") {
    fields({"major_radius", "minor_radius"});
    node.kind = CsgKind::torus;
    node.major_radius = positive(required(v, "major_radius", w), w.at("major_radius"));
    node.minor_radius = positive(required(v, "minor_radius", w), w.at("minor_radius"));
    if (node.minor_radius >= node.major_radius)
      w.at("minor_radius").fail("a torus needs minor_radius < major_radius");
  } else if (type == "revolve") {
    fields({"points", "angle"});
    node.kind = CsgKind::revolve;
    node.points = polygon(required(v, "points", w), w.at("points"));
    for (std::size_t i = 0; i < node.points.size(); ++i) {
      if (node.points[i].x() < 0.0)
        w.at("points").at(i).fail("a revolve profile point needs radius >= 0");
    }
    if (const json* a = optional(v, "angle")) {
      node.angle = number(*a, w.at("angle"));
      if (!(node.angle > 0.0 && node.angle <= 360.0)) w.at("angle").fail("expected degrees in (0, 360]");
    }
  } else if (type == "extrusion") {
    fields({"points", "holes", "height", "center"});
    node.kind = CsgKind::extrusion;
    node.points = polygon(required(v, "points", w), w.at("points"));
    if (const json* h = optional(v, "holes")) {
      for (std::size_t i = 0; i < array(*h, w.at("holes")).size(); ++i) {
        node.holes.push_back(polygon((*h)[i], w.at("holes").at(i)));
      }
    }
    node.height = positive(required(v, "height", w), w.at("height"));
    node.center = center();
  } else if (type == "union" || type == "difference" || type == "intersection") {
    fields({"of"});
    node.kind = type == "union"        ? CsgKind::union_of
                : type == "difference" ? CsgKind::difference
                                       : CsgKind::intersection;
    const json& of = array(required(v, "of", w), w.at("of"));
    if (of.empty()) w.at("of").fail("a " + type + " needs at least one shape");
    for (std::size_t i = 0; i < of.size(); ++i)
      node.children.push_back(csg_node(of[i], w.at("of").at(i), depth + 1));
  } else {
    w.fail("unknown primitive '" + type +
           "' (expected box, cylinder, cone, sphere, torus, extrusion, revolve, union, difference, "
           "intersection)");
  }
  node.placement = placement(v, w);
  return node;
}

// "line L, column C" of a byte offset (1-based, as nlohmann reports the last byte read).
std::string line_column(const std::string& text, std::size_t byte) {
  const std::size_t idx = std::min(byte == 0 ? 0 : byte - 1, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < idx; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(idx - line_start + 1);
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix.
std::string parse_reason(const std::string& what) {
  const std::size_t col = what.find("column ");
  if (col != std::string::npos) {
    const std::size_t colon = what.find(": ", col);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// nlohmann's DOM builder, which also remembers where the parser gave up: it reports a number
// that overflows a double (error 406) as an out_of_range exception without a position.
class PositionedDomParser : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  explicit PositionedDomParser(json& root) : json_sax_dom_parser(root, true) {}

  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
    // `position` counts the characters read, the token's last one included.
    token_start = position >= token.size() ? position - token.size() + 1 : 1;
    return json_sax_dom_parser::parse_error(position, token, ex);
  }

  std::size_t token_start = 0;  // 1-based, as nlohmann's parse_error::byte
};

void place_part(Part& part, const Pose& pose) {
  if (pose.is_identity()) return;
  part.mesh.transform(pose);
  for (AnalyticFace& f : part.faces) transform(f.surface, pose);
  part.pose = pose.compose(part.pose);
}

// Builds a part from its CSG tree, placed by the part's pose. With `shapes`, also hands over the
// solid in the part's own frame, keyed by the tree's JSON so that equal parts share a product.
Part csg_part(const json& shape, const std::string& name, const Pose& pose, const Where& w,
              const LoadOptions& options, std::vector<std::string>& warnings,
              std::vector<PartShape>* shapes) {
  const CsgNode node = csg_node(shape, w);
  const TopoDS_Shape local = build_csg(node, {*w.file, name});
  const TopoDS_Shape built = place_shape(local, pose);
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer ex(built, TopAbs_SOLID); ex.More(); ex.Next())
    solids.push_back(ex.Current());
  if (solids.size() != 1) {
    w.fail("the shape is " + std::to_string(solids.size()) +
           " separate solids; a part must be one solid");
  }
  std::optional<Part> part = solid_to_part(solids.front(), name, *w.file, options, warnings);
  if (!part) w.fail("the shape has no faces");
  part->pose = pose;
  if (shapes != nullptr) shapes->push_back({name, *w.file + "#" + shape.dump(), local, pose});
  return std::move(*part);
}

}  // namespace

LoadResult read_grasp_json(const std::filesystem::path& path, const LoadOptions& options) {
  return read_grasp_json(path, options, nullptr);
}

LoadResult read_grasp_json(const std::filesystem::path& path, const LoadOptions& options,
                           std::vector<PartShape>* shapes) {
  silence_opencascade();
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(file, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  json doc;
  PositionedDomParser parser(doc);
  try {
    json::sax_parse(text, &parser);
  } catch (const json::parse_error& e) {
    throw Error(file, line_column(text, e.byte) + ": syntax error: " + parse_reason(e.what()));
  } catch (const json::out_of_range& e) {
    // A number too large for a double (`1e400`): the position is where its token starts.
    throw Error(file, line_column(text, parser.token_start) + ": " + parse_reason(e.what()));
  }

  if (json_depth >= kMaxJsonDepth) {
    throw Error(file, "assembly files refer to each other more than " +
                          std::to_string(kMaxJsonDepth) + " levels deep (a cycle?)");
  }
  struct DepthGuard {
    DepthGuard() { ++json_depth; }
    ~DepthGuard() { --json_depth; }
  } depth_guard;

  const Where top{&file, "", ""};
  expect_object(doc, top, {"name", "units", "up", "description", "parts", "threads", "fixed"});
  LoadResult result;
  Assembly& assembly = result.assembly;
  assembly.source = file;
  assembly.name = string(required(doc, "name", top), top.at("name"));
  if (assembly.name.empty()) top.at("name").fail("the assembly name must not be empty");
  if (const json* u = optional(doc, "units")) string(*u, top.at("units"));
  if (const json* d = optional(doc, "description")) string(*d, top.at("description"));
  // Only this file's own "up" counts: a referenced file's (a glTF's +y) is in that file's frame,
  // which the part's pose may turn.
  if (const json* u = optional(doc, "up")) {
    const std::string name = string(*u, top.at("up"));
    try {
      assembly.up = parse_up_axis(name);
    } catch (const Error& e) {
      top.at("up").fail(e.what());
    }
  }

  const json& parts = array(required(doc, "parts", top), top.at("parts"));
  if (parts.empty()) top.at("parts").fail("an assembly needs at least one part");
  std::map<std::string, std::size_t> declared;  // JSON part name -> index in "parts"
  const std::filesystem::path dir = path.parent_path();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const json& p = parts[i];
    Where w{&file, "part " + std::to_string(i), "/parts/" + std::to_string(i)};
    expect_object(p, w, {"name", "shape", "file", "pose"});
    const std::string name = string(required(p, "name", w), w.at("name"));
    if (name.empty()) w.at("name").fail("the part name must not be empty");
    w.who = "part '" + name + "'";
    if (const auto [it, fresh] = declared.emplace(name, i); !fresh) {
      w.at("name").fail("duplicate part name (also part " + std::to_string(it->second) + ")");
    }
    const json* shape = optional(p, "shape");
    const json* ref = optional(p, "file");
    if ((shape == nullptr) == (ref == nullptr))
      w.fail("a part needs exactly one of 'shape' and 'file'");
    Pose pose;
    if (const json* ps = optional(p, "pose")) {
      expect_object(*ps, w.at("pose"), {"translation", "rotation"});
      pose = placement(*ps, w.at("pose"));
    }
    if (options.progress) {
      options.progress("building part " + name, static_cast<double>(i) / parts.size());
    }
    if (shape != nullptr) {
      assembly.parts.push_back(
          csg_part(*shape, name, pose, w.at("shape"), options, result.warnings, shapes));
      continue;
    }
    const Where wf = w.at("file");
    const std::string rel = string(*ref, wf);
    const std::filesystem::path target =
        std::filesystem::path(rel).is_absolute() ? std::filesystem::path(rel) : dir / rel;
    std::error_code ec;
    if (!std::filesystem::exists(target, ec)) {
      wf.fail("file '" + rel + "' not found (looked for " + target.string() + ")");
    }
    LoadResult inner;
    std::vector<PartShape> inner_shapes;
    const bool nested_json = target.filename().string().ends_with(".grasp.json");
    if (shapes != nullptr && !nested_json) {
      wf.fail("file '" + rel + "' is not a .grasp.json; only CSG parts have exact solids to write");
    }
    try {
      inner = shapes != nullptr ? read_grasp_json(target, options, &inner_shapes)
                                : load_assembly(target, options);
    } catch (const Error& e) {
      wf.fail("cannot load file '" + rel + "': " + e.what());
    }
    const bool single_shape = inner_shapes.size() == 1;
    for (PartShape& ps : inner_shapes) {
      ps.name = single_shape ? name : name + "/" + ps.name;
      ps.pose = pose.compose(ps.pose);
      shapes->push_back(std::move(ps));
    }
    const int offset = static_cast<int>(assembly.parts.size());
    const bool single = inner.assembly.parts.size() == 1;
    for (Part& part : inner.assembly.parts) {
      part.name = single ? name : name + "/" + part.name;
      place_part(part, pose);
      assembly.parts.push_back(std::move(part));
    }
    for (ThreadDeclaration t : inner.assembly.threads) {
      t.point = pose.apply(t.point);
      assembly.threads.push_back(t);
    }
    for (FixedPair f : inner.assembly.fixed) {
      f.a += offset;
      f.b += offset;
      assembly.fixed.push_back(f);
    }
    result.warnings.insert(result.warnings.end(), inner.warnings.begin(), inner.warnings.end());
  }
  // Names made of "<part>/<inner>" could collide with a declared name.
  std::set<std::string> names;
  for (const Part& part : assembly.parts) {
    if (!names.insert(part.name).second) {
      top.at("parts").fail("duplicate part name '" + part.name + "' after expanding files");
    }
  }

  if (const json* threads = optional(doc, "threads")) {
    const Where wt = top.at("threads");
    for (std::size_t i = 0; i < array(*threads, wt).size(); ++i) {
      const json& t = (*threads)[i];
      const Where w{&file, "thread " + std::to_string(i), wt.at(i).pointer};
      expect_object(t, w, {"point", "pitch", "hand"});
      ThreadDeclaration decl;
      decl.point = vec3(required(t, "point", w), w.at("point"));
      decl.pitch = positive(required(t, "pitch", w), w.at("pitch"));
      if (const json* h = optional(t, "hand")) {
        const std::string hand = string(*h, w.at("hand"));
        if (hand == "right") {
          decl.hand = Hand::right;
        } else if (hand == "left") {
          decl.hand = Hand::left;
        } else {
          w.at("hand").fail("unknown hand '" + hand + "' (expected 'right' or 'left')");
        }
      }
      assembly.threads.push_back(decl);
    }
  }

  if (const json* fixed = optional(doc, "fixed")) {
    const Where wx = top.at("fixed");
    for (std::size_t i = 0; i < array(*fixed, wx).size(); ++i) {
      const json& f = (*fixed)[i];
      const Where w{&file, "fixed pair " + std::to_string(i), wx.at(i).pointer};
      expect_object(f, w, {"parts", "kind"});
      const json& names_json = array(required(f, "parts", w), w.at("parts"));
      if (names_json.size() != 2) w.at("parts").fail("expected the names of 2 parts");
      FixedPair pair;
      int* ends[2] = {&pair.a, &pair.b};
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string n = string(names_json[k], w.at("parts").at(k));
        *ends[k] = assembly.find_part(n);
        if (*ends[k] < 0) w.at("parts").at(k).fail("unknown part '" + n + "'");
      }
      if (pair.a == pair.b) w.at("parts").fail("a part cannot be fixed to itself");
      if (const json* k = optional(f, "kind")) {
        try {
          pair.kind = parse_fixed_kind(string(*k, w.at("kind")));
        } catch (const Error& e) {
          w.at("kind").fail(e.what());
        }
      }
      assembly.fixed.push_back(pair);
    }
  }
  if (options.progress) options.progress("loaded " + assembly.name, 1.0);
  return result;
}

}  // namespace grasp::detail
