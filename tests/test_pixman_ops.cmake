# pixman is the reference for the 8-bit Porter-Duff operators; only this test links it.
if(NOT TARGET PkgConfig::PIXMAN)
  pkg_check_modules(PIXMAN REQUIRED IMPORTED_TARGET pixman-1)
endif()
target_link_libraries(${name} PRIVATE PkgConfig::PIXMAN)
