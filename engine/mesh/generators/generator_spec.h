// A parsed "gen:NAME?key=value&..." spec with typed, range-checked parameter access.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <string_view>

namespace facetray::mesh::generators {

class GeneratorSpec {
public:
    explicit GeneratorSpec(std::string_view spec);

    const std::string& text() const { return text_; }
    const std::string& name() const { return name_; }

    int64_t integer(const std::string& key, int64_t fallback, int64_t min, int64_t max);
    double real(const std::string& key, double fallback, double min, double max);
    // Throws for keys no accessor asked for (call after reading every parameter).
    void rejectUnknownKeys() const;

private:
    [[noreturn]] void fail(const std::string& what) const;

    std::string text_;
    std::string name_;
    std::map<std::string, std::string> values_;
    std::set<std::string> used_;
};

}  // namespace facetray::mesh::generators
