#include "mesh/derived/gradients.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/geometry.h"
#include "mesh/parallel_for.h"

namespace facetray::mesh::derived {

namespace {

struct FaceData {
    std::vector<FaceGeometry> faces;
    CellGeometry cells;
};

FaceData geometryOf(const Mesh& mesh) {
    FaceData g;
    g.faces.resize(mesh.faceCount());
    parallelFor(mesh.faceCount(), [&](size_t begin, size_t end, size_t) {
        for (size_t f = begin; f < end; ++f) g.faces[f] = faceGeometry(mesh, uint32_t(f));
    });
    g.cells = computeCellGeometry(mesh);
    return g;
}

// Per cell, the cells its least-squares gradient fits to and the inverse of the fit's normal
// matrix: built once per mesh, then each field's gradient is one cheap pass.
struct LeastSquaresStencil {
    std::vector<uint32_t> offsets{0}, cells;
    std::vector<glm::dmat3> inverse;  // zero where even the widened stencil spans no volume
};

// The normal matrix sum w d d^T (w = 1 / |d|^2) of cell c over `stencil`, inverted; false
// when the stencil spans fewer than three directions.
bool invertedNormalMatrix(const FaceData& g, uint32_t c, const std::vector<uint32_t>& stencil, glm::dmat3& inverse) {
    glm::dmat3 a(0.0);
    for (uint32_t m : stencil) {
        const glm::dvec3 d = g.cells.centroids[m] - g.cells.centroids[c];
        a += (1.0 / glm::dot(d, d)) * glm::outerProduct(d, d);
    }
    const double scale = a[0][0] + a[1][1] + a[2][2];
    if (!(std::abs(glm::determinant(a)) > 1e-9 * scale * scale * scale)) return false;
    inverse = glm::inverse(a);
    return true;
}

// Face neighbours per cell; where they span fewer than three directions, their neighbours
// too (a corner tetrahedron has one face neighbour). Linear fields stay exact either way.
LeastSquaresStencil leastSquaresStencil(const Mesh& mesh, const FaceData& g) {
    std::vector<std::vector<uint32_t>> neighbours(mesh.cellCount);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        if (mesh.isBoundaryFace(f)) continue;
        neighbours[uint32_t(mesh.owner[f])].push_back(uint32_t(mesh.neighbour[f]));
        neighbours[uint32_t(mesh.neighbour[f])].push_back(uint32_t(mesh.owner[f]));
    }
    LeastSquaresStencil stencil;
    stencil.inverse.assign(mesh.cellCount, glm::dmat3(0.0));
    std::vector<uint32_t> widened;
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        const std::vector<uint32_t>* cells = &neighbours[c];
        if (!invertedNormalMatrix(g, c, neighbours[c], stencil.inverse[c])) {
            widened.clear();
            for (uint32_t m : neighbours[c])
                for (uint32_t k : neighbours[m])
                    if (k != c && std::find(widened.begin(), widened.end(), k) == widened.end()) widened.push_back(k);
            for (uint32_t m : neighbours[c])
                if (std::find(widened.begin(), widened.end(), m) == widened.end()) widened.push_back(m);
            invertedNormalMatrix(g, c, widened, stencil.inverse[c]);  // zero where even two rings span no volume
            cells = &widened;
        }
        stencil.cells.insert(stencil.cells.end(), cells->begin(), cells->end());
        stencil.offsets.push_back(uint32_t(stencil.cells.size()));
    }
    return stencil;
}

std::vector<glm::dvec3> leastSquares(const LeastSquaresStencil& stencil, const FaceData& g, std::span<const float> phi) {
    std::vector<glm::dvec3> gradient(phi.size());
    parallelFor(phi.size(), [&](size_t begin, size_t end, size_t) {
        for (size_t c = begin; c < end; ++c) {
            glm::dvec3 b(0.0);
            for (uint32_t k = stencil.offsets[c]; k < stencil.offsets[c + 1]; ++k) {
                const uint32_t m = stencil.cells[k];
                const glm::dvec3 d = g.cells.centroids[m] - g.cells.centroids[c];
                b += (1.0 / glm::dot(d, d)) * (double(phi[m]) - double(phi[c])) * d;
            }
            gradient[c] = stencil.inverse[c] * b;
        }
    });
    return gradient;
}

// The flux of phi through a face as the fan around its centre (the surface whose enclosed
// volumes computeCellGeometry gives): each triangle's area vector times the value at its
// centroid, phi_f + grad . (centroid - centre), so that linear fields are integrated exactly.
glm::dvec3 faceFlux(const Mesh& mesh, uint32_t f, const glm::dvec3& centre, double value, const glm::dvec3& gradient) {
    const uint32_t* v = mesh.faceBegin(f);
    const uint32_t n = mesh.faceSize(f);
    glm::dvec3 flux(0.0);
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3& a = mesh.points[v[i]];
        const glm::dvec3& b = mesh.points[v[(i + 1) % n]];
        const glm::dvec3 area = 0.5 * glm::cross(a - centre, b - centre);
        flux += (value + glm::dot(gradient, (centre + a + b) / 3.0 - centre)) * area;
    }
    return flux;
}

std::vector<glm::dvec3> greenGauss(const Mesh& mesh, const FaceData& g, const LeastSquaresStencil& stencil,
                                   std::span<const float> phi) {
    const std::vector<glm::dvec3> ls = leastSquares(stencil, g, phi);
    // Each face's flux out of its owner (in parallel), then summed into both cells.
    std::vector<glm::dvec3> flux(mesh.faceCount());
    parallelFor(mesh.faceCount(), [&](size_t begin, size_t end, size_t) {
        for (uint32_t f = uint32_t(begin); f < end; ++f) {
            const FaceGeometry& face = g.faces[f];
            const uint32_t o = uint32_t(mesh.owner[f]);
            const glm::dvec3& xo = g.cells.centroids[o];
            if (mesh.isBoundaryFace(f)) {
                flux[f] = faceFlux(mesh, f, face.centroid, double(phi[o]) + glm::dot(ls[o], face.centroid - xo), ls[o]);
                continue;
            }
            const uint32_t nb = uint32_t(mesh.neighbour[f]);
            const glm::dvec3& xn = g.cells.centroids[nb];
            // The fraction of the way from the owner's centre to the neighbour's at the face plane,
            // and the skewness correction from that point to the face centre.
            const double toFace = glm::dot(face.areaVector, face.centroid - xo);
            const double toNeighbour = glm::dot(face.areaVector, xn - xo);
            const double w = toNeighbour != 0.0 ? std::clamp(toFace / toNeighbour, 0.0, 1.0) : 0.5;
            const glm::dvec3 crossing = xo + w * (xn - xo);
            const glm::dvec3 gradient = (1.0 - w) * ls[o] + w * ls[nb];
            const double value = (1.0 - w) * double(phi[o]) + w * double(phi[nb]) + glm::dot(gradient, face.centroid - crossing);
            flux[f] = faceFlux(mesh, f, face.centroid, value, gradient);
        }
    });
    std::vector<glm::dvec3> sum(mesh.cellCount, glm::dvec3(0.0));
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        sum[uint32_t(mesh.owner[f])] += flux[f];
        if (!mesh.isBoundaryFace(f)) sum[uint32_t(mesh.neighbour[f])] -= flux[f];
    }
    for (uint32_t c = 0; c < mesh.cellCount; ++c) sum[c] /= g.cells.volumes[c];
    return sum;
}

}  // namespace

std::vector<glm::dvec3> cellGradient(const Mesh& mesh, std::span<const float> cellValues, GradientMethod method) {
    const FaceData g = geometryOf(mesh);
    const LeastSquaresStencil stencil = leastSquaresStencil(mesh, g);
    return method == GradientMethod::GreenGauss ? greenGauss(mesh, g, stencil, cellValues)
                                                : leastSquares(stencil, g, cellValues);
}

std::vector<glm::dmat3> cellVelocityGradient(const Mesh& mesh, std::span<const float> cellVectors, GradientMethod method) {
    const FaceData g = geometryOf(mesh);
    const LeastSquaresStencil stencil = leastSquaresStencil(mesh, g);
    std::vector<glm::dmat3> J(mesh.cellCount, glm::dmat3(0.0));
    std::vector<float> component(mesh.cellCount);
    for (int i = 0; i < 3; ++i) {
        for (uint32_t c = 0; c < mesh.cellCount; ++c) component[c] = cellVectors[3 * size_t(c) + size_t(i)];
        const std::vector<glm::dvec3> grad =
            method == GradientMethod::GreenGauss ? greenGauss(mesh, g, stencil, component) : leastSquares(stencil, g, component);
        for (uint32_t c = 0; c < mesh.cellCount; ++c)
            for (int j = 0; j < 3; ++j) J[c][j][i] = grad[c][j];
    }
    return J;
}

glm::dvec3 vorticity(const glm::dmat3& J) {
    // J[j][i] = d u_i / d x_j.
    return {J[1][2] - J[2][1], J[2][0] - J[0][2], J[0][1] - J[1][0]};
}

double qCriterion(const glm::dmat3& J) {
    const glm::dmat3 S = 0.5 * (J + glm::transpose(J)), W = 0.5 * (J - glm::transpose(J));
    double s = 0.0, w = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            s += S[i][j] * S[i][j];
            w += W[i][j] * W[i][j];
        }
    return 0.5 * (w - s);
}

double lambda2(const glm::dmat3& J) {
    const glm::dmat3 S = 0.5 * (J + glm::transpose(J)), W = 0.5 * (J - glm::transpose(J));
    return symmetricEigenvalues(S * S + W * W).y;
}

glm::dvec3 symmetricEigenvalues(const glm::dmat3& m) {
    // The trigonometric solution of the characteristic cubic (Smith 1961).
    const double p1 = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
    const double q = (m[0][0] + m[1][1] + m[2][2]) / 3.0;
    const double p2 = (m[0][0] - q) * (m[0][0] - q) + (m[1][1] - q) * (m[1][1] - q) + (m[2][2] - q) * (m[2][2] - q) + 2.0 * p1;
    const double p = std::sqrt(p2 / 6.0);
    if (p == 0.0) return glm::dvec3(q);
    const glm::dmat3 b = (1.0 / p) * (m - q * glm::dmat3(1.0));
    const double r = std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0);
    const double phi = std::acos(r) / 3.0;
    const double largest = q + 2.0 * p * std::cos(phi);
    const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
    return {smallest, 3.0 * q - largest - smallest, largest};
}

}  // namespace facetray::mesh::derived
