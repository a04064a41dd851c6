# SPDX-License-Identifier: MIT
# SensorFilter: foot-down, attitude, yaw fusion, odometry and fall detection (module/input/SensorFilter/README.md).
mahony:
  kp_standing: 0.8           # 1/s, accelerometer correction while quasi-static (state_estimation.md 1.3)
  kp_dynamic: 0.2            # 1/s, while walking or falling
  ki: 0.1                    # 1/s^2, gyro-bias integral gain
  initial_rpy: [0.0, 0.178, 0.0]  # rad, replaced on the first reading by the attitude from gravity
  initial_bias: [0.0, 0.0, 0.0]   # rad/s
yaw:
  alpha: 0.002               # weight of the kinematic yaw per update (lib/filter YawFilter.hpp: why not 0.01)
  beta: 0.001                # gyro-bias learning rate per update
  max_bias: 0.1              # rad/s
foot_down:
  load_down: 12.0            # N, a foot's summed touch load above this sets it down
  load_up: 4.0               # N, below this lifts it
  height_threshold: 0.01     # m, kinematic fallback: a sole this much higher than the other is up
  height_hysteresis: 0.004   # m
  min_dwell: 0.02            # s, minimum time in a new state
fall:
  fallen_angle: 1.0          # rad, torso tilt that is FALLEN
  falling_angle: 0.6         # rad, tilt beyond which a growing tilt is FALLING
  falling_rate: 0.8          # rad/s
  upright_angle: 0.45        # rad, a fall ends below this tilt ...
  recover_time: 0.5          # s, ... held this long
stability:                   # the measured stance (lib/filter StabilityEstimator)
  upright_angle: 0.45        # rad, torso tilt below which it counts as upright (the NUgus stands pitched 0.2-0.35)
  still_rate: 0.2            # rad/s, gyro magnitude below which the body is still
  hold_time: 0.3             # s, upright + both feet down + still this long is STANDING (before: STATIC)
velocity_time_constant: [0.05, 0.05]  # s, low-pass of the torso velocity (x, y)
reseed_angle: 0.5           # rad, at rest an accelerometer this far off the estimate re-seeds roll/pitch
reseed_hold: 0.2            # s, the same disagreement at 1 g re-seeds after this long even while the gyro moves
use_touch_sensors: true
history: 100                 # samples of Htw kept for image-time lookups
