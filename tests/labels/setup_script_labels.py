#!/usr/bin/python3
"""The test labels that scripts/setup_and_test.sh names (its `# Test labels` comment, up to
`folders: ...`) are those ctest defines: none missing, none extra.

    setup_script_labels.py CTEST BUILD_DIR SOURCE_DIR"""
import os
import re
import subprocess
import sys


def named(script):
    """The labels of the comment block that starts with `# Test labels`."""
    text, inside = [], False
    with open(script) as f:
        for line in f:
            inside = inside or line.startswith("# Test labels")
            if inside:
                if not line.startswith("#"):
                    break
                text.append(line[1:])
    if not text:
        return None
    body = re.sub(r"\([^)]*\)", " ", " ".join(text))  # the explanations in parentheses
    body = body.split(":", 1)[1].replace("folders:", " ")
    return {w for w in re.split(r"[,;.\s]+", body) if w}


def main():
    ctest, build, src = sys.argv[1:4]
    out = subprocess.run([ctest, "--print-labels"], cwd=build, capture_output=True, text=True, check=True).stdout
    defined = {line.strip() for line in out.split("All Labels:", 1)[-1].splitlines() if line.strip()}
    script = os.path.join(src, "scripts", "setup_and_test.sh")
    names = named(script)
    if names is None:
        print(f"{script}: no `# Test labels` comment")
        return 1
    if names != defined:
        print(f"{script}: its `# Test labels` comment names {sorted(names)}; ctest defines "
              f"{sorted(defined)} (missing: {sorted(defined - names)}, not defined: {sorted(names - defined)})")
        return 1
    print(f"{script} names the {len(defined)} labels ctest defines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
