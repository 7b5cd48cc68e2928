// The rasterization rule of engine/lines/tensor_accumulation_inl.h (forEachCoveredPixel),
// and its fixed-point units (kTensorFixedPointScale): keep the two in step.
#ifndef LINES_RASTER_GLSL
#define LINES_RASTER_GLSL

const float LINES_FIXED_POINT_SCALE = 256.0;

int linesFixedPoint(float value) { return int(floor(value * LINES_FIXED_POINT_SCALE + 0.5)); }

const uint LINES_SUMS_PER_PIXEL = 10u;  // kTensorSumsPerPixel

struct WeightedSegment {
    vec4 ends;  // x0, y0, x1, y1 in pixels
    vec4 start;  // count, doi_c, doi_d, doi_s at the first end
    vec4 end;    // doi_c, doi_d, doi_s at the second end, spread (half the bin height in pixels)
};

#endif
