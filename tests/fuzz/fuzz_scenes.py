#!/usr/bin/python3
"""Scene fuzzer (ctest label `fuzz`, docs/robustness.md): mutates the shipped scenes and the
--set overrides of the shipped sweeps, runs `keel check` on each mutant (keel_check_each, a fork
per mutant) and fails if one ends other than with exit 0 or 2 (a signal, another status, a hang
past the timeout) or writes a file.

Usage: fuzz_scenes.py KEEL_CHECK_EACH SOURCE_DIR [--mutants N] [--seed S] [--jobs J] [--timeout S]
Failing mutants are kept in the scratch folder it prints; `keel check` with the printed
arguments reproduces each. Run with OMP_NUM_THREADS=1 (ctest sets it): a check steps nothing,
and idle OpenMP threads on loaded cores cost it several times its work."""
import argparse
import collections
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HOSTILE_NUMBERS = ["0", "-1", "1e300", "-1e300", "1e-300", "nan", "inf", "-inf", "9223372036854775807",
                   "-9223372036854775808", "1e30", "0.5", "3"]
HOSTILE_STRINGS = ['"../x"', '"../../x"', '"a/b"', '"/tmp/x"', '"t"', '","', '""', '"contacts"', '"a\\nb"',
                   '"' + "n" * 5000 + '"', '"dt"', '"x.csv"', '"\\u0000"']
OTHER_TYPES = ['"1"', "true", "[1, 2]", "[]", "{}", "1979-05-27", "[[1, 2], [3]]", "{ a = 1 }"]
KEY_LINE = re.compile(r"^(\s*)([A-Za-z0-9_.\"-]+)(\s*=\s*)(.*)$")
NUMBER = re.compile(r"(?<![\w.])[-+]?(\d+\.?\d*([eE][-+]?\d+)?|\.\d+)(?![\w.])")
STRING = re.compile(r'"[^"\\]*"')
HEADER = re.compile(r"^\s*\[\[?[^\]]+\]\]?\s*$")


def key_lines(lines):
    return [k for k, line in enumerate(lines) if KEY_LINE.match(line)]


def value_of(line):
    return KEY_LINE.match(line).group(4)


def with_value(lines, k, value):
    m = KEY_LINE.match(lines[k])
    lines[k] = m.group(1) + m.group(2) + m.group(3) + value
    return lines


# ---- the mutation operators: each takes the scene's lines and a random source, returns lines ----

def delete_key(lines, rng):
    keys = key_lines(lines)
    del lines[rng.choice(keys)]
    return lines


def duplicate_table(lines, rng):
    headers = [k for k, line in enumerate(lines) if HEADER.match(line)]
    start = rng.choice(headers)
    end = next((k for k in range(start + 1, len(lines)) if HEADER.match(lines[k])), len(lines))
    return lines + lines[start:end]


def replace_number(lines, rng):
    keys = [k for k in key_lines(lines) if NUMBER.search(value_of(lines[k]))]
    k = rng.choice(keys)
    spans = list(NUMBER.finditer(lines[k]))
    span = rng.choice(spans)
    lines[k] = lines[k][:span.start()] + rng.choice(HOSTILE_NUMBERS) + lines[k][span.end():]
    return lines


def replace_string(lines, rng):
    keys = [k for k in key_lines(lines) if STRING.search(value_of(lines[k]))]
    if not keys:
        return replace_number(lines, rng)
    k = rng.choice(keys)
    span = rng.choice(list(STRING.finditer(lines[k])))
    lines[k] = lines[k][:span.start()] + rng.choice(HOSTILE_STRINGS) + lines[k][span.end():]
    return lines


def change_type(lines, rng):
    return with_value(lines, rng.choice(key_lines(lines)), rng.choice(OTHER_TYPES))


def truncate(lines, rng):
    text = "\n".join(lines)
    return text[:rng.randrange(len(text))].split("\n")


def deep_header(lines, rng):
    depth = rng.choice([100, 5000, 50000])
    if rng.random() < 0.5:
        return lines + ["[" + ".".join(["a"] * depth) + "]"]
    return lines + ["deep = " + "[" * depth + "]" * depth]


def duplicate_line(lines, rng):
    k = rng.randrange(len(lines))
    return lines[:k] + [lines[k]] + lines[k:]


def garbage_line(lines, rng):
    junk = "".join(rng.choice("[]{}=\"'.,#\\ az09\t") for _ in range(rng.randrange(1, 40)))
    k = rng.randrange(len(lines) + 1)
    return lines[:k] + [junk] + lines[k:]


def mutate(lines, operator, rng):
    """The lines after `operator`, or as they are when it finds nothing to act on (no key left)."""
    try:
        return operator(list(lines), rng)
    except (IndexError, ValueError):
        return lines


OPERATORS = [delete_key, duplicate_table, replace_number, replace_number, replace_string, change_type,
             truncate, deep_header, duplicate_line, garbage_line]


def sweep_overrides(path):
    """The scene a sweep names and its grid's KEY=VALUE overrides (a seed for --set mutants)."""
    scene, sets, in_grid = None, [], False
    for line in open(path):
        if line.startswith("scene"):
            scene = os.path.normpath(os.path.join(os.path.dirname(path), line.split("=", 1)[1].strip().strip('"')))
        in_grid = line.strip() == "[grid]" or (in_grid and not line.startswith("["))
        m = KEY_LINE.match(line)
        if in_grid and m:
            for value in re.findall(r'"[^"]*"|[^,\[\]\s]+', m.group(4)):
                sets.append((m.group(2), value))
    return scene, sets


def override_mutant(scene, sets, rng):
    """`keel check` arguments: the sweep's scene with one of its overrides given a hostile value."""
    key, value = rng.choice(sets)
    pool = HOSTILE_NUMBERS + HOSTILE_STRINGS + OTHER_TYPES + [value]
    if rng.random() < 0.2:
        key = rng.choice([key + ".x", "nonexistent.key", "walls.99.radius", "." * 60, ".".join(["a"] * 5000)])
    return [scene, "--set", key + "=" + rng.choice(pool)]


def make_mutants(source, count, rng, folder):
    """(arguments, description) pairs: `count` mutants, scene files written into `folder`."""
    cases = sorted(os.path.join(source, "cases", f) for f in os.listdir(os.path.join(source, "cases")) if f.endswith(".toml"))
    sweeps_dir = os.path.join(source, "cases", "sweeps")
    sweeps = [sweep_overrides(os.path.join(sweeps_dir, f)) for f in sorted(os.listdir(sweeps_dir)) if f.endswith(".toml")]
    texts = {c: open(c).read().split("\n") for c in cases}
    mutants = []
    for n in range(count):
        if n % 10 == 9:
            scene, sets = rng.choice(sweeps)
            mutants.append((override_mutant(scene, sets, rng), "sweep override of " + os.path.basename(scene)))
            continue
        case = rng.choice(cases)
        operator = rng.choice(OPERATORS)
        lines = mutate(list(texts[case]), operator, rng)
        if rng.random() < 0.3:  # a second mutation on top of the first
            second = rng.choice(OPERATORS)
            lines, operator_name = mutate(lines, second, rng), operator.__name__ + "+" + second.__name__
        else:
            operator_name = operator.__name__
        path = os.path.join(folder, "m%05d_%s" % (n, os.path.basename(case)))
        with open(path, "w") as out:
            out.write("\n".join(lines))
        mutants.append(([path], operator_name + " of " + os.path.basename(case)))
    return mutants


def files_under(folder):
    return {os.path.join(d, f) for d, _, files in os.walk(folder) for f in files}


def check_all(driver, mutants, jobs, timeout, cwd, scratch):
    """The outcome of each mutant ("0", "2", "signal 6", "timeout"), `jobs` drivers side by side."""
    chunks = [mutants[k::jobs] for k in range(jobs)]
    drivers = []
    for k, chunk in enumerate(chunks):
        listing = os.path.join(scratch, "mutants_%d.tsv" % k)
        with open(listing, "w") as out:
            out.writelines("\t".join(args) + "\n" for args, _ in chunk)
        drivers.append(subprocess.Popen([driver, listing, str(int(timeout))], cwd=cwd, stdout=subprocess.PIPE, text=True))
    outcomes = [driver.communicate()[0].split("\n")[:-1] for driver in drivers]
    merged = [None] * len(mutants)
    for k, chunk_outcomes in enumerate(outcomes):
        merged[k::jobs] = chunk_outcomes
    return merged


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("driver", help="keel_check_each (tests/fuzz/check_each.cpp)")
    parser.add_argument("source", help="the keel source folder (its cases/)")
    parser.add_argument("--mutants", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=13)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=10, help="seconds per mutant")
    a = parser.parse_args()
    a.driver, a.source = os.path.abspath(a.driver), os.path.abspath(a.source)  # the mutants run elsewhere
    rng = random.Random(a.seed)
    scratch = tempfile.mkdtemp(prefix="keel_fuzz_")
    # the mutants run from a folder three levels down, so a "../../x" file would land inside scratch
    inputs, cwd = os.path.join(scratch, "in"), os.path.join(scratch, "a", "b", "c")
    os.makedirs(inputs), os.makedirs(cwd)
    mutants = make_mutants(a.source, a.mutants, rng, inputs)
    start = time.monotonic()
    expected = files_under(scratch) | {os.path.join(scratch, "mutants_%d.tsv" % k) for k in range(a.jobs)}
    outcomes = check_all(a.driver, mutants, a.jobs, a.timeout, cwd, scratch)
    elapsed = time.monotonic() - start
    written = sorted(files_under(scratch) - expected)
    counts = collections.Counter(outcomes)
    failures = ["%s: keel check %s  (%s)" % (o, " ".join(args)[:300], what)
                for (args, what), o in zip(mutants, outcomes) if o not in ("0", "2")]
    print("fuzz: %d mutants (seed %d) in %.1f s; by exit status: %s" % (
        len(mutants), a.seed, elapsed, ", ".join("%s: %d" % kv for kv in sorted(counts.items()))))
    for f in failures[:20]:
        print("FAIL " + f)
    for f in written[:20]:
        print("FAIL wrote a file: " + f)
    if failures or written or len(outcomes) != len(mutants):
        print("fuzz: %d failing mutants, %d files written; inputs kept in %s" % (len(failures), len(written), scratch))
        return 1
    shutil.rmtree(scratch)
    return 0


if __name__ == "__main__":
    sys.exit(main())
