# SPDX-License-Identifier: MIT
# A small demo of the runtime: reactions, timers, configuration and logging. `./b run demo` (exits by itself).
kestrel_add_role(demo SOURCES main.cpp DEPS kestrel::framework kestrel::framework_config)
