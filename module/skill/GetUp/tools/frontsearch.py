# SPDX-License-Identifier: MIT
"""Seeded random search over the crouch and rise frames of StandUpFront (skill/GetUp): gaussian steps around the
hand-set script, each scored by getup_trial as the number of seeds that stood from the front.
  python3 frontsearch.py <search seed> <candidates> <first seed> <last seed>   (build getup_trial first)
"""
import sys

from search import run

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
if __name__ == "__main__":
    run(sys.argv, P, frames_of, "StandUpFront.yaml", ("front",),
        lambda rng, base: [min(max(b + rng.gauss(0, 0.25 * (p[2] - p[1])), p[1]), p[2]) for b, p in zip(base, P)])
