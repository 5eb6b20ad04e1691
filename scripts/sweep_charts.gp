# The four charts of scripts/sweep.sh, from its CSV files. Variables: out, machine.
set terminal pngcairo size 900,560 font "sans,11" noenhanced
set datafile separator ","
set key outside right top
set grid

# 1. Renderer: time against accuracy, per mode, one panel per scene (each its own PSNR
# scale, so that the modes spread out). Labels are the modes' short names (termination
# threshold, then what else differs), stacked downwards where points coincide; the line
# is the Pareto front: the modes no other mode beats in both time and PSNR (sorted by
# time, each of higher PSNR than every faster one).
set output out."/renderer_pareto.png"
set terminal pngcairo size 1100,560 font "sans,11" noenhanced
# the scene's rows with three more columns: a short label, the height to print it at and
# its side (1: right of the point, 0: left). Each label takes the first free place of: right
# of its point at its height, left of it, then the same 4.5% of the scene's PSNR span lower,
# higher, two steps lower...; a place is taken where it would overlap a label already
# placed (a label is about a factor 2.5 wide on the log time axis and 4.5% of the span
# high) or cover another point, so that crowded modes keep their labels beside them
labelled(scene) = '< awk -F, -v OFS=, -v s='.scene.' ''NR == FNR { if ($1 == s) { if (lo == "" || $4 < lo) lo = $4; if (hi == "" || $4 > hi) hi = $4; np++; pt[np] = $3; pp[np] = $4 } next } $1 == s { m = $2; sub(/float ert=/, "", m); sub(/fixed ert=/, "fixed ", m); sub(/trilinear /, "", m); d = (hi - lo) + 1e-9; me++; for (k = 0; k < 40; k++) { L = int(k / 2); off = L % 2 ? -(L + 1) / 2 : L / 2; side = 1 - k % 2; y = $4 + off * 0.045 * d; a = side ? $3 : $3 / 2.5; b = side ? $3 * 2.5 : $3; c = 0; for (i = 1; i <= n; i++) if (a < B[i] && A[i] < b && (ly[i] - y) ^ 2 < (0.045 * d) ^ 2) c = 1; for (j = 1; j <= np; j++) if (j != me && a < pt[j] && pt[j] < b && (pp[j] - y) ^ 2 < (0.03 * d) ^ 2) c = 1; if (!c) break } n++; A[n] = a; B[n] = b; ly[n] = y; print $0, m, y, side }'' '.out.'/renderer.csv '.out.'/renderer.csv'
pareto(scene) = sprintf("< awk -F, '$1 == \"%s\"' %s/renderer.csv | sort -t, -k3,3g | awk -F, 'BEGIN {b = -1e9} $4 > b {b = $4; print}'", scene, out)
set multiplot layout 1,2 title "Software VolumePro: speed against accuracy, 256x256 (".machine.")"
set key inside bottom right
set logscale x
set offsets graph 0.05, graph 0.3, graph 0.08, graph 0.08
set xlabel "time per frame (ms, median of 5 views x 3)"
set ylabel "PSNR vs float64 reference (dB)"
do for [sc in "phantom brainsmall"] {
  set title (sc eq "phantom" ? "phantom 128^3" : "brainsmall.den")
  plot pareto(sc) using 3:4 with linespoints lw 2 pt 6 ps 2.2 lc rgb "#888888" title "Pareto front (ringed)", \
       labelled(sc) using 3:4 with points pt 7 ps 1.2 lc rgb "#1f77b4" title "modes (label: termination threshold)", \
       '' using 3:($7 > 0 ? $6 : NaN):5 with labels left offset 0.8,0 font ",9" notitle, \
       '' using 3:($7 > 0 ? NaN : $6):5 with labels right offset -0.8,0 font ",9" notitle
}
unset multiplot
unset logscale x
set offsets 0, 0, 0, 0
set key outside right top
set terminal pngcairo size 900,560 font "sans,11" noenhanced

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
