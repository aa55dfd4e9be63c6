cmake_minimum_required(VERSION 3.22)
# C is required: Debian's VTK reaches OpenMPI's C target (see README "Building").
project(ShellSPH VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHELLSPH_GUI "Build the Qt/VTK user interface (off: core + headless tools only)" ON)
option(SHELLSPH_WERROR "Treat warnings in project code as errors" OFF)
option(SHELLSPH_TESTS "Build the test suite (needs Qt6 Test)" ON)
option(SHELLSPH_BENCHMARKS "Build Google Benchmark programs" ON)
option(SHELLSPH_CCACHE "Use ccache when it is installed" ON)
option(SHELLSPH_PCH "Precompile the heavy VTK/Qt headers of ui/" ON)
option(SHELLSPH_FUZZ "libFuzzer targets for the case and project readers (clang; .ci/fuzz.sh)" OFF)

# ccache: PCH builds are only cacheable with these sloppiness settings, and paths below the
# source tree are hashed relative to it so that clones and worktrees share hits (ccache 4.7 has
# no key=value launcher syntax, so the settings go through the environment).
find_program(CCACHE_PROGRAM ccache)
if(SHELLSPH_CCACHE AND CCACHE_PROGRAM)
  set(_ccache_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${_ccache_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_ccache_launcher})
endif()

# Sanitizers (preset "asan"): e.g. -DSHELLSPH_SANITIZE=address,undefined instruments every
# target of the project; UBSan findings abort (no recovery) so that a test fails on them.
set(SHELLSPH_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(SHELLSPH_SANITIZE)
  add_compile_options(-fsanitize=${SHELLSPH_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SHELLSPH_SANITIZE})
  # The sanitizer builds carry debug information (-g), for which ccache hashes the compiler's
  # working directory unless it is mapped: with the build folder mapped to "build", the asan
  # and asan-headless folders (and clones elsewhere) share the core's objects. Debug info then
  # names the build folder "build" (gdb: set substitute-path build <folder>).
  add_compile_options(-fdebug-prefix-map=${CMAKE_BINARY_DIR}=build)
endif()

# The C++ runtime linked into the executable and the envelope module from its archive and not
# exported: a headless run then loads no libstdc++.so (its loading and relocation were about a
# millisecond of every run's CPU: the Scordelis-Lo roof at 0.6 m, 19.7 against 18.7 ms, median
# of 21). The GUI module's libraries (Qt, VTK) load the shared one for themselves; no stream,
# locale or other state of the runtime crosses between the two (the core's interface passes
# strings, vectors and functions, which are the same in both). Off under the sanitizers.
if(SHELLSPH_SANITIZE)
  set(_static_cxx_default OFF)
else()
  set(_static_cxx_default ON)
endif()
option(SHELLSPH_STATIC_CXX_RUNTIME "Link libstdc++ statically into the executable"
       ${_static_cxx_default})

# Fuzzing (issue 19, .ci/fuzz.sh): coverage instrumentation for every target; the fuzz
# programs (tests/fuzz) link libFuzzer itself.
if(SHELLSPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHELLSPH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for project targets only (imported targets' headers are included as SYSTEM).
add_library(shellsph_warnings INTERFACE)
target_compile_options(shellsph_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${SHELLSPH_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Found the MPI flavour of HDF5; ShellSPH needs the serial library (libhdf5-dev).")
endif()
# shellsph_hdf5: HDF5 for the core and the tests that read its files, one copy per program. The
# static archive where it is installed (Debian's libhdf5-dev has it): the shared library brings
# about 40 others with it (libcurl, GnuTLS, Kerberos, LDAP, for an S3 driver ShellSPH never
# uses), which cost every start of the program about 450 page faults and 15 ms of CPU (issue
# 15); from the archive only the objects the core calls are linked, and none of those libraries.
option(SHELLSPH_HDF5_STATIC "Link HDF5's static archive when it is installed" ON)
add_library(shellsph_hdf5 INTERFACE)
find_library(SHELLSPH_HDF5_ARCHIVE NAMES libhdf5_serial.a libhdf5.a PATH_SUFFIXES hdf5/serial)
find_library(SHELLSPH_SZIP_LIBRARY sz)
find_package(ZLIB)
# HDF5's filter libraries (szip over libaec, zlib) from their archives too where installed
# (Debian's libaec-dev and zlib1g-dev have them): three shared libraries fewer to load, relocate
# and fault in at every start (`shellsph help run`: 4.96 to 4.38 ms CPU, median of 41).
find_library(SHELLSPH_SZIP_ARCHIVE libsz.a)
find_library(SHELLSPH_AEC_ARCHIVE libaec.a)
find_library(SHELLSPH_ZLIB_ARCHIVE libz.a)
if(SHELLSPH_HDF5_STATIC AND SHELLSPH_HDF5_ARCHIVE AND SHELLSPH_SZIP_LIBRARY AND ZLIB_FOUND)
  target_include_directories(shellsph_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(shellsph_hdf5 INTERFACE ${HDF5_C_DEFINITIONS})
  if(SHELLSPH_SZIP_ARCHIVE AND SHELLSPH_AEC_ARCHIVE AND SHELLSPH_ZLIB_ARCHIVE)
    set(SHELLSPH_HDF5_FILTERS ${SHELLSPH_SZIP_ARCHIVE} ${SHELLSPH_AEC_ARCHIVE}
                              ${SHELLSPH_ZLIB_ARCHIVE})
  else()
    set(SHELLSPH_HDF5_FILTERS ${SHELLSPH_SZIP_LIBRARY} ZLIB::ZLIB)
  endif()
  target_link_libraries(shellsph_hdf5 INTERFACE ${SHELLSPH_HDF5_ARCHIVE} ${SHELLSPH_HDF5_FILTERS}
    ${CMAKE_DL_LIBS} m Threads::Threads)
  message(STATUS "HDF5: static archive ${SHELLSPH_HDF5_ARCHIVE}, filters ${SHELLSPH_HDF5_FILTERS}")
else()
  target_link_libraries(shellsph_hdf5 INTERFACE hdf5::hdf5)
  message(STATUS "HDF5: shared library (${HDF5_C_LIBRARIES})")
endif()
find_package(nlohmann_json 3 REQUIRED)

if(SHELLSPH_GUI)
  # Qt6 widgets host the VTK view themselves (Debian's VTK Qt module is Qt5-only).
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL)
  # Always list VTK components: with none, find_package(VTK) enables ViewsQt and looks for Qt5.
  set(SHELLSPH_VTK_COMPONENTS
    RenderingOpenGL2 InteractionStyle RenderingAnnotation RenderingFreeType ChartsCore
    ViewsContext2D RenderingContext2D RenderingContextOpenGL2 FiltersCore FiltersGeneral
    FiltersSources IOXML IOImage)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${SHELLSPH_VTK_COMPONENTS})
  # OSMesa: headless snapshots with DISPLAY unset (Debian's VTK 9.1 has only the X window).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  add_library(shellsph_osmesa INTERFACE)
  target_link_libraries(shellsph_osmesa INTERFACE PkgConfig::OSMESA)
  add_library(shellsph::osmesa ALIAS shellsph_osmesa)
endif()

if(SHELLSPH_TESTS)
  # Qt Test drives every test program, the core's included (QTEST_GUILESS_MAIN).
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Test)
  enable_testing()
endif()

# A module: a shared object the program loads on first use (core/io/module_loader.hpp), built
# as lib<name>.so beside the executable and installed in lib/shellsph, where it is looked for.
function(shellsph_add_module target)
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES PREFIX "lib" OUTPUT_NAME ${target}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(${target} PRIVATE shellsph_warnings)
  install(TARGETS ${target} LIBRARY DESTINATION lib/shellsph)
endfunction()

add_subdirectory(core)
if(SHELLSPH_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(SHELLSPH_TESTS)
  add_subdirectory(tests)
endif()
if(SHELLSPH_FUZZ)
  enable_testing()  # the bounded fuzz runs are ctest tests (label fuzz), tests or not
  add_subdirectory(tests/fuzz)
endif()
if(SHELLSPH_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
    add_subdirectory(tests/bench)
  endif()
endif()

# A custom target "selection" that builds the targets listed here (;-list). The top-level
# Makefile is .NOTPARALLEL, so `cmake --build --target a b c` builds the listed targets one after
# another (each with only its own 1-2 files in parallel); one target that depends on them all lets
# make build them side by side. .ci/sanitize.sh builds the programs of a test selection this way.
set(SHELLSPH_BUILD_SELECTION "" CACHE STRING "Targets the custom target 'selection' builds")
if(SHELLSPH_BUILD_SELECTION)
  add_custom_target(selection)
  add_dependencies(selection ${SHELLSPH_BUILD_SELECTION})
endif()

message(STATUS "ShellSPH ${PROJECT_VERSION}: GUI=${SHELLSPH_GUI} tests=${SHELLSPH_TESTS} "
               "werror=${SHELLSPH_WERROR} pch=${SHELLSPH_PCH} ccache=${CCACHE_PROGRAM}")
