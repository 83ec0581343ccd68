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
  rho_option.cpp
  plan_settings.cpp
  robot_option.cpp
  batch_command.cpp
  batch_manifest.cpp
  batch_job.cpp
  batch_isolation.cpp
  hdf5_file.cpp
  hdf5_grasp_file.cpp
  view_command.cpp
  plan_html.cpp
  simulate_command.cpp
  grasp_physics.cpp
)
target_link_libraries(inertigrasp PRIVATE inertigrasp::geometry inertigrasp::closure inertigrasp::quality inertigrasp::planner inertigrasp::simulation CLI11::CLI11 nlohmann_json::nlohmann_json
  assimp::assimp ZLIB::ZLIB)
target_link_libraries(inertigrasp PRIVATE inertigrasp_viewer_assets)
# `inertigrasp batch`: HDF5 grasp files, stamped with the library version.
target_link_libraries(inertigrasp PRIVATE HDF5::HDF5)
target_compile_definitions(inertigrasp PRIVATE INERTIGRASP_VERSION="${PROJECT_VERSION}")
inertigrasp_warnings(inertigrasp)
