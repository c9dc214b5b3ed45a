// Writes the example CAD files GRASP's data and tests use, with OpenCASCADE XCAF:
//
//   make_step_examples <data/assemblies dir> <tests/data/occt dir>
//
// data/assemblies/simple.step  the three-part assembly of the thesis' fig. A.1 (App. A.1)
// data/assemblies/crate.step   the crate of fig. 1.1 (§1.2); the two screws are two instances of
//                              one "screw" product, placed by locations
// tests/data/occt/...          small files for the reader's tests (nested assembly, compounds,
//                              a solid without faces, IGES surface models)
//
// The geometry is built here independently of the .grasp.json models (same dimensions, its own
// construction), so the tests that compare the two cross-check both. Output is not byte-for-byte
// reproducible (STEP headers carry a time stamp); the files are committed.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Solid.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// Cylinder of radius r along +x from (x0, y, z) to (x1, y, z).
TopoDS_Shape x_cylinder(double r, double x0, double x1, double y, double z) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x0, y, z), gp::DX()), r, x1 - x0).Shape();
}

TopoDS_Shape refine(const TopoDS_Shape& s) {
  ShapeUpgrade_UnifySameDomain unify(s, true, true, false);
  unify.Build();
  return unify.Shape();
}

TopoDS_Shape fuse(const std::vector<TopoDS_Shape>& shapes) {
  TopoDS_Shape acc = shapes.front();
  for (std::size_t i = 1; i < shapes.size(); ++i) {
    BRepAlgoAPI_Fuse op(acc, shapes[i]);
    if (!op.IsDone() || op.HasErrors()) throw std::runtime_error("fuse failed");
    acc = op.Shape();
  }
  return refine(acc);
}

TopoDS_Shape cut(const TopoDS_Shape& a, const std::vector<TopoDS_Shape>& tools) {
  TopoDS_Shape acc = a;
  for (const TopoDS_Shape& t : tools) {
    BRepAlgoAPI_Cut op(acc, t);
    if (!op.IsDone() || op.HasErrors()) throw std::runtime_error("cut failed");
    acc = op.Shape();
  }
  return refine(acc);
}

TopLoc_Location translation(double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return TopLoc_Location(t);
}

// An XCAF document under construction: products (shapes with names) and their instances.
class StepDocument {
 public:
  explicit StepDocument(const std::string& root_name) {
    app_ = XCAFApp_Application::GetApplication();
    app_->NewDocument("MDTV-XCAF", doc_);
    tool_ = XCAFDoc_DocumentTool::ShapeTool(doc_->Main());
    root_ = assembly(root_name);
  }
  ~StepDocument() { app_->Close(doc_); }
  StepDocument(const StepDocument&) = delete;
  StepDocument& operator=(const StepDocument&) = delete;

  [[nodiscard]] TDF_Label root() const { return root_; }
  TDF_Label assembly(const std::string& name) {
    const TDF_Label l = tool_->NewShape();
    TDataStd_Name::Set(l, name.c_str());
    return l;
  }
  TDF_Label product(const TopoDS_Shape& shape, const std::string& name) {
    const TDF_Label l = tool_->AddShape(shape, false);
    TDataStd_Name::Set(l, name.c_str());
    return l;
  }
  TDF_Label instance(const TDF_Label& parent, const TDF_Label& product, const TopLoc_Location& loc,
                     const std::string& name) {
    const TDF_Label c = tool_->AddComponent(parent, product, loc);
    if (!name.empty()) TDataStd_Name::Set(c, name.c_str());
    return c;
  }
  void write(const fs::path& path) {
    tool_->UpdateAssemblies();
    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    if (!writer.Transfer(doc_, STEPControl_AsIs)) throw std::runtime_error("STEP transfer failed");
    if (writer.Write(path.string().c_str()) != IFSelect_RetDone) {
      throw std::runtime_error("cannot write " + path.string());
    }
    std::cout << "wrote " << path.string() << '\n';
  }

 private:
  Handle(XCAFApp_Application) app_;
  Handle(TDocStd_Document) doc_;
  Handle(XCAFDoc_ShapeTool) tool_;
  TDF_Label root_;
};

// Thesis fig. A.1: block1 on top of block2, the peg in block2's blind hole.
void write_simple(const fs::path& dir) {
  StepDocument doc("simple");
  // Products in their own frames, placed by locations, as a CAD system would store them.
  const TDF_Label block1 = doc.product(box(-50, -50, -25, 50, 50, 25), "block1");
  doc.instance(doc.root(), block1, translation(0, 0, 75), "block1");
  const TDF_Label block2 =
      doc.product(cut(box(-50, -50, -50, 50, 50, 50), {x_cylinder(20, 0, 50, 0, 0)}), "block2");
  doc.instance(doc.root(), block2, TopLoc_Location(), "block2");
  const TDF_Label peg =
      doc.product(BRepPrimAPI_MakeCylinder(gp_Ax2(gp::Origin(), gp::DZ()), 20, 100).Shape(), "peg");
  gp_Trsf turn;  // +z onto +x: a quarter turn about +y
  turn.SetRotation(gp_Ax1(gp::Origin(), gp::DY()), M_PI / 2);
  doc.instance(doc.root(), peg, TopLoc_Location(turn), "peg");
  doc.write(dir / "simple.step");
}

// Thesis fig. 1.1: box open at the top and on the left, cargo inside, an inverted-L lid, two
// screws along x through the lid's left plate into the box floor.
void write_crate(const fs::path& dir) {
  StepDocument doc("crate");
  const TopoDS_Shape crate_box =
      cut(fuse({box(0, 0, 0, 100, 60, 10), box(90, 0, 0, 100, 60, 60), box(0, 0, 0, 100, 10, 60),
                box(0, 50, 0, 100, 60, 60)}),
          {x_cylinder(3, -1, 25, 15, 5), x_cylinder(3, -1, 25, 45, 5)});
  doc.instance(doc.root(), doc.product(crate_box, "box"), TopLoc_Location(), "box");
  doc.instance(doc.root(), doc.product(box(10, 10, 10, 90, 50, 40), "cargo"), TopLoc_Location(),
               "cargo");
  const TopoDS_Shape lid = cut(fuse({box(0, 0, 60, 100, 60, 70), box(-10, 0, 0, 0, 60, 70)}),
                               {x_cylinder(3, -11, 1, 15, 5), x_cylinder(3, -11, 1, 45, 5)});
  doc.instance(doc.root(), doc.product(lid, "lid"), TopLoc_Location(), "lid");
  // The screw in its own frame: head x in [-5, 0], shank x in [0, 35], axis the x axis.
  const TDF_Label screw =
      doc.product(fuse({x_cylinder(6, -5, 0, 0, 0), x_cylinder(3, 0, 35, 0, 0)}), "screw");
  doc.instance(doc.root(), screw, translation(-10, 15, 5), "screw1");
  doc.instance(doc.root(), screw, translation(-10, 45, 5), "screw2");
  doc.write(dir / "crate.step");
}

// Two levels of assembly with a rotation, for the composition of locations: the cube [0, 10]^3
// turned a quarter about +z, moved by (0, 50, 0) inside "sub", which is moved by (100, 0, 0):
// world box [90, 100] x [50, 60] x [0, 10]. A second instance has no name of its own.
void write_nested(const fs::path& dir) {
  StepDocument doc("nested");
  const TDF_Label sub = doc.assembly("sub");
  const TDF_Label cube = doc.product(box(0, 0, 0, 10, 10, 10), "cube");
  gp_Trsf t;
  t.SetRotation(gp_Ax1(gp::Origin(), gp::DZ()), M_PI / 2);
  gp_Trsf move;
  move.SetTranslation(gp_Vec(0, 50, 0));
  doc.instance(sub, cube, TopLoc_Location(move * t), "corner cube");
  doc.instance(sub, cube, translation(0, 0, 20), "");
  doc.instance(doc.root(), sub, translation(100, 0, 0), "sub");
  doc.write(dir / "nested.step");
}

void write_brep(const TopoDS_Shape& s, const fs::path& path) {
  if (!BRepTools::Write(s, path.string().c_str())) throw std::runtime_error("cannot write " + path.string());
  std::cout << "wrote " << path.string() << '\n';
}

void write_iges_faces(const std::vector<TopoDS_Shape>& faces, const fs::path& path) {
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 0);  // mode 0: trimmed surfaces (a surface model), no solids
  for (const TopoDS_Shape& f : faces) writer.AddShape(f);
  writer.ComputeModel();
  if (!writer.Write(path.string().c_str())) throw std::runtime_error("cannot write " + path.string());
  std::cout << "wrote " << path.string() << '\n';
}

void write_test_files(const fs::path& dir) {
  // Two solids in one compound: two parts "two_boxes" and "two_boxes-2".
  BRep_Builder b;
  TopoDS_Compound two;
  b.MakeCompound(two);
  b.Add(two, box(0, 0, 0, 10, 10, 10));
  b.Add(two, box(20, 0, 0, 30, 10, 10));
  write_brep(two, dir / "two_boxes.brep");

  // A box and a solid without any face: one part and a warning.
  TopoDS_Compound with_empty;
  b.MakeCompound(with_empty);
  b.Add(with_empty, box(0, 0, 0, 10, 20, 30));
  TopoDS_Solid empty;
  b.MakeSolid(empty);
  b.Add(with_empty, empty);
  write_brep(with_empty, dir / "empty_solid.brep");

  // The faces of a 10 x 20 x 30 box written as separate trimmed surfaces, and the same without
  // its top face (an open surface model that cannot be sewn closed).
  std::vector<TopoDS_Shape> faces;
  for (TopExp_Explorer ex(box(0, 0, 0, 10, 20, 30), TopAbs_FACE); ex.More(); ex.Next()) {
    faces.push_back(ex.Current());
  }
  write_iges_faces(faces, dir / "box_faces.igs");
  faces.pop_back();
  write_iges_faces(faces, dir / "open_box.igs");
  write_nested(dir);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_step_examples <data/assemblies dir> <tests/data/occt dir>\n";
    return 2;
  }
  try {
    const fs::path data = argv[1], tests = argv[2];
    fs::create_directories(data);
    fs::create_directories(tests);
    write_simple(data);
    write_crate(data);
    write_test_files(tests);
  } catch (const std::exception& e) {
    std::cerr << "make_step_examples: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
