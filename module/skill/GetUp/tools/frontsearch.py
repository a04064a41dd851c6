# SPDX-License-Identifier: MIT
"""Seeded random search over the crouch and rise frames of StandUpFront (skill/GetUp): gaussian steps around the
hand-set script, each scored by getup_trial as the number of seeds that stood from the front.
  python3 frontsearch.py <search seed> <candidates> <first seed> <last seed>   (build getup_trial first)
"""
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

from script_gen import render
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "../../../.."))
SRC = os.path.join(ROOT, "robot/nugus/scripts")
TRIAL = os.path.join(ROOT, "build/release/bin/getup_trial")
WORK = tempfile.mkdtemp(prefix="getup_search_")
P = [("d5", 0.3, 0.6, 0.4), ("d6", 0.2, 0.6, 0.4), ("d7", 0.3, 0.7, 0.4), ("ap7", -1.4, -1.0, -1.2), ("sp7", 1.2, 2.6, 1.7),
     ("d8", 0.4, 1.0, 0.6), ("d9", 0.6, 1.2, 0.8), ("hp9", -1.4, -1.0, -1.2), ("kn9", 1.5, 2.0, 1.8), ("ap9", -1.1, -0.7, -0.9),
     ("d10", 0.8, 1.2, 1.0)]
def frames_of(x):
    v = dict(zip([p[0] for p in P], x))
    return [
      (0.6, dict(sp=1.58, sr=0.15, el=0.0, hy=0, hr=0.05, hp=0.0, kn=0.27, ap=0.0, ar=-0.05)),
      (0.6, dict(sp=2.8, el=-2.5, kn=1.03, hp=0.8)),
      (0.6, dict(hp=1.1, sp=1.4, el=-0.9)),
      (0.6, dict(hp=1.16, sp=1.8, el=-0.8)),
      (v["d5"], dict(hp=-2.4, kn=2.7, ap=-1.6)),
      (v["d6"], dict()),
      (v["d7"], dict(ap=v["ap7"], sp=v["sp7"], el=-0.7)),
      (v["d8"], dict(hp=-1.8, kn=2.7, ap=-1.2, sp=1.7, el=-0.7)),
      (v["d9"], dict(hp=v["hp9"], kn=v["kn9"], ap=v["ap9"], sp=1.7, sr=0.2, el=-0.7, hy=0.069, hr=0.2211, ar=-0.2315)),
      (v["d10"], dict(hp=-1.0406, kn=1.2645, ap=-0.5293)),
    ]
def evaluate(x, tag, seeds):
    d = os.path.join(WORK, f"front{tag}")
    os.makedirs(d, exist_ok=True)
    for fn in os.listdir(SRC):
        shutil.copy(os.path.join(SRC, fn), d)
    open(os.path.join(d, "StandUpFront.yaml"), "w").write(render(frames_of(x), ["search"]))
    out = subprocess.run([TRIAL, d, "front", str(seeds[0]), str(seeds[1])], capture_output=True, text=True).stdout
    return int(out.strip().splitlines()[-1].split()[1])
if __name__ == "__main__":
    rng = random.Random(int(sys.argv[1]))
    count = int(sys.argv[2])
    seeds = (int(sys.argv[3]), int(sys.argv[4]))
    base = [p[3] for p in P]
    xs = [base] + [[min(max(b + rng.gauss(0, 0.25 * (p[2] - p[1])), p[1]), p[2]) for b, p in zip(base, P)] for _ in range(count - 1)]
    with ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda a: evaluate(a[1], a[0], seeds), enumerate(xs)))
    ranked = sorted(zip(res, xs), key=lambda r: -r[0])
    print("all candidates, best first:", os.path.join(WORK, f"ranked_{sys.argv[1]}.json"))
    for r, x in ranked[:6]:
        print(r, [round(v, 3) for v in x], flush=True)
    json.dump([[r, x] for r, x in ranked], open(os.path.join(WORK, f"ranked_{sys.argv[1]}.json"), "w"))
