# SPDX-License-Identifier: MIT
"""Seeded random search over RollSideToBack (skill/GetUp): the hand-set roll and candidates drawn uniformly in each
parameter's range, each scored by getup_trial as the number of seeds that stood from the left and the right side.
  python3 sidesearch.py <search seed> <candidates> <first seed> <last seed>   (build getup_trial first)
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
# name lo hi hand-set
P = [("d1", 0.2, 0.5, 0.3), ("hp", 0.6, 1.4, 1.2), ("hdp", -0.6, 0.0, -0.6), ("sp", -0.6, 0.6, 0.0), ("d2", 0.3, 1.0, 0.6),
     ("d3", 0.4, 1.0, 0.6), ("settle", 0.0, 0.6, 0.0), ("sr", 0.0, 0.6, 0.15)]
def frames_of(x):
    v = dict(zip([p[0] for p in P], x))
    f = [(v["d1"], dict(sp=v["sp"], sr=v["sr"], el=0.0, hy=0.0, hr=0.0, hp=v["hp"], kn=0.0, ap=0.0, ar=0.0, hdy=0.0, hdp=v["hdp"])),
         (v["d2"], dict()),
         (v["d3"], dict(sp=3.14, sr=0.15, hp=0.0, hdp=0.0))]
    if v["settle"] > 0.05:
        f.append((v["settle"], dict()))
    return f
def evaluate(x, tag, seeds):
    d = os.path.join(WORK, f"side{tag}")
    os.makedirs(d, exist_ok=True)
    for fn in os.listdir(SRC):
        shutil.copy(os.path.join(SRC, fn), d)
    open(os.path.join(d, "RollSideToBack.yaml"), "w").write(render(frames_of(x), ["search"]))
    n = 0
    for case in ("left", "right"):
        out = subprocess.run([TRIAL, d, case, str(seeds[0]), str(seeds[1])], capture_output=True, text=True).stdout
        n += int(out.strip().splitlines()[-1].split()[1])
    return n
if __name__ == "__main__":
    rng = random.Random(int(sys.argv[1]))
    count = int(sys.argv[2])
    seeds = (int(sys.argv[3]), int(sys.argv[4]))
    base = [p[3] for p in P]
    xs = [base] + [[rng.uniform(p[1], p[2]) for p in P] for _ in range(count - 1)]
    with ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda a: evaluate(a[1], a[0], seeds), enumerate(xs)))
    ranked = sorted(zip(res, xs), key=lambda r: -r[0])
    print("all candidates, best first:", os.path.join(WORK, f"ranked_{sys.argv[1]}.json"))
    for r, x in ranked[:6]:
        print(r, [round(v, 3) for v in x], flush=True)
    json.dump([[r, x] for r, x in ranked], open(os.path.join(WORK, f"ranked_{sys.argv[1]}.json"), "w"))
