# SPDX-License-Identifier: MIT
# Stilts head camera (a test robot): the link `eye`, 0.3 rad pitched down in the head, a small 60 degree lens.
frame: eye
parent: head
pose_in_parent:
  xyz: [0.04, 0.0, 0.05] # m
  rpy: [0.0, 0.3, 0.0]   # rad
lens:
  projection: rectilinear
  width: 320                          # px
  height: 240                         # px
  horizontal_fov: 1.0471975511965976  # rad (60 deg)
  focal_length_px: 277.12812921102034 # px = 160 / tan(30 deg)
  centre_offset_px: [0.0, 0.0]        # px
  k: [0.0, 0.0]                       # radial distortion terms (none)
