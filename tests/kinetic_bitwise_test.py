#!/usr/bin/python3
"""The kinetic airframe is the code before airframes bit for bit: every dataset (but the timing
profile) of `mfswarm run` on configs/quick.yaml and of a small plane solve hashes as the build
before the airframe change wrote it (tests/data/kinetic_reference.json, SHA-256 of each dataset's
bytes). Regenerate only for a change that is meant to move the kinetic numbers:
    tests/kinetic_bitwise_test.py BINARY --write
"""

import hashlib
import json
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
REFERENCE = ROOT / "tests" / "data" / "kinetic_reference.json"
RUNS = {
    "run.h5": ["run", "--config", "configs/quick.yaml", "--keep-policy", "policy.h5"],
    "plane.h5": ["solve", "--config", "configs/paper_plane.yaml", "--set", "mfg.dx=10",
                 "--set", "time.horizon=5", "--set", "mfg.coarse_grids=0"],
}


def hashes(path):
    out = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and "profile" not in name.split("/"):
            data = np.ascontiguousarray(obj[()])
            out[name] = hashlib.sha256(data.tobytes()).hexdigest()
    with h5py.File(path, "r") as f:
        f.visititems(visit)
    return out


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for out, args in RUNS.items():
            args = [str(pathlib.Path(tmp) / a) if a.endswith(".h5") else a for a in args]
            subprocess.run([binary, *args, "-o", str(pathlib.Path(tmp) / out), "--quiet",
                            "--threads", "2"], cwd=ROOT, check=True)
            files[out] = hashes(pathlib.Path(tmp) / out)
        files["policy.h5"] = hashes(pathlib.Path(tmp) / "policy.h5")
    if "--write" in sys.argv:
        REFERENCE.write_text(json.dumps(files, indent=1, sort_keys=True) + "\n")
        return 0
    want = json.loads(REFERENCE.read_text())
    bad = 0
    for f, table in want.items():
        for name, digest in table.items():
            if files.get(f, {}).get(name) != digest:
                print(f"{f}:{name} differs from the kinetic reference")
                bad += 1
        for name in files.get(f, {}):
            if name not in table:
                print(f"{f}:{name} is new (not in the reference)")
    print(f"{sum(len(t) for t in want.values())} datasets compared, {bad} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
