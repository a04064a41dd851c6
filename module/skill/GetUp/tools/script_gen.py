# SPDX-License-Identifier: MIT
"""Writes a symmetric NUgus keyframe script (robot/nugus/scripts format) from per-frame joint values.

A frame is (duration s, {key: value}) with keys sp (shoulder pitch), sr (shoulder roll, left side sign), el (elbow),
hy, hr (hip yaw / roll, left side sign), hp (hip pitch), kn (knee), ap (ankle pitch), ar (ankle roll, left side
sign), hdy (head yaw), hdp (head pitch). Keys left out keep the previous frame's value (the first frame's defaults
are the Stand pose). Right-side roll and yaw joints get the mirrored sign; "_r" / "_l" suffixes set one side alone.
"""

STAND = dict(sp=1.7, sr=0.2, el=-0.7, hy=0.069, hr=0.2211, hp=-1.0406, kn=1.2645, ap=-0.5293, ar=-0.2315, hdy=0.0,
             hdp=0.0)

# (servo, key, sign for the right side / 1 for the left)
SERVOS = [
    ("R_SHOULDER_PITCH", "sp", "r", 1), ("L_SHOULDER_PITCH", "sp", "l", 1),
    ("R_SHOULDER_ROLL", "sr", "r", -1), ("L_SHOULDER_ROLL", "sr", "l", 1),
    ("R_ELBOW", "el", "r", 1), ("L_ELBOW", "el", "l", 1),
    ("R_HIP_YAW", "hy", "r", -1), ("L_HIP_YAW", "hy", "l", 1),
    ("R_HIP_ROLL", "hr", "r", -1), ("L_HIP_ROLL", "hr", "l", 1),
    ("R_HIP_PITCH", "hp", "r", 1), ("L_HIP_PITCH", "hp", "l", 1),
    ("R_KNEE", "kn", "r", 1), ("L_KNEE", "kn", "l", 1),
    ("R_ANKLE_PITCH", "ap", "r", 1), ("L_ANKLE_PITCH", "ap", "l", 1),
    ("R_ANKLE_ROLL", "ar", "r", -1), ("L_ANKLE_ROLL", "ar", "l", 1),
    ("HEAD_YAW", "hdy", "", 1), ("HEAD_PITCH", "hdp", "", 1),
]

LIMITS = {
    "R_SHOULDER_PITCH": (-2.0, 3.14), "L_SHOULDER_PITCH": (-2.0, 3.14), "R_SHOULDER_ROLL": (-2.0, 0.5),
    "L_SHOULDER_ROLL": (-0.5, 2.0), "R_ELBOW": (-2.8, 0.0), "L_ELBOW": (-2.8, 0.0), "R_HIP_YAW": (-1.0, 1.0),
    "L_HIP_YAW": (-1.0, 1.0), "R_HIP_ROLL": (-1.0, 0.5), "L_HIP_ROLL": (-0.5, 1.0), "R_HIP_PITCH": (-2.4, 1.4),
    "L_HIP_PITCH": (-2.4, 1.4), "R_KNEE": (0.0, 2.7), "L_KNEE": (0.0, 2.7), "R_ANKLE_PITCH": (-1.6, 1.0),
    "L_ANKLE_PITCH": (-1.6, 1.0), "R_ANKLE_ROLL": (-0.7, 0.7), "L_ANKLE_ROLL": (-0.7, 0.7),
    "HEAD_YAW": (-1.5708, 1.5708), "HEAD_PITCH": (-0.6, 1.3),
}


def render(frames, header):
    """YAML text of the script; header lines become comments."""
    out = ["# SPDX-License-Identifier: MIT"] + ["# " + h if h else "#" for h in header] + ["frames:"]
    current = dict(STAND)
    sided = {}
    for duration, values in frames:
        for k, v in values.items():
            if k.endswith("_r") or k.endswith("_l"):
                sided[k] = v
            else:
                current[k] = v
                sided.pop(k + "_r", None)
                sided.pop(k + "_l", None)
        out.append(f"  - duration: {duration:.2f}")
        out.append("    targets:")
        for servo, key, side, sign in SERVOS:
            v = sided.get(f"{key}_{side}", current[key]) if side else current[key]
            q = sign * v
            lo, hi = LIMITS[servo]
            q = min(max(q, lo), hi) + 0.0  # no -0.0
            out.append(f"      - {{ servo: {servo}, position: {q:.4f}, gain: 1.0 }}")
    return "\n".join(out) + "\n"
