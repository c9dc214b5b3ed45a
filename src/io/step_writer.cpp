// .grasp.json → STEP through OpenCASCADE XCAF (include/grasp/io/export.h).
#include <APIHeaderSection_MakeHeader.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <map>

#include "grasp/io/export.h"
#include "grasp/model/error.h"
#include "io/detail/csg.h"
#include "io/detail/occt_shape.h"
#include "io/detail/readers.h"

namespace grasp {
namespace {

// An XCAF document, closed however the export ends.
class XcafDocument {
 public:
  XcafDocument() : app_(XCAFApp_Application::GetApplication()) {
    app_->NewDocument("MDTV-XCAF", doc_);
    tool_ = XCAFDoc_DocumentTool::ShapeTool(doc_->Main());
  }
  ~XcafDocument() { app_->Close(doc_); }
  XcafDocument(const XcafDocument&) = delete;
  XcafDocument& operator=(const XcafDocument&) = delete;

  [[nodiscard]] const Handle(TDocStd_Document) & doc() const { return doc_; }
  [[nodiscard]] const Handle(XCAFDoc_ShapeTool) & tool() const { return tool_; }

 private:
  Handle(XCAFApp_Application) app_;
  Handle(TDocStd_Document) doc_;
  Handle(XCAFDoc_ShapeTool) tool_;
};

void set_name(const TDF_Label& label, const std::string& name) {
  TDataStd_Name::Set(label, TCollection_ExtendedString(name.c_str(), true));
}

// The writer stamps FILE_NAME with the current time; a fixed stamp keeps exports reproducible.
constexpr const char* kTimeStamp = "2000-01-01T00:00:00";

}  // namespace

StepExport export_step(const std::filesystem::path& input, const std::filesystem::path& output) {
  const std::string in = input.string(), out = output.string();
  if (!in.ends_with(".grasp.json")) {
    throw Error(in, "only .grasp.json descriptions can be exported (CAD files are STEP already)");
  }
  std::vector<detail::PartShape> shapes;
  const LoadResult loaded = detail::read_grasp_json(input, LoadOptions{}, &shapes);
  const Assembly& assembly = loaded.assembly;

  StepExport result;
  if (!assembly.threads.empty()) {
    result.warnings.push_back(std::to_string(assembly.threads.size()) +
                              " thread declaration(s) not written: STEP has none, so a reader sees "
                              "the threaded parts as plain cylinders");
  }
  if (!assembly.fixed.empty()) {
    result.warnings.push_back(std::to_string(assembly.fixed.size()) +
                              " fixed pair(s) not written: STEP has no glued or press-fit joints");
  }
  try {
    XcafDocument doc;
    const TDF_Label root = doc.tool()->NewShape();
    set_name(root, assembly.name);
    std::map<std::string, TDF_Label> products;  // PartShape::key -> product label
    for (const detail::PartShape& part : shapes) {
      auto [it, fresh] = products.try_emplace(part.key);
      if (fresh) {
        it->second = doc.tool()->AddShape(part.shape, false);
        set_name(it->second, part.name);
      }
      const TDF_Label instance =
          doc.tool()->AddComponent(root, it->second, detail::pose_location(part.pose));
      set_name(instance, part.name);
      ++result.parts;
    }
    result.products = static_cast<int>(products.size());
    doc.tool()->UpdateAssemblies();

    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    writer.SetColorMode(false);
    writer.SetLayerMode(false);
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    if (!writer.Transfer(doc.doc(), STEPControl_AsIs)) {
      throw Error(in, "STEP translation failed");
    }
    const Handle(StepData_StepModel) model = writer.ChangeWriter().Model();
    APIHeaderSection_MakeHeader header(model);
    header.SetTimeStamp(new TCollection_HAsciiString(kTimeStamp));
    // OpenCASCADE numbers assembly usages from a process-wide counter; number them per file.
    int usage = 0;
    for (int i = 1; i <= model->NbEntities(); ++i) {
      const auto nauo = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(model->Value(i));
      if (!nauo.IsNull()) nauo->SetId(new TCollection_HAsciiString(++usage));
    }
    if (writer.Write(out.c_str()) != IFSelect_RetDone) {
      throw Error(out, "cannot write the STEP file");
    }
  } catch (const Standard_Failure& e) {
    throw Error(in, std::string("STEP export failed: ") + e.GetMessageString());
  }
  return result;
}

}  // namespace grasp
