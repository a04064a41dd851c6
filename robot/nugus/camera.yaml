# SPDX-License-Identifier: MIT
# NUgus head camera. The pose is the URDF frame `left_camera` (the camera NUbots uses); its axes follow the
# project's camera convention {c}: x along the optical axis, y left, z up. Sources: robot/nugus/README.md.
# The C++ copy is include/kestrel/nugus/Camera.hpp; a test keeps the two equal and checks the pose against the URDF.

frame: left_camera # URDF link of the camera frame {c}
parent: head       # URDF link the camera is fixed to
# Hhc (camera in the head link frame), as in the URDF joint `left_camera`
pose_in_parent:
  xyz: [-0.0648803, -0.0699522, 0.033795]         # m
  rpy: [1.5707963267948966, 0.0, -1.5358897417550099] # rad, URDF fixed-axis roll-pitch-yaw
# at the zero configuration, for checks: camera in the torso frame, optical axis 2 deg below the torso x axis
zero_pose_in_torso:
  xyz: [0.0621969, 0.0340503, 0.3212303] # m
  pitch: 0.03490658503988659         # rad (pi / 90), rotation about torso +y

# default lens: what the simulator renders (Webots-equivalent pinhole)
lens:
  projection: rectilinear
  width: 640                # px
  height: 480               # px
  horizontal_fov: 1.5707963267948966 # rad (90 deg)
  focal_length_px: 320.0    # px = (width / 2) / tan(horizontal_fov / 2)
  centre_offset_px: [0.0, 0.0] # px, principal point minus image centre
  k: [0.0, 0.0]             # radial distortion terms (rendered images are undistorted)
  # vertical fov 2 atan(240 / 320) = 1.2870022175865685 rad = 73.74 deg (MuJoCo camera fovy)

# the real lens (Lensation BF10M19828S118C on a FLIR BFS-U3-13Y3C), nominal datasheet numbers, not a calibration;
# each robot will need its own calibrated file
fisheye:
  projection: equidistant   # r = f theta
  width: 1280               # px
  height: 1024              # px
  horizontal_fov: 3.141592653589793 # rad (180 deg)
  focal_length_px: 412.5    # px = 1.98 mm / 4.8 um pixel pitch
  centre_offset_px: [0.0, 0.0] # px
  k: [0.0, 0.0]             # radial distortion terms (uncalibrated: zero)
