// SPDX-License-Identifier: MIT
// The lifecycle triggers a reaction binds to (BindContext::on_startup/on_shutdown/on_idle).
#pragma once

namespace kestrel::detail {

    /// PowerPlant::bind_lifecycle's `which`: an index into the plant's lifecycle reaction lists.
    inline constexpr int LIFECYCLE_STARTUP  = 0;
    inline constexpr int LIFECYCLE_SHUTDOWN = 1;
    inline constexpr int LIFECYCLE_IDLE     = 2;
    inline constexpr int LIFECYCLES         = 3;

}  // namespace kestrel::detail
