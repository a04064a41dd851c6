// SPDX-License-Identifier: MIT
#include "kestrel/framework/ConsoleLogHandler.hpp"

#include <sstream>

#include <gtest/gtest.h>

using namespace std::chrono_literals;
using namespace kestrel;

namespace {
    class Talker : public Reactor {
    public:
        explicit Talker(Environment env) : Reactor(std::move(env)) {
            on<Startup>().then([this] {
                log<INFO>("hello", 42);
                log<DEBUG>("hidden");
                log<ERROR>("bad", 1.5);
            });
        }
    };
}  // namespace

TEST(ConsoleLogHandler, PrintsLevelReactorAndTextAtOrAboveTheDisplayLevel) {
    std::ostringstream out;
    PowerPlant plant(PowerPlant::stepped(Clock::time_point(2500ms)));
    plant.install<ConsoleLogHandler>(out);
    plant.install<Talker>();
    plant.start();
    const std::string text = out.str();
    EXPECT_NE(text.find("[     2.500 INFO ] (anonymous namespace)::Talker: hello 42\n"), std::string::npos) << text;
    EXPECT_NE(text.find("ERROR] (anonymous namespace)::Talker: bad 1.5\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("hidden"), std::string::npos) << text;
}

TEST(ConsoleLogHandler, SkipsMessagesBelowTheirDisplayLevel) {
    std::ostringstream out;
    PowerPlant plant(PowerPlant::stepped());
    plant.install<ConsoleLogHandler>(out);
    auto m           = std::make_unique<LogMessage>();
    m->level         = DEBUG;
    m->display_level = INFO;
    m->text          = "quiet";
    plant.emit<Scope::INLINE>(std::move(m));
    EXPECT_TRUE(out.str().empty());
}
