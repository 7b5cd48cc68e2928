// VTK XML unstructured grid (.vtu) reader on tinyxml2 and zlib.
#include <cstring>
#include <map>

#include <tinyxml2.h>

#include "mesh/cell_builder.h"
#include "mesh/memory_limit.h"
#include "mesh/mesh_error.h"
#include "mesh/vtk/file_bytes.h"
#include "mesh/vtk/vtk_grid.h"
#include "mesh/vtk/vtk_readers.h"
#include "mesh/vtk/vtk_values.h"
#include "mesh/vtk/vtu_data.h"

namespace facetray::mesh {

namespace {

using tinyxml2::XMLElement;
using vtk::ScalarType;

constexpr int64_t kPolyhedron = static_cast<int64_t>(VtkCellType::Polyhedron);

class VtuFile {
public:
    explicit VtuFile(const std::filesystem::path& path);
    vtk::VtkGrid read();

private:
    [[noreturn]] void fail(const XMLElement* element, const std::string& what) const {
        throw MeshError(name_ + ": line " + std::to_string(element->GetLineNum()) + ": " + what);
    }
    std::string arrayLabel(const XMLElement* array) const {
        const char* name = array->Attribute("Name");
        return std::string("DataArray '") + (name ? name : "") + "'";
    }
    const XMLElement* child(const XMLElement* parent, const char* name) const;
    uint64_t countAttribute(const XMLElement* element, const char* name) const;
    int components(const XMLElement* array) const;
    std::optional<ScalarType> scalarType(const XMLElement* array) const;
    template <class T>
    std::vector<T> readArray(const XMLElement* array, std::optional<uint64_t> expectedCount) const;
    std::vector<uint8_t> binaryBytes(const XMLElement* array) const;
    void readArrays(const XMLElement* piece, const char* section, uint64_t tuples, std::vector<vtk::VtkArray>& into,
                    bool firstPiece) const;
    void readPiece(const XMLElement* piece, vtk::VtkGrid& grid, bool firstPiece) const;

    std::string name_;
    std::string content_;
    tinyxml2::XMLDocument document_;
    vtk::BinaryLayout layout_;
    std::string_view appended_;
    bool appendedBase64_ = false;
    bool hasAppended_ = false;
};

VtuFile::VtuFile(const std::filesystem::path& path) : name_(path.string()), content_(vtk::readFileBytes(path)) {
    // Appended raw data is not XML: parse only what precedes <AppendedData>, closed by hand.
    std::string xml;
    const size_t appendedTag = content_.find("<AppendedData");
    if (appendedTag != std::string::npos) {
        const size_t tagEnd = content_.find('>', appendedTag);
        const size_t underscore = tagEnd == std::string::npos ? tagEnd : content_.find('_', tagEnd);
        if (underscore == std::string::npos)
            throw MeshError(name_ + ": its AppendedData element is cut short before the '_' that starts the data");
        tinyxml2::XMLDocument tag;
        const std::string tagText = content_.substr(appendedTag, tagEnd + 1 - appendedTag) + "</AppendedData>";
        const char* encoding = tag.Parse(tagText.c_str()) == tinyxml2::XML_SUCCESS ? tag.RootElement()->Attribute("encoding") : nullptr;
        if (!encoding || (std::strcmp(encoding, "raw") != 0 && std::strcmp(encoding, "base64") != 0))
            throw MeshError(name_ + ": its AppendedData element has encoding '" + (encoding ? encoding : "") +
                            "', not 'raw' or 'base64'");
        hasAppended_ = true;
        appendedBase64_ = std::strcmp(encoding, "base64") == 0;
        appended_ = std::string_view(content_).substr(underscore + 1);
        if (appendedBase64_) appended_ = appended_.substr(0, appended_.find('<'));
        xml = content_.substr(0, appendedTag) + "</VTKFile>";
    }
    const std::string& text = hasAppended_ ? xml : content_;
    if (document_.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
        throw MeshError(name_ + ": line " + std::to_string(document_.ErrorLineNum()) + ": is not well-formed XML (" +
                        document_.ErrorName() + "); the file may be truncated or damaged");
}

const XMLElement* VtuFile::child(const XMLElement* parent, const char* name) const {
    const XMLElement* element = parent->FirstChildElement(name);
    if (!element) fail(parent, std::string("the ") + parent->Name() + " element has no " + name + " element");
    return element;
}

uint64_t VtuFile::countAttribute(const XMLElement* element, const char* name) const {
    int64_t value = -1;
    if (element->QueryInt64Attribute(name, &value) != tinyxml2::XML_SUCCESS || value < 0)
        fail(element, std::string("the ") + element->Name() + " element has no valid " + name + " attribute");
    return static_cast<uint64_t>(value);
}

int VtuFile::components(const XMLElement* array) const {
    int value = 1;
    const tinyxml2::XMLError status = array->QueryIntAttribute("NumberOfComponents", &value);
    if ((status != tinyxml2::XML_SUCCESS && status != tinyxml2::XML_NO_ATTRIBUTE) || value < 1)
        fail(array, arrayLabel(array) + " has an invalid NumberOfComponents");
    return value;
}

std::optional<ScalarType> VtuFile::scalarType(const XMLElement* array) const {
    const char* type = array->Attribute("type");
    return type ? vtk::xmlScalarType(type) : std::nullopt;
}

std::vector<uint8_t> VtuFile::binaryBytes(const XMLElement* array) const {
    const std::string format = array->Attribute("format") ? array->Attribute("format") : "";
    try {
        if (format == "binary") {
            const char* text = array->GetText();
            vtk::ByteSource source = vtk::ByteSource::base64(text ? text : "");
            return vtk::readBinaryBlock(source, layout_);
        }
        uint64_t offset = 0;
        if (array->QueryUnsigned64Attribute("offset", &offset) != tinyxml2::XML_SUCCESS)
            fail(array, arrayLabel(array) + " is appended but has no valid offset attribute");
        if (!hasAppended_) fail(array, arrayLabel(array) + " is appended but the file has no AppendedData element");
        if (offset > appended_.size())
            fail(array, arrayLabel(array) + " has offset " + std::to_string(offset) + " beyond the " +
                            std::to_string(appended_.size()) + " bytes of appended data");
        vtk::ByteSource source = appendedBase64_ ? vtk::ByteSource::base64(appended_.substr(offset))
                                                 : vtk::ByteSource::raw(appended_.substr(offset));
        return vtk::readBinaryBlock(source, layout_);
    } catch (const MeshError&) {
        throw;
    } catch (const std::runtime_error& e) {
        fail(array, arrayLabel(array) + " (" + format + "): " + e.what());
    }
}

template <class T>
std::vector<T> VtuFile::readArray(const XMLElement* array, std::optional<uint64_t> expectedCount) const {
    const std::optional<ScalarType> type = scalarType(array);
    if (!type)
        fail(array, arrayLabel(array) + " has type " + vtk::quoted(array->Attribute("type") ? array->Attribute("type") : "") +
                        ", which is not a numeric type");
    const std::string format = array->Attribute("format") ? array->Attribute("format") : "";
    std::vector<T> values;
    if (format == "ascii") {
        const char* text = array->GetText();
        std::string_view rest = text ? text : "";
        // Each value takes at least two characters: the count in the header cannot reserve more.
        if (expectedCount) values.reserve(std::min<uint64_t>(*expectedCount, rest.size() / 2 + 1));
        while (true) {
            const size_t begin = rest.find_first_not_of(" \t\r\n");
            if (begin == std::string_view::npos) break;
            const size_t end = std::min(rest.find_first_of(" \t\r\n", begin), rest.size());
            const std::string_view token = rest.substr(begin, end - begin);
            const std::optional<T> value = [&]() -> std::optional<T> {
                if constexpr (std::is_integral_v<T>) return vtk::parseInteger(token);
                else return vtk::parseReal(token);
            }();
            if (!value)
                fail(array, arrayLabel(array) + ": value " + std::to_string(values.size()) + " is " + vtk::quoted(token) + ", not " + (std::is_integral_v<T> ? "an integer" : "a number"));
            values.push_back(*value);
            rest = rest.substr(end);
        }
    } else if (format == "binary" || format == "appended") {
        const std::vector<uint8_t> bytes = binaryBytes(array);
        const size_t size = vtk::scalarSize(*type);
        if (bytes.size() % size != 0)
            fail(array, arrayLabel(array) + " holds " + std::to_string(bytes.size()) + " bytes, not a whole number of " +
                            array->Attribute("type") + " values");
        if (const std::optional<size_t> bad =
                vtk::decodeValues(bytes.data(), bytes.size() / size, *type, layout_.bigEndian, values))
            fail(array, arrayLabel(array) + ": value " + std::to_string(*bad) + " is not a whole number an index can hold");
    } else {
        fail(array, arrayLabel(array) + " has format '" + format + "', not ascii, binary or appended");
    }
    if (expectedCount && values.size() != *expectedCount)
        fail(array, arrayLabel(array) + " has " + std::to_string(values.size()) + " values but " +
                        std::to_string(*expectedCount) + " are expected");
    return values;
}

// Offsets the point ids in one polyhedron's face stream by `base` (for pieces after the
// first); a malformed stream is left for buildMesh to report.
void offsetFaceStream(std::vector<int64_t>& stream, size_t begin, size_t end, int64_t base) {
    if (begin >= end) return;
    size_t at = begin + 1;
    for (int64_t f = 0; f < stream[begin] && at < end; ++f) {
        const int64_t size = stream[at++];
        for (int64_t k = 0; k < size && at < end; ++k) stream[at++] += base;
    }
}

void VtuFile::readArrays(const XMLElement* piece, const char* section, uint64_t tuples, std::vector<vtk::VtkArray>& into,
                         bool firstPiece) const {
    const XMLElement* data = piece->FirstChildElement(section);
    size_t index = 0;
    for (const XMLElement* array = data ? data->FirstChildElement("DataArray") : nullptr; array;
         array = array->NextSiblingElement("DataArray")) {
        if (!scalarType(array)) continue;  // strings and bits are not fields
        const int comps = components(array);
        const char* name = array->Attribute("Name");
        if (firstPiece) {
            into.push_back({name ? name : "array" + std::to_string(into.size()), comps, {}});
        } else if (index >= into.size() || into[index].name != (name ? name : into[index].name) || into[index].components != comps) {
            fail(array, arrayLabel(array) + " does not match the arrays of the first piece");
        }
        std::vector<double> values = readArray<double>(array, saturatingProduct(tuples, uint64_t(comps)));
        std::vector<double>& target = into[index++].values;
        target.insert(target.end(), values.begin(), values.end());
    }
    if (index != into.size())
        fail(piece, std::string("this piece's ") + section + " lacks arrays the first piece has");
}

void VtuFile::readPiece(const XMLElement* piece, vtk::VtkGrid& grid, bool firstPiece) const {
    const uint64_t pointCount = countAttribute(piece, "NumberOfPoints");
    const uint64_t cellCount = countAttribute(piece, "NumberOfCells");
    if (!memoryLimitExcess(meshBytesAtLeast(pointCount, cellCount), "").empty())
        fail(piece, memoryLimitExcess(meshBytesAtLeast(pointCount, cellCount), "a mesh of " + std::to_string(pointCount) +
                                                                            " points and " + std::to_string(cellCount) + " cells"));
    const int64_t pointBase = static_cast<int64_t>(grid.points.size());

    const XMLElement* pointArray = child(child(piece, "Points"), "DataArray");
    if (components(pointArray) != 3) fail(pointArray, "the Points array does not have 3 components");
    const std::vector<double> xyz = readArray<double>(pointArray, saturatingProduct(pointCount, 3));
    grid.points.reserve(grid.points.size() + pointCount);
    for (size_t p = 0; p < pointCount; ++p) grid.points.emplace_back(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);

    const XMLElement* cells = child(piece, "Cells");
    std::map<std::string, const XMLElement*> cellArrays;
    for (const XMLElement* a = cells->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
        if (a->Attribute("Name")) cellArrays[a->Attribute("Name")] = a;
    auto cellArray = [&](const char* name) {
        if (!cellArrays.count(name)) fail(cells, std::string("the Cells element has no DataArray named '") + name + "'");
        return cellArrays.at(name);
    };
    const std::vector<int64_t> offsets = readArray<int64_t>(cellArray("offsets"), cellCount);
    const std::vector<int64_t> types = readArray<int64_t>(cellArray("types"), cellCount);
    const XMLElement* connectivityArray = cellArray("connectivity");
    std::vector<int64_t> connectivity = readArray<int64_t>(connectivityArray, std::nullopt);
    const int64_t connectivityBase = static_cast<int64_t>(grid.connectivity.size());
    int64_t previous = 0;
    for (size_t c = 0; c < cellCount; ++c) {
        if (offsets[c] < previous || static_cast<uint64_t>(offsets[c]) > connectivity.size())
            fail(cellArray("offsets"), "offsets entry " + std::to_string(c) + " is " + std::to_string(offsets[c]) +
                                           ", not between the previous offset " + std::to_string(previous) +
                                           " and the connectivity size " + std::to_string(connectivity.size()));
        previous = offsets[c];
        grid.cellOffsets.push_back(connectivityBase + offsets[c]);
    }
    if (grid.connectivity.empty() && pointBase == 0) {
        grid.connectivity = std::move(connectivity);
    } else {
        grid.connectivity.reserve(grid.connectivity.size() + connectivity.size());
        for (int64_t id : connectivity) grid.connectivity.push_back(id + pointBase);
    }
    grid.cellTypes.insert(grid.cellTypes.end(), types.begin(), types.end());

    // Polyhedra: faceoffsets[c] is where cell c's face stream in `faces` ends, -1 for others.
    const int64_t streamBase = static_cast<int64_t>(grid.faceStream.size());
    std::vector<int64_t> faces, faceOffsets;
    if (cellArrays.count("faces") || cellArrays.count("faceoffsets")) {
        faces = readArray<int64_t>(cellArray("faces"), std::nullopt);
        faceOffsets = readArray<int64_t>(cellArray("faceoffsets"), cellCount);
    }
    int64_t streamEnd = 0;
    for (size_t c = 0; c < cellCount; ++c) {
        const int64_t begin = streamEnd;
        if (!faceOffsets.empty() && faceOffsets[c] >= 0 && types[c] == kPolyhedron) {
            if (faceOffsets[c] < begin || static_cast<uint64_t>(faceOffsets[c]) > faces.size())
                fail(cellArray("faceoffsets"), "faceoffsets entry " + std::to_string(c) + " is " + std::to_string(faceOffsets[c]) +
                                                   ", not between the previous polyhedron's end " + std::to_string(begin) +
                                                   " and the faces size " + std::to_string(faces.size()));
            streamEnd = faceOffsets[c];
            if (pointBase) offsetFaceStream(faces, static_cast<size_t>(begin), static_cast<size_t>(streamEnd), pointBase);
        }
        grid.faceStreamOffsets.push_back(streamBase + streamEnd);
    }
    grid.faceStream.insert(grid.faceStream.end(), faces.begin(), faces.end());

    readArrays(piece, "PointData", pointCount, grid.pointArrays, firstPiece);
    readArrays(piece, "CellData", cellCount, grid.cellArrays, firstPiece);
}

vtk::VtkGrid VtuFile::read() {
    const XMLElement* root = document_.RootElement();
    if (!root || std::strcmp(root->Name(), "VTKFile") != 0)
        throw MeshError(name_ + ": is XML but not a VTK file (its root element is not VTKFile)");
    const char* type = root->Attribute("type");
    if (!type || std::strcmp(type, "UnstructuredGrid") != 0)
        fail(root, std::string("is a VTK '") + (type ? type : "") + "' file, not an UnstructuredGrid (.vtu)");
    const char* byteOrder = root->Attribute("byte_order");
    layout_.bigEndian = byteOrder && std::strcmp(byteOrder, "BigEndian") == 0;
    const char* header = root->Attribute("header_type");
    if (header && std::strcmp(header, "UInt32") != 0 && std::strcmp(header, "UInt64") != 0)
        fail(root, std::string("has header_type '") + header + "', not UInt32 or UInt64");
    layout_.headerBytes = header && std::strcmp(header, "UInt64") == 0 ? 8 : 4;
    const char* compressor = root->Attribute("compressor");
    if (compressor && std::strcmp(compressor, "vtkZLibDataCompressor") != 0)
        fail(root, std::string("uses the compressor '") + compressor + "'; only vtkZLibDataCompressor is supported");
    layout_.compressed = compressor != nullptr;

    const XMLElement* unstructured = child(root, "UnstructuredGrid");
    vtk::VtkGrid grid;
    bool first = true;
    for (const XMLElement* piece = child(unstructured, "Piece"); piece; piece = piece->NextSiblingElement("Piece")) {
        readPiece(piece, grid, first);
        first = false;
    }
    return grid;
}

}  // namespace

Mesh readVtu(const std::filesystem::path& path) {
    VtuFile file(path);
    return vtk::buildMesh(file.read(), path.string());
}

}  // namespace facetray::mesh
