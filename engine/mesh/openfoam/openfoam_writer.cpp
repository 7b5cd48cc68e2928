#include "mesh/openfoam/openfoam_writer.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include <zlib.h>

#include "mesh/mesh_error.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;

class FoamOutput {
public:
    FoamOutput(const FoamWriteOptions& options, std::string_view className, std::string_view location,
               std::string_view object, std::string_view note = {})
        : binary_(options.format == FoamFormat::Binary) {
        out_ << "FoamFile\n{\n    version     2.0;\n    format      " << (binary_ ? "binary" : "ascii")
             << ";\n    arch        \"LSB;label=32;scalar=64\";\n    class       " << className << ";\n";
        if (!note.empty()) out_ << "    note        \"" << note << "\";\n";
        out_ << "    location    \"" << location << "\";\n    object      " << object << ";\n}\n\n";
        out_.precision(17);
    }
    std::ostringstream& text() { return out_; }

    template <typename T, typename Ascii>
    void list(const std::vector<T>& values, size_t tuple, Ascii writeAscii) {
        const size_t count = values.size() / tuple;
        out_ << count << "\n(";
        if (binary_) {
            out_.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
        } else {
            out_ << "\n";
            for (size_t i = 0; i < count; ++i) writeAscii(out_, &values[i * tuple]);
        }
        out_ << ")\n";
    }
    void labels(const std::vector<int32_t>& values) {
        list(values, 1, [](std::ostream& o, const int32_t* v) { o << *v << "\n"; });
    }
    void scalars(const std::vector<double>& values, size_t tuple) {
        list(values, tuple, [tuple](std::ostream& o, const double* v) {
            if (tuple == 1) {
                o << *v << "\n";
                return;
            }
            o << "(" << v[0] << " " << v[1] << " " << v[2] << ")\n";
        });
    }
    bool binary() const { return binary_; }

    void save(const fs::path& path, bool gzip) {
        fs::create_directories(path.parent_path());
        const std::string data = out_.str();
        if (!gzip) {
            std::ofstream file(path, std::ios::binary);
            file.write(data.data(), std::streamsize(data.size()));
            if (!file) throw MeshError(path.string() + ": could not be written.");
            return;
        }
        const std::string name = path.string() + ".gz";
        gzFile file = gzopen(name.c_str(), "wb");
        if (!file || gzwrite(file, data.data(), unsigned(data.size())) != int(data.size()) || gzclose(file) != Z_OK)
            throw MeshError(name + ": could not be written.");
    }

private:
    bool binary_;
    std::ostringstream out_;
};

std::vector<int32_t> asLabels(const std::vector<uint32_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

Mesh toOpenFoamOrder(const Mesh& mesh) {
    const uint32_t faces = mesh.faceCount();
    // Patch of each boundary face: its index in mesh.patches, or patches.size() for none.
    std::vector<uint32_t> patchOf(faces, uint32_t(mesh.patches.size()));
    for (uint32_t p = 0; p < mesh.patches.size(); ++p)
        for (uint32_t f = mesh.patches[p].start; f < mesh.patches[p].start + mesh.patches[p].size && f < faces; ++f) patchOf[f] = p;

    std::vector<uint32_t> order(faces);
    std::iota(order.begin(), order.end(), 0u);
    auto key = [&](uint32_t f) {
        const int32_t o = mesh.owner[f], n = mesh.neighbour[f];
        if (n == kNoCell) return std::make_tuple(1u, patchOf[f], 0, 0);
        return std::make_tuple(0u, 0u, std::min(o, n), std::max(o, n));
    };
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });

    Mesh result;
    result.points = mesh.points;
    result.cellCount = mesh.cellCount;
    result.sourceName = mesh.sourceName;
    std::vector<uint32_t> reversed;
    uint32_t boundaryPatch = UINT32_MAX;
    for (uint32_t i = 0; i < faces; ++i) {
        const uint32_t f = order[i];
        const int32_t o = mesh.owner[f], n = mesh.neighbour[f];
        if (n != kNoCell && n < o) {
            reversed.assign(mesh.faceBegin(f), mesh.faceBegin(f) + mesh.faceSize(f));
            std::reverse(reversed.begin(), reversed.end());
            result.addFace(reversed.data(), uint32_t(reversed.size()), n, o);
        } else {
            result.addFace(mesh.faceBegin(f), mesh.faceSize(f), o, n);
        }
        if (n != kNoCell) continue;
        if (patchOf[f] != boundaryPatch) {
            boundaryPatch = patchOf[f];
            const bool named = boundaryPatch < mesh.patches.size();
            result.patches.push_back({named ? mesh.patches[boundaryPatch].name : "defaultFaces",
                                      named ? mesh.patches[boundaryPatch].type : "patch", i, 0});
        }
        ++result.patches.back().size;
    }
    return result;
}

void writeOpenFoamMesh(const Mesh& input, const fs::path& caseDir, const FoamWriteOptions& options) {
    const Mesh mesh = toOpenFoamOrder(input);
    const fs::path polyMesh = caseDir / "constant" / "polyMesh";
    const uint32_t internal = uint32_t(std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int32_t n) { return n != kNoCell; }));
    const std::string note = "nPoints:" + std::to_string(mesh.points.size()) + "  nCells:" + std::to_string(mesh.cellCount) +
                             "  nFaces:" + std::to_string(mesh.faceCount()) + "  nInternalFaces:" + std::to_string(internal);
    {
        FoamOutput out(options, "vectorField", "constant/polyMesh", "points");
        std::vector<double> xyz;
        xyz.reserve(mesh.points.size() * 3);
        for (const glm::dvec3& p : mesh.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
        out.scalars(xyz, 3);
        out.save(polyMesh / "points", options.gzip);
    }
    {
        FoamOutput out(options, options.format == FoamFormat::Binary ? "faceCompactList" : "faceList", "constant/polyMesh", "faces");
        if (out.binary()) {
            out.labels(asLabels(mesh.faceOffsets));
            out.labels(asLabels(mesh.faceVertices));
        } else {
            out.text() << mesh.faceCount() << "\n(\n";
            for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
                out.text() << mesh.faceSize(f) << "(";
                for (uint32_t i = 0; i < mesh.faceSize(f); ++i) out.text() << (i ? " " : "") << mesh.faceBegin(f)[i];
                out.text() << ")\n";
            }
            out.text() << ")\n";
        }
        out.save(polyMesh / "faces", options.gzip);
    }
    {
        FoamOutput out(options, "labelList", "constant/polyMesh", "owner", note);
        out.labels(mesh.owner);
        out.save(polyMesh / "owner", options.gzip);
    }
    {
        FoamOutput out(options, "labelList", "constant/polyMesh", "neighbour", note);
        out.labels(std::vector<int32_t>(mesh.neighbour.begin(), mesh.neighbour.begin() + internal));
        out.save(polyMesh / "neighbour", options.gzip);
    }
    {
        FoamOutput out(FoamWriteOptions{FoamFormat::Ascii, false}, "polyBoundaryMesh", "constant/polyMesh", "boundary");
        out.text() << mesh.patches.size() << "\n(\n";
        for (const BoundaryPatch& p : mesh.patches)
            out.text() << "    " << p.name << "\n    {\n        type            " << (p.type.empty() ? "patch" : p.type)
                       << ";\n        nFaces          " << p.size << ";\n        startFace       " << p.start << ";\n    }\n";
        out.text() << ")\n";
        out.save(polyMesh / "boundary", options.gzip);
    }
    {
        FoamOutput out(FoamWriteOptions{FoamFormat::Ascii, false}, "dictionary", "system", "controlDict");
        out.text() << "application none;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime 0;\ndeltaT 1;\n"
                      "writeControl timeStep;\nwriteInterval 1;\nwriteFormat ascii;\nwritePrecision 8;\n"
                      "writeCompression off;\ntimeFormat general;\ntimePrecision 6;\nrunTimeModifiable false;\n";
        out.save(caseDir / "system" / "controlDict", false);
    }
    {  // what OpenFOAM's utilities (checkMesh, foamFormatConvert) insist on finding
        FoamOutput schemes(FoamWriteOptions{FoamFormat::Ascii, false}, "dictionary", "system", "fvSchemes");
        schemes.text() << "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\ndivSchemes { default none; }\n"
                          "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
                          "snGradSchemes { default corrected; }\n";
        schemes.save(caseDir / "system" / "fvSchemes", false);
        FoamOutput solution(FoamWriteOptions{FoamFormat::Ascii, false}, "dictionary", "system", "fvSolution");
        solution.text() << "solvers { }\n";
        solution.save(caseDir / "system" / "fvSolution", false);
    }
}

void writeOpenFoamField(const Mesh& input, const fs::path& caseDir, const FieldData& field, const FoamWriteOptions& options) {
    if (field.info.location != FieldLocation::Cell || (field.info.components != 1 && field.info.components != 3) ||
        field.values.size() != size_t(input.cellCount) * field.info.components)
        throw MeshError("field '" + field.info.name + "' at time " + field.time +
                        " is not a scalar or vector cell field of this mesh, so it cannot be written as an OpenFOAM field.");
    const Mesh mesh = toOpenFoamOrder(input);
    const bool vector = field.info.components == 3;
    FoamOutput out(options, vector ? "volVectorField" : "volScalarField", field.time, field.info.name);
    out.text() << "dimensions      [0 0 0 0 0 0 0];\n\ninternalField   nonuniform " << (vector ? "List<vector>" : "List<scalar>") << " ";
    out.scalars(std::vector<double>(field.values.begin(), field.values.end()), size_t(field.info.components));
    out.text() << ";\n\nboundaryField\n{\n";
    for (const BoundaryPatch& p : mesh.patches)
        out.text() << "    " << p.name << "\n    {\n        type            " << (p.type == "empty" ? "empty" : "zeroGradient") << ";\n    }\n";
    out.text() << "}\n";
    out.save(caseDir / field.time / field.info.name, options.gzip);
}

}  // namespace facetray::mesh
