# Build step of the viewer: bundles src/main.js and three.js into one
# minified script with esbuild, and checks that it can be inlined in a
# <script> element (no "</script" inside).
#   cmake -DNODE=... -DNPM_DIR=... -DENTRY=src/main.js -DOUTPUT=viewer.bundle.js -P bundle.cmake
set(ENV{NODE_PATH} "${NPM_DIR}/node_modules")  # the sources import 'three' from the build tree
execute_process(
  COMMAND "${NODE}" "${NPM_DIR}/node_modules/esbuild/bin/esbuild" "${ENTRY}" --bundle --minify --format=iife
          --target=es2020 --legal-comments=eof --log-level=warning "--outfile=${OUTPUT}"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "inertigrasp viewer: esbuild failed to bundle ${ENTRY} (${result})")
endif()
file(READ "${OUTPUT}" script)
string(TOLOWER "${script}" script)
string(FIND "${script}" "</script" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "inertigrasp viewer: ${OUTPUT} contains \"</script\" at byte ${at}; it cannot be inlined")
endif()
