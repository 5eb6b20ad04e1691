# Formal proofs of the RTL (scripts/formal.sh, rtl/README.md "Formal proofs"): label
# formal (ctest -L formal runs them all); the ones over a minute on the shared 2-core
# machine are labelled slow as well, so the default run (-LE slow) keeps the short ones.
# Skipped (not failed) when yosys-smtbmc, z3 or yosys-abc is missing: scripts/setup.sh
# installs them (yosys-abc comes with yosys).
find_program(SEPIA_SMTBMC yosys-smtbmc)
find_program(SEPIA_Z3 z3)
find_program(SEPIA_YOSYS_ABC yosys-abc)
function(sepia_formal prop labels)
  add_test(NAME formal.${prop}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/formal.sh ${prop})
  set_tests_properties(formal.${prop} PROPERTIES LABELS "${labels}" TIMEOUT 1800)
  if(NOT SEPIA_SMTBMC OR NOT SEPIA_Z3 OR NOT SEPIA_YOSYS_ABC)
    set_tests_properties(formal.${prop} PROPERTIES DISABLED TRUE)
  endif()
endfunction()
sepia_formal(rx_overflow "formal;slow")
sepia_formal(rx_accounting "formal")
sepia_formal(crc_linear "formal")
sepia_formal(crc_burst "formal")
sepia_formal(crc_rx "formal")
sepia_formal(align_unique "formal;slow")
sepia_formal(streams_rx "formal")
sepia_formal(streams_align "formal")
sepia_formal(streams_tx "formal")
sepia_formal(streams_blend "formal")
sepia_formal(streams_split "formal")
