# SPDX-License-Identifier: MIT
# The soccer field: its description (league defaults, validated), its painted-line model as exact segments and
# arcs, typed line intersections and goal-post positions. Used by the simulator, vision labels and localisation.
kestrel_add_library(field SOURCES src/FieldDescription.cpp src/FieldModel.cpp PUBLIC Eigen3::Eigen)

kestrel_add_test(field_description SOURCES tests/FieldDescription_test.cpp DEPS kestrel::field)
kestrel_add_test(field_model SOURCES tests/FieldModel_test.cpp DEPS kestrel::field)

# reading field descriptions from YAML (kept apart so the model itself needs no YAML)
kestrel_add_library(field_config SOURCES src/FieldDescription_config.cpp PUBLIC kestrel::field PRIVATE kestrel::config)
kestrel_add_test(field_description_config SOURCES tests/FieldDescription_config_test.cpp
                 DEPS kestrel::field_config kestrel::config)
