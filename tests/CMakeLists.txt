# Test suites, one folder per area (each owns its CMakeLists.txt). Every test is a Qt Test
# program registered in CTest through shellsph_add_qtest().
#
#   shellsph_add_qtest(NAME test_name SOURCES a.cpp ... [LIBS lib ...] [GL] [VTK]
#                      [TIMEOUT seconds] [LABELS label ...] [ARGS arg ...] [ENV VAR=value ...])
#
#   GL   the test needs an OpenGL context from a display (QOpenGLWidget, VTK in Qt): it runs
#        under `xvfb-run -a` with the xcb platform. Without GL the test runs with
#        QT_QPA_PLATFORM=offscreen (Qt logic and widgets, no GL) and DISPLAY unset, which is
#        also right for headless offscreen (OSMesa) rendering.
#   VTK  the test itself creates VTK rendering objects: adds the VTK factory registration
#        (vtk_module_autoinit) and puts OSMesa first on the link line.
# Core tests use QTEST_GUILESS_MAIN and link only shellsph_core (+ Qt6::Test).
# Every test runs with OMP_NUM_THREADS=1: ctest -j2 already uses both cores, and OpenMP teams
# on an oversubscribed machine spin (measured 10x slower); results do not depend on threads.
# Settings and caches go to build/test-home (XDG_* variables), never the user's.
# The test runs in its build folder; SHELLSPH_SOURCE_DIR (compile definition of every test in
# this folder) locates tests/data, cases/ and baselines.

set(CMAKE_AUTOMOC ON)
add_compile_definitions(SHELLSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Timeouts are set for an unloaded 2-core machine; on a shared or slower one, scale them all
# (e.g. -DSHELLSPH_TEST_TIMEOUT_SCALE=3) rather than editing each test.
set(SHELLSPH_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor applied to every test timeout")
find_program(XVFB_RUN xvfb-run)

# Tests never read or write the user's settings, caches or runtime folder: QSettings,
# QStandardPaths and Qt's runtime directory point into the build tree (the runtime folder must
# be private, or Qt warns on every start).
set(SHELLSPH_TEST_HOME ${CMAKE_BINARY_DIR}/test-home)
file(MAKE_DIRECTORY ${SHELLSPH_TEST_HOME}/config ${SHELLSPH_TEST_HOME}/data
     ${SHELLSPH_TEST_HOME}/cache ${SHELLSPH_TEST_HOME}/runtime)
file(CHMOD ${SHELLSPH_TEST_HOME}/runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE
     OWNER_EXECUTE)
set(SHELLSPH_TEST_ENV
  XDG_CONFIG_HOME=${SHELLSPH_TEST_HOME}/config
  XDG_DATA_HOME=${SHELLSPH_TEST_HOME}/data
  XDG_CACHE_HOME=${SHELLSPH_TEST_HOME}/cache
  XDG_RUNTIME_DIR=${SHELLSPH_TEST_HOME}/runtime)

function(shellsph_add_qtest)
  cmake_parse_arguments(T "GL;VTK" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;ARGS;ENV" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "shellsph_add_qtest: NAME and SOURCES are required")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${SHELLSPH_TEST_TIMEOUT_SCALE}")

  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES ENABLE_EXPORTS ON)  # GLX stand-ins, see app/
  if(T_VTK OR T_GL)
    if(NOT SHELLSPH_GUI)
      message(FATAL_ERROR "shellsph_add_qtest(${T_NAME}): GL/VTK tests need SHELLSPH_GUI=ON")
    endif()
    target_link_libraries(${T_NAME} PRIVATE shellsph::osmesa)
    vtk_module_autoinit(TARGETS ${T_NAME} MODULES ${VTK_LIBRARIES})
  endif()
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} Qt6::Test shellsph_warnings)

  if(T_GL)
    if(NOT XVFB_RUN)
      message(FATAL_ERROR "xvfb-run not found (install xvfb and xauth): needed by ${T_NAME}")
    endif()
    add_test(NAME ${T_NAME}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24 -nolisten tcp"
                     $<TARGET_FILE:${T_NAME}> ${T_ARGS})
    set(_env QT_QPA_PLATFORM=xcb OMP_NUM_THREADS=1)
    list(APPEND T_LABELS gl)
  else()
    add_test(NAME ${T_NAME} COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY
                                    --unset=WAYLAND_DISPLAY $<TARGET_FILE:${T_NAME}> ${T_ARGS})
    set(_env QT_QPA_PLATFORM=offscreen OMP_NUM_THREADS=1)
  endif()
  # Qt Test's own watchdog (5 min per test function by default) follows the test's timeout, so
  # that SHELLSPH_TEST_TIMEOUT_SCALE (x8 under the sanitizers) scales it too (issue 19:
  # test_gui_post::liveViewModes hit the 5 min under ASan on a loaded machine, no report).
  list(APPEND _env QTEST_FUNCTION_TIMEOUT=${T_TIMEOUT}000)
  set_tests_properties(${T_NAME} PROPERTIES
    TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "${_env};${SHELLSPH_TEST_ENV};${T_ENV}"
    LABELS "${T_LABELS}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foreach(dir core solver io study validation foundation loads reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(SHELLSPH_GUI)
  foreach(dir scene gui)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
