# --channel-bits auto through sepia-sim: on the fog column with 1024 nodes (chart 2: 8 and
# 12 bits fall below 40 dB there, 16 keeps it) it picks 16 bits, runs bit-exact with golden
# at that width, reports channel_bits and channel_bits_reason, and the run's own measure
# of the SBP (sbp_psnr_vs_float_db) is at least 40 dB; on 4 nodes it picks 8 bits.
foreach(nodes 1024 4)
  file(REMOVE_RECURSE ${OUT}/n${nodes})
  execute_process(COMMAND ${SIM} --scene fog-column --partition slabs --nodes ${nodes} --yaw 0
                          --pitch 0 --image 96x96 --early-termination 1 --shading off
                          --no-reference --fidelity model --channel-bits auto --quiet
                          --save-frames none --out ${OUT}/n${nodes}
                  RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sepia-sim --channel-bits auto --nodes ${nodes} exited ${rc}")
  endif()
  file(READ ${OUT}/n${nodes}/report.json report)
  string(JSON bits GET "${report}" channel_bits)
  string(JSON reason GET "${report}" channel_bits_reason)
  string(JSON db GET "${report}" sbp_psnr_vs_float_db)
  string(JSON exact GET "${report}" bitexact_vs_golden)
  message(STATUS "${nodes} nodes: ${bits} bits, ${db} dB: ${reason}")
  if(nodes EQUAL 1024)
    set(want 16)
  else()
    set(want 8)
  endif()
  if(NOT bits EQUAL want OR NOT exact)
    message(FATAL_ERROR "${nodes} nodes: channel_bits ${bits} (want ${want}), bitexact ${exact}")
  endif()
  if(NOT reason MATCHES "${nodes} pipeline stages")
    message(FATAL_ERROR "channel_bits_reason does not give the depth: ${reason}")
  endif()
  if(db LESS 40)
    message(FATAL_ERROR "${nodes} nodes at ${bits} bits: ${db} dB, below 40")
  endif()
endforeach()
