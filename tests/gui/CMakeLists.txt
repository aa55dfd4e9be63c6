# Desktop GUI tests (Qt Test). GL tests run under xvfb-run (QOpenGLWidget needs a display);
# the property/undo logic test runs under the offscreen platform.
shellsph_add_qtest(NAME test_gui_properties SOURCES test_gui_properties.cpp
  LIBS shellsph_desktop TIMEOUT 60 LABELS gui ENV SHELLSPH_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR})
shellsph_add_qtest(NAME test_gui_window SOURCES test_gui_window.cpp gui_test_support.cpp
  LIBS shellsph_desktop GL TIMEOUT 900 LABELS gui
  ENV SHELLSPH_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR})
# The Study panel starts `shellsph run` child processes: the test names the executable.
shellsph_add_qtest(NAME test_gui_study SOURCES test_gui_study.cpp gui_test_support.cpp
  LIBS shellsph_desktop GL TIMEOUT 600 LABELS gui study
  ENV SHELLSPH_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR} SHELLSPH_EXECUTABLE=$<TARGET_FILE:shellsph>)
add_dependencies(test_gui_study shellsph)
# Issue 16 (desktop side): post-processing and document behaviour; the live-view budget logic.
shellsph_add_qtest(NAME test_gui_post SOURCES test_gui_post.cpp gui_test_support.cpp
  LIBS shellsph_desktop GL TIMEOUT 900 LABELS gui
  ENV SHELLSPH_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR})
# Issue 14: pick an edge or region in the view, attach a support or a load to it.
shellsph_add_qtest(NAME test_gui_attach SOURCES test_gui_attach.cpp gui_test_support.cpp
  LIBS shellsph_desktop GL TIMEOUT 300 LABELS gui
  ENV SHELLSPH_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR})
shellsph_add_qtest(NAME test_gui_live_budget SOURCES test_gui_live_budget.cpp
  LIBS shellsph_desktop TIMEOUT 60 LABELS gui)
# Benchmark, not a test (bench_gui_live.sh runs it and writes docs/performance.md).
add_executable(bench_gui_live bench_gui_live.cpp gui_test_support.cpp)
set_target_properties(bench_gui_live PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(bench_gui_live PRIVATE shellsph_desktop shellsph::osmesa Qt6::Test
  shellsph_warnings)
vtk_module_autoinit(TARGETS bench_gui_live MODULES ${VTK_LIBRARIES})
