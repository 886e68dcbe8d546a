#!/usr/bin/python3
"""The validation scripts under a python that lacks numpy, matplotlib or h5py: --help works, and
a run ends with exit status 2 and one line naming the missing module's Debian package.

    without_modules.py SOURCE_DIR

Each script runs in a child /usr/bin/python3 whose import system refuses the blocked modules
(a sys.meta_path finder placed first), so the result does not depend on what is installed."""
import os
import subprocess
import sys
import tempfile

BLOCKER = r"""
import runpy, sys
blocked = set(sys.argv[1].split(","))
class Blocker:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in blocked:
            raise ModuleNotFoundError(f"No module named {name!r} (blocked)", name=name)
        return None
sys.meta_path.insert(0, Blocker())
sys.argv = sys.argv[2:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""

PACKAGE = {"numpy": "python3-numpy", "matplotlib": "python3-matplotlib", "h5py": "python3-h5py"}


def run(script, blocked, args):
    return subprocess.run([sys.executable, "-I", "-c", BLOCKER, ",".join(blocked), script, *args],
                          capture_output=True, text=True, timeout=120)


def main():
    src = sys.argv[1]
    out = tempfile.mkdtemp(prefix="keel_without_modules_")
    missing_keel = os.path.join(out, "no_keel")
    scripts = {  # script: (the modules it needs, arguments of a run that writes only under `out`)
        "validation/validate.py": (["numpy", "matplotlib", "h5py"],
                                   ["--cases", "hydrostatic", "--keel", missing_keel, "--report", out]),
        "validation/cylinder_tank.py": (["numpy", "matplotlib"], ["--keel", missing_keel, "--out", out]),
    }
    failures = []
    for rel, (needs, args) in scripts.items():
        script = os.path.join(src, rel)
        r = run(script, needs, ["--help"])
        if r.returncode != 0 or "usage:" not in r.stdout:
            failures.append(f"{rel} --help without {', '.join(needs)}: exit {r.returncode}\n{r.stderr}")
        for module in needs:
            r = run(script, [module], args)
            lines = r.stderr.strip().splitlines()
            if r.returncode != 2 or len(lines) != 1 or PACKAGE[module] not in lines[0]:
                failures.append(f"{rel} without {module}: expected exit 2 and one line naming "
                                f"{PACKAGE[module]}, got exit {r.returncode}, stderr:\n{r.stderr}")
    if failures:
        print("\n".join(failures))
        return 1
    print(f"{len(scripts)} scripts: --help without their modules, and one line naming the package")
    return 0


if __name__ == "__main__":
    sys.exit(main())
