# The simulated world of `./b run sim`: a KidSize field, the ball on the centre mark and two NUgus robots.
# Field keys: lib/field/data/kidsize.yaml. Lengths in m, angles in rad, times in s.
field:                     # the Humanoid League KidSize field (lib/field/data/kidsize.yaml)
  length: 9.0
  width: 6.0
  line_width: 0.05
  border_strip_width: 1.0
  centre_circle_diameter: 1.5
  goal_area_length: 1.0
  goal_area_width: 3.0
  penalty_area_length: 2.0
  penalty_area_width: 5.0
  penalty_mark_distance: 1.5
  mark_size: 0.1
  goal:
    width: 2.6
    depth: 0.6
    crossbar_height: 1.2
    post_diameter: 0.1
ball:
  radius: 0.075            # m, FIFA size 1 (0.146-0.162 m diameter)
  mass: 0.2                # kg
  sliding_friction: 0.8    # against turf and robots
  rolling_friction: 0.009  # m
  spinning_friction: 0.005 # m
ball_position: [0.0, 0.0, 0.075]
robots:                    # joints left out: the NUgus stand pose
  - {prefix: red1_, team: red, pose: [-1.0, 0.3, 0.0]}
  - {prefix: blue1_, team: blue, pose: [1.5, -0.4, 3.14159]}
timestep: 0.002            # s, physics step
solver_iterations: 50
seed: 0
noise:                     # realistic NUgus defaults (lib/sim WorldDescription.hpp); all 0 = a perfect robot
  accelerometer: 0.05      # m/s^2, white noise per reading
  accelerometer_bias: 0.05 # m/s^2, per-axis bias drawn per robot
  gyroscope: 0.005         # rad/s
  gyroscope_bias: 0.005    # rad/s
  joint_position: 0.0005   # rad, before quantisation to the 12-bit encoder
  joint_backlash: 0.002    # rad, gear play
  joint_velocity: 0.02     # rad/s
  foot_touch: 0.5          # N per load cell
  foot_touch_scale: 0.05   # relative gain error per load cell
  servo_target: 0.0        # rad
  sensor_latency: 0.002    # s
  control_latency: 0.004   # s
  mass_variation: 0.05     # relative, per link
  friction_variation: 0.1  # relative
  servo_variation: 0.05    # relative, gains and torque limit per servo
overview_width: 1280       # px
overview_height: 720       # px
