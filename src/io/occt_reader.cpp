// STEP (through XCAF, so assemblies keep their product names and placements), IGES and BREP.
// A component (an XCAF leaf; an IGES or BREP file) may hold several solid bodies; which of them
// form one part is LoadOptions::parts (docs/cli.md, "Input formats"), and the part names are the
// component's, or the bodies' where a component splits into several parts.
// Cost: meshing is linear in faces; under `auto`/`components` every pair of one component's
// bodies whose boxes touch costs one Boolean union, so a component of n touching bodies costs
// O(n^2) unions.
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "grasp/model/error.h"
#include "io/detail/occt_shape.h"
#include "io/detail/precheck.h"
#include "io/detail/readers.h"

namespace grasp::detail {
namespace {

// A component (an XCAF leaf: one product instance; for IGES and BREP the whole file) and the
// names of its solid bodies, where the file gives them, in the order solids_of lists its solids.
struct NamedShape {
  std::string name;
  TopoDS_Shape shape;                   // in world placement
  std::vector<std::string> body_names;  // empty when the file names no bodies
};

// What CAD systems and translators call a body or product they were given no name for: the
// entity type ("SOLID", "MANIFOLD_SOLID_BREP", XCAF's automatic "COMPOUND") or a default
// ("Body1", "Solid 2", "Body (3)"). Such a name says nothing a designer would recognise.
// Default component names ("Part1", "Component2") are left alone: they are what the designer
// sees in the product tree.
bool is_generic_name(const std::string& name) {
  static const std::regex generic(
      R"(^\s*(solid|body|bodies|shape|brep|manifold_solid_brep|compound|compsolid|shell|)"
      R"(open_shell|closed_shell|unnamed|noname)[\s_-]*\(?\d*\)?\s*$)",
      std::regex::icase);
  return std::regex_match(name, generic);
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) attr;
  if (!label.FindAttribute(TDataStd_Name::GetID(), attr)) return {};
  const TCollection_ExtendedString& ext = attr->Get();
  std::string s(static_cast<std::size_t>(ext.LengthOfCString()), '\0');
  Standard_PCharacter buf = s.data();
  ext.ToUTF8CString(buf);
  s.resize(std::char_traits<char>::length(s.c_str()));
  return s;
}

// Walks the XCAF assembly tree, composing locations downwards; leaves are simple shapes. An
// instance's own name (NEXT_ASSEMBLY_USAGE_OCCURRENCE) wins over its product's name, so two
// instances of one screw product keep the names the designer gave them.
void collect_leaves(const TDF_Label& label, const TopLoc_Location& location,
                    const std::string& instance_name, std::vector<NamedShape>& out,
                    const std::string& fallback) {
  // XCAF names unnamed instances after their label entry ("=>[0:1:1:3]"); that is no name.
  const auto usable = [](const std::string& n) {
    return !n.empty() && n.rfind("=>[", 0) != 0 && !is_generic_name(n);
  };
  std::string name = instance_name;
  if (!usable(name)) name = label_name(label);
  if (!usable(name)) name = fallback;
  if (XCAFDoc_ShapeTool::IsAssembly(label)) {
    TDF_LabelSequence components;
    XCAFDoc_ShapeTool::GetComponents(label, components, false);
    for (int i = 1; i <= components.Length(); ++i) {
      const TDF_Label& component = components.Value(i);
      TDF_Label referred;
      if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred)) continue;
      const TopLoc_Location child = location * XCAFDoc_ShapeTool::GetLocation(component);
      std::string component_name = label_name(component);
      if (component_name.rfind("=>[", 0) == 0) component_name.clear();
      collect_leaves(referred, child, component_name, out, name);
    }
    return;
  }
  const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
  if (shape.IsNull()) return;
  // Body names: the labels of named sub-shapes (the STEP representation items' names, read with
  // read.stepcaf.subshapes.name), matched to the product's solids.
  TDF_LabelSequence subs;
  XCAFDoc_ShapeTool::GetSubShapes(label, subs);
  std::vector<std::string> body_names;
  bool any_named = false;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) {
    std::string body;
    for (int i = 1; i <= subs.Length() && body.empty(); ++i) {
      if (XCAFDoc_ShapeTool::GetShape(subs.Value(i)).IsSame(ex.Current())) {
        body = label_name(subs.Value(i));
      }
    }
    any_named = any_named || !body.empty();
    body_names.push_back(std::move(body));
  }
  if (!any_named) body_names.clear();
  out.push_back({name, shape.Moved(location), std::move(body_names)});
}

std::vector<NamedShape> read_step(const std::filesystem::path& path, const std::string& file,
                                  const std::string& stem) {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  STEPCAFControl_Reader reader;
  reader.SetNameMode(true);
  reader.SetColorMode(false);
  reader.SetLayerMode(false);
  // Body names live on the representation items (MANIFOLD_SOLID_BREP); XCAF keeps them as
  // named sub-shape labels only when asked to.
  Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
  std::vector<NamedShape> leaves;
  try {
    if (reader.ReadFile(path.string().c_str()) != IFSelect_RetDone) {
      throw Error(file, "not a readable STEP file (parse failed)");
    }
    if (!reader.Transfer(doc)) throw Error(file, "STEP file holds no transferable shape");
    const Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_LabelSequence roots;
    tool->GetFreeShapes(roots);
    for (int i = 1; i <= roots.Length(); ++i) {
      collect_leaves(roots.Value(i), TopLoc_Location(), {}, leaves, stem);
    }
  } catch (const Standard_Failure& e) {
    app->Close(doc);
    throw Error(file, std::string("STEP read failed: ") + e.GetMessageString());
  } catch (...) {
    app->Close(doc);
    throw;
  }
  app->Close(doc);
  return leaves;
}

std::vector<NamedShape> read_iges(const std::filesystem::path& path, const std::string& file,
                                  const std::string& stem) {
  IGESControl_Reader reader;
  try {
    if (reader.ReadFile(path.string().c_str()) != IFSelect_RetDone) {
      throw Error(file, "not a readable IGES file (parse failed)");
    }
    reader.TransferRoots();
    if (reader.NbShapes() == 0) throw Error(file, "IGES file holds no transferable shape");
    return {{stem, reader.OneShape(), {}}};
  } catch (const Standard_Failure& e) {
    throw Error(file, std::string("IGES read failed: ") + e.GetMessageString());
  }
}

std::vector<NamedShape> read_brep(const std::filesystem::path& path, const std::string& file,
                                  const std::string& stem) {
  {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    check_brep_text(text, file);
  }
  TopoDS_Shape shape;
  BRep_Builder builder;
  try {
    if (!BRepTools::Read(shape, path.string().c_str(), builder) || shape.IsNull()) {
      throw Error(file, "not a readable OpenCASCADE BREP file (parse failed)");
    }
  } catch (const Standard_Failure& e) {
    throw Error(file, std::string("BREP read failed: ") + e.GetMessageString());
  }
  return {{stem, shape, {}}};
}

// Union-find over the bodies of one component.
int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    int& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

// OCCT's Boolean union of `solids` (faces the union split on one plane or cylinder merged
// again); nullopt when the operation fails. Bodies that overlap in volume or share a face give
// one solid; bodies that are apart, or touch only along an edge or at a point, stay several.
std::optional<TopoDS_Shape> fuse(const std::vector<TopoDS_Shape>& solids) {
  try {
    TopTools_ListOfShape arguments, tools;
    arguments.Append(solids.front());
    for (std::size_t i = 1; i < solids.size(); ++i) tools.Append(solids[i]);
    BRepAlgoAPI_Fuse op;
    op.SetArguments(arguments);
    op.SetTools(tools);
    op.SetRunParallel(false);
    op.Build();
    if (!op.IsDone() || op.HasErrors()) return std::nullopt;
    // Contacts are found face by face: the part's faces should be the designer's faces.
    op.SimplifyResult();
    if (op.HasErrors() || op.Shape().IsNull()) return std::nullopt;
    return op.Shape();
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
}

// The one solid of `shape`, else a null shape.
TopoDS_Shape only_solid(const TopoDS_Shape& shape) {
  TopoDS_Shape solid;
  int n = 0;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next(), ++n) solid = ex.Current();
  return n == 1 ? solid : TopoDS_Shape();
}

// Whether two bodies of one component belong to one rigid part: they interpenetrate or share a
// face, i.e. their union is one solid. Bodies whose boxes are apart are never joined; bodies
// whose union OCCT cannot compute are joined (they may well overlap), and the group's fusion
// then reports the failure.
bool bodies_joined(const TopoDS_Shape& a, const Bnd_Box& box_a, const TopoDS_Shape& b,
                   const Bnd_Box& box_b) {
  if (box_a.IsVoid() || box_b.IsVoid() || box_a.IsOut(box_b)) return false;
  const std::optional<TopoDS_Shape> u = fuse({a, b});
  return !u || !only_solid(*u).IsNull();
}

// The parts one component gives under `policy` (LoadOptions::parts), appended to `out` as
// (name, shape) in the order of their first body. Grouping: the connected components of the
// "interpenetrates or shares a face" relation among the bodies.
void split_component(const std::string& name, const std::vector<TopoDS_Shape>& bodies,
                     const std::vector<std::string>& body_names, PartsPolicy policy,
                     const std::string& file,
                     std::vector<std::pair<std::string, TopoDS_Shape>>& out,
                     std::vector<std::string>& warnings) {
  const int n = static_cast<int>(bodies.size());
  if (policy == PartsPolicy::bodies || n < 2) {
    for (const TopoDS_Shape& s : bodies) out.emplace_back(name, s);
    return;
  }
  std::vector<Bnd_Box> boxes(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BRepBndLib::Add(bodies[i], boxes[i], false);
    // Touching bodies have touching boxes; the gap only absorbs the boxes' round-off.
    if (!boxes[i].IsVoid())
      boxes[i].SetGap(std::max(1e-7, 1e-9 * std::sqrt(boxes[i].SquareExtent())));
  }
  std::vector<int> parent(bodies.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      if (find_root(parent, i) == find_root(parent, j)) continue;
      if (bodies_joined(bodies[ui], boxes[ui], bodies[uj], boxes[uj])) {
        parent[static_cast<std::size_t>(find_root(parent, j))] = find_root(parent, i);
      }
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of_root(bodies.size(), -1);
  for (int i = 0; i < n; ++i) {
    const auto r = static_cast<std::size_t>(find_root(parent, i));
    if (group_of_root[r] < 0) {
      group_of_root[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(group_of_root[r])].push_back(i);
  }

  // One shape per group: the body itself, else the union of its bodies; when OCCT cannot fuse
  // them they stay together as a compound, one part all the same.
  BRep_Builder builder;
  const auto group_shape = [&](const std::vector<int>& group, const std::string& part_name) {
    std::vector<TopoDS_Shape> members;
    for (int i : group) members.push_back(bodies[static_cast<std::size_t>(i)]);
    if (members.size() == 1) return members.front();
    const std::optional<TopoDS_Shape> u = fuse(members);
    const TopoDS_Shape fused = u ? only_solid(*u) : TopoDS_Shape();
    if (!fused.IsNull()) return fused;
    warnings.push_back(file + ": part '" + part_name + "': its " + std::to_string(members.size()) +
                       " overlapping bodies could not be fused into one solid; they are meshed "
                       "together as one part (the bodies parts policy keeps them apart)");
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    for (const TopoDS_Shape& m : members) builder.Add(compound, m);
    return TopoDS_Shape(compound);
  };

  if (policy == PartsPolicy::components || groups.size() == 1) {
    if (groups.size() == 1) {
      out.emplace_back(name, group_shape(groups.front(), name));
      return;
    }
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    for (const std::vector<int>& g : groups) builder.Add(compound, group_shape(g, name));
    out.emplace_back(name, compound);
    return;
  }
  // Separate physical parts modelled as bodies of one component: the designer's body names.
  for (const std::vector<int>& g : groups) {
    std::string part_name = name;
    for (int i : g) {
      const std::string& body = body_names[static_cast<std::size_t>(i)];
      if (!body.empty() && body.rfind("=>[", 0) != 0 && !is_generic_name(body)) {
        part_name = body;
        break;
      }
    }
    out.emplace_back(part_name, group_shape(g, part_name));
  }
}

}  // namespace

LoadResult read_cad_file(const std::filesystem::path& path, const LoadOptions& options) {
  silence_opencascade();
  const std::string file = path.string();
  std::string stem = path.stem().string();
  const std::string ext = lower_extension(path);
  std::vector<NamedShape> leaves;
  std::string format;
  if (ext == ".step" || ext == ".stp") {
    format = "STEP";
    leaves = read_step(path, file, stem);
  } else if (ext == ".iges" || ext == ".igs") {
    format = "IGES";
    leaves = read_iges(path, file, stem);
  } else if (ext == ".brep") {
    format = "BREP";
    leaves = read_brep(path, file, stem);
  } else {
    throw Error(
        file, "not a CAD file extension '" + ext + "' (expected .step, .stp, .iges, .igs, .brep)");
  }

  LoadResult result;
  result.assembly.name = stem;
  result.assembly.source = file;
  std::vector<std::pair<std::string, TopoDS_Shape>> solids;  // the parts to mesh
  for (const NamedShape& leaf : leaves) {
    std::vector<TopoDS_Shape> bodies = solids_of(leaf.shape, file, format);
    std::vector<std::string> body_names = leaf.body_names;
    if (body_names.size() != bodies.size()) body_names.assign(bodies.size(), {});
    split_component(leaf.name, bodies, body_names, options.parts, file, solids, result.warnings);
  }
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (options.progress) {
      options.progress("meshing " + solids[i].first, static_cast<double>(i) / solids.size());
    }
    std::optional<Part> part =
        solid_to_part(solids[i].second, solids[i].first, file, options, result.warnings);
    if (part) result.assembly.parts.push_back(std::move(*part));
  }
  if (result.assembly.parts.empty())
    throw Error(file, "no solid with faces in the " + format + " file");
  for (const std::string& r : make_names_unique(result.assembly.parts)) {
    result.warnings.push_back(file + ": duplicate part name renamed: " + r);
  }
  if (options.progress) options.progress("loaded " + stem, 1.0);
  return result;
}

}  // namespace grasp::detail
