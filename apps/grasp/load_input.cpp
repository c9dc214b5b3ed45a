#include <string>

#include "commands.h"

namespace grasp::cli {

LoadResult load_with_progress(const InputArgs& input, const Console& console) {
  Progress progress(console);
  LoadOptions options;
  options.progress = [&progress](const std::string& stage, double fraction) {
    progress.update(stage.empty() ? std::string("loading") : "loading: " + stage, fraction);
  };
  LoadResult result = load_assembly(input.file, options);
  progress.finish();
  for (const std::string& w : result.warnings) console.warning(w);
  return result;
}

}  // namespace grasp::cli
