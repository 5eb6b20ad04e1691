# host/: plain C++ (GLM), no SystemC. Every .cpp here is part of sepia_host.
file(GLOB SEPIA_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sepia_host STATIC ${SEPIA_HOST_SOURCES})
target_include_directories(sepia_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sepia_host PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia_host PUBLIC glm::glm PNG::PNG ZLIB::ZLIB Threads::Threads)
include(${CMAKE_CURRENT_SOURCE_DIR}/deps.cmake OPTIONAL)
