#include "mesh/generators/generator_spec.h"

#include <charconv>

#include "mesh/mesh_error.h"

namespace facetray::mesh::generators {

GeneratorSpec::GeneratorSpec(std::string_view spec) : text_(spec) {
    if (!spec.starts_with("gen:")) fail("is not a generator spec (it must start with 'gen:')");
    spec.remove_prefix(4);
    const size_t query = spec.find('?');
    name_ = std::string(spec.substr(0, query));
    if (query == std::string_view::npos) return;
    std::string_view rest = spec.substr(query + 1);
    while (!rest.empty()) {
        const size_t amp = rest.find('&');
        const std::string_view pair = rest.substr(0, amp);
        const size_t eq = pair.find('=');
        if (eq == std::string_view::npos || eq == 0) fail("has a parameter '" + std::string(pair) + "' that is not key=value");
        const std::string key(pair.substr(0, eq));
        if (!values_.emplace(key, std::string(pair.substr(eq + 1))).second) fail("gives parameter '" + key + "' twice");
        rest = amp == std::string_view::npos ? std::string_view{} : rest.substr(amp + 1);
    }
}

void GeneratorSpec::fail(const std::string& what) const { throw MeshError(text_ + ": the spec " + what + "."); }

int64_t GeneratorSpec::integer(const std::string& key, int64_t fallback, int64_t min, int64_t max) {
    used_.insert(key);
    auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    int64_t value = 0;
    const std::string& s = it->second;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) fail("gives " + key + "=" + s + ", which is not an integer");
    if (value < min || value > max)
        fail("gives " + key + "=" + s + " outside " + std::to_string(min) + ".." + std::to_string(max));
    return value;
}

double GeneratorSpec::real(const std::string& key, double fallback, double min, double max) {
    used_.insert(key);
    auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    double value = 0;
    const std::string& s = it->second;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) fail("gives " + key + "=" + s + ", which is not a number");
    if (!(value >= min && value <= max))
        fail("gives " + key + "=" + s + " outside " + std::to_string(min) + ".." + std::to_string(max));
    return value;
}

void GeneratorSpec::rejectUnknownKeys() const {
    for (const auto& [key, value] : values_)
        if (!used_.count(key)) fail("has an unknown parameter '" + key + "' for gen:" + name_);
}

}  // namespace facetray::mesh::generators
