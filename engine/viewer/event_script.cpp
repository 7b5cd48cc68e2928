#include "viewer/event_script.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace facetray::viewer {

namespace {

using nlohmann::json;

glm::vec2 pixel(const json& event, const char* key, const std::string& where) {
    if (!event.contains(key) || !event[key].is_array() || event[key].size() != 2 || !event[key][0].is_number() ||
        !event[key][1].is_number())
        throw std::runtime_error(where + ": '" + key + "' must be [x, y] in window pixels");
    return {event[key][0].get<float>(), event[key][1].get<float>()};
}

MouseButton button(const json& event, const std::string& where) {
    const std::string name = event.value("button", std::string("left"));
    if (name == "left") return MouseButton::Left;
    if (name == "middle") return MouseButton::Middle;
    if (name == "right") return MouseButton::Right;
    throw std::runtime_error(where + ": button '" + name + "' is not left, middle or right");
}

ScriptEvent parseEvent(const json& event, const std::string& where) {
    if (!event.is_object() || !event.contains("type") || !event["type"].is_string())
        throw std::runtime_error(where + ": an event is an object with a \"type\"");
    const std::string type = event["type"];
    ScriptEvent e;
    if (type == "mouse_drag") {
        e.type = ScriptEvent::Type::MouseDrag;
        e.button = button(event, where);
        e.shift = event.value("shift", false);
        e.from = pixel(event, "from", where);
        e.to = pixel(event, "to", where);
        const int steps = event.value("steps", 1);
        if (steps < 1) throw std::runtime_error(where + ": 'steps' must be at least 1");
        e.steps = uint32_t(steps);
        e.rest = event.value("rest", true);
    } else if (type == "rest") {
        e.type = ScriptEvent::Type::Rest;
    } else if (type == "scroll") {
        e.type = ScriptEvent::Type::Scroll;
        e.at = event.contains("at") ? pixel(event, "at", where) : glm::vec2(0.0f);
        if (!event.contains("dy") || !event["dy"].is_number()) throw std::runtime_error(where + ": a scroll needs 'dy'");
        e.scroll = event["dy"].get<float>();
    } else if (type == "key") {
        e.type = ScriptEvent::Type::Key;
        const std::string name = event.value("key", std::string());
        e.key = keyCode(name);
        if (e.key == 0) throw std::runtime_error(where + ": unknown key '" + name + "'");
    } else if (type == "wait_frames") {
        e.type = ScriptEvent::Type::WaitFrames;
        const int n = event.value("n", 1);
        if (n < 1) throw std::runtime_error(where + ": 'n' must be at least 1");
        e.frames = uint32_t(n);
    } else if (type == "screenshot") {
        e.type = ScriptEvent::Type::Screenshot;
        if (!event.contains("path") || !event["path"].is_string())
            throw std::runtime_error(where + ": a screenshot needs a 'path'");
        e.path = event["path"].get<std::string>();
    } else {
        throw std::runtime_error(where + ": unknown event type '" + type +
                                 "' (mouse_drag, rest, scroll, key, wait_frames, screenshot)");
    }
    return e;
}

}  // namespace

int keyCode(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (lower == "escape") return GLFW_KEY_ESCAPE;
    if (lower == "f12") return GLFW_KEY_F12;
    if (lower == "left") return GLFW_KEY_LEFT;
    if (lower == "right") return GLFW_KEY_RIGHT;
    if (lower == "up") return GLFW_KEY_UP;
    if (lower == "down") return GLFW_KEY_DOWN;
    if (lower.size() != 1) return 0;
    const char c = lower[0];
    if (c >= 'a' && c <= 'z') return GLFW_KEY_A + (c - 'a');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    switch (c) {
        case '[': return GLFW_KEY_LEFT_BRACKET;
        case ']': return GLFW_KEY_RIGHT_BRACKET;
        case ' ': return GLFW_KEY_SPACE;
        default: return 0;
    }
}

std::vector<ScriptEvent> loadEventScript(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot open the event script");
    json events;
    try {
        events = json::parse(in);
    } catch (const json::parse_error& e) {
        throw std::runtime_error(file.string() + ": not JSON (" + e.what() + ")");
    }
    if (!events.is_array()) throw std::runtime_error(file.string() + ": an event script is a JSON list of events");
    std::vector<ScriptEvent> script;
    for (size_t i = 0; i < events.size(); ++i)
        script.push_back(parseEvent(events[i], file.string() + ": event " + std::to_string(i)));
    return script;
}

}  // namespace facetray::viewer
