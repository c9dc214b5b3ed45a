# The HTML report in headless Chromium (tests/web/report_test.mjs): every example's report opened,
# its animation checked against the plan JSON, an AND-arc clicked, the crate's screenshot compared
# with tests/data/report/crate.png. Not under the sanitizers: it tests the page, not the C++.
#   ctest --test-dir build -L browser --output-on-failure
#   node tests/web/report_test.mjs ... --update    (the command below plus --update: a new reference)
if(GRASP_SANITIZE)
  return()
endif()

add_test(NAME web.report_viewer
  COMMAND ${GRASP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.mjs
          --grasp $<TARGET_FILE:grasp>
          --data ${PROJECT_SOURCE_DIR}/data
          --node-modules ${CMAKE_BINARY_DIR}/web/node_modules
          --out ${CMAKE_CURRENT_BINARY_DIR}/report-test
          --reference ${PROJECT_SOURCE_DIR}/tests/data/report/crate.png)
set_tests_properties(web.report_viewer PROPERTIES LABELS browser TIMEOUT 1200)
