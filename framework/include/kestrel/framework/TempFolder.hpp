// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

namespace kestrel::testing {

    /// A fresh temporary folder for one test, `<tmp>/kestrel_<name>_<pid>`, removed with everything in it when the
    /// test is done (part of framework_testing; header-only).
    struct TempFolder {
        std::filesystem::path path;

        explicit TempFolder(const std::string& name)
            : path(std::filesystem::temp_directory_path() / ("kestrel_" + name + "_" + std::to_string(::getpid()))) {
            std::filesystem::remove_all(path);
            std::filesystem::create_directories(path);
        }
        ~TempFolder() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
        TempFolder(const TempFolder&)            = delete;
        TempFolder& operator=(const TempFolder&) = delete;
    };

}  // namespace kestrel::testing
