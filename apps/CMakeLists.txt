# The inertigrasp command-line tool: one executable, one source file per
# subcommand.
add_executable(inertigrasp
  main.cpp
  inspect_command.cpp
  evaluate_command.cpp
  json_conversions.cpp
)
target_link_libraries(inertigrasp PRIVATE inertigrasp::geometry inertigrasp::closure inertigrasp::quality CLI11::CLI11 nlohmann_json::nlohmann_json)
inertigrasp_warnings(inertigrasp)
