# shellsph_core: the numerics. Eigen, HDF5 (shellsph_hdf5, ../CMakeLists.txt), CHOLMOD and
# nlohmann_json only: no Qt, no VTK (enforced by tests/core/include_direction test).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "/(io/gmsh|solve/cholmod|solve/envelope)_module\\.cpp$")  # modules (below)
add_library(shellsph_core STATIC ${CORE_SOURCES})
target_include_directories(shellsph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shellsph_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE shellsph_warnings shellsph_hdf5 nlohmann_json::nlohmann_json)
# No absolute path among the core's definitions: objects then hash the same in every clone or
# worktree and ccache shares them (the source folder is defined for tests and one ui file only).
target_compile_definitions(shellsph_core PUBLIC SHELLSPH_VERSION="${PROJECT_VERSION}")
find_package(OpenMP REQUIRED)
target_link_libraries(shellsph_core PUBLIC OpenMP::OpenMP_CXX)
# Sparse direct solver (issue 15): CHOLMOD (SuiteSparse, with METIS), Debian libsuitesparse-dev.
# The core does not link it: CHOLMOD, METIS, LAPACK, OpenBLAS and gfortran made every process
# start slower (`shellsph help run`: 0.012 s of CPU with them linked, 0.005 s without). A module
# of its own (solve/cholmod_module.cpp) links them and the core loads it on the first
# factorisation too large for the envelope path (solve/spd_solver.cpp), from where the Gmsh
# module is looked for.
find_path(CHOLMOD_INCLUDE_DIR suitesparse/cholmod.h REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(shellsph_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
shellsph_add_module(shellsph_cholmod ${CMAKE_CURRENT_SOURCE_DIR}/solve/cholmod_module.cpp)
target_include_directories(shellsph_cholmod PRIVATE ${PROJECT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(shellsph_cholmod PRIVATE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solve/spd_solver.cpp PROPERTIES
  COMPILE_DEFINITIONS "SHELLSPH_CHOLMOD_MODULE_DIR=\"${PROJECT_BINARY_DIR}\"")
target_link_libraries(shellsph_core PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(shellsph_core shellsph_cholmod)
# The envelope Cholesky's arithmetic for AVX2 and FMA (solve/envelope_kernel.hpp), loaded where
# the processor has both; hidden symbols keep its Eigen kernels from those of the core.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  shellsph_add_module(shellsph_envelope_avx2 ${CMAKE_CURRENT_SOURCE_DIR}/solve/envelope_module.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/solve/envelope_kernel.cpp)
  target_include_directories(shellsph_envelope_avx2 PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(shellsph_envelope_avx2 PRIVATE Eigen3::Eigen)
  target_compile_options(shellsph_envelope_avx2 PRIVATE -mavx2 -mfma -fvisibility=hidden
                                                        -fvisibility-inlines-hidden)
  # Eigen's products take their packing buffers (up to 128 kB) from the stack by default; every
  # 4 kB of stack touched the first time is a page fault (about 30 per run on the roof at 0.6 m,
  # some 10 us each here), where the heap's are already in huge pages: from the heap above 16 kB.
  target_compile_definitions(shellsph_envelope_avx2 PRIVATE EIGEN_STACK_ALLOCATION_LIMIT=16384)
  if(SHELLSPH_STATIC_CXX_RUNTIME)  # as the executable (../CMakeLists.txt): no libstdc++.so
    target_link_options(shellsph_envelope_avx2 PRIVATE -static-libstdc++ "LINKER:--exclude-libs,ALL")
  endif()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solve/envelope.cpp PROPERTIES
    COMPILE_DEFINITIONS "SHELLSPH_ENVELOPE_MODULE_DIR=\"${PROJECT_BINARY_DIR}\"")
  add_dependencies(shellsph_core shellsph_envelope_avx2)
endif()

# Gmsh (Debian libgmsh-dev, no CMake package): CAD, .geo and .msh import and remeshing
# (core/io/mesh_import_gmsh.cpp). Without it those formats are refused with a clear message.
option(SHELLSPH_GMSH "Use Gmsh for CAD and .msh import when it is installed" ON)
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
# The core does not link Gmsh: Gmsh and what it links (OpenCASCADE, FLTK, X11, ...) cost every
# process about 0.3 s of dynamic linking and 45 MB at start-up (measured on `shellsph
# --version`). A module of its own (io/gmsh_module.cpp) links it and the core loads it on the
# first file that needs it (io/mesh_import_gmsh.cpp), from beside the executable, from
# ../lib/shellsph, or from where this build made it.
if(SHELLSPH_GMSH AND GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  shellsph_add_module(shellsph_gmsh ${CMAKE_CURRENT_SOURCE_DIR}/io/gmsh_module.cpp)
  target_include_directories(shellsph_gmsh PRIVATE ${PROJECT_SOURCE_DIR})
  if(NOT GMSH_INCLUDE_DIR STREQUAL "/usr/include")
    target_include_directories(shellsph_gmsh SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
  endif()
  target_link_libraries(shellsph_gmsh PRIVATE Eigen3::Eigen ${GMSH_LIBRARY})
  # Only the loader sees the define and the build folder (no rebuild or cache miss elsewhere).
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/mesh_import_gmsh.cpp PROPERTIES
    COMPILE_DEFINITIONS "SHELLSPH_HAVE_GMSH;SHELLSPH_GMSH_MODULE_DIR=\"${PROJECT_BINARY_DIR}\"")
  target_link_libraries(shellsph_core PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(shellsph_core shellsph_gmsh)
  message(STATUS "Gmsh: ${GMSH_LIBRARY} (module shellsph_gmsh, loaded on first use)")
else()
  message(STATUS "Gmsh: not found (CAD and .msh import disabled)")
endif()
