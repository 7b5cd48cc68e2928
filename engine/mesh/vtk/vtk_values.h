// Numbers as VTK stores them: the scalar types of its arrays, decoded from bytes of either
// byte order, or parsed from text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facetray::mesh::vtk {

enum class ScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

size_t scalarSize(ScalarType type);
bool isInteger(ScalarType type);

// XML type names: "Int32", "Float64", ...
std::optional<ScalarType> xmlScalarType(std::string_view name);
// Legacy type names: "int", "float", "vtktypeint64", "unsigned_char", ...
std::optional<ScalarType> legacyScalarType(std::string_view name);

// count values of `type` from `bytes` (which must hold count * scalarSize(type)). For an
// integer T, the index of the first value that is not a whole number within int64_t's range
// (a fraction, NaN, 1e27, an unsigned value past 2^63): decoding stops there.
template <class T>
std::optional<size_t> decodeValues(const uint8_t* bytes, size_t count, ScalarType type, bool bigEndian,
                                   std::vector<T>& out);

// One number from text: an integer for int64_t, any floating-point notation for double
// (also "nan", "inf"); nothing if the text is not one.
std::optional<int64_t> parseInteger(std::string_view token);
std::optional<double> parseReal(std::string_view token);

// A token from a file as an error message may quote it: at most 24 characters, other than
// printable ASCII shown as '?'.
std::string quoted(std::string_view token);

}  // namespace facetray::mesh::vtk
