# A lab-sized field: NUbots' lab goal and areas (1.8 m goal, 2.9 x 0.9 m goal area, 3.9 x 1.9 m penalty area) on a
# 6 x 4.5 m carpet. Keys left out keep the KidSize defaults.
length: 6.0
width: 4.5
border_strip_width: 0.7
centre_circle_diameter: 1.2
goal_area_length: 0.9
goal_area_width: 2.9
penalty_area_length: 1.9
penalty_area_width: 3.9
penalty_mark_distance: 1.3
goal:
  width: 1.8
