# The Python module `curvesmooth` (pybind11): a package in ${CMAKE_CURRENT_BINARY_DIR}/curvesmooth, the pure
# Python files copied next to the extension, so PYTHONPATH=build/python imports it from the build tree.
pybind11_add_module(curvesmooth_python MODULE
  src/module.cpp
  src/arrays.cpp
  src/keywords.cpp
  src/results.cpp
  src/errors.cpp
  src/pickling.cpp
)
set(CURVESMOOTH_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/curvesmooth)
set_target_properties(curvesmooth_python PROPERTIES
  OUTPUT_NAME _curvesmooth
  LIBRARY_OUTPUT_DIRECTORY ${CURVESMOOTH_PYTHON_PACKAGE})
target_link_libraries(curvesmooth_python PRIVATE curvesmooth opencv_imgcodecs)
target_include_directories(curvesmooth_python PRIVATE ${PROJECT_SOURCE_DIR}/src)  # io/rounded_coordinate.hpp
target_compile_definitions(curvesmooth_python PRIVATE CURVESMOOTH_VERSION="${PROJECT_VERSION}")
target_compile_options(curvesmooth_python PRIVATE -Wall -Wextra -Wpedantic)

set(CURVESMOOTH_PYTHON_SOURCES __init__.py files.py dask.py)
foreach(file IN LISTS CURVESMOOTH_PYTHON_SOURCES)
  configure_file(curvesmooth/${file} ${CURVESMOOTH_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

if(CURVESMOOTH_BUILD_TESTS)
  # pytest from the build tree, one ctest entry per test file so that ctest -j runs them side by side.
  foreach(test_file binding_test dask_test formats_test)
    add_test(NAME python_${test_file}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/${test_file}.py)
    set_tests_properties(python_${test_file} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;CURVESMOOTH_SAMPLES_DIR=${PROJECT_SOURCE_DIR}/samples;CURVESMOOTH_CLI=$<$<TARGET_EXISTS:curvesmooth_cli>:$<TARGET_FILE:curvesmooth_cli>>")
  endforeach()
endif()

include(GNUInstallDirs)
# Installed with the library: `cmake --install build` puts the package where Debian's python3 looks under the
# prefix (/usr/local/lib/python3.X/dist-packages for the default prefix).
set(CURVESMOOTH_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS curvesmooth_python LIBRARY DESTINATION ${CURVESMOOTH_PYTHON_INSTALL_DIR}/curvesmooth)
list(TRANSFORM CURVESMOOTH_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/curvesmooth/ OUTPUT_VARIABLE
     CURVESMOOTH_PYTHON_FILES)
install(FILES ${CURVESMOOTH_PYTHON_FILES} DESTINATION ${CURVESMOOTH_PYTHON_INSTALL_DIR}/curvesmooth)

if(CURVESMOOTH_BUILD_TESTS)
  # The installed package imports and smooths (after tests/CMakeLists.txt's package_install into its prefix).
  set(CURVESMOOTH_INSTALLED_PYTHON ${PROJECT_BINARY_DIR}/tests/package/prefix/${CURVESMOOTH_PYTHON_INSTALL_DIR})
  add_test(NAME python_installed_package WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests
    COMMAND ${Python3_EXECUTABLE} -c
      "import curvesmooth, numpy; assert curvesmooth.__file__.startswith('${CURVESMOOTH_INSTALLED_PYTHON}'), curvesmooth.__file__; m = numpy.zeros((32, 32), bool); m[8:24, 8:24] = True; r = curvesmooth.smooth(m, radius=3); assert r.mask.shape == (32, 32) and len(r.contours) == 1")
  set_tests_properties(python_installed_package PROPERTIES FIXTURES_REQUIRED curvesmooth_package
    ENVIRONMENT "PYTHONPATH=${CURVESMOOTH_INSTALLED_PYTHON};PYTHONDONTWRITEBYTECODE=1")
endif()
