# shellsph: the one executable (GUI and headless command line). Thin: main.cpp dispatches to
# one function per command (app/commands.hpp), each in its own app/cmd_<name>.cpp.
# Sources are globbed; without the GUI (SHELLSPH_GUI=OFF) the files that need Qt or VTK are left
# out: cmd_gui*.cpp, cmd_render*.cpp, gui_*.cpp, render_*.cpp, ui_*.cpp and *_render.cpp.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(UI_SOURCES ${APP_SOURCES})
list(FILTER UI_SOURCES INCLUDE REGEX "/((cmd_gui|cmd_render|gui_|render_)[^/]*|[^/]*_render|ui_module)\\.cpp$")
list(REMOVE_ITEM APP_SOURCES ${UI_SOURCES})
if(NOT SHELLSPH_GUI)
  list(FILTER APP_SOURCES EXCLUDE REGEX "/ui_[^/]*\\.cpp$")
endif()

add_executable(shellsph ${APP_SOURCES})
# ENABLE_EXPORTS: the modules loaded at run time (libshellsph_ui.so, libshellsph_gmsh.so) take
# the core's functions from the executable.
set_target_properties(shellsph PROPERTIES
  ENABLE_EXPORTS ON
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(shellsph PRIVATE shellsph_warnings)
# The modules call the core, never HDF5: the static HDF5 archive's functions are not exported,
# nor those of its filter archives (the GUI's libraries load the shared zlib of their own).
target_link_options(shellsph PRIVATE
  "LINKER:--exclude-libs,libhdf5.a:libhdf5_serial.a:libsz.a:libaec.a:libz.a:libstdc++.a")
if(SHELLSPH_STATIC_CXX_RUNTIME)
  target_link_options(shellsph PRIVATE -static-libstdc++)  # ../CMakeLists.txt
endif()
if(SHELLSPH_GUI)
  # Qt, VTK and OSMesa (about 150 shared libraries, 0.5 s of CPU and 90 MB for every process
  # that links them, issue 15) are in the module libshellsph_ui.so, loaded by app/ui_loader.cpp
  # only when a command draws (app/ui_module.hpp). The executable links all of the core (whole
  # archive) so that the module finds every core function it calls.
  if(CMAKE_VERSION VERSION_LESS 3.24)
    message(FATAL_ERROR "The GUI build needs CMake 3.24 or newer (LINK_LIBRARY:WHOLE_ARCHIVE; "
                        "Debian 12 has 3.25), or configure with -DSHELLSPH_GUI=OFF")
  endif()
  target_link_libraries(shellsph PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,shellsph_core>"
                                         ${CMAKE_DL_LIBS})
  target_compile_definitions(shellsph PRIVATE SHELLSPH_HAS_GUI=1)
  # Only the loader sees the build folder (no cache miss elsewhere).
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ui_loader.cpp PROPERTIES
    COMPILE_DEFINITIONS "SHELLSPH_UI_MODULE_DIR=\"${PROJECT_BINARY_DIR}\"")

  add_library(shellsph_ui MODULE ${UI_SOURCES})
  set_target_properties(shellsph_ui PROPERTIES AUTOMOC ON PREFIX "lib" OUTPUT_NAME shellsph_ui
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    # ui/scene leaves the core off the link line of this target (the executable has it).
    SHELLSPH_CORE_FROM_EXECUTABLE ON)
  # OSMesa first on the link line: libGL (pulled in by Qt) ahead of it gives black snapshots.
  target_link_libraries(shellsph_ui PRIVATE shellsph::osmesa shellsph_desktop shellsph_scene
                                            shellsph_warnings)
  # The core's headers and usage requirements, without its archive.
  target_include_directories(shellsph_ui PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(shellsph_ui PRIVATE SHELLSPH_HAS_GUI=1
    $<TARGET_PROPERTY:shellsph_core,INTERFACE_COMPILE_DEFINITIONS>)
  find_package(OpenMP REQUIRED)  # its imported target is local to core/
  target_link_libraries(shellsph_ui PRIVATE Eigen3::Eigen Threads::Threads OpenMP::OpenMP_CXX)
  # Exports only its entry and the GLX stand-ins (see the file).
  target_link_options(shellsph_ui PRIVATE
    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/ui_module.map")
  set_property(TARGET shellsph_ui APPEND PROPERTY LINK_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/ui_module.map)
  vtk_module_autoinit(TARGETS shellsph_ui MODULES ${VTK_LIBRARIES})
  add_dependencies(shellsph shellsph_ui)
  install(TARGETS shellsph_ui LIBRARY DESTINATION lib/shellsph)
else()
  target_link_libraries(shellsph PRIVATE shellsph_core)
  target_compile_definitions(shellsph PRIVATE SHELLSPH_HAS_GUI=0)
endif()

install(TARGETS shellsph RUNTIME DESTINATION bin)
