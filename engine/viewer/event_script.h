// A recorded session for `facetray view --script EVENTS.json`: a JSON list of mouse and key
// events the viewer replays as if they came from the window (docs/viewer.md has the format).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facetray::viewer {

enum class MouseButton { Left, Middle, Right };

struct ScriptEvent {
    enum class Type { MouseDrag, Scroll, Key, WaitFrames, Screenshot, Rest };
    Type type = Type::WaitFrames;
    MouseButton button = MouseButton::Left;  // MouseDrag
    bool shift = false;                      // MouseDrag: with shift held
    glm::vec2 from{0.0f}, to{0.0f};          // MouseDrag: window pixels, y downwards
    uint32_t steps = 1;                      // MouseDrag: cursor moves from `from` to `to`
    bool rest = true;                        // MouseDrag: false: still moving (low quality) until a Rest
    glm::vec2 at{0.0f};                      // Scroll: the cursor
    float scroll = 0.0f;                     // Scroll: wheel steps, > 0 away from the user (zoom in)
    int key = 0;                             // Key: a GLFW key code
    uint32_t frames = 0;                     // WaitFrames
    std::filesystem::path path;              // Screenshot
};

// Throws std::runtime_error naming the file and the event index for anything malformed.
std::vector<ScriptEvent> loadEventScript(const std::filesystem::path& file);

// The GLFW key code of a key name in a script: one printable character ("]", "p") or
// "escape", "f12", "left", "right", "up", "down"; 0 for an unknown name.
int keyCode(const std::string& name);

}  // namespace facetray::viewer
