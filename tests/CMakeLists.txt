find_package(Catch2 REQUIRED)
include(Catch)

# Unit and property tests of the library (they may use private headers under src/).
add_executable(curvesmooth_tests
  flat_mesh_test.cpp
  signed_distance_test.cpp
  mask_boundary_test.cpp
  adaptive_test.cpp
  energy_test.cpp
  zero_contour_test.cpp
  flow_test.cpp
)
target_link_libraries(curvesmooth_tests PRIVATE curvesmooth_synthetic Catch2::Catch2WithMain)
target_compile_options(curvesmooth_tests PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(curvesmooth_tests PRIVATE CURVESMOOTH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
catch_discover_tests(curvesmooth_tests)
