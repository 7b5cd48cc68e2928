#include "mesh/openfoam/openfoam_case.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

#include "mesh/memory_limit.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh::openfoam {

namespace fs = std::filesystem;

namespace {

struct TimeDirectory {
    double value;
    std::string name;
};

std::vector<TimeDirectory> timeDirectories(const fs::path& caseDir) {
    std::vector<TimeDirectory> times;
    for (const fs::directory_entry& entry : fs::directory_iterator(caseDir)) {
        if (!entry.is_directory()) continue;
        const std::string name = entry.path().filename().string();
        double value = 0;
        auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (ec == std::errc() && end == name.data() + name.size()) times.push_back({value, name});
    }
    std::sort(times.begin(), times.end(), [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return times;
}

}  // namespace

fs::path caseFolder(const fs::path& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec) ? path.parent_path() : path;
}

fs::path polyMeshFolder(const fs::path& path) {
    const fs::path caseDir = caseFolder(path);
    std::error_code ec;
    if (!fs::is_directory(caseDir / "constant" / "polyMesh", ec))
        throw MeshError(caseDir.string() + ": is not an OpenFOAM case (it has no constant/polyMesh folder).");
    return caseDir / "constant" / "polyMesh";
}

std::optional<uint64_t> noteValue(const std::string& note, std::string_view key) {
    const size_t at = note.find(key);
    if (at == std::string::npos) return std::nullopt;
    uint64_t value = 0;
    const char* begin = note.data() + at + key.size();
    auto [end, ec] = std::from_chars(begin, note.data() + note.size(), value);
    if (ec != std::errc()) return std::nullopt;
    return value;
}

void requireClass(const FoamInput& in, std::initializer_list<std::string_view> classes) {
    for (std::string_view c : classes)
        if (in.header().className == c) return;
    std::string expected;
    for (std::string_view c : classes) expected += (expected.empty() ? "" : " or ") + std::string(c);
    in.fail("has class '" + in.header().className + "' where " + expected + " was expected.");
}

void requireMeshMemory(const fs::path& polyMesh) {
    if (const std::optional<FoamHeader> owner = FoamInput::peekHeader(polyMesh / "owner")) {
        const uint64_t points = noteValue(owner->note, "nPoints:").value_or(0), cells = noteValue(owner->note, "nCells:").value_or(0);
        requireMemory((polyMesh / "owner").string(), meshBytesAtLeast(points, cells),
                      "a mesh of " + std::to_string(points) + " points and " + std::to_string(cells) + " cells (its note)");
    }
}

void checkNoteCells(const fs::path& polyMesh, std::optional<uint64_t> noteCells, uint32_t cellCount) {
    if (noteCells && *noteCells != cellCount)
        throw MeshError((polyMesh / "owner").string() + ": its note says nCells:" + std::to_string(*noteCells) +
                        " but owner and neighbour refer to " + std::to_string(cellCount) + " cells.");
}

std::vector<glm::dvec3> readPoints(const fs::path& polyMesh) {
    FoamInput in = FoamInput::open(polyMesh / "points");
    requireClass(in, {"vectorField"});
    TupleStream list(in, 3, "points");
    in.requireListMemory(list.size(), sizeof(glm::dvec3), "points");
    std::vector<glm::dvec3> points(list.size());
    for (glm::dvec3& p : points) list.next(&p.x);
    list.finish();
    return points;
}

FieldData readInternalField(const fs::path& file, const FieldInfo& info, const std::string& time, uint32_t caseCells,
                            const std::vector<uint32_t>* keep) {
    FoamInput in = FoamInput::open(file);
    requireClass(in, {info.components == 3 ? "volVectorField" : "volScalarField"});
    if (!in.seekEntry("internalField")) in.fail("has no internalField entry.");
    FieldData data{info, time, {}};
    const size_t tuple = size_t(info.components);
    std::vector<double> one(tuple);
    const std::string kind = in.readWord();
    if (kind == "uniform") {
        if (info.components == 1) {
            one[0] = in.readScalar();
        } else {
            in.expect('(', "to open the uniform vector");
            for (double& v : one) v = in.readScalar();
            in.expect(')', "to close the uniform vector");
        }
        const size_t count = keep ? keep->size() : caseCells;
        for (size_t c = 0; c < count; ++c) data.values.insert(data.values.end(), one.begin(), one.end());
        return data;
    }
    if (kind != "nonuniform") in.fail("internalField is '" + kind + "' where uniform or nonuniform was expected.");
    const std::string type = in.readWord();
    const std::string expected = info.components == 3 ? "List<vector>" : "List<scalar>";
    if (type != expected) in.fail("internalField is '" + type + "' where " + expected + " was expected.");
    TupleStream list(in, info.components, "internalField");
    if (keep && list.size() != caseCells)
        in.fail("internalField has " + std::to_string(list.size()) + " values but the mesh has " + std::to_string(caseCells) + " cells.");
    data.values.reserve((keep ? keep->size() : list.size()) * tuple);
    size_t kept = 0;
    for (size_t c = 0; c < list.size(); ++c) {
        list.next(one.data());
        if (keep && (kept == keep->size() || (*keep)[kept] != c)) continue;
        ++kept;
        for (double v : one) data.values.push_back(float(v));
    }
    list.finish();
    return data;
}

void catalogFields(const fs::path& caseDir, Mesh& mesh, uint32_t caseCells, std::shared_ptr<const std::vector<uint32_t>> keep) {
    std::map<std::string, FieldInfo> fields;
    auto available = std::make_shared<std::set<std::pair<std::string, std::string>>>();  // (field, time)
    for (const TimeDirectory& time : timeDirectories(caseDir)) {
        bool any = false;
        for (const fs::directory_entry& entry : fs::directory_iterator(caseDir / time.name)) {
            if (!entry.is_regular_file()) continue;
            fs::path objectPath = entry.path();
            if (objectPath.extension() == ".gz") objectPath.replace_extension();
            const std::optional<FoamHeader> header = FoamInput::peekHeader(entry.path());
            if (!header) continue;
            int components = 0;
            if (header->className == "volScalarField") components = 1;
            if (header->className == "volVectorField") components = 3;
            if (!components) continue;
            const std::string name = objectPath.filename().string();
            auto [it, added] = fields.emplace(name, FieldInfo{name, FieldLocation::Cell, components});
            if (!added && it->second.components != components)
                throw MeshError(entry.path().string() + ": field '" + name + "' is a " + header->className +
                                " here but has a different type at another time.");
            available->insert({name, time.name});
            any = true;
        }
        if (any) mesh.fields.timeSteps.push_back(time.name);
    }
    for (auto& [name, info] : fields) mesh.fields.fields.push_back(info);
    mesh.fields.loader = [caseDir, available, caseCells, keep](const Mesh& m, const FieldInfo& field, const std::string& time) {
        if (!available->count({field.name, time}))
            throw MeshError((caseDir / time).string() + ": has no field '" + field.name + "'.");
        if (!keep) return readInternalField(caseDir / time / field.name, field, time, m.cellCount);
        FieldData data = readInternalField(caseDir / time / field.name, field, time, caseCells, keep.get());
        data.values.resize(size_t(m.cellCount) * size_t(field.components), 0.0f);
        return data;
    };
}

}  // namespace facetray::mesh::openfoam
