# Foundation tests: the layering app -> ui -> core, and the executable's own command line.

# Target-level layering, checked when configuring: the core links no Qt and no VTK, the scene
# layer no Qt. (The include-direction test below checks the sources.)
foreach(pair "shellsph_core:Qt|VTK|vtk" "shellsph_scene:Qt")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 pattern)
  if(TARGET ${target})
    get_target_property(libs ${target} LINK_LIBRARIES)
    get_target_property(ilibs ${target} INTERFACE_LINK_LIBRARIES)
    foreach(lib IN LISTS libs ilibs)
      if(lib MATCHES "(^|[:<])(${pattern})")
        message(FATAL_ERROR "${target} links ${lib}: breaks the layering app -> ui -> core")
      endif()
    endforeach()
  endif()
endforeach()

shellsph_add_qtest(NAME foundation_include_direction
  SOURCES test_include_direction.cpp include_scan.hpp
  LIBS Qt6::Core
  LABELS foundation)
target_include_directories(foundation_include_direction PRIVATE ${PROJECT_SOURCE_DIR})

shellsph_add_qtest(NAME foundation_cli SOURCES test_cli.cpp LIBS shellsph_core LABELS foundation cli)
target_compile_definitions(foundation_cli PRIVATE SHELLSPH_EXE="$<TARGET_FILE:shellsph>")
add_dependencies(foundation_cli shellsph)

if(SHELLSPH_GUI)
  shellsph_add_qtest(NAME foundation_gui_smoke SOURCES test_gui_smoke.cpp GL LABELS foundation)
  target_compile_definitions(foundation_gui_smoke PRIVATE SHELLSPH_EXE="$<TARGET_FILE:shellsph>")
  add_dependencies(foundation_gui_smoke shellsph)
endif()

# The heap reservation gives way under an address-space limit (app/main.cpp). Not with the
# sanitizers: their shadow memory needs far more address space than any such limit allows.
if(NOT SHELLSPH_SANITIZE)
  math(EXPR _limit_timeout "120 * ${SHELLSPH_TEST_TIMEOUT_SCALE}")
  add_test(NAME foundation_address_limit
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_address_limit.sh $<TARGET_FILE:shellsph>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(foundation_address_limit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${_limit_timeout}
                       LABELS foundation ENVIRONMENT "OMP_NUM_THREADS=1;${SHELLSPH_TEST_ENV}")
endif()
