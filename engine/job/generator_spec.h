// "gen:NAME?key=value&key=value": how scenes and the command line name built-in data.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace facetray::job {

class GeneratorSpec {
public:
    // Throws std::invalid_argument naming the spec when it is not of that form.
    static GeneratorSpec parse(std::string_view spec);
    static bool isGenerator(std::string_view spec) { return spec.rfind("gen:", 0) == 0; }

    const std::string& name() const { return name_; }
    // The value of `key` as a whole number in [min, max], or `fallback` when absent.
    long integer(const std::string& key, long fallback, long min, long max);
    double number(const std::string& key, double fallback);
    // Throws std::invalid_argument for a key no getter asked for (a typo, say).
    void rejectUnknownKeys() const;

private:
    std::string spec_;
    std::string name_;
    std::map<std::string, std::string> values_;
    std::map<std::string, bool> used_;
};

}  // namespace facetray::job
