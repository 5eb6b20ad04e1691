# The chart of scripts/scaling_wall.sh, from scaling_wall.csv. Variables: out, machine.
# Columns: 1 nodes, 2 fidelity, 3 threads, 4 ranks, 5 wall_s_per_frame, 6 simulated_fps,
# 7 board_cycles_per_frame.
set terminal pngcairo size 900,560 font "sans,11" noenhanced
set datafile separator ","
set output out."/scaling_wall.png"
set title "Wall time per frame, phantom 128^3 in bricks, 256x256 (".machine.")"
set grid
set key left top
set logscale xy
set xrange [0.8:1300]
set xlabel "nodes"
set ylabel "wall seconds per frame (whole process)"
sel(f, t, k) = (strcol(2) eq f && $3 == t && $4 == k) ? $5 : 1/0
# model one colour, rtl another; 1 thread thin, 2 thick; 1 rank circles, 2 ranks triangles
plot for [f in "model rtl"] for [t=1:2] for [k=1:2] out."/scaling_wall.csv" every ::1 \
     using 1:(sel(f, t, k)) with linespoints linecolor (f eq "rtl" ? 1 : 2) \
     linewidth (t == 1 ? 1 : 2.5) pointtype (k == 1 ? 7 : 9) \
     title sprintf("%s, %d thr, %d rank", f, t, k)
