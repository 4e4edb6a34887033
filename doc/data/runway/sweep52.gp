# The 52-row sweep against the paper's Table 5 (doc/validation.md, 'The 52-row sweep').
# gnuplot -e "in='sweep52_compare.csv'; out='sweep52.png'" sweep52.gp
# in: decks/runway/compare_paper.py output (columns run, mass_kg, striking_velocity_m_s,
# slab_thickness_m, paper_dop_m, paper_perforated, dop_m, perforated, ...)
if (!exists("in")) in = 'sweep52_compare.csv'
if (!exists("out")) out = 'sweep52.png'
set terminal pngcairo size 1400,600 font ",11"
set output out
set datafile separator ","
set multiplot layout 1,2

# (a) our DOP against the paper's, by perforation in each
set title "(a) DOP: quick DEM deck vs the paper's DEM (Table 5)"
set xlabel "paper DOP [m]"
set ylabel "this deck's DOP [m] (perforated: stopped by the 0.6 m sand's bottom)"
set logscale xy
set xrange [0.18:8]
set yrange [0.18:8]
set key top left
plot x with lines lc rgb "gray" dt 2 title "equal", \
     in skip 1 using (strcol(7) ne "" && $6 == 0 && $8 == 0 ? $5 : 1/0):7 with points pt 7 lc rgb "#1f77b4" title "held in both", \
     in skip 1 using (strcol(7) ne "" && $6 == 1 && $8 == 1 ? $5 : 1/0):7 with points pt 5 lc rgb "#2ca02c" title "perforated in both", \
     in skip 1 using (strcol(7) ne "" && $6 == 0 && $8 == 1 ? $5 : 1/0):7 with points pt 9 ps 1.5 lc rgb "#d62728" title "perforated here, held in the paper", \
     in skip 1 using (strcol(7) ne "" && $6 == 1 && $8 == 0 ? $5 : 1/0):7 with points pt 11 ps 1.5 lc rgb "#ff7f0e" title "held here, perforated in the paper"

# (b) DOP against striking velocity, 13 kg and 9 kg, by slab
unset logscale
set title "(b) DOP vs velocity: lines this deck, circles the paper (over 1.2 m: at 1.18)"
set xlabel "striking velocity [m/s]"
set ylabel "DOP [m]"
set xrange [160:310]
set yrange [0:1.2]
set key top left
# rows of one (mass, slab): col 7 non-empty (run) or col 5 non-empty (paper)
sel(m, h, c) = sprintf("< awk -F, 'NR > 1 && $2 == %g && $4 + 0 == %g && $%d != \"\"' %s | sort -t, -k3 -g", m, h, c, in)
groups = "13:0.3 13:0.4 9:0.3 9:0.35 9:0.4"
gm(i) = real(word(groups, i)[1:strstrt(word(groups, i), ":") - 1])
gh(i) = real(word(groups, i)[strstrt(word(groups, i), ":") + 1:])
plot for [i = 1:words(groups)] sel(gm(i), gh(i), 7) using 3:7 with linespoints pt 7 lc i \
       title sprintf("%g kg, %g m", gm(i), gh(i)), \
     for [i = 1:words(groups)] sel(gm(i), gh(i), 5) using 3:($5 < 1.2 ? $5 : 1.18) with points pt 6 ps 1.4 lc i notitle
unset multiplot
