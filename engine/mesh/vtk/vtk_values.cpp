#include "mesh/vtk/vtk_values.h"

#include <charconv>
#include <cstring>
#include <limits>
#include <type_traits>

namespace facetray::mesh::vtk {

size_t scalarSize(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
        case ScalarType::UInt8: return 1;
        case ScalarType::Int16:
        case ScalarType::UInt16: return 2;
        case ScalarType::Int32:
        case ScalarType::UInt32:
        case ScalarType::Float32: return 4;
        default: return 8;
    }
}

bool isInteger(ScalarType type) { return type != ScalarType::Float32 && type != ScalarType::Float64; }

std::optional<ScalarType> xmlScalarType(std::string_view name) {
    static constexpr std::pair<std::string_view, ScalarType> kNames[] = {
        {"Int8", ScalarType::Int8},       {"UInt8", ScalarType::UInt8},     {"Int16", ScalarType::Int16},
        {"UInt16", ScalarType::UInt16},   {"Int32", ScalarType::Int32},     {"UInt32", ScalarType::UInt32},
        {"Int64", ScalarType::Int64},     {"UInt64", ScalarType::UInt64},   {"Float32", ScalarType::Float32},
        {"Float64", ScalarType::Float64}, {"Char", ScalarType::Int8},       {"UChar", ScalarType::UInt8}};
    for (const auto& [text, type] : kNames)
        if (text == name) return type;
    return std::nullopt;
}

std::optional<ScalarType> legacyScalarType(std::string_view name) {
    static constexpr std::pair<std::string_view, ScalarType> kNames[] = {
        {"char", ScalarType::Int8},           {"signed_char", ScalarType::Int8},     {"unsigned_char", ScalarType::UInt8},
        {"short", ScalarType::Int16},         {"unsigned_short", ScalarType::UInt16}, {"int", ScalarType::Int32},
        {"unsigned_int", ScalarType::UInt32}, {"long", ScalarType::Int64},           {"unsigned_long", ScalarType::UInt64},
        {"vtktypeint64", ScalarType::Int64},  {"vtktypeuint64", ScalarType::UInt64}, {"vtkidtype", ScalarType::Int64},
        {"float", ScalarType::Float32},       {"double", ScalarType::Float64}};
    for (const auto& [text, type] : kNames)
        if (text.size() == name.size() && std::equal(text.begin(), text.end(), name.begin(), [](char a, char b) {
                return a == (b >= 'A' && b <= 'Z' ? char(b - 'A' + 'a') : b);
            }))
            return type;
    return std::nullopt;
}

namespace {

// Whether `value` is a whole number an int64_t holds: a converted value outside that range
// (or NaN) is undefined behaviour, and a fraction would be silently cut.
template <class Stored>
bool holdsWholeInt64(Stored value) {
    if constexpr (std::is_floating_point_v<Stored>)
        return value >= -0x1p63 && value < 0x1p63 && value == static_cast<Stored>(static_cast<int64_t>(value));
    else if constexpr (std::is_same_v<Stored, uint64_t>)
        return value <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max());
    else
        return true;
}

template <class Stored, class T>
std::optional<size_t> decodeAs(const uint8_t* bytes, size_t count, bool bigEndian, std::vector<T>& out) {
    out.reserve(out.size() + count);
    uint8_t buffer[sizeof(Stored)];
    for (size_t i = 0; i < count; ++i, bytes += sizeof(Stored)) {
        for (size_t k = 0; k < sizeof(Stored); ++k) buffer[k] = bytes[bigEndian ? sizeof(Stored) - 1 - k : k];
        Stored value;
        std::memcpy(&value, buffer, sizeof(Stored));
        if constexpr (std::is_integral_v<T>)
            if (!holdsWholeInt64(value)) return i;
        out.push_back(static_cast<T>(value));
    }
    return std::nullopt;
}

}  // namespace

template <class T>
std::optional<size_t> decodeValues(const uint8_t* bytes, size_t count, ScalarType type, bool bigEndian,
                                   std::vector<T>& out) {
    switch (type) {
        case ScalarType::Int8: return decodeAs<int8_t>(bytes, count, bigEndian, out);
        case ScalarType::UInt8: return decodeAs<uint8_t>(bytes, count, bigEndian, out);
        case ScalarType::Int16: return decodeAs<int16_t>(bytes, count, bigEndian, out);
        case ScalarType::UInt16: return decodeAs<uint16_t>(bytes, count, bigEndian, out);
        case ScalarType::Int32: return decodeAs<int32_t>(bytes, count, bigEndian, out);
        case ScalarType::UInt32: return decodeAs<uint32_t>(bytes, count, bigEndian, out);
        case ScalarType::Int64: return decodeAs<int64_t>(bytes, count, bigEndian, out);
        case ScalarType::UInt64: return decodeAs<uint64_t>(bytes, count, bigEndian, out);
        case ScalarType::Float32: return decodeAs<float>(bytes, count, bigEndian, out);
        case ScalarType::Float64: return decodeAs<double>(bytes, count, bigEndian, out);
    }
    return std::nullopt;
}

template std::optional<size_t> decodeValues<double>(const uint8_t*, size_t, ScalarType, bool, std::vector<double>&);
template std::optional<size_t> decodeValues<int64_t>(const uint8_t*, size_t, ScalarType, bool, std::vector<int64_t>&);

std::optional<int64_t> parseInteger(std::string_view token) {
    int64_t value = 0;
    const char* begin = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);
    const auto [end, error] = std::from_chars(begin, token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return value;
}

std::optional<double> parseReal(std::string_view token) {
    double value = 0;
    const char* begin = token.data() + (token.size() > 1 && token[0] == '+' ? 1 : 0);
    const auto [end, error] = std::from_chars(begin, token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return value;
}

std::string quoted(std::string_view token) {
    std::string text = "'";
    for (char c : token.substr(0, 24)) text += c >= 32 && c < 127 ? c : '?';
    return text + (token.size() > 24 ? "...'" : "'");
}

}  // namespace facetray::mesh::vtk
