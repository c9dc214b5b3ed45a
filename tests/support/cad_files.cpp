#include "support/cad_files.h"

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <string>

#include "support/broken_faces.h"

namespace grasp::test {
namespace {

TopoDS_Shape make_box(const BoxBody& b) {
  return BRepPrimAPI_MakeBox(gp_Pnt(b.lo.x(), b.lo.y(), b.lo.z()),
                             gp_Pnt(b.hi.x(), b.hi.y(), b.hi.z()))
      .Shape();
}

void set_name(const TDF_Label& label, const std::string& name) {
  TDataStd_Name::Set(label, TCollection_ExtendedString(name.c_str(), true));
}

}  // namespace

void write_step_components(const std::filesystem::path& path, const std::string& assembly,
                           const std::vector<BoxComponent>& components) {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  const Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  bool ok = false;
  {
    const TDF_Label root = tool->NewShape();
    set_name(root, assembly);
    BRep_Builder builder;
    for (const BoxComponent& c : components) {
      TopoDS_Compound compound;
      builder.MakeCompound(compound);
      std::vector<TopoDS_Shape> solids;
      for (const BoxBody& b : c.bodies) {
        solids.push_back(make_box(b));
        builder.Add(compound, solids.back());
      }
      const TDF_Label product = tool->AddShape(compound, false);
      set_name(product, c.product);
      for (std::size_t i = 0; i < solids.size(); ++i) {
        if (c.bodies[i].name.empty()) continue;
        const TDF_Label sub = tool->AddSubShape(product, solids[i]);
        if (sub.IsNull()) throw std::runtime_error("cannot add body " + c.bodies[i].name);
        set_name(sub, c.bodies[i].name);
      }
      const TDF_Label instance = tool->AddComponent(root, product, TopLoc_Location());
      if (!c.instance.empty()) set_name(instance, c.instance);
    }
    tool->UpdateAssemblies();
    // The writer's constructor registers the STEP-CAF parameters; setting one before that is
    // silently ignored.
    STEPCAFControl_Writer writer;
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    if (!Interface_Static::SetIVal("write.stepcaf.subshapes.name", 1)) {
      throw std::runtime_error("OpenCASCADE has no write.stepcaf.subshapes.name");
    }
    writer.SetNameMode(true);
    writer.SetColorMode(false);
    writer.SetLayerMode(false);
    ok = writer.Transfer(doc, STEPControl_AsIs) &&
         writer.Write(path.string().c_str()) == IFSelect_RetDone;
    Interface_Static::SetIVal("write.stepcaf.subshapes.name", 0);
  }
  app->Close(doc);
  if (!ok) throw std::runtime_error("cannot write " + path.string());
}

void write_step_components_with_broken_face(const std::filesystem::path& path,
                                            const std::string& assembly,
                                            const std::vector<BoxComponent>& components) {
  write_step_components(path, assembly, components);
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"((#\d+) = PLANE\('[^']*',#\d+\);)"))) {
    throw std::runtime_error("no PLANE in " + path.string());
  }
  // A bilinear patch over [-1000, 1000]² with its four poles at one point; #999999 is far above
  // the writer's entity numbers.
  const std::string collapsed =
      m[1].str() +
      " = B_SPLINE_SURFACE_WITH_KNOTS('',1,1,((#999999,#999999),(#999999,#999999)),"
      ".UNSPECIFIED.,.F.,.F.,.F.,(2,2),(2,2),(-1000.,1000.),(-1000.,1000.),.UNSPECIFIED.);\n"
      "#999999 = CARTESIAN_POINT('',(1000.,1000.,1000.));";
  text.replace(static_cast<std::size_t>(m.position(0)), static_cast<std::size_t>(m.length(0)),
               collapsed);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_brep_boxes(const std::filesystem::path& path, const std::vector<BoxBody>& boxes) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const BoxBody& b : boxes) builder.Add(compound, make_box(b));
  if (!BRepTools::Write(compound, path.string().c_str())) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

void write_brep_boxes_with_broken_face(const std::filesystem::path& path,
                                       const std::vector<BoxBody>& boxes, std::size_t box,
                                       int face) {
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TopoDS_Shape solid = make_box(boxes[i]);
    if (i == box) break_face(solid, face, Breakage::collapsed_surface);
    builder.Add(compound, solid);
  }
  if (!BRepTools::Write(compound, path.string().c_str())) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

}  // namespace grasp::test
