# Reliability (issue 19): hostile inputs through the core API, through the executable, and a
# deterministic fuzz of the case and project readers. Each check reproduces one reported
# failure (crash, hang, silent acceptance, a wrong answer reported as completed).
# A hang shows as the test's TIMEOUT (and, in the CLI battery, as a child killed after a
# generous limit), never as a wall-clock assertion.
shellsph_add_qtest(NAME reliability_core SOURCES test_reliability_core.cpp LIBS shellsph_core
                   LABELS reliability TIMEOUT 300)
shellsph_add_qtest(NAME reliability_fuzz SOURCES test_fuzz_readers.cpp LIBS shellsph_core
                   LABELS reliability TIMEOUT 300)
shellsph_add_qtest(NAME reliability_hostile_cli SOURCES test_hostile_cli.cpp LIBS Qt6::Core
                   LABELS reliability cli TIMEOUT 400)
target_compile_definitions(reliability_hostile_cli PRIVATE SHELLSPH_EXE="$<TARGET_FILE:shellsph>"
  SHELLSPH_TEST_HAS_GUI=$<BOOL:${SHELLSPH_GUI}>)
add_dependencies(reliability_hostile_cli shellsph)
shellsph_add_qtest(NAME reliability_project SOURCES test_project_integrity.cpp
                   LIBS shellsph_core shellsph_hdf5 LABELS reliability TIMEOUT 300 ENV OMP_NUM_THREADS=1)
