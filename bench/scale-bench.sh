#!/usr/bin/env bash
# Campaign-scale costs, before (BASE: a skyroad binary built from an earlier commit) and after
# (BUILD), in one run: CPU time (user + sys) of whole processes, which a shared machine disturbs
# far less than wall time; each figure is the median of REPEATS runs, the variants interleaved.
#  1. idle pool nodes: v2v-broadcast, 100 cars, pool of 100 vs pool of 400;
#  2. growth: v2v-broadcast at 50/100/200/400 cars on the 6 km x 3 km grid of
#     bench/make-big-grid.sh, the same demand for both binaries (all cars on the road from t = 0),
#     marginal cost of SIM seconds (a run of SIM + 0.5 s minus one of 0.5 s), and the exponent
#     of a least-squares fit cost ~ cars^k;
#  2b. the same at constant density: maps whose area grows with the cars (about 22 per km^2);
#  2c. at constant density, this binary only: the pruned 802.11p channel against ns-3's
#     YansWifiChannel (--pruned-channel=false), and the pairs in range from run.json (evaluated,
#     above the culling threshold, received, within --max-range) with their exponents;
#  3. culling: PDR per distance bin with and without --culling on the same seeds.
# usage: BASE=build-base/keep/skyroad bench/scale-bench.sh [REPEATS] [SIM]   SECTIONS="2b 3"
#   runs a subset (default "1 2 2b 3"; 2c only when asked). PIN_CPU=1 runs every process on that
#   core (taskset): on a virtual machine whose cores differ in speed, interleaving alone is not
#   enough.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$here/build}
base=${BASE:-$here/build-base/keep/skyroad}
new=$build/skyroad
repeats=${1:-3}
sim=${2:-10}
sections=${SECTIONS:-1 2 2b 3}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
cpu() {  # BINARY ARGS... : CPU seconds of the whole process
  local bin=$1
  shift
  /usr/bin/time -f "%U %S" -o "$work/time" ${PIN_CPU:+taskset -c "$PIN_CPU"} "$bin" run \
    v2v-broadcast --quiet "$@" >/dev/null
  awk '{print $1 + $2}' "$work/time"
}

if [[ " $sections " == *" 1 "* ]]; then
echo "## 1. Idle pool nodes (v2v-broadcast, 100 cars, 20 s, staggered departures as before)"
echo
echo "| binary | pool 100 CPU [s] | pool 400 CPU [s] | ratio |"
echo "|---|---|---|---|"
for bin in base new; do
  exe=$base
  extra=()
  [ $bin = new ] && exe=$new && extra=(--car-departures=staggered)
  a=""
  b=""
  for ((r = 0; r < repeats; r++)); do
    a+="$(cpu "$exe" --cars=100 --pool-size=100 --sim-time=20 "${extra[@]}" --out="$work/p") "
    b+="$(cpu "$exe" --cars=100 --pool-size=400 --sim-time=20 "${extra[@]}" --out="$work/p") "
  done
  ma=$(echo $a | tr ' ' '\n' | median)
  mb=$(echo $b | tr ' ' '\n' | median)
  echo "| $bin | $ma | $mb | $(awk "BEGIN {printf \"%.2f\", $mb / $ma}") |"
done
echo
fi

grid=$work/grid-41x21  # 6 km x 3 km
map() {  # NX NY: the folder of a generated grid (made once)
  local g=$work/grid-$1x$2
  [ -f "$g/grid.sumocfg" ] || "$here/bench/make-big-grid.sh" "$g" "$1" "$2" >/dev/null
  echo "$g"
}
demand() {  # N GRID_DIR: a .sumocfg with N cars spread over the network at t = 0 (made once), so
  # that both binaries get one demand
  local cfg=$2/grid-$1.sumocfg
  if [ ! -f "$cfg" ]; then
    local out=$work/demand-$1-$(basename "$2")
    "$new" run v2v-broadcast --quiet --sumo-config="$2/grid.sumocfg" --cars="$1" --sim-time=0.1 \
      --packet-log=false --out="$out" >/dev/null
    sed -e "s|loops.rou.xml,cars.rou.xml|loops.rou.xml,$out/cars.rou.xml|" "$2/grid.sumocfg" >"$cfg"
  fi
  echo "$cfg"
}

exponents() {  # FILE NAME...: the least-squares k of value ~ cars^k for each column after the first
  /usr/bin/python3 - "$@" <<'PY'
import math, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1])]
def slope(col):
    xs = [math.log(r[0]) for r in rows]; ys = [math.log(max(r[col], 1e-3)) for r in rows]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print("\nGrowth exponent k (cost ~ cars^k): "
      + ", ".join(f"{n} {slope(i + 1):.2f}" for i, n in enumerate(sys.argv[2:])) + "\n")
PY
}

growth() {  # TITLE then N:GRID_DIR pairs: one table row per car count, then the fitted exponent
  echo "## $1"
  shift
  echo
  echo "| cars | map [km x km] | before CPU [s] | after CPU [s] | after, culling off [s] | before / after |"
  echo "|---|---|---|---|---|---|"
  : >"$work/growth"
  local pair n g
  for pair in "$@"; do
    n=${pair%%:*}
    g=${pair#*:}
    local cfg
    cfg=$(demand "$n" "$g")
    local size
    size=$(/usr/bin/python3 -c "import re,sys; b=re.search(r'convBoundary=\"([^\"]+)\"', open(sys.argv[1]).read()).group(1).split(','); print(f'{(float(b[2])-float(b[0]))/1000:.1f} x {(float(b[3])-float(b[1]))/1000:.2f}')" "$g/grid.net.xml")
    declare -A c=()
    for ((r = 0; r < repeats; r++)); do
      for v in before after off; do
        local exe=$new
        local extra=()
        [ $v = before ] && exe=$base
        [ $v = off ] && extra=(--culling=false)
        local long short
        long=$(cpu "$exe" --sumo-config="$cfg" --sim-time=$(awk "BEGIN {print $sim + 0.5}") "${extra[@]}" --out="$work/g")
        short=$(cpu "$exe" --sumo-config="$cfg" --sim-time=0.5 "${extra[@]}" --out="$work/g")
        c[$v]+="$(awk "BEGIN {print $long - $short}") "
      done
    done
    local before after off
    before=$(echo ${c[before]} | tr ' ' '\n' | median)
    after=$(echo ${c[after]} | tr ' ' '\n' | median)
    off=$(echo ${c[off]} | tr ' ' '\n' | median)
    unset c
    echo "$n $before $after $off" >>"$work/growth"
    echo "| $n | $size | $before | $after | $off | $(awk "BEGIN {printf \"%.2f\", $before / $after}") |"
  done
  exponents "$work/growth" before after "after with culling off"
}

if [[ " $sections " == *" 2 "* ]]; then
  map 41 21 >/dev/null
  growth "2. Growth with the cars on one map (6 km x 3 km grid, marginal CPU of $sim simulated seconds)" \
    50:"$grid" 100:"$grid" 200:"$grid" 400:"$grid"
fi

if [[ " $sections " == *" 2b "* ]]; then
  # The same density of cars (about 22 per km^2) on maps that grow with them: the receivers in
  # range of a car stay about the same, so a cost that follows the cars in range grows linearly.
  pairs=()
  for spec in 50:15:8 100:21:11 200:29:15 400:41:21; do
    IFS=: read -r n nx ny <<<"$spec"
    pairs+=("$n:$(map "$nx" "$ny")")
  done
  growth "2b. Growth with the cars at constant density (map area grows with the cars, marginal CPU of $sim simulated seconds)" \
    "${pairs[@]}"
fi

if [[ " $sections " == *" 2c "* ]]; then
  echo "## 2c. Pruned channel and pairs in range at constant density (marginal CPU of $sim simulated seconds)"
  echo
  echo "| cars | pruned channel [s] | ns-3's YansWifiChannel [s] | pruned / ns-3 | pairs evaluated | above the culling threshold | received pairs | pairs within --max-range |"
  echo "|---|---|---|---|---|---|---|---|"
  : >"$work/pairs"
  for spec in 50:15:8 100:21:11 200:29:15 400:41:21; do
    IFS=: read -r n nx ny <<<"$spec"
    cfg=$(demand "$n" "$(map "$nx" "$ny")")
    declare -A c=()
    for ((r = 0; r < repeats; r++)); do
      for v in true false; do
        long=$(cpu "$new" --sumo-config="$cfg" --sim-time=$(awk "BEGIN {print $sim + 0.5}") \
          --packet-log=false --pruned-channel=$v --out="$work/c-$v")
        short=$(cpu "$new" --sumo-config="$cfg" --sim-time=0.5 --packet-log=false \
          --pruned-channel=$v --out="$work/s")
        c[$v]+="$(awk "BEGIN {print $long - $short}") "
      done
    done
    pruned=$(echo ${c[true]} | tr ' ' '\n' | median)
    plain=$(echo ${c[false]} | tr ' ' '\n' | median)
    unset c
    pairs=$(/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['summary']; print(s['links_evaluated'], s['links_evaluated'] - s['links_culled'], s['received_pairs'], s['receiver_pairs_within_range'])" "$work/c-true/run.json")
    echo "$n $pruned $plain $pairs" >>"$work/pairs"
    read -r ev above got near <<<"$pairs"
    echo "| $n | $pruned | $plain | $(awk "BEGIN {printf \"%.2f\", $pruned / $plain}") | $ev | $above | $got | $near |"
  done
  exponents "$work/pairs" "pruned channel" "ns-3's channel" "pairs evaluated" \
    "above the culling threshold" "received pairs" "pairs within --max-range"
fi

[[ " $sections " == *" 3 "* ]] || exit 0
echo "## 3. Culling leaves the PDR by distance unchanged (200 cars, 20 s, big grid, seeds 1-2)"
echo
map 41 21 >/dev/null
cull_config=$(demand 200 "$grid")
for seed in 1 2; do
  for v in on off; do
    "$new" run v2v-broadcast --quiet --sumo-config="$cull_config" --sim-time=20 \
      --packet-log=false --seed=$seed --culling=$([ $v = on ] && echo true || echo false) \
      --out="$work/cull-$v-$seed" >/dev/null
  done
done
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
inside = total = 0
for seed in (1, 2):
    on = list(csv.DictReader(open(f"{work}/cull-on-{seed}/pdr.csv")))
    off = list(csv.DictReader(open(f"{work}/cull-off-{seed}/pdr.csv")))
    s = json.load(open(f"{work}/cull-on-{seed}/run.json"))["summary"]
    print(f"seed {seed}: links evaluated {s['links_evaluated']}, culled {s['links_culled']} "
          f"({100 * s['links_culled'] / max(s['links_evaluated'], 1):.1f} %)")
    for a, b in zip(on, off):
        if int(b["pairs"]) == 0:
            continue
        total += 1
        ok = float(b["pdr_ci95_low"]) <= float(a["pdr"]) <= float(b["pdr_ci95_high"])
        inside += ok
        if not ok:
            print(f"  bin {a['bin_start_m']}-{a['bin_end_m']} m: culled {a['pdr']} outside "
                  f"[{b['pdr_ci95_low']}, {b['pdr_ci95_high']}] of the unculled run")
print(f"\n{inside} of {total} bins: the culled run's PDR lies within the unculled run's 95 % "
      "Wilson interval")
PY
