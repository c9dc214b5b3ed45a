// Writes .grasp.json assemblies as STEP files (include/grasp/io/export.h), for the example
// products of data/assemblies/ (tools/models/export-step runs it on each) or any description:
//
//   export_step data/assemblies/doorbell.grasp.json data/assemblies/doorbell.step
//
// Prints what it wrote and what STEP cannot carry (declared threads, fixed pairs) on stderr;
// exit status 2 for bad input, with the loader's one-line message.
#include <exception>
#include <iostream>
#include <string>

#include "grasp/io/export.h"
#include "grasp/model/error.h"

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: export_step INPUT.grasp.json OUTPUT.step\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    const grasp::StepExport e = grasp::export_step(argv[1], argv[2]);
    std::cerr << "wrote " << argv[2] << ": " << e.parts << " parts, " << e.products
              << " distinct solids\n";
    for (const std::string& w : e.warnings)
      std::cerr << "warning: " << argv[1] << ": " << w << '\n';
  } catch (const grasp::Error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
