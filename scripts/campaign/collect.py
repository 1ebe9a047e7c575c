"""`campaign collect`: runs.csv (one row per run) and summary.csv (per grid point and KPI: n, mean,
std, 95 % Student-t interval). A KPI is every numeric value of run.json's "summary" (named by its
path, e.g. summary.pdr, nested tables joined with dots), the run's wall_time_s and its split
time_split.{total,sumo,uav_layer,shadowing,network}: wall seconds per simulated second of the
run, of SUMO (sumo_wall_s), the UAV layer (summary.uav_wall_s), the obstacle shadowing
(summary.shadowing_wall_s) and the rest (the network simulation and the coupling); and
cpu_split.* with the same parts in CPU seconds per simulated second (campaign-run.json's
cpu_time_s, see cpu_split)."""
import csv
import math
import os

from campaign import store


def kpis(record, meta=None):
    """The KPIs of one run from its run.json (`record`) and its campaign-run.json (`meta`)."""
    values = {}

    def walk(prefix, node):
        for key, value in node.items():
            name = f"{prefix}.{key}"
            if isinstance(value, dict):
                walk(name, value)
            elif isinstance(value, (int, float)) and not isinstance(value, bool):
                if math.isfinite(value):
                    values[name] = value
    walk("summary", record.get("summary") or {})
    if isinstance(record.get("wall_time_s"), (int, float)):
        values["wall_time_s"] = record["wall_time_s"]
        values.update(time_split(record))
        values.update(cpu_split(record, meta or {}))
    return values


def time_split(record):
    """The time_split.* KPIs of a run.json (empty without sim-time or the SUMO timer)."""
    summary = record.get("summary") or {}
    try:
        sim_time = float((record.get("parameters") or {}).get("sim-time"))
        sumo = float(record["sumo_wall_s"])
    except (TypeError, ValueError, KeyError):
        return {}
    if not sim_time > 0:
        return {}
    wall = float(record["wall_time_s"])
    uav = float(summary.get("uav_wall_s") or 0.0)
    shadowing = float(summary.get("shadowing_wall_s") or 0.0)
    parts = {"total": wall, "sumo": sumo, "uav_layer": uav, "shadowing": shadowing,
             "network": max(wall - sumo - uav - shadowing, 0.0)}
    return {f"time_split.{k}": v / sim_time for k, v in parts.items()}


def cpu_split(record, meta):
    """The cpu_split.* KPIs: CPU seconds per simulated second of the skyroad process
    (campaign-run.json's cpu_time_s, user + system), split into the time_split parts in their
    shares of the wall time. On a shared machine the wall time counts the time the process waited
    for a core and the CPU time does not; the parts' timers are wall clocks, so the split assumes
    the process got the same share of a core throughout its run. Empty without cpu_time_s."""
    split = time_split(record)
    cpu = meta.get("cpu_time_s")
    if not split or not isinstance(cpu, (int, float)) or not split["time_split.total"] > 0:
        return {}
    share = (cpu / float(record["parameters"]["sim-time"])) / split["time_split.total"]
    return {k.replace("time_split.", "cpu_split."): v * share for k, v in split.items()}


def interval(values):
    """(n, mean, std, low, high): sample standard deviation (n - 1) and the 95 % Student-t
    interval mean -/+ t(0.975, n - 1) * std / sqrt(n); std and interval NaN for one value."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return n, mean, math.nan, math.nan, math.nan
    std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    from scipy import stats  # only here: importing scipy takes a while

    half = stats.t.ppf(0.975, n - 1) * std / math.sqrt(n)
    return n, mean, std, mean - half, mean + half


def number(x):
    return "" if isinstance(x, float) and math.isnan(x) else repr(x)


def collect(campaign, out):
    """Writes OUT/runs.csv and OUT/summary.csv; returns (runs, done) counts."""
    runs = campaign.runs()
    axes = list(campaign.grid)
    fixed = list(campaign.parameters)
    rows, names = [], set()
    for run in runs:
        state, error = store.status(out, run.id)
        values = {}
        if state == store.DONE:
            folder = store.run_dir(out, run.id)
            values = kpis(store.read_json(os.path.join(folder, "run.json")),
                          store.read_json(os.path.join(folder, "campaign-run.json")))
            names.update(values)
        rows.append((run, state, error, values))
    names = sorted(names)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["id"] + axes + ["seed", "status"] + fixed + names)
        for run, state, _, values in rows:
            w.writerow([run.id] + [v for _, v in run.point] + [run.seed, state] +
                       [campaign.parameters[p] for p in fixed] +
                       [number(values[n]) if n in values else "" for n in names])
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(axes + ["kpi", "n", "mean", "std", "ci95_low", "ci95_high"])
        for point in campaign.points():
            for name in names:
                values = [v[name] for run, state, _, v in rows
                          if run.point == point and name in v]
                if values:
                    w.writerow([v for _, v in point] + [name] +
                               [number(x) for x in interval(values)])
    return len(runs), sum(1 for r in rows if r[1] == store.DONE)
