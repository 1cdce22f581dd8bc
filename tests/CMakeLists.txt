find_package(Catch2 REQUIRED)
include(Catch)

# Unit and property tests of the library (they may use private headers under src/).
add_executable(curvesmooth_tests
  flat_mesh_test.cpp
  hilbert_order_test.cpp
  signed_distance_test.cpp
  query_order_test.cpp
  segment_distance_test.cpp
  mask_boundary_test.cpp
  adaptive_test.cpp
  first_mesh_test.cpp
  finest_size_test.cpp
  inscribed_radius_test.cpp
  energy_test.cpp
  zero_contour_test.cpp
  active_part_test.cpp
  flow_test.cpp
  spin_then_sleep_barrier_test.cpp
  front_test.cpp
  threshold_test.cpp
  overlay_test.cpp
  contour_files_test.cpp
  simplify_test.cpp
  grid_tv_l1_test.cpp
  subcritical_rings_test.cpp
  corners_test.cpp
  labels_test.cpp
  polish_test.cpp
  curve_flow_test.cpp
  model_test.cpp
  diagonal_contacts_test.cpp
  raster_only_holes_test.cpp
  data_mask_test.cpp
  determinism_test.cpp
  no_object_lost_test.cpp
  formats_test.cpp
  reliability_test.cpp
  rings_test.cpp
  rasterize_test.cpp
  mask_types_test.cpp
  thin_parts_test.cpp
  isolated_specks_test.cpp
  pixel_components_test.cpp
  noise_scale_test.cpp
  component_counts_test.cpp
  union_find_test.cpp
  zero_plateaus_test.cpp
  even_odd_rule_test.cpp
  bucket_table_test.cpp
  thread_scope_test.cpp
)
target_link_libraries(curvesmooth_tests PRIVATE curvesmooth_synthetic curvesmooth_baselines Catch2::Catch2WithMain
                                               OpenMP::OpenMP_CXX)  # tests that run the library inside a team
target_compile_options(curvesmooth_tests PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(curvesmooth_tests PRIVATE CURVESMOOTH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(curvesmooth_tests PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs)
target_compile_definitions(curvesmooth_tests PRIVATE CURVESMOOTH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
catch_discover_tests(curvesmooth_tests)

# The command line, run as a user runs it (a separate executable: it needs the built CLI).
if(TARGET curvesmooth_cli)
  add_executable(curvesmooth_cli_tests cli_test.cpp)
  target_link_libraries(curvesmooth_cli_tests PRIVATE curvesmooth opencv_imgcodecs nlohmann_json::nlohmann_json
                                                      Catch2::Catch2WithMain)
  target_include_directories(curvesmooth_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)  # huge_pages.hpp
  target_compile_options(curvesmooth_cli_tests PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(curvesmooth_cli_tests PRIVATE CURVESMOOTH_CLI="$<TARGET_FILE:curvesmooth_cli>"
                                                           CURVESMOOTH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
  add_dependencies(curvesmooth_cli_tests curvesmooth_cli)
  catch_discover_tests(curvesmooth_cli_tests TEST_PREFIX "cli: ")
endif()

# The CLI's image codecs against OpenCV's (issue 15): the CLI's own sources, OpenCV's imgcodecs as the reference.
if(TARGET curvesmooth_cli_codecs)
  find_package(PNG REQUIRED)
  find_package(TIFF REQUIRED)
  add_executable(image_codecs_test image_codecs_test.cpp)
  target_link_libraries(image_codecs_test PRIVATE curvesmooth_cli_codecs opencv_imgcodecs opencv_imgproc PNG::PNG TIFF::TIFF
                                                  Catch2::Catch2WithMain)
  target_compile_options(image_codecs_test PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(image_codecs_test PRIVATE
                             CURVESMOOTH_PNG_SEEDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/png"
                             CURVESMOOTH_CODECS_PLUGIN_PATH="$<TARGET_FILE:curvesmooth_opencv_codecs>"
                             CURVESMOOTH_CLI="$<TARGET_FILE:curvesmooth_cli>")
  add_dependencies(image_codecs_test curvesmooth_opencv_codecs curvesmooth_cli)
  catch_discover_tests(image_codecs_test TEST_PREFIX "image codecs: ")
endif()

# The installed CMake package: install into the build tree, then configure, build and run
# samples/example against it with find_package(curvesmooth).
set(CURVESMOOTH_TEST_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/package/prefix)
add_test(NAME package_install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${CURVESMOOTH_TEST_PREFIX})
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP curvesmooth_package)
add_test(NAME package_example_builds
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR}/samples/example
          ${CMAKE_CURRENT_BINARY_DIR}/package/example
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCMAKE_PREFIX_PATH=${CURVESMOOTH_TEST_PREFIX} -DCMAKE_BUILD_TYPE=Release
                          # a sanitized build links its example with the same compiler and flags
                          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                          "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          --test-command example_smooth ${PROJECT_SOURCE_DIR}/samples/noisy_shape.png
                         ${CMAKE_CURRENT_BINARY_DIR}/package/noisy_shape_smoothed.png)
set_tests_properties(package_example_builds PROPERTIES FIXTURES_REQUIRED curvesmooth_package)
