# --blend depth on brainsmall.den (a real MRI head) at pitch 45: each node renders its
# brick's isosurface with a depth a pixel, the boards z-composite them, and the 7-brick
# frames equal the 1-node frames bit for bit (PNGs; an iso plane's hits never tie across
# nodes, tests/test_iso.cpp). Each run is bit-exact with golden at colour and depth (sepia-sim
# exits non-zero otherwise) and its report.json says the blend is depth, at BITS (8 unless
# given) channel bits.
set(VOL /usr/share/doc/libvolpack1-dev/examples/brainsmall.den)
set(ARGS --volume ${VOL} --blend depth --pitch 45 --frames 2 --orbit-deg 40 --image 128x128
         --no-reference --quiet)
if(NOT DEFINED BITS)
  set(BITS 8)
endif()
list(APPEND ARGS --channel-bits ${BITS})
foreach(n 1 7)
  file(REMOVE_RECURSE ${OUT}/n${n})
  execute_process(COMMAND ${SIM} ${ARGS} --nodes ${n} --partition bricks --fidelity ${FIDELITY}
                          --out ${OUT}/n${n} RESULT_VARIABLE rc TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sepia-sim --nodes ${n} exited ${rc}")
  endif()
  file(READ ${OUT}/n${n}/report.json report)
  string(JSON blend GET "${report}" blend)
  string(JSON has_depth GET "${report}" depth_frames)
  string(JSON bits GET "${report}" channel_bits)
  if(NOT blend STREQUAL "depth" OR NOT has_depth OR NOT bits EQUAL BITS)
    message(FATAL_ERROR "--nodes ${n}: report.json blend '${blend}', depth_frames ${has_depth}, "
                        "channel_bits ${bits} (want ${BITS})")
  endif()
  foreach(f 0 1)
    file(SHA256 ${OUT}/n${n}/frame_000${f}.png png_${n}_${f})
  endforeach()
endforeach()
foreach(f 0 1)
  if(NOT png_1_${f} STREQUAL png_7_${f})
    message(FATAL_ERROR "frame ${f}: 7 bricks differ from 1 node")
  endif()
endforeach()
# not trivially equal: the frame shows the head (a PNG of an empty frame is a few hundred bytes)
file(SIZE ${OUT}/n7/frame_0000.png size)
if(size LESS 4000)
  message(FATAL_ERROR "frame 0 is ${size} bytes: no isosurface was drawn")
endif()
