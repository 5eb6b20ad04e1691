# The sweep programs behind scripts/sweep.sh (speed against accuracy; not tests).
foreach(sweep sweep_renderer sweep_blend_depth)
  add_executable(${sweep} ${CMAKE_CURRENT_SOURCE_DIR}/${sweep}.cpp)
  target_compile_options(${sweep} PRIVATE ${SEPIA_WARNINGS})
  target_link_libraries(${sweep} PRIVATE sepia_host)
  set_target_properties(${sweep} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
