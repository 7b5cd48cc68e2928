// Named cell and point fields over time steps, loaded on demand from their source.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace facetray::mesh {

enum class FieldLocation { Cell, Point };

struct FieldInfo {
    std::string name;
    FieldLocation location = FieldLocation::Cell;
    int components = 1;  // 1 for scalars, 3 for vectors
};

// Values of one field at one time step: components interleaved, one tuple per cell or point.
struct FieldData {
    FieldInfo info;
    std::string time;
    std::vector<float> values;
};

// What a reader or generator offers: the fields and time steps it has, and a loader that
// reads one (field, time) pair when asked, so a 20-step case is never read whole.
class FieldCatalog {
public:
    using Loader = std::function<FieldData(const FieldInfo& field, const std::string& time)>;

    std::vector<std::string> timeSteps;  // in increasing time order
    std::vector<FieldInfo> fields;
    Loader loader;

    const FieldInfo* find(const std::string& name) const {
        for (const FieldInfo& f : fields)
            if (f.name == name) return &f;
        return nullptr;
    }
};

}  // namespace facetray::mesh
