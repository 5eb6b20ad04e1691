# tests/: every tests/test_*.cpp is its own Catch2 executable, registered with ctest.
# Each case not tagged [slow] is its own ctest test. A file's [slow] cases (long sweeps,
# 10^7-vector runs) form one ctest test `<file>.slow` with the label `slow`, which the
# default run skips (ctest -LE slow).
include(Catch)

add_library(sepia_catch_main OBJECT catch_main.cpp)
target_link_libraries(sepia_catch_main PUBLIC Catch2::Catch2)

file(GLOB SEPIA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SEPIA_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:sepia_catch_main>)
  target_compile_options(${name} PRIVATE ${SEPIA_WARNINGS})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 sepia_host)
  # RTL tests get the Verilated models and their drivers; SystemC tests the SystemC layer;
  # app tests sepia-sim's layer.
  if(name MATCHES "^test_rtl_")
    target_link_libraries(${name} PRIVATE sepia_drivers)
  elseif(name MATCHES "^test_sc_")
    target_link_libraries(${name} PRIVATE sepia_systemc)
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sc_main_stub.cpp)
  elseif(name MATCHES "^test_app_|^test_widths")  # sepia-sim's own layer (app/)
    target_link_libraries(${name} PRIVATE sepia_app)
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sc_main_stub.cpp)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake)
  endif()
  # -w NoTests: a ctest entry whose name matches no test case fails (ctest cuts a name at
  # ';', and Catch2 would pass the stump by running nothing).
  catch_discover_tests(${name} TEST_SPEC "~[slow]" EXTRA_ARGS -w NoTests)
  file(READ ${src} text)
  string(FIND "${text}" "[slow]" has_slow)
  if(NOT has_slow EQUAL -1)
    add_test(NAME ${name}.slow COMMAND ${name} "[slow]")
    set_tests_properties(${name}.slow PROPERTIES LABELS slow)
  endif()
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
