# offrisk_risk: the campaign layer, computation only (style.md §3.1): the run matrix and
# case keys, the TBB scheduler, refinement rounds; the probability maths next (issues 5-7).
add_library(offrisk_risk matrix.cpp refine.cpp refine_grid.cpp rounds.cpp scheduler.cpp)
add_library(offrisk::risk ALIAS offrisk_risk)
target_include_directories(offrisk_risk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offrisk_risk PUBLIC offrisk::engine offrisk::scenarios PRIVATE TBB::tbb fmt::fmt offrisk::warnings)
