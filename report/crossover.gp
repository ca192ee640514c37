# The crossover figure: on log-log axes, milliseconds per frame against N for the four
# accelerators (top row) and their build times (bottom row), spheres and triangles side by side,
# the measured crossovers of the linear list with the KdBVH and with the BVH and the course's 31
# marked. report/generate calls it with data_dir (KIND.dat, KIND.crossover, KIND.crossover_bvh),
# out_dir and png_terminal.

course_n = 31
read_file(kind, suffix) = system(sprintf("cat '%s/%s.%s'", data_dir, kind, suffix))

set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "N, shapes in the scene"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set key top left box opaque
set datafile missing "NaN"
set style line 1 lc rgb "#c0392b" lw 2 pt 7 ps 0.6
set style line 2 lc rgb "#2471a3" lw 2 pt 5 ps 0.6
set style line 3 lc rgb "#1e8449" lw 2 pt 9 ps 0.7
set style line 4 lc rgb "#7d3c98" lw 2 pt 13 ps 0.7

do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 1000,860 dynamic font "sans,12" background rgb "white"
  } else {
    if (png_terminal eq "pngcairo") {
      set terminal pngcairo size 1000,860 font "sans,10" background rgb "white"
    } else {
      set terminal png size 1000,860 background rgb "white"
    }
  }
  set output sprintf("%s/crossover.%s", out_dir, format)
  set multiplot layout 2,2
  do for [kind in "spheres triangles"] {
    unset arrow
    unset label
    set title sprintf("%s: ms per frame", kind)
    set ylabel "ms per frame, one thread"
    set arrow from course_n, graph 0 to course_n, graph 1 nohead dt 3 lc rgb "#777777"
    set label "course: 31" at course_n, graph 0.04 offset 0.5,0 tc rgb "#777777"
    crossover = read_file(kind, "crossover")
    if (strlen(crossover) > 0) {
      set arrow from real(crossover), graph 0 to real(crossover), graph 1 nohead dt 2 lc rgb "#2471a3"
      set label sprintf("kdbvh: %.0f", real(crossover)) at real(crossover), graph 0.60 offset 0.5,0 tc rgb "#2471a3"
    }
    crossover_bvh = read_file(kind, "crossover_bvh")
    if (strlen(crossover_bvh) > 0) {
      set arrow from real(crossover_bvh), graph 0 to real(crossover_bvh), graph 1 nohead dt 2 lc rgb "#1e8449"
      set label sprintf("bvh: %.0f", real(crossover_bvh)) at real(crossover_bvh), graph 0.52 offset 0.5,0 tc rgb "#1e8449"
    }
    plot sprintf("%s/%s.dat", data_dir, kind) using 1:2 with linespoints ls 1 title "linear list", \
         ""                                using 1:3 with linespoints ls 2 title "KdBVH", \
         ""                                using 1:4 with linespoints ls 3 title "BVH (ours)", \
         ""                                using 1:5 with linespoints ls 4 title "Embree"
  }
  do for [kind in "spheres triangles"] {
    unset arrow
    unset label
    set title sprintf("%s: build time", kind)
    set ylabel "build ms"
    plot sprintf("%s/%s.dat", data_dir, kind) using 1:6 with linespoints ls 1 title "linear list", \
         ""                                using 1:7 with linespoints ls 2 title "KdBVH", \
         ""                                using 1:8 with linespoints ls 3 title "BVH (ours)", \
         ""                                using 1:9 with linespoints ls 4 title "Embree"
  }
  unset multiplot
  set output
}
