#include "volume/unstructured_traversal.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/tetrahedron_table.h"
#include "mesh/tsfsl/traversal.h"
#include "volume/device_vertices.h"
#include "volume/ray_face_intersection.h"
#include "volume/unstructured_face_geometry.h"
#include "volume/optical_model.h"
#include "volume/ray_setup_reference.h"
#include "volume/unstructured_mean_value.h"

namespace facetray::volume {

namespace tsfsl = mesh::tsfsl;

namespace {

// The same constants as unstructured_traverse.comp.
constexpr float kFarAway = 3.0e38f;
constexpr float kMaxSubSteps = 1048576.0f;  // per segment
constexpr float kMeanValueVertexEpsilon = 1.0e-4f;  // relative to the segment length

struct Compositing {
    glm::vec3 color;
    float transmittance;
    float largest;
    bool sampled;
};

struct Segment {
    float t0, t1;
    VertexValue s0, s1;
    VertexValue sMid;
    bool meanValue;  // sMid is a mean value sample at the midpoint
};

// The face after `face` in its cell's cycle; reads the cell index at the terminator.
tsfsl::FaceRef nextFace(std::span<const uint32_t> words, tsfsl::FaceRef face, uint32_t& cellIndex) {
    const uint32_t header = words[face.address];
    if (!face.cellInFront) return {tsfsl::linkOf(header), tsfsl::flagOf(header)};
    const uint32_t after = tsfsl::afterFace(face.address, header);
    if (!tsfsl::isLast(header)) return {after, true};
    const uint32_t terminator = words[after];
    cellIndex = words[after + 1u];
    return {tsfsl::linkOf(terminator), tsfsl::flagOf(terminator)};
}

// Vertex v's value on the face at `address`: its point value, or for the fan centroid the
// mean of the fan's ring (which the device holds in the centroid's texel: device_vertices.h).
VertexValue vertexValue(const UnstructuredBrickView& brick, uint32_t address, uint32_t v) {
    if (v < brick.params.mode_counts.y) return brick.values[v];
    return fanCentroidValue(brick.words, address, brick.values);
}

// The barycentric value on the hit triangle.
VertexValue hitValue(const UnstructuredBrickView& brick, const ShearedRay& ray, const FaceHit& hit) {
    const uint32_t header = brick.words[hit.address];
    const glm::uvec3 tri = faceTriangle(brick.words, hit.address, header, hit.triangle);
    const glm::vec3 weights = triangleWeights(ray, vertexPosition(brick.vertices, tri.x),
                                              vertexPosition(brick.vertices, tri.y),
                                              vertexPosition(brick.vertices, tri.z));
    return weights.x * vertexValue(brick, hit.address, tri.x) +
           weights.y * vertexValue(brick, hit.address, tri.y) +
           weights.z * vertexValue(brick, hit.address, tri.z);
}

// Mean value interpolation at x over every triangle of the cell `start` refers to.
VertexValue meanValueAt(const UnstructuredBrickView& brick, tsfsl::FaceRef start, const glm::vec3& x,
                        float vertexEpsilon, VertexValue fallback) {
    MeanValueSums sums;
    uint32_t unusedCell = 0;
    tsfsl::FaceRef face = start;
    uint32_t faces = 0;
    do {
        const uint32_t header = brick.words[face.address];
        const float orientation = face.cellInFront ? 1.0f : -1.0f;
        const uint32_t triangles = faceTriangleCount(header);
        const bool fan = triangles > 2u;
        // Each vertex is seen from x once per face (faceRingWord).
        const uint32_t apexIndex = brick.words[face.address + 1u];
        const MeanValueVertex apex =
            meanValueVertex(x, vertexPosition(brick.vertices, apexIndex), vertexValue(brick, face.address, apexIndex));
        const uint32_t ring = faceRingWord(face.address, fan);
        const auto ringVertex = [&](uint32_t k) {
            const uint32_t v = brick.words[ring + k];
            return meanValueVertex(x, vertexPosition(brick.vertices, v), brick.values[v]);
        };
        MeanValueVertex b = ringVertex(0);
        for (uint32_t i = 0; i < triangles; ++i) {
            const MeanValueVertex c = ringVertex(ringVertexAfter(i, triangles, fan));
            addMeanValueTriangle(sums, apex, b, c, orientation, vertexEpsilon);
            b = c;
        }
        face = nextFace(brick.words, face, unusedCell);
    } while (face.address != start.address && !sums.exact && ++faces < brick.params.mode_counts.w);
    return meanValueResult(sums, fallback);
}

VertexValue lerpValue(VertexValue a, VertexValue b, float f) { return a + (b - a) * f; }

// Linear from s0 at t0 to s1 at t1, through sMid at the midpoint for a mean value segment.
VertexValue segmentValue(const Segment& s, float t) {
    if (!(s.t1 > s.t0)) return s.s0;
    const float f = std::clamp((t - s.t0) / (s.t1 - s.t0), 0.0f, 1.0f);
    if (!s.meanValue) return lerpValue(s.s0, s.s1, f);
    return f < 0.5f ? lerpValue(s.s0, s.sMid, 2.0f * f) : lerpValue(s.sMid, s.s1, 2.0f * f - 1.0f);
}

// The normal of the hit triangle as stored (its sign does not matter to the boundary models).
glm::vec3 hitNormal(const UnstructuredBrickView& brick, const FaceHit& hit) {
    const glm::uvec3 tri = faceTriangle(brick.words, hit.address, brick.words[hit.address], hit.triangle);
    const glm::vec3 p0 = vertexPosition(brick.vertices, tri.x);
    return glm::cross(vertexPosition(brick.vertices, tri.y) - p0, vertexPosition(brick.vertices, tri.z) - p0);
}

// Composites the boundary sample of a hit where the ray enters (frontFace) or leaves the
// mesh; returns true when the ray terminated early.
bool compositeBoundary(Compositing& state, const MarchFrame& frame, const UnstructuredBrickView& brick,
                       const scene::Ray& ray, const FaceHit& hit, bool frontFace) {
    const glm::vec4 c = boundarySample(frame, hitNormal(brick, hit), ray.direction, frontFace);
    state.color += state.transmittance * c.a * glm::vec3(c);
    state.transmittance *= 1.0f - c.a;
    state.sampled = true;
    return state.transmittance < frame.background_and_termination.w;
}

// Samples [a, b) of the segment; returns true when the ray terminated early.
bool compositeSegment(Compositing& state, const MarchFrame& frame, std::span<const glm::vec4> table, const Segment& s,
                      float a, float b, float inverseUnitDistance) {
    if (!(b > a)) return false;
    const float step = frame.window_and_step.w;
    const float len = b - a;
    const float n = std::min(std::max(1.0f, std::ceil(len / step)), kMaxSubSteps);
    const float h = len / n;
    const float exponent = h * inverseUnitDistance;
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    for (float j = 0.0f; j < n; j += 1.0f) {
        const float t = a + (j + 0.5f) * h;
        const VertexValue sample = segmentValue(s, t);
        const float value = scene::windowScalar(sample.x, frame.window_and_step.x, frame.window_and_step.y);
        state.sampled = true;
        if (mip) {
            state.largest = std::max(state.largest, value);
            continue;
        }
        const glm::vec4 c = classifySample(frame, table, value, sample.y);
        const float alpha = scene::correctOpacity(c.a, exponent);
        state.color += state.transmittance * alpha * glm::vec3(c);
        state.transmittance *= 1.0f - alpha;
        if (state.transmittance < frame.background_and_termination.w) return true;
    }
    return false;
}

}  // namespace

bool RecentFaces::contains(uint32_t a) const {
    for (uint32_t i = 0; i < kRecentFaces; ++i)
        if (address[i] == a) return true;
    return false;
}

std::array<uint32_t, kRecentFaces> RecentFaces::newestFirst() const {
    std::array<uint32_t, kRecentFaces> order;
    for (uint32_t i = 0; i < kRecentFaces; ++i) order[i] = address[(next + kRecentFaces - 1 - i) % kRecentFaces];
    return order;
}

CellCrossing crossCell(const UnstructuredBrickView& brick, const scene::Ray& ray, const ShearedRay& sheared,
                       mesh::tsfsl::FaceRef cell, float tCur, float tolerance, const RecentFaces& recent,
                       bool findEntry) {
    CellCrossing crossing;
    crossing.exit.t = kFarAway;
    crossing.entry.t = -kFarAway;
    FaceHit behind, behindAny;
    behind.t = -kFarAway;
    behindAny.t = -kFarAway;
    uint32_t faces = 0;
    tsfsl::FaceRef face = cell;
    do {
        const uint32_t header = brick.words[face.address];
        const uint32_t triangles = faceTriangleCount(header);
        bool test = true;
        if (triangles > 2u) {
            const uint32_t centroid = brick.words[face.address + 1u];
            test = raySphereMayHit(ray, vertexPosition(brick.vertices, centroid),
                                   std::bit_cast<float>(brick.words[face.address + 2u]));
        }
        for (uint32_t i = 0; test && i < triangles; ++i) {
            const glm::uvec3 tri = faceTriangle(brick.words, face.address, header, i);
            const glm::vec3 p0 = vertexPosition(brick.vertices, tri.x);
            const glm::vec3 p1 = vertexPosition(brick.vertices, tri.y);
            const glm::vec3 p2 = vertexPosition(brick.vertices, tri.z);
            // (p0, q1, q2) winds with its normal out of the current cell: the cell in front
            // of a face lies along the stored normal.
            const glm::vec3& q1 = face.cellInFront ? p2 : p1;
            const glm::vec3& q2 = face.cellInFront ? p1 : p2;
            float t;
            if (intersectAlongNormal(sheared, p0, q1, q2, t)) {
                const bool recentFace = recent.contains(face.address);
                const bool ahead = t > tCur || (t >= tCur - tolerance && !recentFace);
                if (ahead && t < crossing.exit.t) crossing.exit = {true, t, face.address, face.cellInFront, i};
                if (!ahead && !recentFace && t > behind.t) behind = {true, t, face.address, face.cellInFront, i};
                if (!ahead && t > behindAny.t) behindAny = {true, t, face.address, face.cellInFront, i};
            } else if (findEntry && intersectAlongNormal(sheared, p0, q2, q1, t)) {
                if (t <= tCur + tolerance && t > crossing.entry.t)
                    crossing.entry = {true, t, face.address, face.cellInFront, i};
            }
        }
        face = nextFace(brick.words, face, crossing.cell);
    } while (face.address != cell.address && ++faces < brick.params.mode_counts.w);
    crossing.closed = face.address == cell.address;
    // Fans of non-planar faces can cut through each other or fold over themselves, so a ray
    // can leave a cell's boundary before it last entered it: then the nearest exit behind it
    // is the way on, on a face not crossed recently if there is one.
    if (!crossing.exit.found) crossing.exit = behind.found ? behind : behindAny;
    return crossing;
}

UnstructuredBrickView brickView(const mesh::bricks::Brick& brick, std::span<const VertexValue> values,
                                const UnstructuredSampling& sampling) {
    return {brick.tsfsl.words, brick.tsfsl.vertices, values, makeUnstructuredBrickParams(brick, sampling),
            tsfsl::tetrahedronTable(brick.tsfsl.words, brick.tsfsl.cellAddress)};
}

TetrahedronStep walkTetrahedron(const UnstructuredBrickView& brick, const ShearedRay& sheared, uint32_t cell,
                                const glm::uvec3& entry, float tCurrent) {
    TetrahedronStep step;
    CellCrossing& crossing = step.crossing;
    crossing.cell = cell;
    crossing.closed = true;
    const uint32_t fourth = tsfsl::vertexOppositeFace(brick.tetrahedra, cell, entry.x, entry.y, entry.z);

    const bool values = SamplingMode(brick.params.mode_counts.x) != SamplingMode::Constant;
    struct Corner {
        glm::vec3 position;
        VertexValue value;
    };
    auto corner = [&](uint32_t v) {
        return Corner{shearVertex(sheared, vertexPosition(brick.vertices, v)), values ? brick.values[v] : VertexValue(0.0f)};
    };
    const Corner a = corner(entry.x), b = corner(entry.y), c = corner(entry.z), d = corner(fourth);
    const float eab = edgeFunction(a.position, b.position), ebc = edgeFunction(b.position, c.position),
                eca = edgeFunction(c.position, a.position);
    const bool positive = eab + ebc + eca >= 0.0f;
    const float eda = edgeFunction(d.position, a.position), edb = edgeFunction(d.position, b.position),
                edc = edgeFunction(d.position, c.position);
    // How well the face (x, y, d) holds the ray: 3 strictly inside, 2 on its boundary, 1 on
    // the boundary of a face seen edge-on (all its edge functions 0 at the ray), 0 outside.
    auto holds = [&](float edx, float edy, float exy) {
        const bool closed = positive ? edx >= 0.0f && edy <= 0.0f : edx <= 0.0f && edy >= 0.0f;
        const bool strict = positive ? edx > 0.0f && edy < 0.0f : edx < 0.0f && edy > 0.0f;
        return !closed ? 0 : -edy + edx + exy == 0.0f ? 1 : strict ? 3 : 2;
    };
    const int holdsC = holds(eda, edb, eab), holdsA = holds(edb, edc, ebc), holdsB = holds(edc, eda, eca);
    // The entry corner the exit leaves out (0 a, 1 b, 2 c): the face that holds the ray best,
    // the first of (a, b, d), (b, c, d), (c, a, d) among equals.
    const int left = holdsC >= holdsA && holdsC >= holdsB ? 2 : holdsA >= holdsB ? 0 : 1;
    const Corner& x = left == 2 ? a : left == 0 ? b : c;
    const Corner& y = left == 2 ? b : left == 0 ? c : a;
    const float exy = left == 2 ? eab : left == 0 ? ebc : eca;
    const float edx = left == 2 ? eda : left == 0 ? edb : edc;
    const float edy = left == 2 ? edb : left == 0 ? edc : eda;
    step.across = tsfsl::acrossFace(brick.tetrahedra, cell, entry[left]);
    // Barycentric weights of (x, y, d): e(y, d) = -e(d, y), e(d, x), e(x, y).
    const float wx = -edy, wy = edx;
    const float sum = wx + wy + exy;
    float t = tCurrent;
    glm::vec3 weights(1.0f / 3.0f);
    if (sum != 0.0f) {
        t = (wx * x.position.z + wy * y.position.z + exy * d.position.z) / sum;
        const float inverse = 1.0f / sum;
        weights = {wx * inverse, wy * inverse, exy * inverse};
    }
    const bool boundaryExit = (step.across & tsfsl::kAcrossBoundaryBit) != 0u;
    crossing.exit = {true, t, boundaryExit ? tsfsl::linkOf(step.across) : 0u, boundaryExit, 0u};
    step.exitValue = weights.x * x.value + weights.y * y.value + weights.z * d.value;
    step.exitEntry = {entry[(left + 1) % 3], entry[(left + 2) % 3], fourth};
    return step;
}

namespace {

// Whether a ray that leaves the mesh at t is still inside the brick's cell bounds more than
// `tolerance` beyond: every face a later depth layer could enter through lies in them, so a
// ray past them is done with the brick (a box-shaped mesh's rays, say, which leave it on its
// bounds). What lies within the tolerance is shorter than the traversal resolves.
bool mayMeetCellsAgain(const scene::Ray& ray, const UnstructuredBrickParams& p, float t, float tolerance) {
    float t0, t1;
    return intersectBox(ray, glm::vec3(p.cells_min), glm::vec3(p.cells_max), t0, t1) && t1 - t > tolerance;
}

}  // namespace

bool startsLayer(const UnstructuredBrickParams& params, const scene::Ray& ray, uint32_t entryFace, uint32_t entryDepth,
                 glm::vec2 interval, float& tb0, float& tb1) {
    if (entryFace == kNoFace) return false;
    const float tEntry = std::bit_cast<float>(entryDepth);
    if (!std::isfinite(tEntry)) return false;
    if (!intersectBox(ray, glm::vec3(params.box_min), glm::vec3(params.box_max), tb0, tb1)) return false;
    tb0 = std::max(tb0, interval.x);
    tb1 = std::min(tb1, interval.y);
    return tEntry < tb1;
}

LayerRayResult traverseRay(const MarchFrame& frame, std::span<const glm::vec4> table, const UnstructuredBrickView& brick,
                           const scene::Ray& ray, uint32_t entryFace, uint32_t entryDepth, glm::vec4 accumulation,
                           glm::vec2 interval, std::vector<CellSegment>* segments) {
    LayerRayResult result{accumulation, kNoFurtherLayer};
    const UnstructuredBrickParams& p = brick.params;
    float tb0, tb1;
    if (!startsLayer(p, ray, entryFace, entryDepth, interval, tb0, tb1)) return result;
    const float tEntry = std::bit_cast<float>(entryDepth);

    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    Compositing state{glm::vec3(accumulation), 1.0f - accumulation.a, accumulation.r, false};
    if (!mip && state.transmittance < frame.background_and_termination.w) return result;

    const SamplingMode mode = SamplingMode(p.mode_counts.x);
    const float inverseUnitDistance = frame.window_and_step.z / frame.window_and_step.w;
    const float diagonal = glm::length(glm::vec3(p.box_max) - glm::vec3(p.box_min));
    const ShearedRay sheared = shearRay(ray.origin, ray.direction);
    const bool boundary = drawsBoundary(frame);

    tsfsl::FaceRef cell{entryFace & tsfsl::kLinkMask, (entryFace & tsfsl::kFlagBit) != 0u};
    float tCur = tEntry;
    RecentFaces recent;
    std::fill(std::begin(recent.address), std::end(recent.address), kNoFace);
    recent.add(cell.address);
    VertexValue s0(0.0f);
    bool first = true;
    uint32_t steps = 0;
    // Walking tetrahedra (walkTetrahedron): the face the ray entered its cell through, the
    // cell's local index, and the neighbour table's word across the exit.
    const bool walks = brick.walksTetrahedra();
    glm::uvec3 walkEntry(0u);
    uint32_t walkCell = 0, across = 0;
    for (;; ++steps) {
        if (steps >= p.mode_counts.z) {
            result.exitDepth = kStepLimitExceeded;
            break;
        }
        CellCrossing crossing;
        VertexValue exitValue(0.0f);
        if (walks && !first) {
            const TetrahedronStep step = walkTetrahedron(brick, sheared, walkCell, walkEntry, tCur);
            crossing = step.crossing;
            exitValue = step.exitValue;
            walkEntry = step.exitEntry;
            across = step.across;
        } else {
            crossing = crossCell(brick, ray, sheared, cell, tCur, p.box_max.w * (std::abs(tCur) + diagonal), recent, first);
            if (mode != SamplingMode::Constant && crossing.exit.found) exitValue = hitValue(brick, sheared, crossing.exit);
            if (walks && crossing.exit.found) {
                walkEntry = faceTriangle(brick.words, crossing.exit.address, brick.words[crossing.exit.address], 0u);
                across = tsfsl::acrossFace(brick.tetrahedra, crossing.cell,
                                           tsfsl::vertexOppositeFace(brick.tetrahedra, crossing.cell, walkEntry.x,
                                                                     walkEntry.y, walkEntry.z));
            }
        }
        if (!crossing.closed) {
            result.exitDepth = kStepLimitExceeded;
            break;
        }
        const FaceHit& exitHit = crossing.exit;
        const FaceHit& entryHit = crossing.entry;
        const uint32_t cellIndex = crossing.cell;
        if (!exitHit.found) {
            result.exitDepth = kExitNotFound;
            break;
        }
        // The mesh boundary where the ray enters it inside this brick's box (each boundary
        // point lies in one box, so one brick draws it).
        if (first && boundary && (entryFace & kFaceReferenceOnMeshBoundaryBit) != 0u && tEntry >= tb0 &&
            entryHit.found && compositeBoundary(state, frame, brick, ray, entryHit, true))
            break;

        Segment s{};
        s.t1 = std::max(exitHit.t, tCur);
        s.t0 = tCur;
        if (mode == SamplingMode::Constant) {
            s.s0 = s.s1 = brick.values[cellIndex];
        } else {
            s.s1 = exitValue;
            if (first) {
                s.t0 = entryHit.found ? std::min(entryHit.t, tCur) : tCur;
                s0 = entryHit.found ? hitValue(brick, sheared, entryHit) : s.s1;
            }
            s.s0 = s0;
            // A tetrahedron's mean value interpolant is the linear one: no mean value sample.
            s.meanValue = !walks && (mode == SamplingMode::MeanValue ||
                                     (mode == SamplingMode::Adaptive && s.t1 - s.t0 > p.box_min.w));
            if (s.meanValue) {
                const float tMid = 0.5f * (s.t0 + s.t1);
                s.sMid = meanValueAt(brick, cell, ray.origin + tMid * ray.direction,
                                     kMeanValueVertexEpsilon * (s.t1 - s.t0), 0.5f * (s.s0 + s.s1));
            }
        }
        if (segments) segments->push_back({cellIndex, s.t0, s.t1, s.s0.x, s.s1.x});

        if (compositeSegment(state, frame, table, s, std::max(tCur, tb0), std::min(s.t1, tb1), inverseUnitDistance) ||
            s.t1 >= tb1)
            break;
        const bool leavesSubmesh =
            walks ? (across & tsfsl::kAcrossBoundaryBit) != 0u
                  : exitHit.cellInFront && tsfsl::linkOf(brick.words[exitHit.address]) == tsfsl::kNoLink;
        if (leavesSubmesh) {
            // Faces without a cell behind them inside the box lie on the mesh boundary (the
            // faces towards other bricks' cells lie outside it).
            if (boundary && s.t1 >= tb0) compositeBoundary(state, frame, brick, ray, exitHit, false);
            if (mayMeetCellsAgain(ray, p, s.t1, p.box_max.w * (std::abs(s.t1) + diagonal)))
                result.exitDepth = std::bit_cast<uint32_t>(s.t1);
            break;
        }
        if (walks) {
            walkCell = across;
        } else {
            cell = {exitHit.address, !exitHit.cellInFront};
            recent.add(cell.address);
        }
        tCur = s.t1;
        s0 = s.s1;
        first = false;
    }
    if (isTraversalFailure(result.exitDepth)) {
        TraversalFailure& f = result.failure;
        f.marker = result.exitDepth;
        f.steps = steps;
        f.entryFace = entryFace;
        f.entryDepth = entryDepth;
        f.origin = ray.origin;
        f.direction = ray.direction;
        f.interval = interval;
        f.tCurrent = tCur;
        f.cell = walks && !first ? walkCell | kTetrahedronCellBit : faceReference(cell.address, cell.cellInFront);
        f.recent = recent.newestFirst();
        f.accumulation = accumulation;
    }
    if (state.sampled)
        result.accumulation = mip ? glm::vec4(state.largest, 0.0f, 0.0f, 1.0f) : glm::vec4(state.color, 1.0f - state.transmittance);
    return result;
}

std::optional<TraversalFailure> traverseLayer(const MarchFrame& frame, std::span<const glm::vec4> table,
                                              const UnstructuredBrickView& brick, std::span<const uint32_t> entryFace,
                                              std::span<const uint32_t> entryDepth, AccumulationImage& image,
                                              std::vector<uint32_t>& exitDepth, unsigned threads,
                                              std::span<const glm::vec2> intervals) {
    const size_t pixels = size_t(image.width) * image.height;
    if (image.width != frame.mode_table_size.z || image.height != frame.mode_table_size.w)
        throw std::invalid_argument("accumulation image size differs from the march frame's");
    if (entryFace.size() != pixels || entryDepth.size() != pixels)
        throw std::invalid_argument("ray-setup images differ in size from the accumulation image");
    if (!intervals.empty() && intervals.size() != pixels)
        throw std::invalid_argument("the ray interval image differs in size from the accumulation image");
    exitDepth.assign(pixels, kNoFurtherLayer);
    threads = std::max(1u, threads);
    // Per thread the failed ray of its lowest pixel index.
    std::vector<std::optional<TraversalFailure>> failures(threads);
    auto rows = [&](uint32_t firstRow, uint32_t stride) {
        for (uint32_t y = firstRow; y < image.height; y += stride)
            for (uint32_t x = 0; x < image.width; ++x) {
                const size_t i = size_t(y) * image.width + x;
                const scene::Ray ray = scene::packedCameraRay(frame.camera, x, y);
                LayerRayResult r = traverseRay(frame, table, brick, ray, entryFace[i], entryDepth[i], image.at(x, y),
                                               intervals.empty() ? kWholeRay : intervals[i]);
                image.at(x, y) = r.accumulation;
                exitDepth[i] = r.exitDepth;
                if (isTraversalFailure(r.exitDepth) && !failures[firstRow]) {
                    r.failure.pixelX = x;
                    r.failure.pixelY = y;
                    failures[firstRow] = r.failure;
                }
            }
    };
    {
        std::vector<std::jthread> workers;
        for (unsigned i = 1; i < threads; ++i) workers.emplace_back(rows, i, threads);
        rows(0, threads);
    }
    std::optional<TraversalFailure> first;
    for (const std::optional<TraversalFailure>& f : failures)
        if (f && (!first || std::pair(f->pixelY, f->pixelX) < std::pair(first->pixelY, first->pixelX))) first = f;
    return first;
}

}  // namespace facetray::volume
