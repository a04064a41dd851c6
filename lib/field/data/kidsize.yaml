# Humanoid League KidSize field (Law 1, rules 2022-2025). Every length in metres; lines by their centrelines.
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
