// The HTML report's viewer, built from web/src (web/CMakeLists.txt: esbuild bundles three.js and
// the viewer into one minified script) and embedded in the program by web/embed.py, so that
// `grasp plan FILE --html OUT` writes one self-contained file.
#pragma once

#include <string_view>

namespace grasp::detail {

// The viewer's JavaScript (an IIFE; it builds the page from <script id="grasp-data">). It never
// contains "</script".
std::string_view report_script();
// The page's style sheet. It never contains "</style".
std::string_view report_style();

}  // namespace grasp::detail
