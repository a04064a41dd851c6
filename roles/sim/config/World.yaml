# The simulated world of `./b run sim`: a KidSize field, the ball on the centre mark and two NUgus robots.
# Field keys: lib/field/data/kidsize.yaml. Lengths in m, angles in rad, times in s.
field:
  length: 9.0
  width: 6.0
ball:
  radius: 0.075            # m, FIFA size 1 (0.146-0.162 m diameter)
  mass: 0.2                # kg
ball_position: [0.0, 0.0, 0.075]
robots:                    # joints left out: the NUgus stand pose
  - {prefix: red1_, team: red, pose: [-1.0, 0.3, 0.0]}
  - {prefix: blue1_, team: blue, pose: [1.5, -0.4, 3.14159]}
timestep: 0.002            # s, physics step
solver_iterations: 50
seed: 0
noise:
  accelerometer: 0.0       # m/s^2
  gyroscope: 0.0           # rad/s
  joint_position: 0.0      # rad
  joint_velocity: 0.0      # rad/s
  servo_target: 0.0        # rad
overview_width: 1280       # px
overview_height: 720       # px
