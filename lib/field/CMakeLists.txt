# SPDX-License-Identifier: MIT
# The soccer field: its description (league defaults, validated), its painted-line model as exact segments and
# arcs, typed line intersections and goal-post positions. Used by the simulator, vision labels and localisation.
kestrel_add_library(field SOURCES src/FieldDescription.cpp src/FieldModel.cpp PUBLIC Eigen3::Eigen)

kestrel_add_test(field_description SOURCES tests/FieldDescription_test.cpp DEPS kestrel::field)
kestrel_add_test(field_model SOURCES tests/FieldModel_test.cpp DEPS kestrel::field)
