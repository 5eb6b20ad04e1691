# drivers/: plain C++ drivers of the Verilated models (no SystemC): the valid/ready
# harness (stream_harness.h: sources, sinks, pause generators, the handshake checker), the
# board driver, the blend core's driver (header only, used by its test), the plain-loop
# speed anchor. A SystemC wrapper, a test or a benchmark owns one and clocks it.
file(GLOB SEPIA_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sepia_drivers STATIC ${SEPIA_DRIVER_SOURCES})
target_include_directories(sepia_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sepia_drivers PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia_drivers PUBLIC sepia_golden sepia_rtl)
