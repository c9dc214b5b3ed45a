# The viewer of the HTML reports (`grasp plan FILE --html OUT`): web/src bundled with three.js by
# esbuild into one minified script, embedded in the program as C++ (grasp_report_assets).
#
#   1. package.json and package-lock.json copied to ${CMAKE_BINARY_DIR}/web, `npm ci` there
#      (again only when the lock changes: a stamp file)
#   2. web/src copied beside them, so that its imports find node_modules
#   3. esbuild: src/main.js -> report.js (IIFE, minified, es2020), src/report.css -> report.css
#   4. embed.py: both into ${CMAKE_BINARY_DIR}/generated/report_assets.cpp (rewritten only when
#      they change), compiled into the static library grasp_report_assets
# Nothing runs when nothing in web/ changed.

find_program(GRASP_NODE node)
find_program(GRASP_NPM npm)
find_program(GRASP_PYTHON3 python3)
foreach(tool GRASP_NODE GRASP_NPM GRASP_PYTHON3)
  if(NOT ${tool})
    message(FATAL_ERROR "The HTML report's viewer needs node, npm and python3, and ${tool} was not "
                        "found: run scripts/install-deps, then configure again.")
  endif()
endforeach()

set(GRASP_WEB_DIR ${CMAKE_BINARY_DIR}/web)
set(web_dir ${GRASP_WEB_DIR})
set(web_generated ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${web_dir}/src ${web_generated})

# 1. The packages, from the committed lock.
set(npm_stamp ${web_dir}/npm-ci.stamp)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${web_dir}
  COMMAND ${GRASP_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  WORKING_DIRECTORY ${web_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: three.js, esbuild and playwright-core for the report viewer"
  VERBATIM)

# 2. The sources (one flat folder: a new file is added here), copied when they change.
set(web_sources main.js animation.js viewer.js graphs.js report.css)
set(web_copies)
foreach(name ${web_sources})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/src/${name})
  add_custom_command(
    OUTPUT ${web_dir}/src/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${web_dir}/src/${name}
    DEPENDS ${source}
    VERBATIM)
  list(APPEND web_copies ${web_dir}/src/${name})
endforeach()

# 3. The bundle.
set(esbuild ${web_dir}/node_modules/esbuild/bin/esbuild)
add_custom_command(
  OUTPUT ${web_dir}/report.js ${web_dir}/report.css
  COMMAND ${esbuild} src/main.js --bundle --format=iife --minify --target=es2020
          --platform=browser --charset=utf8 --log-level=warning --outfile=report.js
  COMMAND ${esbuild} src/report.css --bundle --minify --charset=utf8
          --log-level=warning --outfile=report.css
  WORKING_DIRECTORY ${web_dir}
  DEPENDS ${npm_stamp} ${web_copies}
  COMMENT "esbuild: the report viewer (report.js, report.css)"
  VERBATIM)

# 4. The C++ that embeds them.
add_custom_command(
  OUTPUT ${web_generated}/report_assets.cpp
  COMMAND ${GRASP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/embed.py ${web_dir}/report.js
          ${web_dir}/report.css ${web_generated}/report_assets.cpp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed.py ${web_dir}/report.js ${web_dir}/report.css
  COMMENT "embed.py: report_assets.cpp"
  VERBATIM)

add_library(grasp_report_assets STATIC ${web_generated}/report_assets.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/report_assets.h)
target_include_directories(grasp_report_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_report_assets PRIVATE grasp_warnings)
set_target_properties(grasp_report_assets PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(grasp::report_assets ALIAS grasp_report_assets)
