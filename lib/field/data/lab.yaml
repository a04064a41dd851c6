# A lab-sized field: NUbots' lab goal and areas (1.8 m goal, 2.9 x 0.9 m goal area, 3.9 x 1.9 m penalty area) on a
# 6 x 4.5 m carpet. Lines, marks and the goal's other sizes are the KidSize ones.
length: 6.0
width: 4.5
line_width: 0.05
border_strip_width: 0.7
centre_circle_diameter: 1.2
goal_area_length: 0.9
goal_area_width: 2.9
penalty_area_length: 1.9
penalty_area_width: 3.9
penalty_mark_distance: 1.3
mark_size: 0.1
goal:
  width: 1.8
  depth: 0.6
  crossbar_height: 1.2
  post_diameter: 0.1
