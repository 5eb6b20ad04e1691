# golden/: the board's bit-exact model (blend arithmetic and operators, tile merge, board
# frame, SBP composition, packet format and CRC). No GLM, PNG or SystemC: rtl/'s drivers,
# systemc/, host/ and the tests all hold against it.
file(GLOB SEPIA_GOLDEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sepia_golden STATIC ${SEPIA_GOLDEN_SOURCES})
target_include_directories(sepia_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sepia_golden PRIVATE ${SEPIA_WARNINGS})
target_link_libraries(sepia_golden PUBLIC sepia_image_types ZLIB::ZLIB)
