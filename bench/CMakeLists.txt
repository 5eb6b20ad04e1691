# bench/: benchmarks, not tests (nothing here is registered with ctest).
#   cmake --build build --target run_bench_volpack      (builds and runs bench_volpack)
find_path(VOLPACK_INCLUDE_DIR volpack.h)
find_library(VOLPACK_LIBRARY volpack)
if(VOLPACK_INCLUDE_DIR AND VOLPACK_LIBRARY)
  add_executable(bench_volpack bench_volpack.cpp)
  target_compile_options(bench_volpack PRIVATE ${SEPIA_WARNINGS})
  target_include_directories(bench_volpack PRIVATE ${VOLPACK_INCLUDE_DIR})
  target_link_libraries(bench_volpack PRIVATE sepia_host ${VOLPACK_LIBRARY} m)
  add_custom_target(run_bench_volpack
    COMMAND bench_volpack --out ${CMAKE_BINARY_DIR}/bench-out
    DEPENDS bench_volpack
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    USES_TERMINAL)
else()
  message(STATUS "VolPack (libvolpack1-dev) not found: bench_volpack not built")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/sweeps.cmake)
# bench_board_speed: the Verilated board top's cycles/s, bare and in BoardDriver's loop,
# for each build (bench/README.md).
add_executable(bench_board_speed bench_board_speed.cpp)
target_compile_options(bench_board_speed PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(bench_board_speed PRIVATE sepia_drivers CLI11::CLI11)
# bench_collectives: a window's exchange between MPI ranks timed alone (bench/README.md).
if(MPI_C_FOUND)
  add_executable(bench_collectives bench_collectives.cpp)
  target_compile_options(bench_collectives PRIVATE ${SEPIA_WARNINGS})
  target_link_libraries(bench_collectives PRIVATE MPI::MPI_C)
endif()
