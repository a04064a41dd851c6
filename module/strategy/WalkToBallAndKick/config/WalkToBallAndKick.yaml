# SPDX-License-Identifier: MIT
# WalkToBallAndKick: the approach to the kicking spot behind the ball and when it counts as lined up.
ball_ahead: 0.22          # m, ball in front of the kicking sole (where the kick scripts expect it)
foot_side: 0.14           # m, kicking sole beside the torso (half the walk's step width)
far: 0.6                  # m, beyond this: face the spot and walk straight at it
far_speed: 0.3            # m/s
far_gain: 0.5             # 1/s
facing: 0.5               # rad, walk forward only while the spot is within this bearing
turn_gain: 1.2            # 1/s
max_turn: 0.5             # rad/s
near_gain: 0.8            # 1/s
near_forward: 0.15        # m/s
near_backward: 0.12       # m/s
near_side: 0.08           # m/s
near_turn: 0.4            # rad/s
position_tolerance: 0.02  # m
heading_tolerance: 0.06   # rad
