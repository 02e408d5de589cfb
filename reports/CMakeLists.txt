# offrisk_reports: pure formatting of results (text, JSON, CSV) with fmt; never SQL.
add_library(offrisk_reports approach_report.cpp csv.cpp json.cpp risk_report.cpp trial_report.cpp)
add_library(offrisk::reports ALIAS offrisk_reports)
target_include_directories(offrisk_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offrisk_reports PUBLIC offrisk::engine offrisk::risk PRIVATE fmt::fmt offrisk::warnings)
