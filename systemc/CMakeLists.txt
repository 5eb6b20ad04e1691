# systemc/: the SystemC model of the cluster: host nodes, boards (the timed model and the
# rtl wrapper around drivers/' board driver), the network and the display.
file(GLOB SEPIA_SC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sepia_systemc STATIC ${SEPIA_SC_SOURCES})
target_include_directories(sepia_systemc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sepia_systemc PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia_systemc PUBLIC sepia_host sepia_drivers PkgConfig::SYSTEMC
                      PRIVATE nlohmann_json::nlohmann_json)  # timeline.cpp
if(MPI_C_FOUND)
  # rank_exchange.cpp alone includes mpi.h; the rest of the model never sees MPI.
  set_source_files_properties(rank_exchange.cpp PROPERTIES COMPILE_DEFINITIONS SEPIA_HAVE_MPI)
  target_link_libraries(sepia_systemc PRIVATE MPI::MPI_C)
endif()
