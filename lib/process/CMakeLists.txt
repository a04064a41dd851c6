# SPDX-License-Identifier: MIT
# Child processes started from an argument vector without a shell (posix_spawnp), fed through a pipe that never
# raises SIGPIPE, with their start and their end checked; the ffmpeg video encoder the roles record with.
kestrel_add_library(process SOURCES src/Child.cpp src/VideoEncoder.cpp)

kestrel_add_test(process_Child SOURCES tests/Child_test.cpp DEPS kestrel::process kestrel::framework_testing)
kestrel_add_test(process_VideoEncoder SOURCES tests/VideoEncoder_test.cpp DEPS kestrel::process kestrel::framework_testing)
