# systemc/: the SystemC model of the cluster and the sepia-sim program.
file(GLOB SEPIA_SC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SEPIA_SC_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sepia_sim_main.cpp)
add_library(sepia_systemc STATIC ${SEPIA_SC_SOURCES})
target_include_directories(sepia_systemc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sepia_systemc PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia_systemc PUBLIC sepia_host sepia_rtl PkgConfig::SYSTEMC CLI11::CLI11
                                           nlohmann_json::nlohmann_json)

add_executable(sepia-sim sepia_sim_main.cpp)
target_compile_options(sepia-sim PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia-sim PRIVATE sepia_systemc)
# The program sits at the top of the build tree: build/sepia-sim.
set_target_properties(sepia-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
