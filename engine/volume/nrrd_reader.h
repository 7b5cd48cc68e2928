// Reader for NRRD volumes (teem's format, what regular-volume users already have):
// 3 dimensions, attached or detached ("data file") payload, raw or gzip encoding,
// int8/uint8/int16/uint16/int32/uint32/float/double samples in either byte order,
// spacing from "spacings" or axis-aligned "space directions" (a negative direction flips
// that axis so the grid keeps increasing coordinates), "space origin".
#pragma once

#include <filesystem>

#include "volume/scalar_grid.h"

namespace facetray::volume {

// Throws VolumeError with one sentence naming the file, the header line where there is
// one, and what is wrong (missing field, wrong sizes, truncated or corrupt payload,
// unsupported type, encoding or dimension, non-finite sample).
ScalarGrid readNrrd(const std::filesystem::path& path);

}  // namespace facetray::volume
