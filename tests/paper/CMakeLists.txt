# The reproduction report's plot and table scripts (bench/plots), driven by
# Debian's Python: their shared helpers one by one (paper_plotlib_test); the
# scripts on a synthetic database with every experiment and on an empty one
# (paper_plots_synthetic_test), and on the real database the harness writes
# for bench/experiments/tiny.json (paper_plots_tiny_test).
# The full PDF build with results (./scripts/paper) is not a test.
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter)
add_test(NAME paper_plots_synthetic_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py synthetic ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_plots_synthetic_test PROPERTIES TIMEOUT 600)
# The helpers the scripts share (bench/plots/plotlib.py) against hand-worked values.
add_test(NAME paper_plotlib_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plotlib_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_plotlib_test PROPERTIES TIMEOUT 120)
# The plot and table scripts on small databases of hand-chosen rows.
add_test(NAME paper_scripts_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_scripts_test PROPERTIES TIMEOUT 300)
# The physics-prediction analysis (bench/plots/prediction.py): ROC AUC against
# hand-worked values and SciPy, and its scripts on a database of known answer.
add_test(NAME paper_prediction_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prediction_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_prediction_test PROPERTIES TIMEOUT 300)
# The report built with no result generated: every figure and table a "not
# measured" box, names with underscores printed as they are. Skipped (77)
# without latexmk and pdflatex, which ./scripts/test does not install.
add_test(NAME paper_report_missing_test
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_report_missing_test PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
if(INERTIGRASP_BUILD_BENCH)
  add_test(NAME paper_plots_tiny_test
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py tiny ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:inertigrasp-bench>)
  set_tests_properties(paper_plots_tiny_test PROPERTIES TIMEOUT 900
    ENVIRONMENT "INERTIGRASP_SHARED_MESHES=${INERTIGRASP_SHARED_MESHES}")
endif()
