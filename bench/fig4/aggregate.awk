# Aggregates termes-bench CSV rows (compiler,family,size,locations,bricks,run,seed,status,
# seconds,peak_rss_kb; concatenated files and repeated headers are fine) for bench/fig4/plot.gnuplot,
# with the same definitions as termes-bench's own summary (apps/termes-bench/scaling/statistics.hpp):
# per size, mean locations over all runs; mean, min and max seconds over the finished runs
# (map, unbuildable, undecided); a size is complete when every run finished; the slope is the
# least-squares fit of log10(mean seconds) against log10(mean locations) over the complete sizes
# with at least fit_from locations.
#
#   awk -F, -v what=compilers -f aggregate.awk FILE...     compiler names, in order of appearance
#   awk -F, -v what=points   -v compiler=C -v family=F ...  "locations mean min max" per complete size
#   awk -F, -v what=timeouts -v compiler=C -v family=F ...  "locations seconds" per size that did not
#                                                           complete (timeout or crash)
#   (points and timeouts start with a dummy point at 1 location, outside the plot's x range)
#   awk -F, -v what=slope    -v compiler=C -v family=F [-v fit_from=1000] ...  "1.02", or "-"
BEGIN { if (fit_from == "") fit_from = 1000 }

$1 == "compiler" || NF != 10 { next }  # headers (and anything that is not a row)

what == "compilers" {
  if (!($1 in seen)) { seen[$1] = 1; order[++compiler_count] = $1 }
  next
}

$1 == compiler && $2 == family {
  size = $3 + 0
  if (!(size in runs)) sizes[++size_count] = size
  runs[size]++
  location_sum[size] += $4
  if ($8 == "map" || $8 == "unbuildable" || $8 == "undecided") {
    finished[size]++
    second_sum[size] += $9
    if (!(size in low) || $9 + 0 < low[size]) low[size] = $9 + 0
    if (!(size in high) || $9 + 0 > high[size]) high[size] = $9 + 0
  } else if (!(size in stopped_at) || $9 + 0 > stopped_at[size]) {
    stopped_at[size] = $9 + 0
  }
}

END {
  if (what == "compilers") {
    line = ""
    for (k = 1; k <= compiler_count; ++k) line = line (k > 1 ? " " : "") order[k]
    print line
    exit
  }
  # Sizes ascending (insertion sort: there are a dozen at most).
  for (i = 2; i <= size_count; ++i)
    for (j = i; j > 1 && sizes[j - 1] > sizes[j]; --j) { t = sizes[j]; sizes[j] = sizes[j - 1]; sizes[j - 1] = t }
  # A point left of every plot (x = 1 location), then a break in the line, so that gnuplot
  # does not warn about series without points.
  if (what == "points") print "1 1 1 1\n"
  if (what == "timeouts") print "1 1\n"
  n = 0; sx = 0; sy = 0
  for (k = 1; k <= size_count; ++k) {
    size = sizes[k]
    locations = location_sum[size] / runs[size]
    complete = finished[size] == runs[size]
    mean = complete ? second_sum[size] / finished[size] : 0
    if (what == "points" && complete && mean > 0)
      printf "%.0f %.9g %.9g %.9g\n", locations, mean, low[size], high[size]
    if (what == "timeouts" && !complete)
      printf "%.0f %.9g\n", locations, stopped_at[size]
    if (what == "slope" && complete && mean > 0 && locations >= fit_from && locations > 0) {
      x[++n] = log(locations) / log(10); y[n] = log(mean) / log(10); sx += x[n]; sy += y[n]
    }
  }
  if (what == "slope") {
    if (n < 2) { print "-"; exit }
    mx = sx / n; my = sy / n; sxx = 0; sxy = 0
    for (k = 1; k <= n; ++k) { sxx += (x[k] - mx) ^ 2; sxy += (x[k] - mx) * (y[k] - my) }
    if (sxx <= 0) { print "-"; exit }
    printf "%.2f\n", sxy / sxx
  }
}
