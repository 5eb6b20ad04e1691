# host/: plain C++ (GLM), no SystemC, in sub-folders by concern:
#   volume/     volume types, readers, procedural volumes, transfer functions, classification
#   render/     shear-warp factorization, the software VolumePro, the 2D warp, shading,
#               the vector-code dispatch (cpu_features),
#               the worker pool
#   reference/  the float64 reference ray caster and image metrics
#   image/      image value types and PNG files
#   frames/     partition, visibility order, frame planning, the scenes' frames
# All of it is one library, sepia_host; image/image.h alone is also sepia_image_types,
# the plain pixel containers the golden model shares.
add_library(sepia_image_types INTERFACE)
target_include_directories(sepia_image_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/image)

set(SEPIA_HOST_DIRS volume render reference image frames)
set(SEPIA_HOST_SOURCES)
foreach(dir ${SEPIA_HOST_DIRS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(APPEND SEPIA_HOST_SOURCES ${sources})
endforeach()
add_library(sepia_host STATIC ${SEPIA_HOST_SOURCES})
foreach(dir ${SEPIA_HOST_DIRS})
  target_include_directories(sepia_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
endforeach()
target_compile_options(sepia_host PRIVATE ${SEPIA_WARNINGS})
# The warp's and the renderer's AVX-512 code must give the scalar code's floats: AVX-512F
# has fused multiply-adds, which GCC would otherwise contract a * b + c into (one rounding
# where the scalar code has two). No other code here is compiled for a target with FMA, so
# this changes nothing else.
set_source_files_properties(render/warp2d.cpp render/shear_warp_renderer.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(sepia_host PUBLIC sepia_golden glm::glm PNG::PNG ZLIB::ZLIB
                                        Threads::Threads nlohmann_json::nlohmann_json)
