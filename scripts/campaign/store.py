"""The results folder of a campaign and the life of one run in it.

  OUT/runs/<id>/             a finished run (done or failed): skyroad's run.json and files,
                             stdout.log, stderr.log, campaign-run.json (command, exit status, host,
                             wall and CPU time)
  OUT/runs/.<id>.tmp-HOST-PID/  a run in progress; renamed to OUT/runs/<id>/ when its process ends

A run is done only when its run.json says "complete": true; a folder without it is a failed run,
redone by the next `campaign run` or `campaign slurm`; a run without a folder is missing."""
import json
import os
import shutil
import socket
import subprocess
import time

DONE, FAILED, MISSING = "done", "failed", "missing"


def runs_dir(out):
    return os.path.join(out, "runs")


def run_dir(out, run_id):
    return os.path.join(runs_dir(out), run_id)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def status(out, run_id):
    """(DONE | FAILED | MISSING, error text or "") of the run with that identity."""
    folder = run_dir(out, run_id)
    if not os.path.isdir(folder):
        return MISSING, ""
    record = read_json(os.path.join(folder, "run.json")) or {}
    if record.get("complete") is True:
        return DONE, ""
    error = record.get("error", "")
    if not error:
        try:
            with open(os.path.join(folder, "stderr.log")) as f:
                lines = [l.strip() for l in f if l.strip()]
            error = lines[-1] if lines else ""
        except OSError:
            pass
    if not error:
        code = (read_json(os.path.join(folder, "campaign-run.json")) or {}).get("exit_status")
        error = (f"killed by signal {-code}" if isinstance(code, int) and code < 0 else
                 f"exit status {code}")
    return FAILED, error


def in_progress(out):
    """Temporary folders of runs whose process has not ended (or was killed with its job)."""
    try:
        return [n for n in os.listdir(runs_dir(out)) if n.startswith(".") and ".tmp-" in n]
    except OSError:
        return []


def run_measured(command, stdout, stderr):
    """Runs the command to its end; (exit status as subprocess gives it, CPU seconds of the
    process: user + system, from its own resource usage, so other processes on the machine do
    not count)."""
    process = subprocess.Popen(command, stdout=stdout, stderr=stderr, stdin=subprocess.DEVNULL)
    _, wait_status, usage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(wait_status)
    return process.returncode, usage.ru_utime + usage.ru_stime


def execute(out, scenario, run_id, options, seed, binary):
    """Runs one skyroad process into a temporary folder, then renames it to OUT/runs/<id>/
    (replacing a failed attempt). Returns (done, error text)."""
    final = os.path.join(runs_dir(out), run_id)
    tag = f"{socket.gethostname()}-{os.getpid()}"
    tmp = os.path.join(runs_dir(out), f".{run_id}.tmp-{tag}")
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    command = [binary, "run", scenario] + list(options) + [f"--seed={seed}", f"--out={tmp}",
                                                           "--quiet"]
    started = time.time()
    with open(os.path.join(tmp, "stdout.log"), "w") as o, \
            open(os.path.join(tmp, "stderr.log"), "w") as e:
        code, cpu = run_measured(command, o, e)
    meta = {"id": run_id, "scenario": scenario, "seed": seed, "options": list(options),
            "command": command, "exit_status": code, "host": socket.gethostname(),
            "started": started, "wall_time_s": time.time() - started, "cpu_time_s": cpu}
    with open(os.path.join(tmp, "campaign-run.json"), "w") as f:
        json.dump(meta, f, indent=1)
    if os.path.isdir(final):
        old = os.path.join(runs_dir(out), f".{run_id}.old-{tag}")
        os.rename(final, old)
        os.rename(tmp, final)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.rename(tmp, final)
    state, error = status(out, run_id)
    return state == DONE, error
