# The crossover figure: milliseconds per frame against N, linear list and KdBVH, on log-log
# axes, spheres and triangles side by side, the measured crossover and the course's 31 marked.
# report/generate calls it with data_dir (KIND.dat, KIND.crossover), out_dir and png_terminal.

course_n = 31
read_crossover(kind) = system(sprintf("cat '%s/%s.crossover'", data_dir, kind))

set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "N, shapes in the scene"
set ylabel "ms per frame, one thread"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set key bottom right box opaque
set style line 1 lc rgb "#c0392b" lw 2 pt 7 ps 0.6
set style line 2 lc rgb "#2471a3" lw 2 pt 5 ps 0.6

do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 1000,440 dynamic font "sans,12" background rgb "white"
  } else {
    if (png_terminal eq "pngcairo") {
      set terminal pngcairo size 1000,440 font "sans,10" background rgb "white"
    } else {
      set terminal png size 1000,440 background rgb "white"
    }
  }
  set output sprintf("%s/crossover.%s", out_dir, format)
  set multiplot layout 1,2
  do for [kind in "spheres triangles"] {
    unset arrow
    unset label
    set title kind
    set arrow from course_n, graph 0 to course_n, graph 1 nohead dt 3 lc rgb "#777777"
    set label "course: 31" at course_n, graph 0.06 offset 0.5,0 tc rgb "#777777"
    crossover = read_crossover(kind)
    if (strlen(crossover) > 0) {
      set arrow from real(crossover), graph 0 to real(crossover), graph 1 nohead dt 2 lc rgb "#000000"
      set label sprintf("crossover: %.0f", real(crossover)) at real(crossover), graph 0.94 offset 0.5,0
    }
    plot sprintf("%s/%s.dat", data_dir, kind) using 1:2 with linespoints ls 1 title "linear list", \
         ""                                using 1:3 with linespoints ls 2 title "KdBVH"
  }
  unset multiplot
  set output
}
