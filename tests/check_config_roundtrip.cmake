# A run repeated from its report: report.json's 'config' given back through --config (with
# only --out changed) gives the same frames byte for byte and the same simulated figures.
file(REMOVE_RECURSE ${OUT})

# Runs `args` into OUT/name, checks its config records `recorded` (a regex of one line),
# repeats it from that config into OUT/name_again and requires the report `keys` and both
# frames' PNGs to be the same. Leaves the first report in `first`.
function(roundtrip name recorded keys)
  execute_process(COMMAND ${SIM} ${ARGN} --out ${OUT}/${name} RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the first run exited ${rc}")
  endif()
  file(READ ${OUT}/${name}/report.json first)
  string(JSON config GET "${first}" config)
  if(NOT config MATCHES "(^|\n)${recorded}\n")
    message(FATAL_ERROR "${name}: report.json's config does not record ${recorded}:\n${config}")
  endif()
  file(WRITE ${OUT}/${name}.toml "${config}")
  execute_process(COMMAND ${SIM} --config ${OUT}/${name}.toml --out ${OUT}/${name}_again
                  RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the run from its config exited ${rc}")
  endif()
  file(READ ${OUT}/${name}_again/report.json again)
  foreach(key ${keys})
    string(JSON a ERROR_VARIABLE missing GET "${first}" ${key})
    string(JSON b GET "${again}" ${key})
    if(missing OR NOT a STREQUAL b)
      message(FATAL_ERROR "${name}: report.json '${key}' differs: ${a} then ${b}")
    endif()
  endforeach()
  foreach(f frame_0000.png frame_0001.png)
    file(SHA256 ${OUT}/${name}/${f} a)
    file(SHA256 ${OUT}/${name}_again/${f} b)
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "${name}: ${f} differs when run again from its config")
    endif()
  endforeach()
  set(first "${first}" PARENT_SCOPE)
  message(STATUS "${name}: repeated from its config: same frames and figures")
endfunction()

roundtrip(volume "threads=2"
  "frames;nodes;fidelity;blend;rtl_boards;topology;partition;yaw_deg_per_frame;frame_latency_ms;board_cycles;packets;bitexact_vs_golden;reference_paths"
  --fidelity model --rtl-boards 1 --partition slabs --topology chain --nodes 3 --frames 2
  --orbit-deg 25 --yaw 10 --volume-size 48 --image 96x96 --no-reference --quiet --threads 2)

# --blend: the layers scene with an operator whose identity is not transparent (so every
# tile is sent).
roundtrip(blend "blend=\"atop_reverse\""
  "blend;blend_op;full_sbp;bitexact_vs_golden;active_tiles_per_frame;board_cycles"
  --scene layers --blend atop_reverse --fidelity rtl --nodes 3 --frames 2 --image 48x48 --quiet)
# the rtl boards are the full build (the over build lacks atop_reverse)
string(JSON build GET "${first}" simulation_speed board_build)
if(NOT build STREQUAL "full")
  message(FATAL_ERROR "--blend atop_reverse ran the '${build}' board build")
endif()
string(JSON full GET "${first}" full_sbp)
if(NOT full)
  message(FATAL_ERROR "--blend atop_reverse did not send every tile (full_sbp ${full})")
endif()
