// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

#include "kestrel/field/FieldDescription.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::field {

    /// Reads a goal mapping (width, depth, crossbar_height, post_diameter; m).
    void read(config::Reader& reader, GoalDescription& goal);
    /// Reads a field mapping (every FieldDescription key, m) and validates it: an impossible field is a
    /// config::Error naming the file and the offending key.
    void read(config::Reader& reader, FieldDescription& field);

    /// Reads and validates a field description file (e.g. lib/field/data/kidsize.yaml); throws config::Error.
    FieldDescription load_field(const std::filesystem::path& file);

}  // namespace kestrel::field
