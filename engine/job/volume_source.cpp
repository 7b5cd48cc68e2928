#include "job/volume_source.h"

#include <filesystem>

#include "mesh/generators/generate.h"
#include "mesh/generators/generator_spec.h"
#include "volume/nrrd_reader.h"
#include "volume/procedural_fields.h"

namespace facetray::job {

bool isVolumeSource(const std::string& path) {
    if (mesh::isGeneratorSpec(path)) {
        const std::string name = mesh::generators::GeneratorSpec(path).name();
        return name == "marschner_lobb" || name == "blobs";
    }
    return std::filesystem::path(path).extension() == ".nrrd" || std::filesystem::path(path).extension() == ".nhdr";
}

volume::ScalarGrid loadVolume(const std::string& path) {
    if (!mesh::isGeneratorSpec(path)) return volume::readNrrd(path);
    mesh::generators::GeneratorSpec spec(path);
    const uint32_t size = uint32_t(spec.integer("size", 64, 2, 1024));
    volume::ScalarGrid grid;
    if (spec.name() == "marschner_lobb") {
        grid = volume::sampleMarschnerLobb(glm::uvec3(size));
    } else {
        const uint32_t count = uint32_t(spec.integer("count", 8, 1, 1000));
        const uint32_t seed = uint32_t(spec.integer("seed", 1, 0, 1L << 31));
        grid = volume::sampleGaussianBlobs(glm::uvec3(size), volume::randomGaussianBlobs(count, seed));
    }
    spec.rejectUnknownKeys();
    return grid;
}

}  // namespace facetray::job
