# fuzz/: libFuzzer harnesses, one per input the program takes from outside. Built only
# with -DSEPIA_FUZZ=ON by a clang whose -fsanitize=fuzzer links (Debian: clang-14 and
# libclang-rt-14-dev); scripts/fuzz.sh configures such a build (the whole tree compiled
# with -DSEPIA_SANITIZE=address,undefined,fuzzer-no-link, so the libraries under test are
# instrumented for coverage too) and runs each harness for a bounded time on its seed
# corpus in tests/fuzz_corpus/<harness>/.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
  SEPIA_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SEPIA_HAVE_LIBFUZZER)
  message(WARNING "fuzz/: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer; no harnesses "
                  "(use clang++-14 with libclang-rt-14-dev: scripts/fuzz.sh)")
  return()
endif()

function(sepia_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SEPIA_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

sepia_fuzzer(fuzz_volume sepia_host)
sepia_fuzzer(fuzz_transfer_function sepia_host)
sepia_fuzzer(fuzz_packet sepia_golden)
sepia_fuzzer(fuzz_board_rx sepia_drivers)
# sepia-sim's option parser alone (app/sim_options.cpp, with the --fail/--stall parser of
# systemc/fault_plan.cpp, whose header needs SystemC's sc_time; the rest of app/ needs the
# whole cluster model); libsystemc wants an sc_main, which the stub gives and nothing calls.
sepia_fuzzer(fuzz_sim_options sepia_drivers sepia_host CLI11::CLI11 PkgConfig::SYSTEMC)
target_sources(fuzz_sim_options PRIVATE ${CMAKE_SOURCE_DIR}/app/sim_options.cpp
                                        ${CMAKE_SOURCE_DIR}/systemc/fault_plan.cpp
                                        ${CMAKE_SOURCE_DIR}/tests/sc_main_stub.cpp)
target_include_directories(fuzz_sim_options PRIVATE ${CMAKE_SOURCE_DIR}/app
                                                    ${CMAKE_SOURCE_DIR}/systemc)
add_custom_target(fuzzers DEPENDS fuzz_volume fuzz_transfer_function fuzz_packet fuzz_board_rx
                                  fuzz_sim_options)
