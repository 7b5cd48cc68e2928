#include "mesh/geometry.h"

#include "mesh/parallel_for.h"

namespace facetray::mesh {

glm::dvec3 faceVertexAverage(const Mesh& mesh, uint32_t face) {
    const uint32_t* v = mesh.faceBegin(face);
    const uint32_t n = mesh.faceSize(face);
    glm::dvec3 sum(0.0);
    for (uint32_t i = 0; i < n; ++i) sum += mesh.points[v[i]];
    return n ? sum / double(n) : sum;
}

FaceGeometry faceGeometry(const Mesh& mesh, uint32_t face) {
    const uint32_t* v = mesh.faceBegin(face);
    const uint32_t n = mesh.faceSize(face);
    const glm::dvec3 apex = faceVertexAverage(mesh, face);
    glm::dvec3 sumNormal(0.0), sumWeightedCentre(0.0);
    double sumArea = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3& a = mesh.points[v[i]];
        const glm::dvec3& b = mesh.points[v[(i + 1) % n]];
        const glm::dvec3 normal = glm::cross(b - a, apex - a);
        const double area = glm::length(normal);
        sumNormal += normal;
        sumArea += area;
        sumWeightedCentre += area * (a + b + apex);
    }
    FaceGeometry g;
    g.areaVector = 0.5 * sumNormal;
    // A degenerate face (all vertices on one line or point) keeps the vertex average.
    g.centroid = sumArea > 1e-300 ? sumWeightedCentre / (3.0 * sumArea) : apex;
    return g;
}

glm::dvec3 faceCentroid(const Mesh& mesh, uint32_t face) { return faceGeometry(mesh, face).centroid; }
glm::dvec3 faceAreaVector(const Mesh& mesh, uint32_t face) { return faceGeometry(mesh, face).areaVector; }

CellGeometry computeCellGeometry(const Mesh& mesh) {
    std::vector<glm::dvec3> centroids(mesh.faceCount());
    parallelFor(mesh.faceCount(), [&](size_t begin, size_t end, size_t) {
        for (size_t f = begin; f < end; ++f) centroids[f] = faceCentroid(mesh, uint32_t(f));
    });
    const CellFaces cellFaces = CellFaces::build(mesh);

    CellGeometry g;
    g.centroids.assign(mesh.cellCount, glm::dvec3(0.0));
    g.volumes.assign(mesh.cellCount, 0.0);
    parallelFor(mesh.cellCount, [&](size_t begin, size_t end, size_t) {
        for (size_t c = begin; c < end; ++c) {
            const uint32_t first = cellFaces.offsets[c], last = cellFaces.offsets[c + 1];
            // The tetrahedra's apex: the mean of the cell's face centroids.
            glm::dvec3 apex(0.0);
            for (uint32_t k = first; k < last; ++k) apex += centroids[cellFaces.faces[k]];
            if (last > first) apex /= double(last - first);
            double volume = 0.0;
            glm::dvec3 weighted(0.0);
            for (uint32_t k = first; k < last; ++k) {
                const uint32_t f = cellFaces.faces[k];
                const double sign = mesh.owner[f] == int32_t(c) ? 1.0 : -1.0;
                const uint32_t* v = mesh.faceBegin(f);
                const uint32_t n = mesh.faceSize(f);
                const glm::dvec3& fc = centroids[f];
                for (uint32_t i = 0; i < n; ++i) {
                    const glm::dvec3& a = mesh.points[v[i]];
                    const glm::dvec3& b = mesh.points[v[i + 1 < n ? i + 1 : 0]];
                    const double tet = sign * glm::dot(glm::cross(a - fc, b - fc), fc - apex) / 6.0;
                    volume += tet;
                    weighted += tet * 0.25 * (apex + fc + a + b);
                }
            }
            g.volumes[c] = volume;
            g.centroids[c] = std::abs(volume) > 1e-300 ? weighted / volume : apex;
        }
    });
    return g;
}

std::vector<double> cellVolumes(const Mesh& mesh) { return computeCellGeometry(mesh).volumes; }
std::vector<glm::dvec3> cellCentres(const Mesh& mesh) { return computeCellGeometry(mesh).centroids; }

}  // namespace facetray::mesh
