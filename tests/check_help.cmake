# sepia-sim --help exits 0 and documents every flag the program takes.
execute_process(COMMAND ${SIM} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out TIMEOUT 30)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--help exited ${rc}")
endif()
foreach(flag --out --scene --volume --volume-size --tf --partition --yaw --pitch --orbit-deg
             --render-mode --no-reference --nodes --frames --image --tile --fidelity
             --full-sbp --blend --rtl-boards --topology --frame-hz --quantum --threads --quiet
             --trace --trace-frames --trace-boards --trace-on-mismatch --timeline
             --early-termination --shading --supersample --skip --channel-bits --seed --link-ber
             --drop --max-retries --fail --stall --watchdog --iso-threshold --help)
  # An option entry: a line that starts with the flag (after CLI11's two-space indent and
  # an optional short name, as in "  -h,--help"), the whole flag, not a prefix of a longer
  # one (--trace of --trace-frames) nor a mention in another flag's description.
  string(REGEX MATCH "\n  (-[A-Za-z],)?${flag}([^-A-Za-z0-9_]|$)" entry "${out}")
  if(NOT entry)
    message(FATAL_ERROR "--help does not document ${flag}:\n${out}")
  endif()
endforeach()
# and says how to run across MPI ranks
if(NOT out MATCHES "mpirun -np K")
  message(FATAL_ERROR "--help does not say how to run across ranks (mpirun -np K):\n${out}")
endif()
