# Sanitizer and fuzzing builds (docs/reliability.md). Included by the top-level
# CMakeLists.txt before the modules, so that the flags reach every target of
# the project (the library, the tests, the apps). Third-party libraries come
# from Debian and are NOT instrumented: ASan still sees our heap, TSan may
# report races inside TBB/Embree (tests/sanitizers/tsan.supp).
#
#   -DINERTIGRASP_SANITIZE=address  ASan + UBSan, UB is fatal
#                                   (-fno-sanitize-recover=undefined): gcc or clang
#   -DINERTIGRASP_SANITIZE=thread   TSan: gcc or clang
#   -DINERTIGRASP_FUZZ=ON           clang only: ASan + UBSan + libFuzzer
#                                   coverage everywhere, and the *_fuzz
#                                   executables of tests/fuzz (scripts/fuzz)
#
# Without any of them nothing changes. Use a separate build directory for each
# (scripts/test --sanitize, scripts/fuzz do).
set(INERTIGRASP_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE INERTIGRASP_SANITIZE PROPERTY STRINGS "" address thread)
option(INERTIGRASP_FUZZ "Build the libFuzzer targets (clang), everything with ASan+UBSan" OFF)

# -g1: line tables, so that sanitizer reports name files and lines without
# the compile cost of full debug information.
set(_inertigrasp_sanitizer_common -fno-omit-frame-pointer -g1)

# clang links the ASan runtime statically into each executable by default,
# and a shared library (the Python module) gets none: it needs the runtime
# preloaded into python3 (scripts/test does). The CLI and test programs that
# such a python3 starts inherit LD_PRELOAD, and a static runtime next to the
# preloaded one aborts ("linked against incompatible ASan runtimes"). So with
# clang every executable uses the shared runtime, as gcc's do by default
# (-shared-libasan), found through an rpath to clang's runtime folder. The
# libFuzzer executables keep the static one (-static-libsan in
# tests/fuzz/CMakeLists.txt: libFuzzer's startup order needs it).
set(_inertigrasp_asan_link -fsanitize=address,undefined)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND (INERTIGRASP_FUZZ OR INERTIGRASP_SANITIZE STREQUAL "address"))
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} --print-runtime-dir
                  OUTPUT_VARIABLE _inertigrasp_clang_runtime_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _inertigrasp_asan_link -shared-libasan "-Wl,-rpath,${_inertigrasp_clang_runtime_dir}")
endif()

if(INERTIGRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INERTIGRASP_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
  endif()
  # The fuzz build is an ASan+UBSan build too: scripts/test --sanitize
  # address runs the whole suite in it (build-fuzz, its default).
  if(INERTIGRASP_SANITIZE AND NOT INERTIGRASP_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "INERTIGRASP_FUZZ builds with ASan+UBSan: INERTIGRASP_SANITIZE='${INERTIGRASP_SANITIZE}' cannot be added")
  endif()
  # fuzzer-no-link: coverage instrumentation in every object; only the fuzz
  # executables link libFuzzer itself (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      ${_inertigrasp_sanitizer_common})
  add_link_options(${_inertigrasp_asan_link})
elseif(INERTIGRASP_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      ${_inertigrasp_sanitizer_common})
  add_link_options(${_inertigrasp_asan_link})
elseif(INERTIGRASP_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread ${_inertigrasp_sanitizer_common})
  add_link_options(-fsanitize=thread)
  # TSan sees TBB's task hand-over only when libtbb, and Embree (which
  # inlines TBB's task code), are instrumented: scripts/test --sanitize thread
  # passes -DTBB_DIR / -Dembree_DIR into <build>/_tsan-deps, built by
  # scripts/tsan-deps (which leaves a stamp per library in the prefix). With
  # Debian's libraries TBB-parallel code shows false races in our frames.
  foreach(_inertigrasp_dep IN ITEMS tbb:TBB_DIR embree:embree_DIR)
    string(REPLACE ":" ";" _inertigrasp_dep "${_inertigrasp_dep}")
    list(GET _inertigrasp_dep 0 _inertigrasp_dep_name)
    list(GET _inertigrasp_dep 1 _inertigrasp_dep_var)
    get_filename_component(_inertigrasp_dep_prefix "${${_inertigrasp_dep_var}}/../../.." ABSOLUTE)
    if(EXISTS "${_inertigrasp_dep_prefix}/inertigrasp-tsan-${_inertigrasp_dep_name}.stamp")
      message(STATUS "TSan: instrumented ${_inertigrasp_dep_name} from ${_inertigrasp_dep_prefix}")
    else()
      message(WARNING "INERTIGRASP_SANITIZE=thread with an uninstrumented ${_inertigrasp_dep_name} "
                      "(${_inertigrasp_dep_var}=${${_inertigrasp_dep_var}}): TSan will report false races in "
                      "TBB-parallel code; use scripts/test --sanitize thread, or the folders scripts/tsan-deps prints")
    endif()
  endforeach()
elseif(INERTIGRASP_SANITIZE)
  message(FATAL_ERROR "INERTIGRASP_SANITIZE='${INERTIGRASP_SANITIZE}': accepted are '', address, thread")
endif()

# CTest TIMEOUTs of the long tests (the hostile corpus shards: 4-5 min each
# under ASan on an idle 2-core machine, past 10 min on a loaded one) are
# multiplied by this in sanitizer builds; the normal build keeps its limits.
if(INERTIGRASP_FUZZ OR INERTIGRASP_SANITIZE)
  set(INERTIGRASP_TEST_TIMEOUT_SCALE 5)
else()
  set(INERTIGRASP_TEST_TIMEOUT_SCALE 1)
endif()
