"""Shared by scripts/tsp-vs-linkern and scripts/tsp-ab: where an instance named on their
command line comes from, and the commit tag of their output files."""
import os
import re
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def instance_file(name, tmp, fail):
    """The TSPLIB file NAME.tsp in $VIGIL_SHARED_DIR/tsplib (default ../shared) when it exists (so
    u574, u1060 are TSPLIB's), else uN / cN generated into tmp by scripts/uniform-tsp N /
    scripts/clustered-tsp N, or uN-S / cN-S by the same generator with seed S (other instances
    of the same kind and size: whether a gap is one instance's or its class's); calls
    fail(message) when it is none of these."""
    shared = os.environ.get("VIGIL_SHARED_DIR", os.path.join(REPO, "..", "shared"))
    path = os.path.join(shared, "tsplib", name + ".tsp")
    if os.path.exists(path):
        return path
    m = re.fullmatch(r"([uc])(\d+)(?:-(\d+))?", name)
    if not m:
        fail(f"--instances: no {path} (and {name} is not uN, cN, uN-S or cN-S)")
    path = os.path.join(tmp, name + ".tsp")
    script = "uniform-tsp" if m.group(1) == "u" else "clustered-tsp"
    seed = [m.group(3)] if m.group(3) else []
    with open(path, "w") as f:
        subprocess.run([os.path.join(HERE, script), m.group(2)] + seed, stdout=f, check=True)
    return path


def commit_tag():
    """`git rev-parse --short HEAD`, with -dirty when tracked files have changes."""
    head = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True, check=True).stdout.strip()
    return head + ("-dirty" if dirty else "")
