#include "mesh/geometry.h"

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
    const uint32_t faces = mesh.faceCount();
    std::vector<glm::dvec3> centroids(faces);
    for (uint32_t f = 0; f < faces; ++f) centroids[f] = faceCentroid(mesh, f);

    // The tetrahedra's apex: the mean of the cell's face centroids.
    std::vector<glm::dvec3> estimate(mesh.cellCount, glm::dvec3(0.0));
    std::vector<uint32_t> faceCounts(mesh.cellCount, 0);
    for (uint32_t f = 0; f < faces; ++f) {
        estimate[mesh.owner[f]] += centroids[f];
        ++faceCounts[mesh.owner[f]];
        if (mesh.neighbour[f] != kNoCell) {
            estimate[mesh.neighbour[f]] += centroids[f];
            ++faceCounts[mesh.neighbour[f]];
        }
    }
    for (uint32_t c = 0; c < mesh.cellCount; ++c)
        if (faceCounts[c]) estimate[c] /= double(faceCounts[c]);

    CellGeometry g;
    g.centroids.assign(mesh.cellCount, glm::dvec3(0.0));
    g.volumes.assign(mesh.cellCount, 0.0);
    auto addFace = [&](uint32_t f, int32_t cell, double sign) {
        const uint32_t* v = mesh.faceBegin(f);
        const uint32_t n = mesh.faceSize(f);
        const glm::dvec3& fc = centroids[f];
        const glm::dvec3& apex = estimate[cell];
        for (uint32_t i = 0; i < n; ++i) {
            const glm::dvec3& a = mesh.points[v[i]];
            const glm::dvec3& b = mesh.points[v[(i + 1) % n]];
            const double volume = sign * glm::dot(glm::cross(a - fc, b - fc), fc - apex) / 6.0;
            g.volumes[cell] += volume;
            g.centroids[cell] += volume * 0.25 * (apex + fc + a + b);
        }
    };
    for (uint32_t f = 0; f < faces; ++f) {
        addFace(f, mesh.owner[f], 1.0);
        if (mesh.neighbour[f] != kNoCell) addFace(f, mesh.neighbour[f], -1.0);
    }
    for (uint32_t c = 0; c < mesh.cellCount; ++c)
        g.centroids[c] = std::abs(g.volumes[c]) > 1e-300 ? g.centroids[c] / g.volumes[c] : estimate[c];
    return g;
}

std::vector<double> cellVolumes(const Mesh& mesh) { return computeCellGeometry(mesh).volumes; }
std::vector<glm::dvec3> cellCentres(const Mesh& mesh) { return computeCellGeometry(mesh).centroids; }

}  // namespace facetray::mesh
