# The doctest suite: one executable per concern, every TEST_CASE visible to ctest
# (doctest_discover_tests). Tests are silent and deterministic (style.md §3.8).
include(doctest)

add_library(offrisk_test_main OBJECT test_main.cpp)
target_link_libraries(offrisk_test_main PUBLIC doctest::doctest)

# offrisk_test(NAME SOURCES...): one doctest executable linked to every library.
function(offrisk_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:offrisk_test_main>)
  target_link_libraries(${name} PRIVATE offrisk::engine offrisk::scenarios offrisk::reports
                        doctest::doctest offrisk::warnings)
  target_compile_definitions(${name} PRIVATE OFFRISK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             OFFRISK_BINARY="$<TARGET_FILE:offrisk>")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  doctest_discover_tests(${name} ADD_LABELS 0)
endfunction()

offrisk_test(offrisk_engine_tests
  engine_approach_test.cpp
  engine_contact_test.cpp
  engine_facility_test.cpp
  engine_failure_test.cpp
  engine_geometry_test.cpp
  engine_hawser_test.cpp
  engine_lq_test.cpp
  engine_tug_test.cpp
  engine_hull_test.cpp
  engine_propulsion_test.cpp
  engine_rudder_test.cpp
  engine_environment_test.cpp
  engine_vessel_test.cpp
  engine_trials_test.cpp)

offrisk_test(offrisk_scenarios_tests
  scenarios_run_files_test.cpp
  scenarios_vessel_file_test.cpp)

offrisk_test(offrisk_risk_tests
  risk_matrix_test.cpp
  risk_query_test.cpp
  risk_refine_test.cpp
  risk_scheduler_test.cpp
  risk_what_if_test.cpp)
# offrisk::db for tests/paper_store.hpp, which also writes its example as a store
target_link_libraries(offrisk_risk_tests PRIVATE offrisk::risk offrisk::db TBB::tbb)

offrisk_test(offrisk_cli_tests
  tools_cli_test.cpp
  tools_query_cli_test.cpp
  tools_refine_test.cpp)
target_link_libraries(offrisk_cli_tests PRIVATE offrisk::db)
add_dependencies(offrisk_cli_tests offrisk)

# counts every operator new of the process: its own binary, run single-threaded
offrisk_test(offrisk_allocation_tests engine_no_allocation_test.cpp)

# the SQLite store: temporary files under /tmp, removed at the end of each test
offrisk_test(offrisk_db_tests
  db_refinement_test.cpp
  db_risk_reader_test.cpp
  db_store_test.cpp
  db_database_test.cpp
  db_schema_test.cpp)
target_link_libraries(offrisk_db_tests PRIVATE offrisk::db offrisk::risk)
