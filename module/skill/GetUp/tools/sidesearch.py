# SPDX-License-Identifier: MIT
"""Seeded random search over RollSideToBack (skill/GetUp): the hand-set roll and candidates drawn uniformly in each
parameter's range, each scored by getup_trial as the number of seeds that stood from the left and the right side.
  python3 sidesearch.py <search seed> <candidates> <first seed> <last seed>   (build getup_trial first)
"""
import sys

from search import run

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
if __name__ == "__main__":
    run(sys.argv, P, frames_of, "RollSideToBack.yaml", ("left", "right"),
        lambda rng, base: [rng.uniform(p[1], p[2]) for p in P])
