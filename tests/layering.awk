# tests/layering.awk (used by test_packing.sh): awk -v lo=L -v hi=H -v w=W -f layering.awk packing.data
# layering of sphere centres: counts in bins of width w along x, y, z over
# [lo, hi]; prints the ratio of the bins' standard deviation to the Poisson
# one sqrt(mean) (about 1 for a random packing) per axis
/^Atoms/ {a = 1; next}
a && NF >= 8 {n++; for (k = 0; k < 3; k++) {c = $(6 + k); if (c >= lo && c < hi) h[k, int((c - lo) / w)]++}}
a && NF == 0 && n > 0 {exit}
END {nb = int((hi - lo) / w); for (k = 0; k < 3; k++) {s = 0; s2 = 0; for (i = 0; i < nb; i++) {s += h[k, i]; s2 += h[k, i]^2}
  m = s / nb; sd = sqrt(s2 / nb - m * m); printf "%s %.2f ", substr("xyz", k + 1, 1), sd / sqrt(m)} print ""}
