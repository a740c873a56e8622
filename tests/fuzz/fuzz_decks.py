#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Deck fuzzer: mutations of the example decks, each checked with `shatter check` and, for some
that pass, run for a few steps with `shatter run --end-time`. Every case must end within its time
bound with exit code 0 or 2 (3, an unstable run, for `run`), print an error for exit 2, and print
only Shatter's own messages: no library text (yaml-cpp, HDF5, std::), no `terminate called`, no
sanitizer report, no line of input echoed at length.

    tests/fuzz/fuzz_decks.py build/shatter .                  # short mode: 300 cases (ctest)
    tests/fuzz/fuzz_decks.py build/shatter . --cases 10000 --seed 0 --save fuzz-failures

The mutations are structure-aware where it helps: they work on the deck's lines, keys, flow
lists and quantities (a number and its unit), and draw values from edge cases (0, -1, 1e308,
1e-308, subnormals, nan, inf, huge integers, empty and huge strings, lists for scalars and maps
for lists, deep nesting, swapped units). Python 3 only, no other packages. A case is reproduced
by its seed: --seed S --cases 1 --first N runs case N of seed S alone.
"""

import argparse
import concurrent.futures
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

NUMBERS = ["0", "-0", "-1", "1", "2", "1e308", "-1e308", "1.8e308", "1e-308", "-1e-308",
           "1e-320", "5e-324", "nan", ".nan", "NaN", "inf", "-inf", ".inf", "-.inf", "1e30",
           "1e-30", "1e15", "1e-15", "2147483647", "2147483648", "-2147483649",
           "9223372036854775807", "9223372036854775808", "1e400", "0x10", "1_000", "1e", "--1",
           "+5", "0.0000001", "123456789012345678901234567890"]
UNITS = ["mm", "m", "um", "km", "us", "ns", "ms", "s", "m/s", "km/s", "mm/us", "Pa", "kPa", "MPa",
         "GPa", "kg", "g", "tonne", "kg/m^3", "g/cm^3", "tonne/mm^3", "J", "J/kg", "J/m^2", "K",
         "1/s", "m^2", "m^-3", "N", "W", "furlong", "mm^1000", "m/s/s/s/s", "kg*m", "(m)",
         "GPa^0.5", "%", "deg", ""]
VALUES = ["[]", "{}", "[1, 2, 3]", "[[1, 2], [3, 4]]", "{a: 1}", "{type: linear}", "~", "null",
          "''", '""', "true", "false", "yes", "-", "|", ">", "? x", "&anchor 1", "*anchor",
          "!!binary aGVsbG8=", "!!str 1", "!custom x", "1 kg", "1 mm", "1 us", "12 parsecs",
          "[1 mm, 2 kg]", "{min: [0], max: [1]}", "x: y", "\"\\u0000\"", "é", "\t1",
          "1 mm 2 mm", "(((1))) mm", "1 mm)", "((1 mm", "1e308 mm", "1e-308 mm", "nan mm",
          "inf GPa", "0 mm", "-1 mm", "sph", "fdem", "cubic-spline", "none", "linear",
          "westerly-granite", "no-such-preset", "../../etc/passwd", "/dev/zero", "."]
KEYS = ["problem", "dimension", "end_time", "bodies", "material", "resolution", "box", "min",
        "max", "sphere", "center", "radius", "inner_radius", "cylinder", "velocity", "solver",
        "bonded", "boundaries", "type", "plane", "gauges", "between", "at", "body", "output",
        "every", "fields", "checkpoint", "every_steps", "every_minutes", "sph", "kernel",
        "h_factor", "alpha", "beta", "cfl", "sort_every", "density", "elastic", "eos",
        "strength", "failure", "preset", "analysis", "spall", "detonation", "point", "time",
        "internal_energy", "mesh", "fdem", "xx", "Bodies", "end-time", "<<"]
GARBAGE = ["\t", ":", ": ", "- ", "#", '"', "'", "{", "}", "[", "]", ",", "&", "*", "!", "%",
           "@", "`", "|", ">", "?", "\\", "\u00e9", "\ufeff", "\r", "\x00", "\x7f", "\u2028"]

NUMBER_RE = re.compile(r"(?<![\w.])[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(?![\w.])")
UNIT_RE = re.compile(r"(?<=\d )(" + "|".join(re.escape(u) for u in sorted(UNITS, key=len,
                                                                         reverse=True) if u)
                     + r")(?![\w^/])")
KEY_LINE_RE = re.compile(r"^(\s*(?:- )?)([\w-]+)(:\s*)(.*?)(\s*#.*)?$")
FLOW_KEY_RE = re.compile(r"([{,]\s*)([\w-]+)(:\s*)")
FLOW_LIST_RE = re.compile(r"\[[^\[\]\n]*\]")

FOREIGN = re.compile(r"yaml-cpp|YAML::|terminate called|std::|what\(\)|bad conversion|"
                     r"operator\[\]|invalid node|bad_alloc|basic_string|vector::|_M_|stoi|stod|"
                     r"HDF5-DIAG|Assertion|AddressSanitizer|LeakSanitizer|runtime error:|"
                     r"Segmentation|core dumped|Aborted|libc\+\+|\bCLI::|Eigen", re.IGNORECASE)
LONG_LINE = 1000  # characters: a message longer than this echoes its input whole


def huge_string(rng):
    return rng.choice(["x" * 4096, "a" * 100000, "é" * 3000, "%s" * 500, "../" * 200])


def deep_nesting(rng):
    n = rng.choice([50, 500, 5000, 50000])
    kind = rng.randrange(3)
    if kind == 0:
        return "[" * n + "1" + "]" * n
    if kind == 1:
        return "{a: " * n + "1" + "}" * n
    return "(" * n + "1 mm" + ")" * n


def mutate_number(text, rng):
    spans = list(NUMBER_RE.finditer(text))
    if not spans:
        return text
    m = rng.choice(spans)
    if rng.random() < 0.3:  # a realistic number off by orders of magnitude
        try:
            value = float(m.group(0)) * 10.0 ** rng.randint(-40, 40)
            new = repr(value)
        except (ValueError, OverflowError):
            new = rng.choice(NUMBERS)
    else:
        new = rng.choice(NUMBERS)
    return text[:m.start()] + new + text[m.end():]


def mutate_unit(text, rng):
    spans = list(UNIT_RE.finditer(text))
    if not spans:
        return text
    m = rng.choice(spans)
    return text[:m.start()] + rng.choice(UNITS) + text[m.end():]


def key_lines(lines):
    return [i for i, line in enumerate(lines) if KEY_LINE_RE.match(line)]


def mutate_value(lines, rng):
    """A block key's value or a flow key's value replaced by an edge case of another kind."""
    choices = key_lines(lines)
    if not choices:
        return lines
    i = rng.choice(choices)
    m = KEY_LINE_RE.match(lines[i])
    roll = rng.random()
    new = (huge_string(rng) if roll < 0.08 else deep_nesting(rng) if roll < 0.16 else
           rng.choice(NUMBERS) if roll < 0.3 else rng.choice(VALUES))
    if m.group(4) and m.group(4)[0] in "{[" and rng.random() < 0.5:
        # inside a flow map: replace one of its values
        flows = list(FLOW_KEY_RE.finditer(lines[i]))
        if flows:
            f = rng.choice(flows)
            rest = lines[i][f.end():]
            stop = re.search(r"[,}\]]", rest)
            end = f.end() + (stop.start() if stop else len(rest))
            if rest.startswith(("[", "{")):
                match = FLOW_LIST_RE.match(rest) or re.match(r"\{[^{}\n]*\}", rest)
                end = f.end() + (match.end() if match else 0)
            lines[i] = lines[i][:f.end()] + new + lines[i][end:]
            return lines
    lines[i] = m.group(1) + m.group(2) + m.group(3) + new
    return lines


def delete_line(lines, rng):
    if len(lines) > 1:
        del lines[rng.randrange(len(lines))]
    return lines


def duplicate_line(lines, rng):
    choices = key_lines(lines) or list(range(len(lines)))
    i = rng.choice(choices)
    lines.insert(i + rng.choice([0, 1]), lines[i])
    return lines


def rename_key(lines, rng):
    choices = key_lines(lines)
    if not choices:
        return lines
    i = rng.choice(choices)
    if rng.random() < 0.5:
        flows = list(FLOW_KEY_RE.finditer(lines[i]))
        if flows:
            f = rng.choice(flows)
            lines[i] = lines[i][:f.start(2)] + rng.choice(KEYS) + lines[i][f.end(2):]
            return lines
    m = KEY_LINE_RE.match(lines[i])
    lines[i] = lines[i][:m.start(2)] + rng.choice(KEYS) + lines[i][m.end(2):]
    return lines


def reshape(lines, rng):
    """A list for a scalar, a scalar for a list, a map for either."""
    i = rng.randrange(len(lines))
    line = lines[i]
    lists = list(FLOW_LIST_RE.finditer(line))
    if lists and rng.random() < 0.6:
        m = rng.choice(lists)
        inner = m.group(0)[1:-1].split(",")
        new = rng.choice([inner[0].strip() or "1", "{x: " + m.group(0) + "}", "[" + m.group(0) + "]",
                          "[]", m.group(0)[:-1] + ", " + m.group(0)[1:]])
        lines[i] = line[:m.start()] + new + line[m.end():]
        return lines
    m = KEY_LINE_RE.match(line)
    if m and m.group(4):
        lines[i] = m.group(1) + m.group(2) + m.group(3) + rng.choice(
            ["[" + m.group(4) + "]", "{value: " + m.group(4) + "}", "[" + m.group(4) + ", 1]"])
    return lines


def indent(lines, rng):
    i = rng.randrange(len(lines))
    if rng.random() < 0.5:
        lines[i] = " " * rng.choice([1, 2, 4, 8]) + lines[i]
    else:
        lines[i] = lines[i].lstrip()
    return lines


def swap_lines(lines, rng):
    if len(lines) > 1:
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    return lines


def garbage(text, rng):
    at = rng.randrange(len(text) + 1)
    return text[:at] + "".join(rng.choice(GARBAGE) for _ in range(rng.randint(1, 4))) + text[at:]


def truncate(text, rng):
    return text[:rng.randrange(len(text) + 1)]


def crossover(lines, rng, decks):
    other = rng.choice(decks)[1].splitlines()
    if not other:
        return lines
    start = rng.randrange(len(other))
    piece = other[start:start + rng.randint(1, 6)]
    at = rng.randrange(len(lines) + 1)
    return lines[:at] + piece + lines[at:]


LINE_MUTATIONS = [mutate_value, delete_line, duplicate_line, rename_key, reshape, indent,
                  swap_lines]
TEXT_MUTATIONS = [mutate_number, mutate_number, mutate_unit, garbage, truncate]


def mutate(text, rng, decks):
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
        roll = rng.random()
        if roll < 0.55:
            lines = text.splitlines()
            if not lines:
                continue
            lines = rng.choice(LINE_MUTATIONS)(lines, rng)
            text = "\n".join(lines) + "\n"
        elif roll < 0.6:
            text = "\n".join(crossover(text.splitlines(), rng, decks)) + "\n"
        else:
            mutation = rng.choice(TEXT_MUTATIONS)
            if mutation is truncate and rng.random() < 0.7:
                continue  # keep truncations rare: most cut decks fail the same way
            text = mutation(text, rng)
    return text


def limit_resources():
    # 4 GiB of address space: a deck that asks for more fails (as it must, with a message)
    # instead of swapping the machine; no core files.
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def execute(args, cwd, timeout):
    env = dict(os.environ, OMP_NUM_THREADS="1", ASAN_OPTIONS="detect_leaks=0")
    start = time.monotonic()
    try:
        p = subprocess.run(args, cwd=cwd, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                           timeout=timeout, preexec_fn=limit_resources)
        output = (p.stdout + p.stderr).decode("utf-8", "replace")
        return p.returncode, output, time.monotonic() - start
    except subprocess.TimeoutExpired as e:
        output = ((e.stdout or b"") + (e.stderr or b"")).decode("utf-8", "replace")
        return None, output, time.monotonic() - start


def judge(code, output, allowed):
    """The failure class of one command's outcome, or None."""
    if code is None:
        return "hang"
    if code < 0 or code >= 128:
        return "crash"
    if code not in allowed:
        return f"exit-{code}"
    if FOREIGN.search(output):
        return "foreign-message"
    if code != 0 and "error" not in output.lower():
        return "no-message"
    if any(len(line) > LONG_LINE for line in output.splitlines()):
        return "long-message"
    return None


POINTS_RE = re.compile(r"(\d+) (particles|elements)")


def run_case(index, seed, shatter, decks, work, opts):
    rng = random.Random(f"{seed}:{index}")
    name, text = rng.choice(decks)
    deck_text = mutate(text, rng, decks)
    folder = os.path.join(work, f"case-{index}")
    os.makedirs(folder)
    deck = os.path.join(folder, "deck.yaml")
    with open(deck, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(deck_text)
    results = []
    code, output, seconds = execute([shatter, "check", deck], folder, opts.check_timeout)
    results.append(("check", code, output, seconds, judge(code, output, (0, 2))))
    estimate = POINTS_RE.findall(output) if code == 0 else []
    count = sum(int(n) for n, _ in estimate) if estimate else None
    small = count <= opts.run_max_particles if count is not None else opts.run_unestimated
    if code == 0 and small and rng.random() < opts.run_fraction:
        end = rng.choice(["1 ns", "10 ns", "0.1 us", "1e-12 s"])
        args = [shatter, "run", deck, "--out", os.path.join(folder, "run"), "--no-plots",
                "--threads", "1", "--end-time", end]
        code, output, seconds = execute(args, folder, opts.run_timeout)
        results.append(("run", code, output, seconds, judge(code, output, (0, 2, 3))))
    failed = [r for r in results if r[4]]
    if failed and opts.save:
        target = os.path.join(opts.save, f"seed{seed}-case{index}-{failed[0][4]}")
        shutil.rmtree(target, ignore_errors=True)
        os.makedirs(target)
        shutil.copy(deck, target)
        with open(os.path.join(target, "output.txt"), "w") as f:
            for kind, code, output, seconds, verdict in results:
                f.write(f"== {kind}: exit {code}, {seconds:.2f} s, {verdict or 'ok'} "
                        f"(from {name})\n{output[:20000]}\n")
    shutil.rmtree(folder, ignore_errors=True)
    return index, name, results


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("shatter")
    ap.add_argument("root", help="the source tree (its examples/ are the seeds)")
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--first", type=int, default=0, help="index of the first case")
    ap.add_argument("--seed", default="11")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--check-timeout", type=float, default=20.0, help="s per `check`")
    ap.add_argument("--run-timeout", type=float, default=60.0, help="s per `run`")
    ap.add_argument("--run-fraction", type=float, default=0.3,
                    help="share of the decks that pass `check` that are also run")
    ap.add_argument("--run-max-particles", type=int, default=20000,
                    help="decks `check` estimates above this are not run")
    ap.add_argument("--run-unestimated", action="store_true",
                    help="also run decks whose `check` prints no estimate (an older shatter)")
    ap.add_argument("--save", help="folder for the decks and outputs of failed cases")
    opts = ap.parse_args()
    shatter = os.path.abspath(opts.shatter)
    if opts.save:
        opts.save = os.path.abspath(opts.save)

    examples = os.path.join(opts.root, "examples")
    decks = []
    for f in sorted(os.listdir(examples)):
        if f.endswith(".yaml"):
            with open(os.path.join(examples, f), encoding="utf-8") as d:
                decks.append((f, d.read()))
    if not decks:
        sys.exit(f"no decks in {examples}")

    work = tempfile.mkdtemp(prefix="shatter-fuzz-")
    # A deck's own materials/ folder is searched for presets: the examples' folder has none, and
    # neither has the work folder, so every case sees only the installed presets.
    start = time.monotonic()
    counts, failures, commands, slowest = {}, [], {"check": 0, "run": 0}, (0.0, "")
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=opts.jobs) as pool:
            jobs = [pool.submit(run_case, opts.first + k, opts.seed, shatter, decks, work, opts)
                    for k in range(opts.cases)]
            for job in concurrent.futures.as_completed(jobs):
                index, name, results = job.result()
                for kind, code, output, seconds, verdict in results:
                    commands[kind] += 1
                    outcome = verdict or f"exit {code}"
                    counts[(kind, outcome)] = counts.get((kind, outcome), 0) + 1
                    if seconds > slowest[0]:
                        slowest = (seconds, f"case {index} {kind}")
                    if verdict:
                        last = output.strip().splitlines()[-1:] or [""]
                        failures.append((index, name, kind, verdict, code, last[0][:300]))
    finally:
        shutil.rmtree(work, ignore_errors=True)

    elapsed = time.monotonic() - start
    print(f"fuzz_decks: seed {opts.seed}, cases {opts.first}..{opts.first + opts.cases - 1}, "
          f"{commands['check']} checks, {commands['run']} runs, {elapsed:.0f} s "
          f"(slowest: {slowest[1]}, {slowest[0]:.1f} s)")
    for (kind, outcome), n in sorted(counts.items()):
        print(f"  {kind:5s} {outcome:16s} {n}")
    for index, name, kind, verdict, code, last in sorted(failures)[:50]:
        print(f"FAIL case {index} ({name}, {kind}): {verdict}, exit {code}: {last}")
    if failures:
        print(f"{len(failures)} failures; reproduce one with --seed {opts.seed} --first N "
              f"--cases 1 --save DIR")
        sys.exit(1)
    print("ok: every case ended in time with exit 0 or 2 (3: unstable runs) and Shatter's own "
          "messages")


if __name__ == "__main__":
    main()
