#!/usr/bin/python3
"""Every `--set` shown in the comments of a shipped scene (cases/*.toml) or sweep
(cases/sweeps/*.toml) is accepted by `keel check`: the hints of one comment line, read as the
shell reads them, run together on that scene (on a sweep's `scene`).

    check_scene_hints.py KEEL SOURCE_DIR

A failure names the file, the line and the hint, with keel's message."""
import glob
import os
import re
import shlex
import subprocess
import sys
import tomllib

# `--set` and one shell word after it: quoted parts and unquoted characters (not a backtick)
HINT = re.compile(r"""--set\s+((?:'[^']*'|"(?:[^"\\]|\\.)*"|[^\s'"`])+)""")


def comment(line):
    """The comment of a TOML line: after its first # outside a string."""
    quote, escaped = None, False
    for i, c in enumerate(line):
        if quote:
            if escaped:
                escaped = False
            elif c == "\\" and quote == '"':
                escaped = True
            elif c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif c == "#":
            return line[i + 1:]
    return ""


def hints(path):
    """(line number, [override, ...]) of each comment line with a --set."""
    with open(path) as f:
        for number, line in enumerate(f, 1):
            words = HINT.findall(comment(line))
            if words:
                # a sentence's closing punctuation after the word is prose, not the value
                yield number, [shlex.split(re.sub(r"[.,;:)]+$", "", w))[0] for w in words]


def scene_of(path):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    if "scene" in data and isinstance(data["scene"], str):  # a sweep: its scene, relative to it
        return os.path.normpath(os.path.join(os.path.dirname(path), data["scene"]))
    return path


def main():
    keel, src = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(src, "cases", "*.toml")) +
                   glob.glob(os.path.join(src, "cases", "sweeps", "*.toml")))
    failures, checked = [], 0
    for path in files:
        rel = os.path.relpath(path, src)
        for number, sets in hints(path):
            cmd = [keel, "check", scene_of(path)] + [a for s in sets for a in ("--set", s)]
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
            checked += 1
            if r.returncode != 0:
                shown = " ".join(f"--set {shlex.quote(s)}" for s in sets)
                failures.append(f"{rel}:{number}: the hint `{shown}` fails `keel check` (exit "
                                f"{r.returncode}):\n{(r.stderr or r.stdout).strip()}")
    if not files or not checked:
        failures.append(f"no --set hint found in {os.path.join(src, 'cases')}")
    if failures:
        print("\n".join(failures))
        return 1
    print(f"{checked} hint lines in {len(files)} files: keel check accepts each")
    return 0


if __name__ == "__main__":
    sys.exit(main())
