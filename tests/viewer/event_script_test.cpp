// Event scripts: a click is a drag that does not move, and Ctrl rides along as shift does.
#include <fstream>

#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "viewer/event_script.h"

namespace {

using facetray::viewer::loadEventScript;
using facetray::viewer::MouseButton;
using facetray::viewer::ScriptEvent;

std::filesystem::path writeScript(const std::string& name, const std::string& text) {
    const auto path = facetray::testing::testOutputDir() / name;
    std::ofstream(path) << text;
    return path;
}

TEST(EventScript, ClickAndCtrlDrag) {
    const auto events = loadEventScript(writeScript("click.events.json", R"([
        {"type": "mouse_click", "at": [120, 40], "button": "right"},
        {"type": "mouse_drag", "from": [100, 10], "to": [110, 60], "ctrl": true}])"));
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].type, ScriptEvent::Type::MouseDrag);
    EXPECT_EQ(events[0].button, MouseButton::Right);
    EXPECT_EQ(events[0].from, glm::vec2(120, 40));
    EXPECT_EQ(events[0].to, glm::vec2(120, 40));
    EXPECT_FALSE(events[0].ctrl);
    EXPECT_EQ(events[1].button, MouseButton::Left);
    EXPECT_TRUE(events[1].ctrl);
    EXPECT_FALSE(events[1].shift);
}

TEST(EventScript, AClickWithoutAPlaceIsNamed) {
    const auto path = writeScript("click_bad.events.json", R"([{"type": "mouse_click", "button": "right"}])");
    try {
        loadEventScript(path);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("event 0: 'at' must be [x, y]"), std::string::npos) << e.what();
    }
}

}  // namespace
