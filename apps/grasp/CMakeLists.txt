# The command-line program; depends on everything, nothing depends on it (docs/design.md).
add_executable(grasp
  main.cpp
  console.cpp
  load_input.cpp
  info.cpp
  contacts.cpp
  plan.cpp
  render.cpp
  sequences.cpp
  directions.cpp
)
target_compile_definitions(grasp PRIVATE GRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(grasp PRIVATE grasp::core grasp::extended grasp::report_html grasp::render CLI11::CLI11
                      grasp_warnings nlohmann_json::nlohmann_json)
