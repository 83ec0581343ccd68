# The inertigrasp command-line tool: one executable, one source file per
# subcommand.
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
)
target_link_libraries(inertigrasp PRIVATE inertigrasp::geometry inertigrasp::closure inertigrasp::quality inertigrasp::planner CLI11::CLI11 nlohmann_json::nlohmann_json
  assimp::assimp ZLIB::ZLIB)
inertigrasp_warnings(inertigrasp)
