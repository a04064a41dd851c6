# SPDX-License-Identifier: MIT
"""The seeded random search both GetUp script searches run (frontsearch.py, sidesearch.py): the hand-set parameters
and `candidates - 1` drawn ones, each rendered into a copy of robot/nugus/scripts and scored by getup_trial as the
number of seeds that stood, summed over the lying cases; prints the best six and writes every candidate, best
first, to a JSON file. Build getup_trial first (./b build getup_trial)."""
import json
import os
import random
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

from script_gen import render

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "../../../.."))
SRC = os.path.join(ROOT, "robot/nugus/scripts")
TRIAL = os.path.join(ROOT, "build/release/bin/getup_trial")


def stood(folder, case, seeds):
    """getup_trial's count of seeds first..last (inclusive) that stood from `case` with the scripts in `folder`"""
    out = subprocess.run([TRIAL, folder, case, str(seeds[0]), str(seeds[1])], capture_output=True, text=True).stdout
    return int(out.strip().splitlines()[-1].split()[1])


def run(argv, params, frames_of, script, cases, draw):
    """argv: <search seed> <candidates> <first seed> <last seed>; params: (name, lo, hi, hand-set) rows;
    frames_of(values) -> script_gen frames; script: the file the candidates replace; draw(rng, base) -> values"""
    work = tempfile.mkdtemp(prefix="getup_search_")
    rng = random.Random(int(argv[1]))
    count = int(argv[2])
    seeds = (int(argv[3]), int(argv[4]))
    base = [p[3] for p in params]
    xs = [base] + [draw(rng, base) for _ in range(count - 1)]

    def evaluate(tag, x):
        folder = os.path.join(work, f"{os.path.splitext(script)[0]}{tag}")
        os.makedirs(folder, exist_ok=True)
        for fn in os.listdir(SRC):
            shutil.copy(os.path.join(SRC, fn), folder)
        with open(os.path.join(folder, script), "w") as f:
            f.write(render(frames_of(x), ["search"]))
        return sum(stood(folder, case, seeds) for case in cases)

    with ThreadPoolExecutor(2) as ex:
        res = list(ex.map(lambda a: evaluate(*a), enumerate(xs)))
    ranked = sorted(zip(res, xs), key=lambda r: -r[0])
    path = os.path.join(work, f"ranked_{argv[1]}.json")
    print("all candidates, best first:", path)
    for r, x in ranked[:6]:
        print(r, [round(v, 3) for v in x], flush=True)
    with open(path, "w") as f:
        json.dump([[r, x] for r, x in ranked], f)
