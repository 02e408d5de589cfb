# The doctest suite: one executable per concern, every TEST_CASE visible to ctest
# (doctest_discover_tests). Tests are silent and deterministic (docs/architecture.md §7).
include(doctest)

# Under the sanitizers (RelWithDebInfo: the asan, tsan presets) the tests' own code is
# compiled at -O1: it only drives the libraries, which keep -O2, and its doctest assertions
# are the dearest code of the sanitized build (a CLI test file about 40 % less CPU at -O1
# than at -O2, with -g1). The release build keeps -O3 on it, and its -Werror warnings.
if(OFFRISK_SANITIZE)
  set(OFFRISK_TEST_OPT $<$<CONFIG:RelWithDebInfo>:-O1>)
endif()

add_library(offrisk_test_main OBJECT test_main.cpp)
target_link_libraries(offrisk_test_main PUBLIC doctest::doctest)
target_compile_options(offrisk_test_main PRIVATE ${OFFRISK_TEST_OPT})

# offrisk_test(NAME SOURCES...): one doctest executable linked to every library. Its ctest
# names are the test cases' names, after ${OFFRISK_TEST_PREFIX} when that is set (the hydro
# executables set "hydro/", so that `ctest -R hydro` selects them; a space in it would be
# lost on the way to doctest's discovery script).
function(offrisk_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:offrisk_test_main>)
  target_link_libraries(${name} PRIVATE offrisk::engine offrisk::scenarios offrisk::reports
                        doctest::doctest offrisk::warnings)
  target_compile_definitions(${name} PRIVATE OFFRISK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             OFFRISK_BINARY="$<TARGET_FILE:offrisk>")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${OFFRISK_TEST_OPT})
  # a ctest test whose filter matches no test case (a name with ';' splits in two) must
  # fail, not pass having run nothing (issue 18, item 7). Each test is labelled with its
  # executable's name: the tsan test preset selects the executables it builds by label.
  # OFFRISK_TEST_COST (set before the call): ctest's COST, so that executables with tests
  # of a minute or more start first under -j on a fresh clone, which has no timings yet
  # (declared last, the hydro tests stretched the sanitizer run's tail on one core)
  set(_cost)
  if(OFFRISK_TEST_COST)
    set(_cost COST ${OFFRISK_TEST_COST})
  endif()
  if(OFFRISK_TEST_PREFIX)
    doctest_discover_tests(${name} ADD_LABELS 0 TEST_PREFIX "${OFFRISK_TEST_PREFIX}"
                           PROPERTIES FAIL_REGULAR_EXPRESSION "${OFFRISK_NO_TEST_RAN}" LABELS ${name} ${_cost})
  else()
    doctest_discover_tests(${name} ADD_LABELS 0 PROPERTIES FAIL_REGULAR_EXPRESSION "${OFFRISK_NO_TEST_RAN}"
                           LABELS ${name} ${_cost})
  endif()
endfunction()
set(OFFRISK_NO_TEST_RAN "test cases: *0 *[|]")  # doctest's summary when its filter matched nothing

offrisk_test(offrisk_engine_tests
  engine_approach_test.cpp
  engine_conduct_test.cpp
  engine_capability_test.cpp
  engine_contact_test.cpp
  engine_facility_test.cpp
  engine_fender_test.cpp
  engine_shielding_test.cpp
  engine_failure_test.cpp
  engine_geometry_test.cpp
  engine_gust_test.cpp
  engine_wave_groups_test.cpp
  engine_hawser_test.cpp
  engine_lq_test.cpp
  engine_tug_test.cpp
  engine_hull_test.cpp
  engine_propulsion_test.cpp
  engine_rudder_test.cpp
  engine_environment_test.cpp
  engine_vessel_test.cpp
  engine_trials_test.cpp)

# the two-body tandem offloading model (issue 14): statics, fishtailing, the hawser's break;
# prefixed "offload/" so that `ctest -R offload/` selects them
set(OFFRISK_TEST_PREFIX "offload/")
offrisk_test(offrisk_offload_tests offload_tandem_test.cpp offload_side_by_side_test.cpp offload_cli_test.cpp
             offload_handover_test.cpp offload_slow_drift_test.cpp)
target_link_libraries(offrisk_offload_tests PRIVATE offrisk::offload)
add_dependencies(offrisk_offload_tests offrisk)

# the tandem step under a counting operator new: its own binary, single-threaded
offrisk_test(offrisk_offload_allocation_tests offload_no_allocation_test.cpp counting_new.cpp)
target_link_libraries(offrisk_offload_allocation_tests PRIVATE offrisk::offload)
add_test(NAME "offload/page: the offrisk offload --html page of the squall case opens in headless Chromium with every chart drawn and no console message"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/offload_page_browser_test.sh $<TARGET_FILE:offrisk> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/offload_page_browser)
set_tests_properties("offload/page: the offrisk offload --html page of the squall case opens in headless Chromium with every chart drawn and no console message"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
add_test(NAME "offload/page: the offrisk offload --html page of the side-by-side case opens in headless Chromium with every chart drawn and no console message"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/offload_page_browser_test.sh $<TARGET_FILE:offrisk> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/offload_page_browser_sbs side_by_side_135)
set_tests_properties("offload/page: the offrisk offload --html page of the side-by-side case opens in headless Chromium with every chart drawn and no console message"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
unset(OFFRISK_TEST_PREFIX)

offrisk_test(offrisk_scenarios_tests
  scenarios_run_files_test.cpp
  scenarios_stored_inputs_test.cpp
  scenarios_vessel_file_test.cpp)

offrisk_test(offrisk_risk_tests
  risk_joint_cells_test.cpp
  risk_matrix_test.cpp
  risk_query_test.cpp
  risk_refine_test.cpp
  risk_sampled_matrix_test.cpp
  risk_sampled_what_if_test.cpp
  risk_sampling_test.cpp
  risk_scheduler_test.cpp
  risk_what_if_test.cpp
  risk_wire_test.cpp)
# offrisk::db for tests/paper_store.hpp, which also writes its example as a store
target_link_libraries(offrisk_risk_tests PRIVATE offrisk::risk offrisk::db TBB::tbb)

offrisk_test(offrisk_cli_tests
  report_store.cpp
  tools_cli_test.cpp
  tools_compare_cli_test.cpp
  tools_query_cli_test.cpp
  tools_refine_test.cpp
  tools_report_cli_test.cpp
  tools_hardening_cli_test.cpp
  tools_bad_input_corpus_test.cpp
  tools_session_store_test.cpp)
target_link_libraries(offrisk_cli_tests PRIVATE offrisk::db SQLite::SQLite3)
add_dependencies(offrisk_cli_tests offrisk)

# `offrisk run` on the small campaign of tests/data: runs the binary, reads its stores
set(OFFRISK_TEST_COST 30)  # campaigns run, killed and run again: tens of seconds each under ASan
offrisk_test(offrisk_campaign_tests
  tools_campaign_test.cpp
  tools_campaign_sampled_test.cpp
  tools_campaigns_cli_test.cpp)
target_link_libraries(offrisk_campaign_tests PRIVATE SQLite::SQLite3)
unset(OFFRISK_TEST_COST)
add_dependencies(offrisk_campaign_tests offrisk)
if(OFFRISK_WITH_MPI AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(offrisk_campaign_tests PRIVATE OFFRISK_MPIRUN="${MPIEXEC_EXECUTABLE}")
endif()

# the full-mission simulator (issue 17): the stepping API (engine/manual_run.hpp), the order
# list's CSV and the bridge's messages (bridge/), and `sim --orders` through the binary
offrisk_test(offrisk_bridge_tests engine_manual_run_test.cpp)
target_link_libraries(offrisk_bridge_tests PRIVATE offrisk::bridge)
add_dependencies(offrisk_bridge_tests offrisk)

# the tanker bridge in headless Chromium with a scripted pilot (puppeteer-core from
# tests/browser/node_modules against Debian's chromium): orders, the chart moving, hostile
# messages refused, pause, a reload rejoining, an injected failure, and the replay of the
# recorded orders through `sim --orders` byte for byte. Skipped (77) when chromium, node or
# puppeteer-core is missing; tools/setup-debian.sh installs them.
add_test(NAME "bridge: a scripted pilot steers the tanker bridge in headless Chromium and sim --orders replays the session bit for bit"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bridge_browser_test.sh $<TARGET_FILE:offrisk> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bridge_browser)
set_tests_properties("bridge: a scripted pilot steers the tanker bridge in headless Chromium and sim --orders replays the session bit for bit"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)

# the weather window (offrisk limits): the search on synthetic criteria and on a sample of
# the bundled study, the limits file's errors and the store, through the binary
offrisk_test(offrisk_limits_tests
  risk_limits_test.cpp
  risk_threshold_campaign_test.cpp
  tools_limits_cli_test.cpp)
target_link_libraries(offrisk_limits_tests PRIVATE offrisk::risk offrisk::db TBB::tbb)
add_dependencies(offrisk_limits_tests offrisk)
add_test(NAME "report: a limits store's polar limit diagram opens in headless Chromium with no console error"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits_report_browser_test.sh $<TARGET_FILE:offrisk> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/limits_report_browser)
set_tests_properties("report: a limits store's polar limit diagram opens in headless Chromium with no console error"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)

# the weather downtime (issue 14, item 5): the operability arithmetic, and `offrisk run` and
# `query` on a downtime campaign through the binary; prefixed "downtime/"
set(OFFRISK_TEST_PREFIX "downtime/")
offrisk_test(offrisk_downtime_tests risk_downtime_test.cpp tools_downtime_cli_test.cpp)
target_link_libraries(offrisk_downtime_tests PRIVATE offrisk::risk offrisk::offload SQLite::SQLite3 TBB::tbb)
add_dependencies(offrisk_downtime_tests offrisk)
unset(OFFRISK_TEST_PREFIX)

# counts every operator new of the process: its own binary, run single-threaded
offrisk_test(offrisk_allocation_tests engine_no_allocation_test.cpp counting_new.cpp)

# the SQLite store: temporary files under /tmp, removed at the end of each test
offrisk_test(offrisk_db_tests
  db_key_index_test.cpp
  db_refinement_test.cpp
  db_risk_reader_test.cpp
  db_store_test.cpp
  db_database_test.cpp
  db_report_reader_test.cpp
  db_schema_test.cpp
  report_store.cpp)
target_link_libraries(offrisk_db_tests PRIVATE offrisk::db offrisk::risk)

# the HTML report as text (escaping, structure); the browser test is below
offrisk_test(offrisk_reports_tests reports_html_report_test.cpp)

# the HTML report in headless Chromium: a hand-made store (report_store.hpp), `offrisk
# report` on it (`offrisk compare` on two), the DOM Chromium leaves (report_browser_test.sh).
# Skipped (77) only when chromium is missing; tools/setup-debian.sh installs it.
add_executable(offrisk_make_report_store make_report_store.cpp report_store.cpp)
target_link_libraries(offrisk_make_report_store PRIVATE offrisk::db offrisk::engine offrisk::warnings)
target_include_directories(offrisk_make_report_store PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(offrisk_make_report_store PRIVATE OFFRISK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(mode charts hostile compare)
  if(mode STREQUAL "charts")
    set(_name "report: opens in headless Chromium with every chart drawn and no console error")
  elseif(mode STREQUAL "compare")
    set(_name "compare: the report of two stores opens in headless Chromium, every chart drawn, labels as text")
  else()
    set(_name "report: a hostile vessel or campaign name shows as text and runs nothing")
  endif()
  add_test(NAME ${_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:offrisk>
                   $<TARGET_FILE:offrisk_make_report_store> ${CMAKE_CURRENT_BINARY_DIR}/report_browser_${mode} ${mode})
  set_tests_properties(${_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
endforeach()
add_test(NAME "report: a sampled campaign's page draws its Monte Carlo histogram with error bars in headless Chromium, no console error"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:offrisk>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/small_sampled_campaign.toml ${CMAKE_CURRENT_BINARY_DIR}/report_browser_sampled
                 sampled)
set_tests_properties("report: a sampled campaign's page draws its Monte Carlo histogram with error bars in headless Chromium, no console error"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)

# the rule above, checked: an invocation whose filter matches no test case must fail
add_test(NAME "ctest: a doctest filter that matches no test case fails, it does not pass having run nothing"
         COMMAND offrisk_db_tests "--test-case=no test case has this name")
set_tests_properties("ctest: a doctest filter that matches no test case fails, it does not pass having run nothing"
                     PROPERTIES FAIL_REGULAR_EXPRESSION "${OFFRISK_NO_TEST_RAN}" WILL_FAIL TRUE)

set(OFFRISK_TEST_PREFIX "hydro/")
# the hydrodynamic core (hydro/): WAMIT readers, retardation functions, the Cummins equation,
# irregular-sea wave loads and the time- against frequency-domain RAO check, on the bundled
# databases of hydro/data
set(OFFRISK_TEST_COST 60)  # the RAO checks run for a minute and more under ASan
offrisk_test(offrisk_hydro_tests
  hydro_cummins_test.cpp
  hydro_large_yaw_test.cpp
  hydro_netcdf_test.cpp
  hydro_rao_test.cpp
  hydro_retardation_test.cpp
  hydro_spreading_test.cpp
  hydro_wamit_test.cpp
  hydro_wave_position_test.cpp
  hydro_waves_test.cpp)
target_link_libraries(offrisk_hydro_tests PRIVATE offrisk::hydro offrisk::hydro_netcdf PkgConfig::NETCDF)
unset(OFFRISK_TEST_COST)

# the Cummins step under a counting operator new: its own binary, single-threaded
offrisk_test(offrisk_hydro_allocation_tests hydro_no_allocation_test.cpp counting_new.cpp)
target_link_libraries(offrisk_hydro_allocation_tests PRIVATE offrisk::hydro)

# `offrisk hydro` through the binary: the database figures against the WAMIT files, exit 2 on bad input
set(OFFRISK_TEST_COST 60)  # --time-domain: a Cummins run, a minute under ASan
offrisk_test(offrisk_hydro_cli_tests tools_hydro_cli_test.cpp)
unset(OFFRISK_TEST_COST)
target_link_libraries(offrisk_hydro_cli_tests PRIVATE offrisk::hydro offrisk::hydro_netcdf)
add_dependencies(offrisk_hydro_cli_tests offrisk)
add_test(NAME "hydro/report: the offrisk hydro --html page of the FPSO opens in headless Chromium with every chart drawn and no console message"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hydro_report_browser_test.sh $<TARGET_FILE:offrisk> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/hydro_report_browser)
set_tests_properties("hydro/report: the offrisk hydro --html page of the FPSO opens in headless Chromium with every chart drawn and no console message"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
unset(OFFRISK_TEST_PREFIX)
