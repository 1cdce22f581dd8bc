cmake_minimum_required(VERSION 3.21)
project(curvesmooth VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(CURVESMOOTH_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(CURVESMOOTH_BUILD_TOOLS "Build the command-line tool and benchmarks" ON)
option(CURVESMOOTH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan and UBSan)" OFF)

# The Python module (python/) needs pybind11 and a Python with numpy. Debian's /usr/bin/python3 is the
# default, since that is where Debian's python3-numpy, -pytest and -dask live (another python3 may be first
# on PATH); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(CURVESMOOTH_PYTHON_DEFAULT ON)
else()
  set(CURVESMOOTH_PYTHON_DEFAULT OFF)
endif()
option(CURVESMOOTH_BUILD_PYTHON "Build the Python module (on when pybind11 is found)" ${CURVESMOOTH_PYTHON_DEFAULT})

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

# Sources listed by hand: one concept per file (see STYLE.md).
add_library(curvesmooth
  src/options.cpp
  src/smooth.cpp
  src/output/finished_result.cpp
  src/solve/adaptive_loop.cpp
  src/solve/first_mesh.cpp
  src/solve/uniform_solve.cpp
  src/solve/solve_level_set.cpp
  src/solve/lambda_field.cpp
  src/solve/raised_rings.cpp
  src/model/polish_solution.cpp
  src/model/curve_flow.cpp
  src/model/model.cpp
  src/model/model_data.cpp
  src/model/auto_radius.cpp
  src/front/data_mask.cpp
  src/front/foreground.cpp
  src/front/pixel_components.cpp
  src/front/thin_parts.cpp
  src/front/isolated_specks.cpp
  src/front/noise_scale.cpp
  src/front/inscribed_radius.cpp
  src/front/mask_boundary.cpp
  src/render/diagonal_contacts.cpp
  src/render/raster_only_holes.cpp
  src/render/rasterize_mesh.cpp
  src/geometry/point_grid.cpp
  src/geometry/query_order.cpp
  src/geometry/segment_distance.cpp
  src/geometry/rings.cpp
  src/geometry/subcritical_rings.cpp
  src/mesh/flat_mesh.cpp
  src/mesh/triangulation.cpp
  src/mesh/hilbert_order.cpp
  src/mesh/sizing.cpp
  src/mesh/finest_size.cpp
  src/mesh/red_green.cpp
  src/mesh/refine.cpp
  src/mesh/triangle_locator.cpp
  src/level_set/transfer.cpp
  src/level_set/signed_distance.cpp
  src/level_set/energy.cpp
  src/level_set/zero_plateaus.cpp
  src/level_set/zero_contour.cpp
  src/level_set/explicit_flow.cpp
  src/level_set/active_part.cpp
  src/level_set/primal_dual_flow.cpp
  src/level_set/reinitialize.cpp
  src/model/polish.cpp
  src/model/clear_subcritical.cpp
  src/corners/detect_corners.cpp
  src/corners/corner_lambda.cpp
  src/corners/chord_turns.cpp
  src/corners/polish_guard.cpp
  src/solve/corner_solve.cpp
  src/front/threshold.cpp
  src/render/rasterize_contours.cpp
  src/render/overlay.cpp
  src/geometry/polyline.cpp
  src/geometry/simplify.cpp
  src/geometry/simplify_rings.cpp
  src/io/contours_json.cpp
  src/io/contours_svg.cpp
  src/io/contours_geojson.cpp
  src/io/contours_coco.cpp
  src/io/contours_labelme.cpp
  src/io/stats_json.cpp
  src/io/atomic_write.cpp
  src/io/image_header.cpp
  src/render/sample_phi.cpp
  src/front/component_counts.cpp
  src/labels/smooth_crop.cpp
  src/labels/smooth_labels.cpp
  src/labels/partition_contours.cpp
  src/labels/label_export.cpp
  src/labels/label_overlay.cpp
)
add_library(curvesmooth::curvesmooth ALIAS curvesmooth)
target_compile_features(curvesmooth PUBLIC cxx_std_17)
set_target_properties(curvesmooth PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(curvesmooth
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curvesmooth
  PUBLIC opencv_core opencv_imgproc
  PRIVATE CGAL::CGAL Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(curvesmooth PRIVATE -Wall -Wextra -Wpedantic)
# Header-only and used in src/io only: kept out of the exported link interface.
target_link_libraries(curvesmooth PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# Scaffolding of the tests and benchmarks, outside the library's tree (not installed): synthetic noisy
# shapes, and the peers the benchmarks compare with. They may use the library's private headers (src/).
set(CURVESMOOTH_SUPPORT ${PROJECT_SOURCE_DIR}/tools/bench/support)
add_library(curvesmooth_synthetic STATIC
  ${CURVESMOOTH_SUPPORT}/synthetic/noisy_shapes.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/corner_shapes.cpp
  ${CURVESMOOTH_SUPPORT}/synthetic/random_mask.cpp)
target_link_libraries(curvesmooth_synthetic PUBLIC curvesmooth)
target_include_directories(curvesmooth_synthetic PUBLIC ${CURVESMOOTH_SUPPORT} ${PROJECT_SOURCE_DIR}/src)

# The paper's uniform-grid scheme and the simple mask smoothers, as baselines for tools/bench_paper.
add_library(curvesmooth_baselines STATIC
  ${CURVESMOOTH_SUPPORT}/baselines/grid_flow.cpp
  ${CURVESMOOTH_SUPPORT}/baselines/mask_filters.cpp
  ${CURVESMOOTH_SUPPORT}/baselines/curve_distance.cpp
  ${CURVESMOOTH_SUPPORT}/baselines/grid_tv_l1.cpp
)
target_link_libraries(curvesmooth_baselines PUBLIC curvesmooth)
target_include_directories(curvesmooth_baselines PUBLIC ${CURVESMOOTH_SUPPORT} ${PROJECT_SOURCE_DIR}/src)
target_compile_options(curvesmooth_baselines PRIVATE -Wall -Wextra -Wpedantic)

if(CURVESMOOTH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(CURVESMOOTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CURVESMOOTH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(CURVESMOOTH_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "CURVESMOOTH_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-pybind11)")
  endif()
  add_subdirectory(python)
endif()

# --- install and export ---
# find_package(curvesmooth) + target_link_libraries(app curvesmooth::curvesmooth), as pmp does it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CURVESMOOTH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/curvesmooth)
install(TARGETS curvesmooth EXPORT curvesmoothTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/curvesmooth DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT curvesmoothTargets NAMESPACE curvesmooth:: DESTINATION ${CURVESMOOTH_CMAKE_DIR})
configure_package_config_file(cmake/curvesmoothConfig.cmake.in ${PROJECT_BINARY_DIR}/curvesmoothConfig.cmake
  INSTALL_DESTINATION ${CURVESMOOTH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/curvesmoothConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/curvesmoothConfig.cmake ${PROJECT_BINARY_DIR}/curvesmoothConfigVersion.cmake
  DESTINATION ${CURVESMOOTH_CMAKE_DIR})
