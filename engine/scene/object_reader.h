// Reads one JSON object of a scene file, remembering which keys were used, so that
// anything left over is reported; every section parser of a scene file shares it.
#pragma once

#include <array>
#include <cmath>
#include <set>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace facetray::scene {

// Walks one JSON object, remembering which keys were used, so that anything left over
// (a typo, a key from another program) is reported instead of silently ignored.
class ObjectReader {
public:
    using json = nlohmann::json;

    ObjectReader(const json& object, std::string path, const std::string& origin)
        : object_(object), path_(std::move(path)), origin_(origin) {
        if (!object.is_object()) fail(path_.empty() ? "the scene must be a JSON object" : "must be an object");
    }

    bool has(const char* key) const { return object_.contains(key); }

    const json& get(const char* key) {
        used_.insert(key);
        return object_.at(key);
    }

    [[noreturn]] void fail(const std::string& what, const char* key = nullptr) const {
        std::string where = key ? keyPath(key) : path_;
        throw SceneError(origin_ + ": " + (where.empty() ? "" : "key '" + where + "' ") + what);
    }

    const std::string& origin() const { return origin_; }
    std::string keyPath(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

    ObjectReader child(const char* key) { return ObjectReader(get(key), keyPath(key), origin_); }

    double number(const char* key) {
        const json& v = get(key);
        if (!v.is_number()) fail("must be a number", key);
        double d = v.get<double>();
        if (!std::isfinite(d)) fail("must be finite", key);
        return d;
    }

    bool boolean(const char* key) {
        const json& v = get(key);
        if (!v.is_boolean()) fail("must be true or false", key);
        return v.get<bool>();
    }

    // A non-empty array of objects, each named by its index in errors ("doi.features[1]").
    std::vector<ObjectReader> objects(const char* key) {
        const json& v = get(key);
        if (!v.is_array() || v.empty()) fail("must be a non-empty array of objects", key);
        std::vector<ObjectReader> out;
        for (size_t i = 0; i < v.size(); ++i) out.emplace_back(v[i], keyPath(key) + "[" + std::to_string(i) + "]", origin_);
        return out;
    }

    std::string string(const char* key) {
        const json& v = get(key);
        if (!v.is_string()) fail("must be a string", key);
        return v.get<std::string>();
    }

    // A fixed-length array of numbers.
    template <size_t N>
    std::array<double, N> numbers(const char* key) {
        const json& v = get(key);
        if (!v.is_array() || v.size() != N) fail("must be an array of " + std::to_string(N) + " numbers", key);
        std::array<double, N> out{};
        for (size_t i = 0; i < N; ++i) {
            if (!v[i].is_number()) fail("must be an array of " + std::to_string(N) + " numbers", key);
            out[i] = v[i].get<double>();
        }
        return out;
    }

    glm::vec3 vec3(const char* key) {
        auto a = numbers<3>(key);
        return glm::vec3(float(a[0]), float(a[1]), float(a[2]));
    }

    // A string naming one of `options`; anything else is an error listing them.
    template <typename E>
    E choice(const char* key, std::initializer_list<std::pair<const char*, E>> options) {
        const std::string value = string(key);
        std::string names;
        for (const auto& [name, option] : options) {
            if (value == name) return option;
            names += std::string(names.empty() ? "" : ", ") + name;
        }
        fail("must be one of " + names, key);
    }

    // Rows of numbers, each `width` long (transfer function control points).
    std::vector<std::vector<double>> rows(const char* key, size_t width) {
        const json& v = get(key);
        std::string shape = "must be an array of [" + std::string(width == 4 ? "x, r, g, b" : "x, a") + "] rows";
        if (!v.is_array() || v.empty()) fail(shape, key);
        std::vector<std::vector<double>> out;
        for (const json& row : v) {
            if (!row.is_array() || row.size() != width) fail(shape, key);
            std::vector<double> values;
            for (const json& x : row) {
                if (!x.is_number()) fail(shape, key);
                values.push_back(x.get<double>());
            }
            out.push_back(std::move(values));
        }
        return out;
    }

    void rejectUnknownKeys() const {
        for (const auto& [key, value] : object_.items())
            if (!used_.count(key)) fail("is not a known scene key", key.c_str());
    }

private:
    const json& object_;
    std::string path_;
    const std::string& origin_;
    std::set<std::string> used_;
};

}  // namespace facetray::scene
