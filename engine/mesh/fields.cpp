#include "mesh/fields.h"

#include <charconv>
#include <cmath>

#include "mesh/derived/expression.h"
#include "mesh/mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/validate.h"

namespace facetray::mesh {
namespace {

struct DerivedScalar {
    std::string_view suffix;
    int component;  // -1: magnitude
};
constexpr DerivedScalar kDerivedScalars[] = {{"_mag", -1}, {"_x", 0}, {"_y", 1}, {"_z", 2}};

std::optional<double> parseNumber(std::string_view text) {
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

// The expression `name`, parsed and checked; its errors as MeshError.
derived::Expression expressionFor(std::string_view name, const FieldCatalog& catalog) {
    try {
        return derived::Expression(name, catalog);
    } catch (const derived::ExpressionError& e) {
        throw MeshError(e.what());
    }
}

// The time steps for an error message: all of a few, the first and last five of many.
std::string timeStepList(const std::vector<std::string>& steps) {
    constexpr size_t kShown = 5;
    std::string list;
    for (size_t i = 0; i < steps.size(); ++i) {
        if (steps.size() > 4 * kShown && i == kShown) {
            list += " ... (" + std::to_string(steps.size()) + " in all)";
            i = steps.size() - kShown;
        }
        list += " " + steps[i];
    }
    return list;
}

}  // namespace

const FieldInfo* FieldCatalog::find(const std::string& name) const {
    for (const FieldInfo& f : fields)
        if (f.name == name) return &f;
    return nullptr;
}

std::optional<FieldInfo> FieldCatalog::resolve(std::string_view name) const {
    if (const FieldInfo* stored = find(std::string(name))) return *stored;
    for (const DerivedScalar& d : kDerivedScalars) {
        if (!name.ends_with(d.suffix)) continue;
        const FieldInfo* base = find(std::string(name.substr(0, name.size() - d.suffix.size())));
        if (base && base->components == 3) return FieldInfo{std::string(name), base->location, 1};
    }
    if (derived::looksLikeExpression(name)) return expressionFor(name, *this).info();
    return std::nullopt;
}

std::vector<FieldInfo> FieldCatalog::scalarFields() const {
    std::vector<FieldInfo> result;
    for (const FieldInfo& f : fields)
        if (f.components == 1) result.push_back(f);
    for (const FieldInfo& f : fields)
        if (f.components == 3)
            for (const DerivedScalar& d : kDerivedScalars)
                if (!find(f.name + std::string(d.suffix))) result.push_back({f.name + std::string(d.suffix), f.location, 1});
    return result;
}

const std::string* FieldCatalog::findTime(std::string_view time) const {
    for (const std::string& t : timeSteps)
        if (t == time) return &t;
    const std::optional<double> wanted = parseNumber(time);
    if (!wanted) return nullptr;
    for (const std::string& t : timeSteps)
        if (parseNumber(t) == wanted) return &t;
    return nullptr;
}

FieldData FieldCatalog::load(const Mesh& mesh, std::string_view name, std::string_view time) const {
    const std::optional<FieldInfo> info = resolve(name);
    if (!info)
        throw MeshError(mesh.sourceName + ": there is no field named '" + std::string(name) + "'.");
    const std::string* step = findTime(time);
    if (!step)
        throw MeshError(mesh.sourceName + ": field '" + std::string(name) + "' has no time step '" +
                        std::string(time) + "' (it has:" + timeStepList(timeSteps) + ").");
    if (!loader) throw MeshError(mesh.sourceName + ": this mesh has no field loader.");

    if (derived::looksLikeExpression(name) && !find(info->name)) {
        FieldData data = expressionFor(name, *this).evaluate(mesh, *this, *step);
        validateFieldData(mesh, data);
        return data;
    }
    const FieldInfo* stored = find(info->name);
    int component = -2;  // -2: stored as asked
    if (!stored) {
        for (const DerivedScalar& d : kDerivedScalars)
            if (info->name.ends_with(d.suffix)) {
                stored = find(info->name.substr(0, info->name.size() - d.suffix.size()));
                component = d.component;
                break;
            }
    }
    FieldData data = loader(mesh, *stored, *step);
    data.info = *stored;
    data.time = *step;
    validateFieldData(mesh, data);
    if (component == -2) return data;

    FieldData derived{*info, *step, {}};
    const size_t tuples = data.values.size() / 3;
    derived.values.resize(tuples);
    for (size_t i = 0; i < tuples; ++i) {
        const float* v = &data.values[3 * i];
        derived.values[i] = component < 0 ? std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) : v[component];
    }
    return derived;
}

}  // namespace facetray::mesh
