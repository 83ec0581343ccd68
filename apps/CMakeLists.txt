# The inertigrasp command-line tool: one executable, one source file per
# subcommand.
add_subdirectory(viewer)  # the HTML viewer's bundled script (npm, esbuild)
add_executable(inertigrasp
  main.cpp
  inspect_command.cpp
  evaluate_command.cpp
  plan_command.cpp
  plan_json.cpp
  plan_scene.cpp
  plan_glb.cpp
  plan_png.cpp
  png_writer.cpp
  json_conversions.cpp
  view_command.cpp
  plan_html.cpp
)
target_link_libraries(inertigrasp PRIVATE inertigrasp::geometry inertigrasp::closure inertigrasp::quality inertigrasp::planner CLI11::CLI11 nlohmann_json::nlohmann_json
  assimp::assimp ZLIB::ZLIB)
target_link_libraries(inertigrasp PRIVATE inertigrasp_viewer_assets)
inertigrasp_warnings(inertigrasp)
