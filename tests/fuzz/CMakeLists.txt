# libFuzzer targets (issue 18), with AddressSanitizer and UBSan: configure with clang and
# -DCURVESMOOTH_FUZZ=ON; .ci/run runs each for about a minute on the seed corpus in corpus/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CURVESMOOTH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CURVESMOOTH_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# The library is instrumented for coverage, so the fuzzer sees its branches, but without comparison tracing:
# the inputs are drawn byte by byte (fuzz_input.hpp), with no magic values for it to solve, and tracing the
# solver's loop compares took 45 % of a sanitized run (perf, the noise seed).
target_compile_options(curvesmooth PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize-coverage=trace-cmp
                       ${CURVESMOOTH_FUZZ_FLAGS})
target_link_options(curvesmooth PUBLIC ${CURVESMOOTH_FUZZ_FLAGS})
foreach(target smooth_fuzz smooth_contours_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE curvesmooth)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${CURVESMOOTH_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI's PNG decoding (tools/cli/gray_png.cpp, codec_png.cpp), edge coverage on its codecs.
if(TARGET curvesmooth_cli_codecs)
  find_package(ZLIB REQUIRED)
  target_compile_options(curvesmooth_cli_codecs PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize-coverage=trace-cmp
                         ${CURVESMOOTH_FUZZ_FLAGS})
  add_executable(png_fuzz png_fuzz.cpp)
  target_link_libraries(png_fuzz PRIVATE curvesmooth_cli_codecs ZLIB::ZLIB)
  target_compile_options(png_fuzz PRIVATE -fsanitize=fuzzer ${CURVESMOOTH_FUZZ_FLAGS})
  target_link_options(png_fuzz PRIVATE -fsanitize=fuzzer ${CURVESMOOTH_FUZZ_FLAGS})
endif()
