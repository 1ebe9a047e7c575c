#!/usr/bin/env bash
# Memory over a paper-length run: 30 simulated minutes of v2v-broadcast (100 cars), of
# aerial-base-station (25 UEs) and of aerial-sensors over LTE (12 cars, 12 UAVs), the packet logs
# off (a 30-minute packets.csv is gigabytes). The resident set size (VmRSS) of the skyroad process
# is sampled every PERIOD seconds of wall time together with the simulated time of its latest
# progress line; the table gives the anonymous part (RssAnon, the heap) at the start (10 % of the
# simulated time, after set-up), the middle (50 %) and the end, and the peak. The runs go side by
# side (RSS does not depend on the load).
#   usage: bench/soak.sh [SIM_TIME] [PERIOD]      BUILD=... picks another build folder; RUNS="..."
#   a subset of v2v-broadcast aerial-base-station aerial-sensors (all by default); WORK=DIR
#   keeps the samples (DIR/*.samples: simulated time [s], VmRSS [kB], RssAnon [kB]) to look at
#   while it runs
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$here/build}
sim=${1:-1800}
period=${2:-5}
selected=${RUNS:-v2v-broadcast aerial-base-station aerial-sensors}
if [ -n "${WORK:-}" ]; then
  work=$WORK
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

soak() {  # NAME ARGS... : prints one table row
  local name=$1
  shift
  local samples="$work/$name.samples"
  : >"$samples"
  "$build/skyroad" run "$@" --sim-time="$sim" --packet-log=false --out="$work/$name" \
    >"$work/$name.stdout" 2>"$work/$name.progress" &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    local rss t
    # VmRSS and RssAnon [kB]: the anonymous part (heap) is what grows with a leak; the file-backed
    # part (binary, libraries) shrinks when a busy machine evicts page cache.
    rss=$(awk '/^VmRSS:/ {r = $2} /^RssAnon:/ {a = $2} END {if (r) print r, a}' \
      "/proc/$pid/status" 2>/dev/null || true)
    # No progress line yet is not an error (set -e with pipefail would end the sampler).
    t=$( (grep -o 't = [0-9.]*' "$work/$name.progress" 2>/dev/null || true) | tail -1 | awk '{print $3}')
    [ -n "$rss" ] && [ -n "$t" ] && echo "$t $rss" >>"$samples"
    sleep "$period"
  done
  wait "$pid"
  /usr/bin/python3 - "$samples" "$sim" "$name" "$work/$name/run.json" <<'PY'
import json, sys
# simulated time [s], VmRSS [kB], RssAnon [kB]; the table gives RssAnon (heap)
rows = [(lambda f: (f[0], f[2]))(list(map(float, l.split()))) for l in open(sys.argv[1]) if l.strip()]
sim = float(sys.argv[2])
run = json.load(open(sys.argv[4]))
def at(fraction):  # the first sample at or after this share of the simulated time
    for t, rss in rows:
        if t >= fraction * sim:
            return t, rss
    return rows[-1]
(t0, r0), (t1, r1), (t2, r2) = at(0.1), at(0.5), rows[-1]
peak = max(r for _, r in rows)
mb = lambda kb: kb / 1024.0
print(f"| {sys.argv[3]} | {run['wall_time_s']:.0f} | {mb(r0):.1f} (t = {t0:.0f} s) | "
      f"{mb(r1):.1f} (t = {t1:.0f} s) | {mb(r2):.1f} (t = {t2:.0f} s) | {mb(peak):.1f} | "
      f"{100 * (r2 - r1) / r1:+.1f} % |")
PY
}

echo "Simulated time $sim s, RSS sampled every $period s of wall time ($(date -u +%F))."
echo
echo "| run | wall [s] | RssAnon start [MB] | middle [MB] | end [MB] | peak [MB] | end vs middle |"
echo "|---|---|---|---|---|---|---|"
declare -A runs=(
  [v2v-broadcast]="v2v-broadcast-100-cars v2v-broadcast --cars=100"
  [aerial-base-station]="aerial-base-station-25-ues aerial-base-station --ues=25"
  [aerial-sensors]="aerial-sensors-lte-24-ues aerial-sensors --tech=lte --ues=12"
)
for run in $selected; do
  soak ${runs[$run]} >"$work/row-$run" &
done
wait
for run in $selected; do cat "$work/row-$run"; done
