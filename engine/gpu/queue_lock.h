// The lock held around every use of a Vulkan queue in the process (Context::submitAndWait
// takes it): the viewer builds a renderer on a worker thread while its window thread presents.
// Vulkan requires queue access and command-pool use to be externally synchronised.
#pragma once

#include <mutex>

namespace facetray::gpu {

std::mutex& queueMutex();

}  // namespace facetray::gpu
