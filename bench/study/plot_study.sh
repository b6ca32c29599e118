#!/usr/bin/env bash
# Plots volren-study's CSV: RMS error against time per frame, one panel per
# scene, with each scene's Pareto front; below them, the target guard's
# predicted error against the rounding error measured. Usage:
# plot_study.sh study.csv out.png
set -euo pipefail
csv=${1:?usage: plot_study.sh STUDY.csv OUT.png}
png=${2:?usage: plot_study.sh STUDY.csv OUT.png}
command -v gnuplot >/dev/null || { echo "plot_study: error: gnuplot: not installed (apt-get install gnuplot-nox)" >&2; exit 1; }
[ -r "$csv" ] || { echo "plot_study: error: $csv: cannot read" >&2; exit 1; }

scenes=$(tail -n +2 "$csv" | cut -d, -f1 | awk '!seen[$0]++')
count=$(echo "$scenes" | wc -l)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One data file per scene and series, so gnuplot needs no filtering.
for s in $scenes; do
  for c in pre post preintegrated; do
    for t in rgba8 rgba16f rgba32f; do
      awk -F, -v s="$s" -v c="$c" -v t="$t" '$1==s && $2==c && $3==t {print $5, $6, $4}' "$csv" > "$tmp/$s.$c.$t"
    done
  done
  awk -F, -v s="$s" '$1==s && $9==1 {print $5, $6}' "$csv" | sort -g > "$tmp/$s.front"
  # The target guard: predicted against measured rounding error (rgba8, rgba16f).
  for t in rgba8 rgba16f; do
    awk -F, -v s="$s" -v t="$t" '$1==s && $3==t && $12>0 {print $12, $10}' "$csv" > "$tmp/$s.guard.$t"
  done
done

{
  echo "set terminal pngcairo size $((520 * count)),1040 font 'sans,10'"
  echo "set output '$png'"
  echo "set multiplot layout 2,$count title 'volren: error against time per frame (256x256, llvmpipe); line = Pareto front. Below: the target guard, predicted against measured rounding error'"
  echo "set logscale xy; set grid; set xlabel 'ms per frame'; set ylabel 'RMS error (8-bit LSB)'"
  echo "set key top right font 'sans,8'"
  for s in $scenes; do
    echo "set title '$s'"
    plot="plot '$tmp/$s.front' with lines lw 2 lc 'black' title 'Pareto front'"
    pt=(4 7 9); col=("#d62728" "#1f77b4" "#2ca02c")
    i=0
    for c in pre post preintegrated; do
      j=0
      for t in rgba8 rgba16f rgba32f; do
        plot+=", '$tmp/$s.$c.$t' using 1:2 with points pt ${pt[$i]} ps 1.2 lc '${col[$j]}' title '$c $t'"
        j=$((j + 1))
      done
      i=$((i + 1))
    done
    echo "$plot"
  done
  echo "set xlabel 'rounding error measured: max |target - rgba32f| (8-bit LSB)'; set ylabel 'predicted (8-bit LSB)'"
  echo "set key top left font 'sans,8'"
  for s in $scenes; do
    echo "set title '$s: rgba8 and rgba16f, every classification and rate'"
    echo "plot x with lines lc 'black' title 'predicted = measured', 4*x with lines dt 2 lc 'black' title '4 x measured'," \
         "'$tmp/$s.guard.rgba8' using 1:2 with points pt 7 lc '#d62728' title 'rgba8'," \
         "'$tmp/$s.guard.rgba16f' using 1:2 with points pt 9 lc '#1f77b4' title 'rgba16f'"
  done
  echo "unset multiplot"
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
echo "plot_study: wrote $png"
