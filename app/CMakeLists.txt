# app/: the sepia-sim program: its command line (CLI11), the run's frames, the display's
# checks and report.json (nlohmann-json). Only this links CLI11.
file(GLOB SEPIA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sepia-sim ${SEPIA_APP_SOURCES})
target_compile_options(sepia-sim PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia-sim PRIVATE sepia_systemc CLI11::CLI11 nlohmann_json::nlohmann_json)
# The program sits at the top of the build tree: build/sepia-sim.
set_target_properties(sepia-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
