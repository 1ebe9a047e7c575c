"""Mutation fuzzer of the campaign files (scripts/campaign/spec.py: the TOML loader and the grid
expansion), deterministic from its seed.

Every input must either load and expand into a valid list of runs, or raise CampaignError with a
one-line message naming the file; anything else (a traceback, a message of several lines, an
expansion that breaks its own invariants) is a finding. The input of a finding is written to the
findings folder (turn it into a test in tests/campaign/test_grid.py, then fix).

  python3 tests/fuzz/campaign_fuzz.py [--seconds=S] [--runs=N] [--seed=K] [--findings=DIR]
                                      [CORPUS_DIR...]

The seed inputs: the corpus folders (default tests/fuzz/corpus/campaign/) and campaigns/*.toml.
Stops at the first finding (exit 1) or when S seconds or N inputs are done (exit 0).
"""
import argparse
import glob
import os
import random
import signal
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

from campaign import spec  # noqa: E402
from campaign.errors import CampaignError  # noqa: E402

# Values and fragments a hostile or careless campaign file might hold.
TOKENS = [
    "0", "-1", "1", "2147483647", "2147483648", "9223372036854775807", "99999999999999999999",
    "1e308", "inf", "-inf", "nan", "0.5", "-0.0", "true", "false", '""', '"x"', "'a\\nb'",
    '"""\nmulti\nline"""', "[]", "[1, 2]", '["a", "a"]', "[1, 1.0]", "[[1], [2]]", "{}",
    "{a = 1}", "1979-05-27T07:32:00Z", "07:32:00", "[1, [2, [3]]]", '"seed"', '"out"', '"quiet"',
    '"summary.pdr"', '["summary.pdr", "summary.rss"]', "0x10", "1_000", "+5", "[true, 1]",
]
KEYS = ["scenario", "seeds", "out", "description", "parameters", "grid", "plot", "x", "y",
        "series", "name", "xlabel", "ylabels", "seed", "quiet", "cars", "sim-time", "a.b",
        '"quoted key"', "[grid]", "[parameters]", "[plot]", "[[grid]]", "[grid.sub]"]


def mutate(rng, text, pool):
    """One to four random edits of `text` (bytes-level and TOML-aware)."""
    data = bytearray(text)
    for _ in range(rng.randint(1, 4)):
        choice = rng.randrange(9)
        pos = rng.randint(0, len(data))
        if choice == 0 and data:  # flip a byte
            i = rng.randrange(len(data))
            data[i] = rng.randrange(256)
        elif choice == 1 and data:  # delete a span
            end = min(len(data), pos + rng.randint(1, 16))
            del data[pos:end]
        elif choice == 2:  # insert a token
            data[pos:pos] = rng.choice(TOKENS).encode()
        elif choice == 3:  # insert a key assignment or a table header on its own line
            key = rng.choice(KEYS)
            line = key if key.startswith("[") else f"{key} = {rng.choice(TOKENS)}"
            data[pos:pos] = f"\n{line}\n".encode()
        elif choice == 4:  # replace the value after some '='
            eqs = [i for i, c in enumerate(data) if c == ord("=")]
            if eqs:
                i = rng.choice(eqs) + 1
                end = data.find(b"\n", i)
                end = len(data) if end < 0 else end
                data[i:end] = b" " + rng.choice(TOKENS).encode()
        elif choice == 5 and data:  # duplicate a line
            lines = bytes(data).split(b"\n")
            k = rng.randrange(len(lines))
            lines.insert(rng.randrange(len(lines) + 1), lines[k])
            data = bytearray(b"\n".join(lines))
        elif choice == 6:  # splice with another input
            other = rng.choice(pool)
            cut = rng.randint(0, len(other))
            data = data[:pos] + bytearray(other[cut:cut + rng.randint(1, 200)])
        elif choice == 7:  # deep nesting
            depth = rng.choice([10, 100, 1000, 5000])
            data[pos:pos] = (b"[" * depth + b"]" * depth) if rng.random() < 0.5 else (
                b"{a=" * depth + b"1" + b"}" * depth)
        else:  # a random run of bytes
            data[pos:pos] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
    return bytes(data[:8192])


class Hang(Exception):
    """An input took longer than the per-input limit."""


def on_alarm(signum, frame):
    raise Hang("the input took more than the per-input time limit")


def check(path):
    """Raises AssertionError (or anything else) for a finding; returns the outcome text."""
    try:
        campaign = spec.load(path)
    except CampaignError as e:
        message = str(e)
        assert message.startswith(path + ": "), f"the error does not name the file: {message!r}"
        assert "\n" not in message, f"the error is not one line: {message!r}"
        return "error"
    runs = campaign.runs()
    expected = len(campaign.seeds)
    for values in campaign.grid.values():
        expected *= len(values)
    assert len(runs) == expected, f"{len(runs)} runs, expected {expected}"
    assert len({r.id for r in runs}) == len(runs), "two runs share an id"
    for r in runs:
        assert isinstance(r.seed, int) and 1 <= r.seed <= spec.MAX_SEED, r.seed
        for option in r.options:
            assert option.startswith("--") and "=" in option, option
        r.label()
    return "runs"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=60.0)
    p.add_argument("--runs", type=int, default=0, help="stop after N inputs (0: no limit)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--timeout", type=int, default=10, help="seconds per input before a hang")
    p.add_argument("--findings", default=os.path.join(ROOT, "build-fuzz", "findings", "campaign"))
    p.add_argument("corpus", nargs="*")
    args = p.parse_args()
    sys.setrecursionlimit(1000)  # Python's default, whatever the environment says

    files = []
    for d in args.corpus or [os.path.join(HERE, "corpus", "campaign")]:
        files += sorted(glob.glob(os.path.join(d, "*")))
    files += sorted(glob.glob(os.path.join(ROOT, "campaigns", "*.toml")))
    pool = [open(f, "rb").read() for f in files]
    if not pool:
        sys.exit("campaign fuzz: no seed inputs")

    signal.signal(signal.SIGALRM, on_alarm)
    rng = random.Random(args.seed)
    start = time.monotonic()
    counts = {"error": 0, "runs": 0}
    with tempfile.TemporaryDirectory(prefix="skyroad-campaign-fuzz-") as tmp:
        path = os.path.join(tmp, "campaign.toml")
        n = 0
        # The seed inputs themselves first, then mutants.
        while True:
            if args.runs and n >= args.runs:
                break
            if time.monotonic() - start >= args.seconds:
                break
            data = pool[n] if n < len(pool) else mutate(rng, rng.choice(pool), pool)
            with open(path, "wb") as f:
                f.write(data)
            try:
                signal.alarm(args.timeout)
                try:
                    counts[check(path)] += 1
                finally:
                    signal.alarm(0)
            except BaseException as e:  # noqa: B902 - a finding, whatever it is
                if isinstance(e, KeyboardInterrupt):
                    raise
                os.makedirs(args.findings, exist_ok=True)
                out = os.path.join(args.findings, f"crash-{args.seed}-{n}.toml")
                with open(out, "wb") as f:
                    f.write(data)
                traceback.print_exc()
                print(f"campaign fuzz: finding after {n} inputs, input in {out}", file=sys.stderr)
                sys.exit(1)
            n += 1
    print(f"campaign fuzz: {n} inputs in {time.monotonic() - start:.0f} s "
          f"({counts['runs']} expanded, {counts['error']} rejected), no findings")


if __name__ == "__main__":
    main()
