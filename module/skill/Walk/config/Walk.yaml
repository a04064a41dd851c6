# SPDX-License-Identifier: MIT
# Walk: the quintic walk engine's parameters (kestrel::walk::WalkConfig) and the arm pose held while walking.
# Tuned for the simulated NUgus (lib/sim, MuJoCo 2.2.2) by a seeded random search over the torso and step
# parameters against the scenario tests (lib/walk/tests/WalkScenario_slow_test.cpp); the reference values of
# motion.md 2.2 are the WalkConfig defaults and are noted beside each changed key.
walk:
  period: 0.3367               # s per step (reference 0.32)
  step:
    limits: [0.5, 0.2, 0.4]    # largest step (x m, y m, yaw rad)
    height: 0.09               # m swing apex (reference 0.085)
    width: 0.28                # m between the soles (reference 0.27)
    apex_ratio: 0.4
  torso:
    height: 0.4507             # m above the planted sole (reference 0.44)
    pitch: 0.2977              # rad forward lean, 17 deg (reference 12 deg)
    position_offset: [-0.0051, 0.0, 0.0]  # m (reference 0.01 forward)
    sway_offset: [0.0, 0.1266, 0.0]       # m over the planted foot at peak sway (reference 0.1)
    sway_ratio: 0.5
    final_position_ratio: [0.5, 0.5, 1.0]
    start_sway_offset: [0.0, 0.1, 0.0]
    offset_per_speed: 0.05     # s: torso 5 mm further forward per 0.1 m/s (reference 0)
    pitch_per_speed: -0.2384   # rad s/m: leans less when walking fast forward, more backward (reference 0)
  acceleration: [0.2, 0.2, 0.5]  # command slew (m/s^2, m/s^2, rad/s^2)
  only_switch_when_planted: false
arms:                          # rad, held while walking (motion.md 2.2)
  shoulder_pitch: 1.7
  shoulder_roll: 0.2           # outwards: right -0.2, left +0.2
  elbow: -0.7
