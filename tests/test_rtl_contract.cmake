# The contract test reads the Verilog header itself (rtl/sepia_defs.vh), at run time.
target_compile_definitions(test_rtl_contract
                           PRIVATE SEPIA_DEFS_VH="${CMAKE_SOURCE_DIR}/rtl/sepia_defs.vh")
