cmake_minimum_required(VERSION 3.16)
project(sepia2_cosim LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings apply to the project's own code only (Verilator's generated C++ and
# SystemC's headers are outside our control and get no -Werror).
set(SEPIA_WARNINGS -Wall -Wextra)

# -DSEPIA_SANITIZE=address,undefined (a list for -fsanitize=) builds every target with the
# sanitizers: the project's code, the Verilated models and Verilator's runtime (all are
# compiled in this tree), and links them into every program. scripts/sanitize.sh runs
# the default tests so. Frame pointers keep the reports' stacks whole.
set(SEPIA_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined); empty: none")
if(SEPIA_SANITIZE)
  add_compile_options(-fsanitize=${SEPIA_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SEPIA_SANITIZE})
  message(STATUS "sepia: sanitizers on: ${SEPIA_SANITIZE}")
endif()

find_package(verilator 5.0 REQUIRED HINTS /usr/share/verilator)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Catch2 2 REQUIRED)
# Optional: with MPI (Debian's OpenMPI), `mpirun -np K sepia-sim` spreads a run over K
# ranks (systemc/window_sync.h); without it the build is the same less that, and sepia-sim
# says so if launched by mpirun.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  message(STATUS "sepia: MPI found (${MPI_C_LIBRARY_VERSION_STRING}): runs across ranks built")
  find_program(SEPIA_MPIRUN NAMES mpirun mpiexec)
else()
  message(STATUS "sepia: MPI not found: sepia-sim runs in one process only")
endif()

enable_testing()

add_subdirectory(golden)
add_subdirectory(host)
add_subdirectory(rtl)
add_subdirectory(drivers)
add_subdirectory(systemc)
add_subdirectory(app)
add_subdirectory(tests)
# -DSEPIA_FUZZ=ON adds the libFuzzer harnesses (fuzz/; clang only: scripts/fuzz.sh).
option(SEPIA_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang)" OFF)
if(SEPIA_FUZZ)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
