# pixman is the reference for the whole pipeline's Porter-Duff operators (as for the core's
# in test_pixman_ops.cmake).
if(NOT TARGET PkgConfig::PIXMAN)
  pkg_check_modules(PIXMAN REQUIRED IMPORTED_TARGET pixman-1)
endif()
target_link_libraries(${name} PRIVATE PkgConfig::PIXMAN)
