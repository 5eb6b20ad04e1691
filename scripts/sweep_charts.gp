# The four charts of scripts/sweep.sh, from its CSV files. Variables: out, machine.
set terminal pngcairo size 900,560 font "sans,11" noenhanced
set datafile separator ","
set key outside right top
set grid

# 1. Renderer: time against accuracy, per mode.
set output out."/renderer_pareto.png"
set title "Software VolumePro: speed against accuracy, 256x256 (".machine.")"
set xlabel "time per frame (ms, median of 5 views x 3)"
set ylabel "PSNR vs float64 reference (dB)"
set logscale x
plot out."/renderer.csv" using (strcol(1) eq "phantom" ? $3 : 1/0):4:(strcol(2)) with labels left offset 0.5,0.3 font ",8" notitle, \
     '' using (strcol(1) eq "phantom" ? $3 : 1/0):4 with points pt 7 ps 1.3 title "phantom 128^3", \
     '' using (strcol(1) eq "brainsmall" ? $3 : 1/0):4:(strcol(2)) with labels left offset 0.5,-0.5 font ",8" notitle, \
     '' using (strcol(1) eq "brainsmall" ? $3 : 1/0):4 with points pt 5 ps 1.3 title "brainsmall.den"
unset logscale x

# 2. Blending depth: PSNR against pipeline depth per channel width, resources in the key.
# The key inside and a two-line title, so that nothing is cut off at 900 pixels; each
# width's rows filtered by awk so that its points are joined (a 1/0 filter breaks lines);
# N = 1 at 8 and 16 bits is exact (no error, PSNR inf) and not drawn.
set output out."/blend_depth.png"
set title "Blending N stages at W bits against the one-volume image\nsepia-sim --scene fog-column --partition slabs --fidelity model (".machine.")"
set xlabel "pipeline stages N (slabs of a 48x48x1024 fog column; every ray crosses all N)"
set ylabel "PSNR (dB)"
set logscale x 2
set xrange [0.8:1300]
set yrange [0:90]
set key inside left bottom box opaque
set lmargin 10
set rmargin 4
res(w) = system(sprintf("awk -F, '$1==%d {printf \"%%s LUT, %%s FF, %%s DSP\", $2, $3, $4}' %s/synth.csv", w, out))
set label 2 "N = 1 at 8 and 16 bits: no error at all (PSNR infinite, not drawn)" at graph 0.02, graph 0.95 font ",9"
width_rows(w) = sprintf("< awk -F, '$2==%d && $3 != \"inf\"' %s/blend_depth.csv", w, out)
plot 40 with lines dt 2 lc rgb "gray" title "40 dB", \
     width_rows(8) using 1:3 with linespoints pt 7 title "8 bit: ".res(8), \
     width_rows(12) using 1:3 with linespoints pt 5 title "12 bit: ".res(12), \
     width_rows(16) using 1:3 with linespoints pt 9 title "16 bit: ".res(16)
unset logscale x
unset label 2
set autoscale x
set autoscale y
set key outside right top nobox noopaque
unset lmargin
unset rmargin

# 3. Simulation: wall time against timing error.
set output out."/simulation.png"
set title "Co-simulation: wall time against timing error, 8 nodes (".machine.")"
set xlabel "wall time per frame (ms, SystemC run)"
set ylabel "1 + mean frame latency error vs rtl at quantum 1 (us)"
set logscale xy
plot out."/simulation.csv" using 2:($3 == $3 ? 1 + $3 : 1/0):(strcol(1)) every ::1 with labels left offset 0.6,0.4 font ",9" notitle, \
     '' using 2:($3 == $3 ? 1 + $3 : 1/0) every ::1 with points pt 7 ps 1.4 title "runs (golden: no timing)"
unset logscale xy

# 4. Orbit: PSNR around a full turn, principal-axis switches marked.
set output out."/orbit.png"
set title "PSNR across an orbit, pitch 20, 8 bricks (".machine.")"
set xlabel "yaw (degrees)"
set ylabel "PSNR vs float64 reference (dB)"
set xrange [0:360]
set xtics 45
do for [a in "45 135 225 315"] { set arrow from a, graph 0 to a, graph 1 nohead dt 3 lc rgb "red" }
set label 1 "red: principal-axis switches (x <-> z)" at graph 0.02, graph 0.05 tc rgb "red"
plot out."/orbit.csv" using 1:2 every ::1 with linespoints pt 7 ps 0.6 title "final image"
