# I/O tests: case files, project files, exports, command line (Qt Test, headless).
shellsph_add_qtest(NAME io_case_json SOURCES test_case_json.cpp LIBS shellsph_core LABELS io)
shellsph_add_qtest(NAME io_case_schema SOURCES test_case_schema.cpp LIBS shellsph_core LABELS io)
shellsph_add_qtest(NAME io_mesh_case SOURCES test_mesh_case.cpp LIBS shellsph_core LABELS io)
# The project test also writes foreign and damaged HDF5 files itself.
shellsph_add_qtest(NAME io_project SOURCES test_project.cpp sample_run.hpp
                   LIBS shellsph_core shellsph_hdf5 LABELS io)
shellsph_add_qtest(NAME io_export SOURCES test_export.cpp sample_run.hpp LIBS shellsph_core Qt6::Core LABELS io)
shellsph_add_qtest(NAME io_run_report SOURCES test_run_report.cpp sample_run.hpp LIBS shellsph_core Qt6::Core LABELS io)
shellsph_add_qtest(NAME io_frame_fields SOURCES test_frame_fields.cpp sample_run.hpp LIBS shellsph_core LABELS io)
shellsph_add_qtest(NAME io_module_loader SOURCES test_module_loader.cpp LIBS shellsph_core LABELS io)
shellsph_add_qtest(NAME io_shipped_stages SOURCES test_shipped_stages.cpp LIBS shellsph_core LABELS io)
# The command line, through the executable (headless).
shellsph_add_qtest(NAME io_cli_run SOURCES test_cli_run.cpp LIBS shellsph_core Qt6::Core LABELS io cli TIMEOUT 600)
target_compile_definitions(io_cli_run PRIVATE SHELLSPH_EXE="$<TARGET_FILE:shellsph>")
add_dependencies(io_cli_run shellsph)
# With VTK in the build, the VTU export is also read back by VTK's own reader.
if(SHELLSPH_GUI)
  shellsph_add_qtest(NAME io_vtu_vtk SOURCES test_vtu_vtk.cpp sample_run.hpp
                     LIBS shellsph_core VTK::IOXML VTK::CommonDataModel LABELS io)
endif()
