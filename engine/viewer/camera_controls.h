// Mouse-driven changes of the scene camera, as ParaView's default 3D interaction
// (vtkInteractorStyleTrackballCamera): orbit about the focal point, pan in the view plane,
// dolly towards the focal point. Drags are in window pixels, y downwards, for a view
// `height` pixels high.
#pragma once

#include <cstdint>

#include "scene/camera.h"

namespace facetray::viewer {

// A drag across the whole view height turns the camera by 180 degrees: horizontally about
// its up vector (azimuth), vertically about its right vector (elevation; dragging down
// raises the camera). View-up follows the rotation, so the camera never degenerates.
void orbit(scene::Camera& camera, float dx, float dy, uint32_t height);

// Moves position and focal point together in the view plane so that the focal plane
// follows the mouse: what was under the cursor stays under it.
void pan(scene::Camera& camera, float dx, float dy, uint32_t height);

// factor > 1 comes closer: the distance to the focal point (perspective) or the parallel
// scale (orthographic) is divided by it.
void zoom(scene::Camera& camera, float factor);

}  // namespace facetray::viewer
