# SPDX-License-Identifier: MIT
# Message types: plain value types, one header per area (include/kestrel/message/<area>.hpp).
kestrel_add_library(message INTERFACE PUBLIC Eigen3::Eigen)
