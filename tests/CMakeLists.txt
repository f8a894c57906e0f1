# Catch2 test suite: one executable per library folder, every TEST_CASE registered with ctest.
find_package(Catch2 REQUIRED)
include(Catch)

add_executable(fluid-tests
  main.cpp
  fluid/neighbor_grid_test.cpp
  fluid/rest_density_test.cpp
  fluid/momentum_test.cpp
  fluid/settled_pool_test.cpp
  fluid/coarse_projection_test.cpp
  fluid/presets_test.cpp
  fluid/pass_skipping_test.cpp
  fluid/validation_test.cpp
  fluid/origin_test.cpp
  fluid/particles_test.cpp
  fluid/springs_test.cpp
  fluid/threads_test.cpp
  fluid/sources_test.cpp
  fluid/controls_test.cpp
  fluid/queries_test.cpp
  fluid/surface_test.cpp
  fluid/snapshot_test.cpp
  fluid/position_based_test.cpp
  fluid/relaxation_reference_test.cpp
)
target_link_libraries(fluid-tests PRIVATE fluid Catch2::Catch2)
# Tests may reach the library's internals (grid, lattice sums) to check them against references.
target_include_directories(fluid-tests PRIVATE ${PROJECT_SOURCE_DIR}/fluid/src ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(fluid-tests)

# Counts heap allocations in the step loop; an executable of its own because it replaces operator new.
add_executable(fluid-allocation-test fluid/allocation_test.cpp)
target_link_libraries(fluid-allocation-test PRIVATE fluid)
add_test(NAME "step loop allocates nothing after warm-up" COMMAND fluid-allocation-test)

add_executable(coupling-tests
  main.cpp
  coupling/momentum_test.cpp
  coupling/projection_coupling_test.cpp
  coupling/archimedes_test.cpp
  coupling/contact_test.cpp
  coupling/world_test.cpp
  coupling/springs_coupling_test.cpp
  coupling/events_test.cpp
  coupling/point_distance_test.cpp
)
target_link_libraries(coupling-tests PRIVATE coupling Catch2::Catch2)
target_include_directories(coupling-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/coupling/src)
catch_discover_tests(coupling-tests)

# A game project builds against the installed package.
add_test(NAME "installed package builds the embedding example"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
