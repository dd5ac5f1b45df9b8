#!/usr/bin/env bash
# Writes the curves of the thesis' Figures 30-32 (Case 1: P(goal) over a long
# and a short time for the three runs; Case 2: P(R2HasBall) for the short and
# the long pass) as CSV and SVG into docs/figures/, solved by pnet solve.
# Usage: scripts/gspn-figures.sh [BUILD_DIR]   (needs gnuplot: gnuplot-nox)
# With GSPN_CALIBRATION=FILE.json (scripts/calibrate-gspn.py --json) it also
# draws, per pass (short, long), the probability that the receiver has had the
# ball by time t: Case 2 with the guessed rates, with the calibrated rates
# (cortex/nets/analysis/case2.py --calibrated), and the measured curve of the
# passes in FILE.json, or of GSPN_RUNS=runs.jsonl (deploy/launch/thesis-test.sh)
# when given: docs/figures/case2-{short,long}-measured.{csv,svg}.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
pnet="${1:-$root/build}/bin/pnet"
out="$root/docs/figures"
nets="$root/cortex/nets/analysis"
mkdir -p "$out"
command -v gnuplot >/dev/null || { echo "gspn-figures: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }

# csv FILE TIMES MEASURE NETS... [--set ...]: one "t,value" CSV from pnet's JSON.
csv() {
  local file="$1" times="$2" measure="$3"; shift 3
  "$pnet" solve "$@" --transient "$times" --measure "$measure" --json --quiet |
    python3 -c 'import json,sys
d=json.load(sys.stdin); k=[n for n in d["transient"][0] if n!="t"][0]
print("t,"+k)
for r in d["transient"]: print("%g,%.12g" % (r["t"], r[k]))' > "$file"
}

case1=("$nets"/case1/*.pnml)
intercept=(--set InterceptBall:s7.rate=0.75 --set InterceptBall:s8.rate=0.75 --set InterceptBall:s9.rate=0.75)
dribble=(--set HasBall:T1.rate=0.2)
for span in long short; do
  times=$([ "$span" = long ] && echo 0:5:300 || echo 0:0.5:30)
  csv "$out/case1-$span-base.csv" "$times" "goal=prob(BallOppGoal)" "${case1[@]}"
  csv "$out/case1-$span-intercept.csv" "$times" "goal=prob(BallOppGoal)" "${case1[@]}" "${intercept[@]}"
  csv "$out/case1-$span-dribble.csv" "$times" "goal=prob(BallOppGoal)" "${case1[@]}" "${dribble[@]}"
  paste -d, "$out/case1-$span-base.csv" <(cut -d, -f2 "$out/case1-$span-intercept.csv") \
    <(cut -d, -f2 "$out/case1-$span-dribble.csv") |
    sed '1s/.*/t,base,intercept_ball_improved,dribble2goal_improved/' > "$out/case1-$span.csv"
  rm "$out/case1-$span-"{base,intercept,dribble}.csv
  gnuplot <<GP
set terminal svg size 720,440 font "sans,12"
set output "$out/case1-$span.svg"
set datafile separator ","
set key bottom right
set grid
set xlabel "time [s]"
set ylabel "P(token in predicate.BallOppGoal)"
set title "Case 1: probability of a goal ($span time span)"
plot "$out/case1-$span.csv" using 1:2 with lines lw 2 lc rgb "blue" title "base values", \
     "" using 1:3 with lines lw 2 lc rgb "forest-green" title "InterceptBall improved 50 %", \
     "" using 1:4 with lines lw 2 lc rgb "magenta" title "Dribble2Goal improved 50 %"
GP
done

case2=("$nets"/case2/*.pnml)
csv "$out/case2-short.csv" 0:0.5:40 "got=prob(R2HasBall)" "${case2[@]}" "$nets/case2/scenarios/short_pass.pnml"
csv "$out/case2-long.csv" 0:0.5:40 "got=prob(R2HasBall)" "${case2[@]}" "$nets/case2/scenarios/long_pass.pnml"
paste -d, "$out/case2-short.csv" <(cut -d, -f2 "$out/case2-long.csv") |
  sed '1s/.*/t,short_pass,long_pass/' > "$out/case2.csv"
rm "$out/case2-short.csv" "$out/case2-long.csv"
gnuplot <<GP
set terminal svg size 720,440 font "sans,12"
set output "$out/case2.svg"
set datafile separator ","
set key top right
set grid
set xlabel "time [s]"
set ylabel "P(token in predicate.R2HasBall)"
set title "Case 2: the receiver has the ball"
plot "$out/case2.csv" using 1:2 with lines lw 2 lc rgb "blue" title "short pass", \
     "" using 1:3 with lines lw 2 lc rgb "red" title "long pass"
GP
if [ -n "${GSPN_CALIBRATION:-}" ]; then
  mapfile -t calibrated < <(python3 "$nets/case2.py" --calibrated "$GSPN_CALIBRATION")
  # "Has had the ball by t": a caught ball is not lost again (R2HasBall:T1 off), so
  # prob(R2HasBall) is the first-passage probability the measured curve estimates.
  first=(--set R2HasBall:T1.rate=0)
  cal=()
  for s in "${calibrated[@]}"; do
    case "$s" in R2HasBall:T1.*) ;; *) cal+=(--set "$s") ;; esac
  done
  measured=("${GSPN_RUNS:-$GSPN_CALIBRATION}")
  for pass in short long; do
    scenario="$nets/case2/scenarios/${pass}_pass.pnml"
    csv "$out/case2-$pass-g.csv" 0:0.5:40 "got=prob(R2HasBall)" "${case2[@]}" "$scenario" "${first[@]}"
    csv "$out/case2-$pass-c.csv" 0:0.5:40 "got=prob(R2HasBall)" "${case2[@]}" "$scenario" \
      "${first[@]}" ${cal[@]+"${cal[@]}"}
    python3 "$root/scripts/pass-curve.py" "${measured[@]}" --pass "$pass" --times 0:0.5:40 \
      > "$out/case2-$pass-m.csv" 2> "$out/case2-$pass-m.log"
    n=$(sed -n 's/.*: \([0-9]*\) committed, \([0-9]*\) caught/\2 of \1/p' "$out/case2-$pass-m.log")
    paste -d, "$out/case2-$pass-g.csv" <(cut -d, -f2 "$out/case2-$pass-c.csv") \
      <(cut -d, -f2 "$out/case2-$pass-m.csv") |
      sed '1s/.*/t,model_guessed,model_calibrated,measured/' > "$out/case2-$pass-measured.csv"
    rm "$out/case2-$pass-"{g,c,m}.csv "$out/case2-$pass-m.log"
    gnuplot <<GP
set terminal svg size 720,440 font "sans,12"
set output "$out/case2-$pass-measured.svg"
set datafile separator ","
set datafile missing "NaN"
set key bottom right
set grid
set yrange [0:1]
set xlabel "time since the REQUEST [s]"
set ylabel "P(the receiver has had the ball by t)"
set title "Case 2, $pass pass: model vs measured ($n passes caught)"
plot "$out/case2-$pass-measured.csv" using 1:2 with lines lw 2 lc rgb "blue" title "model, guessed rates", \
     "" using 1:3 with lines lw 2 lc rgb "forest-green" title "model, calibrated rates", \
     "" using 1:4 with steps lw 2 lc rgb "red" title "measured (empirical CDF)"
GP
  done
fi
echo "gspn-figures: wrote $(ls "$out" | tr '\n' ' ')"
