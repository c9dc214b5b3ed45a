// STEP (through XCAF, so assemblies keep their product names and placements), IGES and BREP.
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS_Shape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "grasp/model/error.h"
#include "io/detail/occt_shape.h"
#include "io/detail/readers.h"

namespace grasp::detail {
namespace {

struct NamedShape {
  std::string name;
  TopoDS_Shape shape;  // in world placement
};

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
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
  std::string name = instance_name.empty() ? label_name(label) : instance_name;
  // XCAF names unnamed instances after their label entry ("=>[0:1:1:3]"); that is no name.
  if (name.rfind("=>[", 0) == 0) name = label_name(label);
  if (name.empty()) name = fallback;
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
  out.push_back({name, shape.Moved(location)});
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
    return {{stem, reader.OneShape()}};
  } catch (const Standard_Failure& e) {
    throw Error(file, std::string("IGES read failed: ") + e.GetMessageString());
  }
}

std::vector<NamedShape> read_brep(const std::filesystem::path& path, const std::string& file,
                                  const std::string& stem) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  try {
    if (!BRepTools::Read(shape, path.string().c_str(), builder) || shape.IsNull()) {
      throw Error(file, "not a readable OpenCASCADE BREP file (parse failed)");
    }
  } catch (const Standard_Failure& e) {
    throw Error(file, std::string("BREP read failed: ") + e.GetMessageString());
  }
  return {{stem, shape}};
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
    throw Error(file, "not a CAD file extension '" + ext + "' (expected .step, .stp, .iges, .igs, .brep)");
  }

  LoadResult result;
  result.assembly.name = stem;
  result.assembly.source = file;
  // One part per solid; a leaf holding several solids gives them all the leaf's name and
  // make_names_unique below numbers them (name, name-2, ...).
  std::vector<std::pair<std::string, TopoDS_Shape>> solids;
  for (const NamedShape& leaf : leaves) {
    for (const TopoDS_Shape& s : solids_of(leaf.shape, file, format)) solids.emplace_back(leaf.name, s);
  }
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (options.progress) {
      options.progress("meshing " + solids[i].first, static_cast<double>(i) / solids.size());
    }
    std::optional<Part> part =
        solid_to_part(solids[i].second, solids[i].first, file, options, result.warnings);
    if (part) result.assembly.parts.push_back(std::move(*part));
  }
  if (result.assembly.parts.empty()) throw Error(file, "no solid with faces in the " + format + " file");
  for (const std::string& r : make_names_unique(result.assembly.parts)) {
    result.warnings.push_back(file + ": duplicate part name renamed: " + r);
  }
  if (options.progress) options.progress("loaded " + stem, 1.0);
  return result;
}

}  // namespace grasp::detail
