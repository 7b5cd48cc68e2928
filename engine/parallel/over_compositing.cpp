#include "parallel/over_compositing.h"

namespace facetray::parallel {

void compositeOver(const float* front, float* back, size_t pixels) {
    for (size_t p = 0; p < pixels; ++p) {
        const float* f = front + 4 * p;
        float* b = back + 4 * p;
        const float transmittance = 1.0f - f[3];
        for (int c = 0; c < 4; ++c) b[c] = f[c] + transmittance * b[c];
    }
}

}  // namespace facetray::parallel
