#include "job/generator_spec.h"

#include <charconv>
#include <stdexcept>

namespace facetray::job {

GeneratorSpec GeneratorSpec::parse(std::string_view spec) {
    if (!isGenerator(spec)) throw std::invalid_argument(std::string(spec) + ": a generator is named gen:NAME");
    GeneratorSpec result;
    result.spec_ = spec;
    std::string_view rest = spec.substr(4);
    size_t query = rest.find('?');
    result.name_ = rest.substr(0, query);
    if (result.name_.empty()) throw std::invalid_argument(result.spec_ + ": the generator has no name");
    if (query == std::string_view::npos) return result;
    std::string_view pairs = rest.substr(query + 1);
    while (!pairs.empty()) {
        size_t amp = pairs.find('&');
        std::string_view pair = pairs.substr(0, amp);
        size_t eq = pair.find('=');
        if (eq == std::string_view::npos || eq == 0)
            throw std::invalid_argument(result.spec_ + ": '" + std::string(pair) + "' is not key=value");
        result.values_[std::string(pair.substr(0, eq))] = pair.substr(eq + 1);
        pairs = amp == std::string_view::npos ? std::string_view() : pairs.substr(amp + 1);
    }
    return result;
}

long GeneratorSpec::integer(const std::string& key, long fallback, long min, long max) {
    used_[key] = true;
    auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    long value = 0;
    auto [end, error] = std::from_chars(it->second.data(), it->second.data() + it->second.size(), value);
    if (error != std::errc() || end != it->second.data() + it->second.size() || value < min || value > max)
        throw std::invalid_argument(spec_ + ": " + key + " must be a whole number from " + std::to_string(min) +
                                    " to " + std::to_string(max) + ", not '" + it->second + "'");
    return value;
}

double GeneratorSpec::number(const std::string& key, double fallback) {
    used_[key] = true;
    auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    try {
        size_t used = 0;
        double value = std::stod(it->second, &used);
        if (used == it->second.size()) return value;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(spec_ + ": " + key + " must be a number, not '" + it->second + "'");
}

void GeneratorSpec::rejectUnknownKeys() const {
    for (const auto& [key, value] : values_)
        if (!used_.count(key)) throw std::invalid_argument(spec_ + ": unknown parameter '" + key + "'");
}

}  // namespace facetray::job
