#include "mesh/generators/analytic_fields.h"

#include <cmath>
#include <numbers>

#include "mesh/geometry.h"

namespace facetray::mesh::generators {

double analyticTemperature(const glm::dvec3& u, double t) {
    const double angle = 0.5 * std::numbers::pi * t;
    const glm::dvec3 centre(0.5 + 0.25 * std::cos(angle), 0.3 + 0.1 * t, 0.5 + 0.25 * std::sin(angle));
    const glm::dvec3 d = u - centre;
    return 300.0 + 10.0 * std::exp(-glm::dot(d, d) / 0.08) + 2.0 * u.y;
}

double analyticPressure(const glm::dvec3& u, double t) {
    return 1e5 + 50.0 * (1.0 - u.y) + 5.0 * std::sin(2.0 * std::numbers::pi * (u.x + 0.1 * t)) * std::cos(2.0 * std::numbers::pi * u.z);
}

glm::dvec3 analyticVelocity(const glm::dvec3& u, double t) {
    return (1.0 + 0.25 * t) * glm::dvec3(0.5 - u.z, 0.2 * std::sin(std::numbers::pi * u.x), u.x - 0.5);
}

void attachAnalyticFields(Mesh& mesh) {
    mesh.fields.timeSteps = {"0", "1", "2", "3"};
    mesh.fields.fields = {{"temperature", FieldLocation::Point, 1},
                          {"pressure", FieldLocation::Cell, 1},
                          {"velocity", FieldLocation::Cell, 3}};
    mesh.fields.loader = [](const Mesh& m, const FieldInfo& field, const std::string& time) {
        const Bounds bounds = meshBounds(m);
        const glm::dvec3 extent = glm::max(bounds.extent(), glm::dvec3(1e-300));
        const double t = std::stod(time);
        auto normalised = [&](const glm::dvec3& x) { return (x - bounds.lo) / extent; };
        FieldData data{field, time, {}};
        if (field.name == "temperature") {
            data.values.reserve(m.points.size());
            for (const glm::dvec3& p : m.points) data.values.push_back(float(analyticTemperature(normalised(p), t)));
            return data;
        }
        const std::vector<glm::dvec3> centres = cellCentres(m);
        data.values.reserve(centres.size() * size_t(field.components));
        for (const glm::dvec3& c : centres) {
            if (field.name == "pressure") {
                data.values.push_back(float(analyticPressure(normalised(c), t)));
            } else {
                const glm::dvec3 v = analyticVelocity(normalised(c), t);
                data.values.insert(data.values.end(), {float(v.x), float(v.y), float(v.z)});
            }
        }
        return data;
    };
}

}  // namespace facetray::mesh::generators
