# Chart 5 of scripts/sweep.sh, from faults.csv. Variables: out, machine.
# Columns: 1 ber, 2 fidelity, 3 delivered_fps, 4 latency_ms, 5 ok, 6 recovered,
# 7 degraded, 8 lost, 9 retries, 10 crc_errors, 11 timeouts, 12 bitexact.
set terminal pngcairo size 900,760 font "sans,11" noenhanced
set datafile separator ","
set output out."/faults.png"
set multiplot layout 2,1 title "Link bit errors, 8 bricks, 8 frames, 128x128 (".machine.")"
set grid
set key outside right top
set logscale x
set xrange [5e-10:2e-3]
set format x "%.0e"
set xlabel "link bit error rate"
set ylabel "delivered frames/s"
set y2label "mean latency of delivered frames (ms)"
set ytics nomirror
set y2tics
set yrange [0:*]
set y2range [0:*]
plot out."/faults.csv" every ::1 using (strcol(2) eq "model" ? $1 : 1/0):3 with linespoints pt 7 title "frames/s, model", \
     '' every ::1 using (strcol(2) eq "rtl" ? $1 : 1/0):3 with points pt 6 ps 2 title "frames/s, rtl", \
     '' every ::1 using (strcol(2) eq "model" ? $1 : 1/0):4 axes x1y2 with linespoints pt 5 dt 2 title "latency, model", \
     '' every ::1 using (strcol(2) eq "rtl" ? $1 : 1/0):4 axes x1y2 with points pt 4 ps 2 title "latency, rtl"
unset y2tics
unset y2label
set ytics mirror
set ylabel "frames (of 8)"
set yrange [0:8.5]
plot out."/faults.csv" every ::1 using (strcol(2) eq "model" ? $1 : 1/0):5 with linespoints pt 7 title "ok, model", \
     '' every ::1 using (strcol(2) eq "model" ? $1 : 1/0):6 with linespoints pt 5 title "recovered, model", \
     '' every ::1 using (strcol(2) eq "model" ? $1 : 1/0):7 with linespoints pt 9 title "degraded, model", \
     '' every ::1 using (strcol(2) eq "model" ? $1 : 1/0):8 with linespoints pt 11 title "lost, model", \
     '' every ::1 using (strcol(2) eq "rtl" ? $1 : 1/0):6 with points pt 4 ps 2 title "recovered, rtl", \
     '' every ::1 using (strcol(2) eq "rtl" ? $1 : 1/0):8 with points pt 10 ps 2 title "lost, rtl"
unset multiplot
