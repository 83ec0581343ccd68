# Build step of the viewer (apps/viewer/CMakeLists.txt): installs the pinned
# npm packages (package-lock.json) into a build-tree folder with `npm ci`,
# never into the source tree, and fails with a message that says what is
# missing when npm or the registry cannot be reached.
#   cmake -DNPM=... -DSOURCE_DIR=apps/viewer -DNPM_DIR=<build>/npm -DSTAMP=file -P npm_ci.cmake
file(MAKE_DIRECTORY "${NPM_DIR}")
file(COPY_FILE "${SOURCE_DIR}/package.json" "${NPM_DIR}/package.json" ONLY_IF_DIFFERENT)
file(COPY_FILE "${SOURCE_DIR}/package-lock.json" "${NPM_DIR}/package-lock.json" ONLY_IF_DIFFERENT)
execute_process(
  COMMAND "${NPM}" ci --no-audit --no-fund --ignore-scripts --loglevel=error
  WORKING_DIRECTORY "${NPM_DIR}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR
    "inertigrasp viewer: `npm ci` in ${NPM_DIR} failed (${result}). The viewer needs the npm packages pinned in "
    "${SOURCE_DIR}/package-lock.json (three, esbuild, playwright-core) from the npm registry: is it reachable?\n"
    "${output}")
endif()
foreach(tool esbuild three playwright-core)
  if(NOT EXISTS "${NPM_DIR}/node_modules/${tool}/package.json")
    message(FATAL_ERROR "inertigrasp viewer: `npm ci` ran but ${NPM_DIR}/node_modules/${tool} is missing")
  endif()
endforeach()
file(TOUCH "${STAMP}")
