// SPDX-License-Identifier: MIT
#pragma once

#include "kestrel/walk/WalkConfig.hpp"

namespace kestrel::config {
    class Reader;
}

namespace kestrel::walk {

    /// Reads the walk parameters (keys as in WalkConfig: period, step.{limits,height,width,apex_ratio},
    /// torso.{height,pitch,position_offset,sway_offset,sway_ratio,final_position_ratio,start_sway_offset},
    /// acceleration, only_switch_when_planted) with ranges; found by ADL from config::read<WalkConfig>.
    void read(config::Reader& r, WalkConfig& c);
    void read(config::Reader& r, StepConfig& c);
    void read(config::Reader& r, TorsoConfig& c);

}  // namespace kestrel::walk
