# The browser viewer the inertigrasp tool embeds in its HTML pages
# (`inertigrasp view`, `plan --html`): at build time `npm ci` installs the
# pinned packages into the build tree, esbuild bundles src/*.js with three.js
# into one minified script, and cmake/EmbedFile.cmake turns the script and
# page.html into C++ arrays (target inertigrasp_viewer_assets,
# viewer_assets.hpp). Needs node and npm, and the npm registry once.
#
# Without them, or with INERTIGRASP_BUILD_VIEWER=OFF, the tool still builds:
# the assets are empty (absent_viewer.cpp) and `--html` is refused with a
# message saying why (plan_html.cpp).
if(INERTIGRASP_BUILD_VIEWER)
  find_program(INERTIGRASP_NPM npm)
  find_program(INERTIGRASP_NODE node)
  if(NOT INERTIGRASP_NPM OR NOT INERTIGRASP_NODE)
    message(WARNING
      "inertigrasp viewer: not built: node and npm are needed (found node: '${INERTIGRASP_NODE}', "
      "npm: '${INERTIGRASP_NPM}'); install Node.js 20 with npm and reconfigure for `--html`")
    set(viewer_absent TRUE)
  endif()
else()
  message(STATUS "inertigrasp viewer: not built (INERTIGRASP_BUILD_VIEWER=OFF); the tool refuses `--html`")
  set(viewer_absent TRUE)
endif()
if(viewer_absent)
  unset(INERTIGRASP_VIEWER_NODE_MODULES CACHE)  # no viewer_test (tests/apps)
  add_library(inertigrasp_viewer_assets STATIC absent_viewer.cpp)
  target_include_directories(inertigrasp_viewer_assets INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
  return()
endif()

set(viewer_npm_dir "${CMAKE_CURRENT_BINARY_DIR}/npm")
# The viewer test (tests/apps) drives chromium with playwright-core from here.
set(INERTIGRASP_VIEWER_NODE_MODULES "${viewer_npm_dir}/node_modules" CACHE INTERNAL "npm packages of the viewer")

add_custom_command(
  OUTPUT "${viewer_npm_dir}/npm-ci.stamp"
  COMMAND "${CMAKE_COMMAND}" "-DNPM=${INERTIGRASP_NPM}" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
          "-DNPM_DIR=${viewer_npm_dir}" "-DSTAMP=${viewer_npm_dir}/npm-ci.stamp"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake"
  DEPENDS package.json package-lock.json npm_ci.cmake
  COMMENT "npm ci: three, esbuild, playwright-core for the viewer"
  VERBATIM)

set(viewer_sources src/main.js src/scene_data.js src/scene_objects.js src/friction_cone.js src/camera_framing.js
                   src/trajectory_replay.js src/replay_control.js)
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/viewer.bundle.js"
  COMMAND "${CMAKE_COMMAND}" "-DNODE=${INERTIGRASP_NODE}" "-DNPM_DIR=${viewer_npm_dir}"
          "-DENTRY=${CMAKE_CURRENT_SOURCE_DIR}/src/main.js" "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer.bundle.js"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/bundle.cmake"
  DEPENDS ${viewer_sources} bundle.cmake "${viewer_npm_dir}/npm-ci.stamp"
  COMMENT "esbuild: bundling the viewer script"
  VERBATIM)

set(viewer_embedded)
foreach(asset IN ITEMS "viewer_script|${CMAKE_CURRENT_BINARY_DIR}/viewer.bundle.js"
                       "viewer_page|${CMAKE_CURRENT_SOURCE_DIR}/page.html")
  string(REPLACE "|" ";" asset "${asset}")
  list(GET asset 0 symbol)
  list(GET asset 1 input)
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp"
    COMMAND "${CMAKE_COMMAND}" "-DINPUT=${input}" "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp"
            "-DSYMBOL=${symbol}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
    DEPENDS "${input}" "${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake"
    COMMENT "embedding ${symbol}"
    VERBATIM)
  list(APPEND viewer_embedded "${CMAKE_CURRENT_BINARY_DIR}/${symbol}_data.cpp")
endforeach()

add_library(inertigrasp_viewer_assets STATIC ${viewer_embedded})
target_include_directories(inertigrasp_viewer_assets INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
