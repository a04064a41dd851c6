# SPDX-License-Identifier: MIT
# Robot folders are found at run time (robot/common, kestrel::robot::find_robot), among other places in
# share/kestrel/robot above the running executable. A build tree gets that folder as a link to this one, so every
# executable of the build finds the source tree's robots wherever it is run from, and edits need no rebuild.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/kestrel)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/kestrel/robot SYMBOLIC)
