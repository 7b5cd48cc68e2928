// Legacy VTK (.vtk) UNSTRUCTURED_GRID reader: ASCII and big-endian BINARY, the 4.2 cell
// layout (one row per cell) and the 5.1 one (OFFSETS and CONNECTIVITY), point and cell
// attributes (SCALARS, VECTORS, NORMALS, FIELD, ...). Header lines are text in both.
#include <algorithm>
#include <cctype>

#include "mesh/cell_builder.h"
#include "mesh/memory_limit.h"
#include "mesh/mesh_error.h"
#include "mesh/vtk/file_bytes.h"
#include "mesh/vtk/vtk_grid.h"
#include "mesh/vtk/vtk_readers.h"
#include "mesh/vtk/vtk_values.h"

namespace facetray::mesh {

namespace {

using vtk::ScalarType;

constexpr int64_t kPolyhedron = static_cast<int64_t>(VtkCellType::Polyhedron);

bool sameWord(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// The legacy writer escapes unusual characters in names as %XX.
std::string decodeName(std::string_view name) {
    std::string result;
    for (size_t i = 0; i < name.size(); ++i) {
        if (name[i] == '%' && i + 2 < name.size() && std::isxdigit(static_cast<unsigned char>(name[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(name[i + 2]))) {
            result += static_cast<char>(std::stoi(std::string(name.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            result += name[i];
        }
    }
    return result;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class LegacyFile {
public:
    explicit LegacyFile(const std::filesystem::path& path) : name_(path.string()), content_(vtk::readFileBytes(path)) {}
    vtk::VtkGrid read();

private:
    enum class Location { None, Point, Cell };
    struct Cursor {
        size_t position = 0;
        size_t line = 1;  // the line `position` is on
    };
    using Tokens = std::vector<std::string_view>;

    [[noreturn]] void failAt(size_t line, const std::string& what) const {
        throw MeshError(name_ + ": line " + std::to_string(line) + ": " + what);
    }
    [[noreturn]] void failHeader(const std::string& what) const { failAt(headerLine_, what); }

    std::string_view rawLine();
    Tokens headerLine();
    std::string_view token();
    uint64_t count(std::string_view token, const char* what) const;
    ScalarType scalarType(std::string_view token) const;
    template <class T>
    std::vector<T> readValues(uint64_t count, ScalarType type, const std::string& what);
    void skipMetadataAfter();
    void skipMetadataBlock();
    std::vector<vtk::VtkArray>* attributeArrays(const char* keyword);
    void readAttribute(const Tokens& header);
    void readField(const Tokens& header);
    void readCells(const Tokens& header);
    void readDataSection(const Tokens& header);
    void finishCells();

    std::string name_;
    std::string content_;
    Cursor at_;
    size_t headerLine_ = 1;
    bool binary_ = false;
    vtk::VtkGrid grid_;
    bool hasPoints_ = false, hasCells_ = false, hasTypes_ = false;
    std::vector<int64_t> cellOffsets_, cellIds_;  // CELLS as read: rows, then point ids / face streams
    size_t cellsLine_ = 0;
    Location location_ = Location::None;
    uint64_t locationTuples_ = 0;
};

std::string_view LegacyFile::rawLine() {
    const size_t end = std::min(content_.find('\n', at_.position), content_.size());
    std::string_view line(content_.data() + at_.position, end - at_.position);
    at_.position = std::min(end + 1, content_.size());
    if (end < content_.size()) ++at_.line;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

// The tokens of the next non-blank line, or none at the end of the file. Leaves the cursor
// at the start of the following line, where binary data begins.
LegacyFile::Tokens LegacyFile::headerLine() {
    while (at_.position < content_.size()) {
        headerLine_ = at_.line;
        const std::string_view line = rawLine();
        Tokens tokens;
        for (size_t i = 0; i < line.size();) {
            const size_t begin = line.find_first_not_of(" \t", i);
            if (begin == std::string_view::npos) break;
            const size_t end = std::min(line.find_first_of(" \t", begin), line.size());
            tokens.push_back(line.substr(begin, end - begin));
            i = end;
        }
        if (!tokens.empty()) return tokens;
    }
    return {};
}

std::string_view LegacyFile::token() {
    while (at_.position < content_.size() && isSpace(content_[at_.position]))
        if (content_[at_.position++] == '\n') ++at_.line;
    const size_t begin = at_.position;
    while (at_.position < content_.size() && !isSpace(content_[at_.position])) ++at_.position;
    return std::string_view(content_).substr(begin, at_.position - begin);
}

uint64_t LegacyFile::count(std::string_view token, const char* what) const {
    const std::optional<int64_t> value = vtk::parseInteger(token);
    if (!value || *value < 0) failHeader(vtk::quoted(token) + " is not a valid " + what);
    return static_cast<uint64_t>(*value);
}

ScalarType LegacyFile::scalarType(std::string_view token) const {
    const std::optional<ScalarType> type = vtk::legacyScalarType(token);
    if (!type) failHeader(vtk::quoted(token) + " is not a data type this reader knows (int, float, double, ...)");
    return *type;
}

template <class T>
std::vector<T> LegacyFile::readValues(uint64_t count, ScalarType type, const std::string& what) {
    std::vector<T> values;
    if (binary_) {
        const uint64_t bytes = saturatingProduct(count, vtk::scalarSize(type));
        const size_t left = content_.size() - at_.position;
        if (bytes > left)
            failHeader(what + " needs " + std::to_string(bytes) + " bytes of binary data but the file ends after " +
                                 std::to_string(left));
        requireMemory(name_, saturatingProduct(count, sizeof(T)), what);
        const char* begin = content_.data() + at_.position;
        if (const std::optional<size_t> bad =
                vtk::decodeValues(reinterpret_cast<const uint8_t*>(begin), count, type, true, values))
            failHeader("binary value " + std::to_string(*bad) + " of " + what + " is not a whole number an index can hold");
        at_.line += static_cast<size_t>(std::count(begin, begin + bytes, '\n'));
        at_.position += bytes;
        return values;
    }
    // Each value takes at least two characters: the count in the header cannot reserve more.
    const uint64_t most = std::min<uint64_t>(count, (content_.size() - at_.position) / 2 + 1);
    requireMemory(name_, saturatingProduct(most, sizeof(T)), what);
    values.reserve(most);
    for (uint64_t i = 0; i < count; ++i) {
        const std::string_view text = token();
        if (text.empty())
            failHeader("the file ends after " + std::to_string(i) + " of the " + std::to_string(count) + " values of " + what);
        std::optional<T> value;
        if constexpr (std::is_integral_v<T>) value = vtk::parseInteger(text);
        else value = vtk::parseReal(text);
        if (!value)
            failAt(at_.line, "value " + std::to_string(i) + " of " + what + " is " + vtk::quoted(text) + ", not " +
                                 (std::is_integral_v<T> ? "an integer" : "a number"));
        values.push_back(*value);
    }
    return values;
}

// An array's METADATA block (information keys, component names) ends at a blank line.
void LegacyFile::skipMetadataAfter() {
    const Cursor before = at_;
    const size_t beforeHeader = headerLine_;
    const Tokens next = headerLine();
    if (next.empty() || !sameWord(next[0], "METADATA")) {
        at_ = before;
        headerLine_ = beforeHeader;
        return;
    }
    skipMetadataBlock();
}

// After a METADATA line: information keys and component names up to a blank line.
void LegacyFile::skipMetadataBlock() {
    while (at_.position < content_.size())
        if (rawLine().find_first_not_of(" \t") == std::string_view::npos) return;
    failHeader("the file ends inside this METADATA block, before the blank line that closes it");
}

std::vector<vtk::VtkArray>* LegacyFile::attributeArrays(const char* keyword) {
    if (location_ == Location::None) failHeader(std::string(keyword) + " comes before POINT_DATA or CELL_DATA");
    return location_ == Location::Point ? &grid_.pointArrays : &grid_.cellArrays;
}

// SCALARS, VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES, GLOBAL_IDS, PEDIGREE_IDS,
// COLOR_SCALARS: one array of the current POINT_DATA or CELL_DATA section.
void LegacyFile::readAttribute(const Tokens& header) {
    const std::string_view keyword = header[0];
    std::vector<vtk::VtkArray>* arrays = attributeArrays(std::string(keyword).c_str());
    if (header.size() < 3) failHeader(std::string(keyword) + " needs a name and a data type");
    vtk::VtkArray array{decodeName(header[1]), 1, {}};
    ScalarType type = ScalarType::Float32;
    if (sameWord(keyword, "COLOR_SCALARS")) {
        array.components = static_cast<int>(count(header[2], "component count"));
        type = binary_ ? ScalarType::UInt8 : ScalarType::Float32;
    } else if (sameWord(keyword, "TEXTURE_COORDINATES")) {
        if (header.size() < 4) failHeader("TEXTURE_COORDINATES needs a name, a dimension and a data type");
        array.components = static_cast<int>(count(header[2], "dimension"));
        type = scalarType(header[3]);
    } else {
        type = scalarType(header[2]);
        if (sameWord(keyword, "SCALARS") && header.size() > 3) array.components = static_cast<int>(count(header[3], "component count"));
        if (sameWord(keyword, "VECTORS") || sameWord(keyword, "NORMALS")) array.components = 3;
        if (sameWord(keyword, "TENSORS")) array.components = 9;
        if (sameWord(keyword, "TENSORS6")) array.components = 6;
    }
    if (array.components < 1 || array.components > 9) failHeader(std::string(keyword) + " has an invalid component count");
    if (sameWord(keyword, "SCALARS")) {
        // A LOOKUP_TABLE line names the table the scalars map through; it may be left out.
        const Cursor before = at_;
        const size_t beforeHeader = headerLine_;
        const Tokens next = headerLine();
        if (next.empty() || !sameWord(next[0], "LOOKUP_TABLE")) {
            at_ = before;
            headerLine_ = beforeHeader;
        }
    }
    array.values = readValues<double>(saturatingProduct(locationTuples_, uint64_t(array.components)), type,
                                      std::string(keyword) + " '" + array.name + "'");
    arrays->push_back(std::move(array));
    skipMetadataAfter();
}

// FIELD name n: n arrays "name components tuples type" each followed by its values.
void LegacyFile::readField(const Tokens& header) {
    if (header.size() < 3) failHeader("FIELD needs a name and an array count");
    const uint64_t arrayCount = count(header[2], "array count");
    for (uint64_t a = 0; a < arrayCount; ++a) {
        const Tokens line = headerLine();
        if (line.empty()) failAt(at_.line, "the file ends before array " + std::to_string(a) + " of FIELD " + std::string(header[1]));
        if (line.size() == 1 && line[0] == "NULL_ARRAY") continue;
        if (line.size() < 4) failHeader("a FIELD array needs a name, components, tuples and a data type");
        vtk::VtkArray array{decodeName(line[0]), static_cast<int>(count(line[1], "component count")), {}};
        const uint64_t tuples = count(line[2], "tuple count");
        const ScalarType type = scalarType(line[3]);
        if (location_ != Location::None && tuples != locationTuples_)
            failHeader("FIELD array '" + array.name + "' has " + std::to_string(tuples) + " tuples but its section has " +
                       std::to_string(locationTuples_));
        array.values = readValues<double>(saturatingProduct(tuples, uint64_t(array.components)), type, "FIELD array '" + array.name + "'");
        // Field data of the data set itself (before POINT_DATA / CELL_DATA) is not a field.
        if (location_ != Location::None) attributeArrays("FIELD")->push_back(std::move(array));
        skipMetadataAfter();
    }
}

void LegacyFile::readCells(const Tokens& header) {
    if (header.size() < 3) failHeader("CELLS needs two counts");
    cellsLine_ = headerLine_;
    const uint64_t first = count(header[1], "cell count"), second = count(header[2], "size");
    const Cursor before = at_;
    const size_t beforeHeader = headerLine_;
    const Tokens next = headerLine();
    if (!next.empty() && sameWord(next[0], "OFFSETS")) {
        // 5.1: CELLS offsets connectivity, then OFFSETS type / values, CONNECTIVITY type / values.
        if (next.size() < 2) failHeader("OFFSETS needs a data type");
        if (first == 0) failHeader("CELLS needs at least one offset");
        cellOffsets_ = readValues<int64_t>(first, scalarType(next[1]), "OFFSETS");
        const Tokens connectivity = headerLine();
        if (connectivity.size() < 2 || !sameWord(connectivity[0], "CONNECTIVITY"))
            failHeader("CONNECTIVITY with a data type must follow the OFFSETS");
        cellIds_ = readValues<int64_t>(second, scalarType(connectivity[1]), "CONNECTIVITY");
        if (cellOffsets_.front() != 0 || cellOffsets_.back() != int64_t(second))
            failAt(cellsLine_, "the OFFSETS run from " + std::to_string(cellOffsets_.front()) + " to " +
                                   std::to_string(cellOffsets_.back()) + ", not from 0 to the " + std::to_string(second) +
                                   " CONNECTIVITY entries");
    } else {
        // 4.2 and older: CELLS cells size, then per cell its point count and ids.
        at_ = before;
        headerLine_ = beforeHeader;
        const std::vector<int64_t> rows = readValues<int64_t>(second, ScalarType::Int32, "CELLS");
        cellOffsets_.assign(1, 0);
        size_t at = 0;
        for (uint64_t c = 0; c < first; ++c) {
            if (at >= rows.size())
                failAt(cellsLine_, "CELLS lists " + std::to_string(first) + " cells but its " + std::to_string(second) +
                                       " entries end after " + std::to_string(c));
            const int64_t size = rows[at++];
            if (size < 0 || uint64_t(size) > rows.size() - at)
                failAt(cellsLine_, "cell " + std::to_string(c) + " claims " + std::to_string(size) +
                                       " entries but only " + std::to_string(rows.size() - at) + " remain");
            cellIds_.insert(cellIds_.end(), rows.begin() + at, rows.begin() + at + size);
            cellOffsets_.push_back(static_cast<int64_t>(cellIds_.size()));
            at += static_cast<size_t>(size);
        }
        if (at != rows.size())
            failAt(cellsLine_, "CELLS has " + std::to_string(rows.size()) + " entries but its " + std::to_string(first) +
                                   " cells use " + std::to_string(at));
    }
    hasCells_ = true;
}

void LegacyFile::readDataSection(const Tokens& header) {
    const std::string_view keyword = header[0];
    if (header.size() < 2) failHeader(std::string(keyword) + " needs a count");
    const uint64_t tuples = count(header[1], "count");
    const bool points = sameWord(keyword, "POINT_DATA");
    const uint64_t expected = points ? grid_.points.size() : grid_.cellTypes.size();
    if ((points ? hasPoints_ : hasTypes_) && tuples != expected)
        failHeader(std::string(keyword) + " has " + std::to_string(tuples) + " tuples but the file has " +
                   std::to_string(expected) + (points ? " points" : " cells"));
    location_ = points ? Location::Point : Location::Cell;
    locationTuples_ = tuples;
}

// A polyhedron's CELLS row is its face stream; other cells' rows are their point ids.
void LegacyFile::finishCells() {
    if (!hasPoints_) throw MeshError(name_ + ": has no POINTS section");
    if (!hasCells_) throw MeshError(name_ + ": has no CELLS section");
    if (!hasTypes_) throw MeshError(name_ + ": has no CELL_TYPES section");
    const size_t cells = grid_.cellTypes.size();
    if (cellOffsets_.size() != cells + 1)
        failAt(cellsLine_, "CELLS describes " + std::to_string(cellOffsets_.size() - 1) + " cells but CELL_TYPES lists " +
                               std::to_string(cells));
    grid_.cellOffsets = cellOffsets_;
    grid_.connectivity = std::move(cellIds_);
    grid_.faceStreamOffsets.assign(1, 0);
    for (size_t c = 0; c < cells; ++c) {
        if (grid_.cellTypes[c] == kPolyhedron && grid_.cellOffsets[c] >= 0 && grid_.cellOffsets[c] <= grid_.cellOffsets[c + 1] &&
            uint64_t(grid_.cellOffsets[c + 1]) <= grid_.connectivity.size())
            grid_.faceStream.insert(grid_.faceStream.end(), grid_.connectivity.begin() + grid_.cellOffsets[c],
                                    grid_.connectivity.begin() + grid_.cellOffsets[c + 1]);
        grid_.faceStreamOffsets.push_back(static_cast<int64_t>(grid_.faceStream.size()));
    }
}

vtk::VtkGrid LegacyFile::read() {
    const std::string_view magic = rawLine();
    if (magic.substr(0, 14) != "# vtk DataFile")
        throw MeshError(name_ + ": line 1: is not a legacy VTK file (it does not start with '# vtk DataFile')");
    rawLine();  // title
    const Tokens format = headerLine();
    if (format.empty() || !(sameWord(format[0], "ASCII") || sameWord(format[0], "BINARY")))
        failHeader("the file type must be ASCII or BINARY");
    binary_ = sameWord(format[0], "BINARY");
    const Tokens dataset = headerLine();
    if (dataset.size() < 2 || !sameWord(dataset[0], "DATASET"))
        failHeader("a DATASET line must follow the file type");
    if (!sameWord(dataset[1], "UNSTRUCTURED_GRID"))
        failHeader("the data set is " + vtk::quoted(dataset[1]) + ", not UNSTRUCTURED_GRID");

    for (Tokens header = headerLine(); !header.empty(); header = headerLine()) {
        const std::string_view keyword = header[0];
        if (sameWord(keyword, "POINTS")) {
            if (header.size() < 3) failHeader("POINTS needs a count and a data type");
            const uint64_t points = count(header[1], "point count");
            const std::vector<double> xyz = readValues<double>(saturatingProduct(points, 3), scalarType(header[2]), "POINTS");
            for (uint64_t p = 0; p < points; ++p) grid_.points.emplace_back(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
            hasPoints_ = true;
            skipMetadataAfter();
        } else if (sameWord(keyword, "CELLS")) {
            readCells(header);
        } else if (sameWord(keyword, "CELL_TYPES")) {
            if (header.size() < 2) failHeader("CELL_TYPES needs a count");
            grid_.cellTypes = readValues<int64_t>(count(header[1], "cell count"), ScalarType::Int32, "CELL_TYPES");
            hasTypes_ = true;
        } else if (sameWord(keyword, "POINT_DATA") || sameWord(keyword, "CELL_DATA")) {
            readDataSection(header);
        } else if (sameWord(keyword, "FIELD")) {
            readField(header);
        } else if (sameWord(keyword, "LOOKUP_TABLE")) {
            // A colour table definition: size RGBA entries, bytes in binary files.
            if (header.size() < 3) failHeader("LOOKUP_TABLE needs a name and a size");
            readValues<double>(saturatingProduct(count(header[2], "size"), 4), binary_ ? ScalarType::UInt8 : ScalarType::Float32, "LOOKUP_TABLE");
        } else if (sameWord(keyword, "METADATA")) {
            skipMetadataBlock();
        } else if (sameWord(keyword, "SCALARS") || sameWord(keyword, "VECTORS") || sameWord(keyword, "NORMALS") ||
                   sameWord(keyword, "TENSORS") || sameWord(keyword, "TENSORS6") || sameWord(keyword, "TEXTURE_COORDINATES") ||
                   sameWord(keyword, "GLOBAL_IDS") || sameWord(keyword, "PEDIGREE_IDS") || sameWord(keyword, "COLOR_SCALARS")) {
            readAttribute(header);
        } else {
            failHeader(vtk::quoted(keyword) + " is not a section of a legacy VTK unstructured grid");
        }
    }
    finishCells();
    for (auto [arrays, tuples, what] : {std::tuple{&grid_.pointArrays, grid_.points.size(), "points"},
                                        std::tuple{&grid_.cellArrays, grid_.cellTypes.size(), "cells"}})
        for (const vtk::VtkArray& array : *arrays)
            if (array.values.size() != tuples * size_t(array.components))
                throw MeshError(name_ + ": array '" + array.name + "' has " + std::to_string(array.values.size() / array.components) +
                                " tuples but the file has " + std::to_string(tuples) + " " + what);
    return std::move(grid_);
}

}  // namespace

Mesh readLegacyVtk(const std::filesystem::path& path) {
    LegacyFile file(path);
    return vtk::buildMesh(file.read(), path.string());
}

}  // namespace facetray::mesh
