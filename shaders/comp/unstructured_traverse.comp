#version 460
#extension GL_GOOGLE_include_directive : require
// TSFSL traversal of one depth layer of one unstructured brick (thesis §2.4.2.3, Figure
// 2.19): every pixel's ray from the ray-setup entry face through the brick's cells, each
// cell segment sampled and composited into the accumulation image, and the depth where the
// ray left the submesh written for the next layer's ray setup. The specification is the
// C++ reference in engine/volume/unstructured_traversal.{h,cpp}; this shader performs the
// same operations in the same order.
//
// Descriptor set 0 (mirrored in engine/volume/unstructured_params.h):
//   binding 0  storage buffer  MarchFrame (160 bytes)
//   binding 1  uniform texel buffer  r32ui    the brick's TSFSL array
//   binding 2  uniform texel buffer  rgba32f  vertex v: x, y, z and its scalar (point values; 0 in
//                                             the constant mode), fan centroids included
//                                             (engine/volume/device_vertices.h)
//   binding 3  uniform texel buffer  rg32f    (scalar, DOI) per local cell (constant), or r32f: the
//                                             DOI per vertex (point values)
//   binding 4  uniform texel buffer  rgba32f transfer_table
//   binding 5  storage image   r32ui entry_face     (readonly)
//   binding 6  storage image   r32ui entry_depth    (readonly)
//   binding 7  storage image   rgba32f accumulation (read and written)
//   binding 8  storage image   r32ui exit_depth     (written for every pixel)
//   binding 9  storage image   rg32f ray_interval   (readonly) (near, far): samples only there
//   binding 10 storage buffer  uint failures[]      traversal-check slots (traversal_check_pass.h):
//                                                   the first failed ray of this dispatch's slot
//                                                   writes its state (traversal_failure.h)
//   binding 11 storage buffer  uint resume[]        rays waiting for the next dispatch
//                                                   (traversal_resume_pass.h)
//   binding 12 uniform texel buffer  rgba32ui  the neighbour table of a brick of tetrahedra
//                                             (mesh/tsfsl/tetrahedron_table.h), two texels a
//                                             cell: its vertices, what lies across its faces
//   binding 13 storage buffer  the dispatch's parameters: UnstructuredBrickParams (std430, 96
//                              bytes), then uvec4 slot_dispatch, uvec4 resume_layout (TraversalPush
//                              of unstructured_traversal_pass.cpp).
// Local size 8x8x1. The first dispatch of a brick and layer: ceil(rect width / 8) x
// ceil(rect height / 8) x 1 over pixel_rect (exit_depth outside it is left unwritten: the
// next layer and the check read only the rect). A ray that has run its loop budget stops at
// a cell boundary and waits; every later dispatch (indirect, one invocation per waiting ray)
// carries on the rays the one before it left waiting; rays the last one leaves waiting are
// seen by the host in the records, which renders the frame again with more dispatches.

// Settled when the pipeline is built (UnstructuredPipelines::traverse, TraversalVariant): the
// brick's sampling mode (SAMPLING_*), the frame's compositing mode and boundary style, and
// whether the brick has fan faces. llvmpipe executes both sides of a branch on a runtime value
// under a lane mask; with these constant the mean-value, boundary, maximum-intensity and fan
// code is gone where it is not needed.
layout(constant_id = 0) const uint samplingMode = 1u;
layout(constant_id = 1) const uint compositingMode = 0u;
layout(constant_id = 2) const uint boundaryStyle = 0u;
layout(constant_id = 3) const bool brickHasFans = true;
layout(constant_id = 4) const bool brickTetrahedra = false;
#define COMPOSITING_MODE compositingMode
#define BOUNDARY_STYLE boundaryStyle
#define TSFSL_HAS_FANS brickHasFans

#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 4
#include "dispatch_parameters.glsl"
#include "march_frame.glsl"
#include "optical_model.glsl"
#include "ray_face_intersection.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

// Texel buffers rather than storage buffers: on llvmpipe a storage-buffer load at an address
// that differs per lane is a loop over the lanes, a texel fetch one gather. The vertices are
// 16-byte texels: llvmpipe loads a four-component texel with one load a lane, where it
// loads a three-component one component by component (hotRoomDual's traversal 1450 -> 1232
// ms against three one-component fetches). The vertex's scalar rides in w.
layout(set = 0, binding = 1) uniform usamplerBuffer wordTexels;
layout(set = 0, binding = 2) uniform samplerBuffer vertexTexels;
layout(set = 0, binding = 3) uniform samplerBuffer valueTexels;
layout(set = 0, binding = 12) uniform usamplerBuffer tetrahedronTexels;
#define TSFSL_WORD(i) texelFetch(wordTexels, int(i)).r
#define TSFSL_VERTEX(v) texelFetch(vertexTexels, int(v)).xyz
layout(set = 0, binding = 5, r32ui) uniform readonly uimage2D entry_face_image;
layout(set = 0, binding = 6, r32ui) uniform readonly uimage2D entry_depth_image;
layout(set = 0, binding = 7, rgba32f) uniform image2D accumulation_image;
layout(set = 0, binding = 8, r32ui) uniform writeonly uimage2D exit_depth_image;
layout(set = 0, binding = 9, rg32f) uniform readonly image2D ray_interval_image;
layout(std430, set = 0, binding = 10) buffer TraversalFailures { uint failures[]; };
layout(std430, set = 0, binding = 11) buffer TraversalResume { uint resume[]; };

struct UnstructuredBrickParams {
    vec4 box_min;      // xyz: brick box; w: adaptive threshold
    vec4 box_max;      // xyz: brick box; w: relative t tolerance
    uvec4 mode_counts; // sampling mode (read as samplingMode), pointCount, step limit, face limit
    ivec4 pixel_rect;  // the pixels dispatched: x0, y0, x1, y1 inclusive
    vec4 cells_min;    // xyz: the bounds of the brick's cells
    vec4 cells_max;
    uvec4 slot_dispatch; // x: the traversal-check slot of this brick and layer, y: dispatch (0 the
                         // first), z: records per slot, w: loop runs per ray (0: no budget)
    uvec4 resume_layout; // x: list word, y: list capacity, z: state word
};
DISPATCH_PARAMETERS(13) BrickParamsBuffer { UnstructuredBrickParams values; } brickBuffer;
// A copy made at the start of main, as march_frame.glsl's frame.
UnstructuredBrickParams brick;

#include "tsfsl.glsl"
#include "unstructured_face_geometry.glsl"
#include "unstructured_mean_value.glsl"
#include "ray_box.glsl"
#include "layer_start.glsl"

const uint SAMPLING_CONSTANT = 0u;
const uint SAMPLING_MEAN_VALUE = 2u;
const uint SAMPLING_ADAPTIVE = 3u;
const uint NO_FACE = 0xFFFFFFFFu;
const uint NO_FURTHER_LAYER = 0xFFFFFFFFu;
const uint STEP_LIMIT_EXCEEDED = 0xFFFFFFFEu;
const uint EXIT_NOT_FOUND = 0xFFFFFFFDu;
const uint LOOP_CUT = 0xFFFFFFFCu;
const float FAR_AWAY = 3.0e38;
const float MAX_SUB_STEPS = 1048576.0;
const float MEAN_VALUE_VERTEX_EPSILON = 1.0e-4;

// A candidate hit, three words to keep the per-lane state small: t (FAR_AWAY or -FAR_AWAY
// until found: candidates replace one another only by strict comparisons with t), the face
// address with TSFSL_FLAG_BIT set when the cell lies in front, and the triangle.
struct FaceHit {
    float t;
    uint face;
    uint triangle;
};

bool hitFound(FaceHit hit) { return abs(hit.t) < FAR_AWAY; }
uint hitAddress(FaceHit hit) { return hit.face & TSFSL_LINK_MASK; }
bool hitCellInFront(FaceHit hit) { return (hit.face & TSFSL_FLAG_BIT) != 0u; }

struct Segment {
    float t0, t1;
    vec2 s0, s1;
    vec2 sMid;
    bool meanValue;
};

// The entry faces of the last eight cells, newest first (the reference's recent faces).
// Two vectors shifted by a fixed amount rather than an array with a moving index: a
// dynamically indexed array lives in per-lane scratch memory on CPU drivers.
uvec4 recentNewer = uvec4(0xFFFFFFFFu), recentOlder = uvec4(0xFFFFFFFFu);

void addRecent(uint address) {
    recentOlder = uvec4(recentNewer.w, recentOlder.xyz);
    recentNewer = uvec4(address, recentNewer.xyz);
}

// Set where a loop ended with its condition still true: the driver cut the invocation's loops
// short (llvmpipe ends every loop of an invocation once all its loops together have iterated
// 65535 times, LP_MAX_TGSI_LOOP_ITERATIONS). The ray is then marked LOOP_CUT, not drawn wrong.
bool loopCut = false;

// Loop runs of this ray in this dispatch, every loop's iterations counted (traversal_budget.h).
uint work = 0u;

bool isRecent(uint address) { return any(equal(recentNewer, uvec4(address))) || any(equal(recentOlder, uvec4(address))); }

// kTraversalCheckWords and kTraversalRecordWord of traversal_check_pass.h.
const uint TRAVERSAL_CHECK_WORDS = 32u;
const uint TRAVERSAL_RECORD_WORD = 4u;

// The first failed ray of the slot writes its TraversalFailure (traversal_failure.h, toWords):
// enough to replay exactly this ray on the host.
void recordFailure(uvec2 pixel, uint marker, uint steps, uint entryFace, uint entryDepth, Ray ray, vec2 interval,
                   float tCur, uint cellWord, vec4 accumulation) {
    const uint base = TRAVERSAL_CHECK_WORDS * brick.slot_dispatch.x;
    if (atomicAdd(failures[base + 3u], 1u) != 0u) return;
    const uint r = base + TRAVERSAL_RECORD_WORD;
    failures[r] = pixel.x | (pixel.y << 16);
    failures[r + 1u] = marker;
    failures[r + 2u] = steps;
    failures[r + 3u] = entryFace;
    failures[r + 4u] = entryDepth;
    // No loops here: after a cut every loop of the invocation runs at most once.
    failures[r + 5u] = floatBitsToUint(ray.origin.x);
    failures[r + 6u] = floatBitsToUint(ray.origin.y);
    failures[r + 7u] = floatBitsToUint(ray.origin.z);
    failures[r + 8u] = floatBitsToUint(ray.direction.x);
    failures[r + 9u] = floatBitsToUint(ray.direction.y);
    failures[r + 10u] = floatBitsToUint(ray.direction.z);
    failures[r + 11u] = floatBitsToUint(interval.x);
    failures[r + 12u] = floatBitsToUint(interval.y);
    failures[r + 13u] = floatBitsToUint(tCur);
    failures[r + 14u] = cellWord;
    failures[r + 15u] = recentNewer.x;
    failures[r + 16u] = recentNewer.y;
    failures[r + 17u] = recentNewer.z;
    failures[r + 18u] = recentNewer.w;
    failures[r + 19u] = recentOlder.x;
    failures[r + 20u] = recentOlder.y;
    failures[r + 21u] = recentOlder.z;
    failures[r + 22u] = recentOlder.w;
    const uvec4 a = floatBitsToUint(accumulation);
    failures[r + 23u] = a.x;
    failures[r + 24u] = a.y;
    failures[r + 25u] = a.z;
    failures[r + 26u] = a.w;
}

// (scalar, DOI) of cell i (the constant mode) or of vertex i (fan centroids included).
vec2 storedValue(uint i) {
    if (samplingMode == SAMPLING_CONSTANT) return texelFetch(valueTexels, int(i)).xy;
    return vec2(texelFetch(vertexTexels, int(i)).w, texelFetch(valueTexels, int(i)).r);
}

// A vertex of the tetrahedron a ray is in: its position in the ray's sheared frame and, where
// the brick holds point values, its value.
struct TetrahedronCorner {
    vec3 position;
    vec2 value;
};

// The vertex words of the triangle face at address (a tetrahedron's faces are all triangles).
uvec3 triangleFaceVertices(uint address) {
    return uvec3(TSFSL_WORD(address + 1u), TSFSL_WORD(address + 2u), TSFSL_WORD(address + 3u));
}

TetrahedronCorner loadTetrahedronCorner(ShearedRay sheared, uint v) {
    return TetrahedronCorner(shearVertex(sheared, vertexPosition(v)),
                             samplingMode == SAMPLING_CONSTANT ? vec2(0.0) : storedValue(v));
}

// The four corners of the tetrahedron crossTetrahedron crossed: known holds the indices of c0,
// c1 and c2, c3 is the fourth. hitValue and enterThrough read the cell's corners from here
// instead of fetching them again.
struct ShearedTetrahedron {
    uvec3 known;
    TetrahedronCorner c0, c1, c2, c3;
};
ShearedTetrahedron tetrahedron;

TetrahedronCorner tetrahedronCorner(uint i) {
    return i == tetrahedron.known.x ? tetrahedron.c0
         : i == tetrahedron.known.y ? tetrahedron.c1
         : i == tetrahedron.known.z ? tetrahedron.c2
                                    : tetrahedron.c3;
}

vec2 hitValue(ShearedRay sheared, FaceHit hit) {
    const uint address = hitAddress(hit);
    if (brickTetrahedra) {
        // The hit is on the tetrahedron crossed last: its vertices are sheared already.
        const uvec3 tri = triangleFaceVertices(address);
        const TetrahedronCorner a = tetrahedronCorner(tri.x), b = tetrahedronCorner(tri.y), c = tetrahedronCorner(tri.z);
        const vec3 w = shearedTriangleWeights(a.position, b.position, c.position);
        return w.x * a.value + w.y * b.value + w.z * c.value;
    }
    const uint header = TSFSL_WORD(address);
    const uvec3 tri = faceTriangle(address, header, hit.triangle);
    const vec3 w = triangleWeights(sheared, vertexPosition(tri.x), vertexPosition(tri.y), vertexPosition(tri.z));
    return w.x * storedValue(tri.x) + w.y * storedValue(tri.y) + w.z * storedValue(tri.z);
}

vec2 meanValueAt(FaceRef start, vec3 x, float vertexEpsilon, vec2 fallback) {
    MeanValueSums sums = MeanValueSums(vec2(0.0), 0.0, false, vec2(0.0));
    uint unusedCell = 0u;
    FaceRef face = start;
    uint faces = 0u;
    // The next header and each ring word fetched ahead, as in crossCell.
    uint header = TSFSL_WORD(face.address);
    do {
        const FaceRef next = nextFace(face, header, unusedCell);
        const uint nextHeader = TSFSL_WORD(next.address);
        const float orientation = face.cellInFront ? 1.0 : -1.0;
        const uint triangles = faceTriangleCount(header);
        const bool fan = brickHasFans && triangles > 2u;
        // Each vertex is seen from x once per face (faceRingWord).
        const uint apexIndex = TSFSL_WORD(face.address + 1u);
        const MeanValueVertex apex = meanValueVertex(x, vertexPosition(apexIndex), storedValue(apexIndex));
        const uint ring = faceRingWord(face.address, fan);
        uint v = TSFSL_WORD(ring);
        MeanValueVertex b = meanValueVertex(x, vertexPosition(v), storedValue(v));
        uint ahead = TSFSL_WORD(ring + ringVertexAfter(0u, triangles, fan));
        uint i = 0u;
        for (; i < triangles; ++i) {
            v = ahead;
            ahead = TSFSL_WORD(ring + ringVertexAfter(min(i + 1u, triangles - 1u), triangles, fan));
            const MeanValueVertex c = meanValueVertex(x, vertexPosition(v), storedValue(v));
            addMeanValueTriangle(sums, apex, b, c, orientation, vertexEpsilon);
            b = c;
        }
        loopCut = loopCut || i < triangles;
        work += i + 1u;
        face = next;
        header = nextHeader;
    } while (face.address != start.address && !sums.exact && ++faces < brick.mode_counts.w);
    loopCut = loopCut || (face.address != start.address && !sums.exact && faces < brick.mode_counts.w);
    return meanValueResult(sums, fallback);
}

vec2 lerpValue(vec2 a, vec2 b, float f) { return a + (b - a) * f; }

// Linear from s0 at t0 to s1 at t1, through sMid at the midpoint for a mean value segment.
vec2 segmentValue(Segment s, float t) {
    if (!(s.t1 > s.t0)) return s.s0;
    const float f = clamp((t - s.t0) / (s.t1 - s.t0), 0.0, 1.0);
    if (!s.meanValue) return lerpValue(s.s0, s.s1, f);
    return f < 0.5 ? lerpValue(s.s0, s.sMid, 2.0 * f) : lerpValue(s.sMid, s.s1, 2.0 * f - 1.0);
}

// The normal of the hit triangle as stored (its sign does not matter to the boundary models).
vec3 hitNormal(FaceHit hit) {
    const uint address = hitAddress(hit);
    const uvec3 tri = faceTriangle(address, TSFSL_WORD(address), hit.triangle);
    const vec3 p0 = vertexPosition(tri.x);
    return cross(vertexPosition(tri.y) - p0, vertexPosition(tri.z) - p0);
}

// mayMeetCellsAgain of the reference: whether a ray that leaves the mesh at t is still inside
// the brick's cell bounds more than the t tolerance beyond, so that a later depth layer may
// find it an entry.
bool mayMeetCellsAgain(Ray ray, float t, float tolerance) {
    float t0, t1;
    return intersectBox(ray, brick.cells_min.xyz, brick.cells_max.xyz, t0, t1) && t1 - t > tolerance;
}

// Composites the boundary sample of a hit where the ray enters (frontFace) or leaves the
// mesh; returns true when the ray terminated early.
bool compositeBoundary(inout vec3 color, inout float transmittance, inout bool sampled, Ray ray, FaceHit hit,
                       bool frontFace) {
    const vec4 c = boundarySample(hitNormal(hit), ray.direction, frontFace);
    color += transmittance * c.a * c.rgb;
    transmittance *= 1.0 - c.a;
    sampled = true;
    return transmittance < frame.background_and_termination.w;
}

// Samples [a, b) of the segment; returns true when the ray terminated early.
bool compositeSegment(inout vec3 color, inout float transmittance, inout float largest, inout bool sampled, Segment s,
                      float a, float b, float inverseUnitDistance) {
    if (!(b > a)) return false;
    const float step = frame.window_and_step.w;
    const float len = b - a;
    const float n = min(max(1.0, ceil(len / step)), MAX_SUB_STEPS);
    const float h = len / n;
    const float exponent = h * inverseUnitDistance;
    const bool mip = COMPOSITING_MODE == MARCH_MODE_MAXIMUM_INTENSITY;
    float j = 0.0;
    for (; j < n; j += 1.0) {
        const float t = a + (j + 0.5) * h;
        const vec2 here = segmentValue(s, t);
        const float value = windowScalar(here.x, frame.window_and_step.x, frame.window_and_step.y);
        sampled = true;
        if (mip) {
            largest = max(largest, value);
            continue;
        }
        const vec4 c = classifySample(value, here.y);
        const float alpha = correctOpacity(c.a, exponent);
        color += transmittance * alpha * c.rgb;
        transmittance *= 1.0 - alpha;
        if (transmittance < frame.background_and_termination.w) {
            work += uint(j) + 1u;
            return true;
        }
    }
    loopCut = loopCut || j < n;
    work += uint(j);
    return false;
}

// What crossCell of the reference finds in one cell: the exit (the nearest hit ahead, else the
// nearest behind), with findEntry also the entry hit (the farthest hit entering the cell up to
// tCur), the cell's local index and whether its face cycle closed. findEntry is a constant at
// each call: llvmpipe runs both sides of a branch under a lane mask, so the cell-to-cell loop
// compiles without the entering test that only the first cell of a layer needs.
struct CellCrossing {
    FaceHit exit;
    FaceHit entry;
    uint cell;
    bool closed;
    vec2 exitValue;  // the value where the ray leaves (not with constant sampling)
    uint exitHeader; // the exit face's header word (not where the walk crossed the cell)
    uint across;     // in a brick of tetrahedra: the neighbour table's word across the exit
};

// One triangle of a face, its sheared vertices (apex, q1, q2) wound with the normal out of the
// current cell: a hit ahead of tCur is a candidate exit, one behind a fallback; with findEntry
// the same triangle the other way round is a candidate entry.
void testTriangle(inout CellCrossing crossing, inout FaceHit behind, inout FaceHit behindAny, uint address,
                  uint faceWord, uint i, vec3 apex, vec3 q1, vec3 q2, float tCur, float tolerance, bool findEntry) {
    float t;
    if (intersectSheared(apex, q1, q2, t)) {
        const FaceHit hit = FaceHit(t, faceWord, i);
        const bool recentFace = isRecent(address);
        const bool ahead = t > tCur || (t >= tCur - tolerance && !recentFace);
        if (ahead && t < crossing.exit.t) crossing.exit = hit;
        if (!ahead && !recentFace && t > behind.t) behind = hit;
        if (!ahead && t > behindAny.t) behindAny = hit;
    } else if (findEntry && intersectSheared(apex, q2, q1, t)) {
        if (t <= tCur + tolerance && t > crossing.entry.t) crossing.entry = FaceHit(t, faceWord, i);
    }
}

// Where a ray's layer in a brick of tetrahedra starts: the vertices of the cell's first face,
// the face it enters through, fetched and sheared.
void loadTetrahedronEntryFace(FaceRef cell, ShearedRay sheared) {
    const uvec3 v = triangleFaceVertices(cell.address);
    const TetrahedronCorner none = TetrahedronCorner(vec3(0.0), vec2(0.0));
    tetrahedron = ShearedTetrahedron(v, loadTetrahedronCorner(sheared, v.x), loadTetrahedronCorner(sheared, v.y),
                                     loadTetrahedronCorner(sheared, v.z), none);
}

// crossCell in a brick of tetrahedra only (brickTetrahedra), for a layer's first cell after
// loadTetrahedronEntryFace: the same tests in the same order on the same sheared vertices, but
// a tetrahedron has four vertices where its faces name twelve: the one of the second face not
// on the first is fetched and sheared, the others were (the host sets brickTetrahedra only where
// every cell has four triangles on four distinct vertices).
CellCrossing crossTetrahedron(FaceRef cell, ShearedRay sheared, float tCur, float tolerance, bool findEntry) {
    CellCrossing crossing = CellCrossing(FaceHit(FAR_AWAY, 0u, 0u), FaceHit(-FAR_AWAY, 0u, 0u), 0u, false, vec2(0.0), 0u, 0u);
    FaceHit behind = FaceHit(-FAR_AWAY, 0u, 0u);
    FaceHit behindAny = FaceHit(-FAR_AWAY, 0u, 0u);
    FaceRef face = cell;
    // A constant trip count: the loop is unrolled, so what the first two faces fetch is not
    // under a branch.
    for (uint k = 0u; k < 4u; ++k) {
        const uint header = TSFSL_WORD(face.address);
        const uvec3 v = triangleFaceVertices(face.address);
        if (k == 1u) {
            const uvec3 known = tetrahedron.known;
            const uint fourth = all(notEqual(uvec3(v.x), known)) ? v.x : all(notEqual(uvec3(v.y), known)) ? v.y : v.z;
            tetrahedron.c3 = loadTetrahedronCorner(sheared, fourth);
        }
        const vec3 apex = tetrahedronCorner(v.x).position;
        const vec3 b = tetrahedronCorner(v.y).position;
        const vec3 c = tetrahedronCorner(v.z).position;
        testTriangle(crossing, behind, behindAny, face.address, face.address | (face.cellInFront ? TSFSL_FLAG_BIT : 0u),
                     0u, apex, face.cellInFront ? c : b, face.cellInFront ? b : c, tCur, tolerance, findEntry);
        face = nextFace(face, header, crossing.cell);
    }
    work += 8u;  // what crossCell counts: one triangle and one face, four times
    crossing.closed = face.address == cell.address;
    if (!hitFound(crossing.exit)) crossing.exit = hitFound(behind) ? behind : behindAny;
    return crossing;
}

CellCrossing crossCell(FaceRef cell, Ray ray, ShearedRay sheared, float tCur, float tolerance, bool findEntry) {
    if (brickTetrahedra) return crossTetrahedron(cell, sheared, tCur, tolerance, findEntry);
    CellCrossing crossing = CellCrossing(FaceHit(FAR_AWAY, 0u, 0u), FaceHit(-FAR_AWAY, 0u, 0u), 0u, false, vec2(0.0), 0u, 0u);
    FaceHit behind = FaceHit(-FAR_AWAY, 0u, 0u);
    FaceHit behindAny = FaceHit(-FAR_AWAY, 0u, 0u);
    uint faces = 0u;
    FaceRef face = cell;
    // Each face's header names the next face: the next header is fetched before this face's
    // triangles are tested, and each ring word a triangle ahead, so that the loads overlap
    // the arithmetic instead of waiting one after the other.
    uint header = TSFSL_WORD(face.address);
    do {
        const FaceRef next = nextFace(face, header, crossing.cell);
        const uint nextHeader = TSFSL_WORD(next.address);
        const uint size = tsfslSize(header);
        const bool fan = brickHasFans && size > TSFSL_MAX_PLAIN_VERTICES;
        const uint triangles = fan ? size - TSFSL_FAN_EXTRA_WORDS : size - 2u;
        const uint data = face.address + 1u;
        const uint faceWord = face.address | (face.cellInFront ? TSFSL_FLAG_BIT : 0u);
        // Each vertex is sheared once per face (faceRingWord). A fan's apex is its centroid, the
        // centre of its bounding sphere.
        const vec3 apexPosition = vertexPosition(TSFSL_WORD(data));
        if (!fan || raySphereMayHit(ray, apexPosition, uintBitsToFloat(TSFSL_WORD(data + 1u)))) {
            const uint ring = faceRingWord(face.address, fan);
            const vec3 apex = shearVertex(sheared, apexPosition);
            vec3 b = shearVertex(sheared, vertexPosition(TSFSL_WORD(ring)));
            uint ahead = TSFSL_WORD(ring + ringVertexAfter(0u, triangles, fan));
            uint i = 0u;
            for (; i < triangles; ++i) {
                const vec3 c = shearVertex(sheared, vertexPosition(ahead));
                ahead = TSFSL_WORD(ring + ringVertexAfter(min(i + 1u, triangles - 1u), triangles, fan));
                // (apex, q1, q2) winds with its normal out of the current cell.
                const vec3 q1 = face.cellInFront ? c : b;
                const vec3 q2 = face.cellInFront ? b : c;
                b = c;
                testTriangle(crossing, behind, behindAny, face.address, faceWord, i, apex, q1, q2, tCur, tolerance,
                             findEntry);
            }
            loopCut = loopCut || i < triangles;
            work += i;
        }
        ++work;
        face = next;
        header = nextHeader;
    } while (face.address != cell.address && ++faces < brick.mode_counts.w);
    crossing.closed = face.address == cell.address;
    loopCut = loopCut || (!crossing.closed && faces < brick.mode_counts.w);
    // Fans of non-planar faces can cut through each other or fold over themselves, so a ray
    // can leave a cell's boundary before it last entered it: then the nearest exit behind it
    // is the way on, on a face not crossed recently if there is one.
    if (!hitFound(crossing.exit)) crossing.exit = hitFound(behind) ? behind : behindAny;
    return crossing;
}

// How well the face (x, y, d) of walkTetrahedron holds the ray, from e(d, x), e(d, y) and
// e(x, y): 3 strictly inside, 2 on its boundary, 1 on the boundary of a face seen edge-on, 0
// outside.
uint faceHoldsRay(bool positive, float edx, float edy, float exy) {
    const bool closed = positive ? edx >= 0.0 && edy <= 0.0 : edx <= 0.0 && edy >= 0.0;
    const bool strict = positive ? edx > 0.0 && edy < 0.0 : edx < 0.0 && edy > 0.0;
    precise float sum = -edy + edx + exy;
    return !closed ? 0u : sum == 0.0 ? 1u : strict ? 3u : 2u;
}

// The neighbour table of a brick of tetrahedra (mesh/tsfsl/tetrahedron_table.h): per cell its
// vertices, then per vertex what lies across the face opposite it, the next cell's local index
// or ACROSS_BOUNDARY_BIT | the face reference where no cell of the brick lies behind.
const uint ACROSS_BOUNDARY_BIT = 0x80000000u;
const uint TETRAHEDRON_CELL_BIT = 0x80000000u;  // kTetrahedronCellBit of a failure's cell word
uvec4 tetrahedronVertices(uint cell) { return texelFetch(tetrahedronTexels, int(2u * cell)); }
uvec4 tetrahedronAcross(uint cell) { return texelFetch(tetrahedronTexels, int(2u * cell + 1u)); }
uint acrossFace(uvec4 vertices, uvec4 across, uint opposite) {
    return vertices.x == opposite ? across.x : vertices.y == opposite ? across.y : vertices.z == opposite ? across.z : across.w;
}
// The cell's vertex not on `face`: the vertex sum less the face's (unsigned, wrapping alike).
uint vertexOppositeFace(uvec4 vertices, uvec3 face) {
    return vertices.x + vertices.y + vertices.z + vertices.w - face.x - face.y - face.z;
}
bool leavesBrickCells(uint across) { return (across & ACROSS_BOUNDARY_BIT) != 0u; }

// The face a ray walking tetrahedra entered its cell through: its vertices in the order the
// walk keeps them and their corners.
struct TetrahedronEntry {
    uvec3 vertices;
    TetrahedronCorner c0, c1, c2;
};
TetrahedronEntry walkEntry;

// The walk enters the next cell through the face v of the cell crossTetrahedron crossed.
void enterThrough(uvec3 v) {
    walkEntry = TetrahedronEntry(v, tetrahedronCorner(v.x), tetrahedronCorner(v.y), tetrahedronCorner(v.z));
}

// walkTetrahedron of the reference (unstructured_traversal.h), the same operations in the same
// order: the neighbour table gives the fourth vertex d, three edge functions from d decide the
// exit where crossTetrahedron makes four triangle tests, the exit's own edge functions give t
// and the barycentric value, the table names what lies across the exit, and the exit (x, y, d)
// is the next cell's entry (walkEntry), its corners already sheared.
CellCrossing walkTetrahedron(uint cellIndex, ShearedRay sheared, float tCur) {
    CellCrossing crossing =
        CellCrossing(FaceHit(FAR_AWAY, 0u, 0u), FaceHit(-FAR_AWAY, 0u, 0u), cellIndex, true, vec2(0.0), 0u, 0u);
    const uvec3 entry = walkEntry.vertices;
    // Both texels depend on the cell index alone: their fetches overlap.
    const uvec4 vertices = tetrahedronVertices(cellIndex);
    const uvec4 across = tetrahedronAcross(cellIndex);
    const uint fourth = vertexOppositeFace(vertices, entry);
    const TetrahedronCorner a = walkEntry.c0, b = walkEntry.c1, c = walkEntry.c2;
    const TetrahedronCorner d = loadTetrahedronCorner(sheared, fourth);
    work += 8u;  // what crossCell counts: one triangle and one face, four times

    const float eab = edgeFunction(a.position, b.position), ebc = edgeFunction(b.position, c.position),
                eca = edgeFunction(c.position, a.position);
    precise float orientation = eab + ebc + eca;
    const bool positive = orientation >= 0.0;
    const float eda = edgeFunction(d.position, a.position), edb = edgeFunction(d.position, b.position),
                edc = edgeFunction(d.position, c.position);
    const uint holdsC = faceHoldsRay(positive, eda, edb, eab), holdsA = faceHoldsRay(positive, edb, edc, ebc),
               holdsB = faceHoldsRay(positive, edc, eda, eca);
    // The entry corner the exit leaves out (0 a, 1 b, 2 c): the face that holds the ray best,
    // the first of (a, b, d), (b, c, d), (c, a, d) among equals.
    const uint left = holdsC >= holdsA && holdsC >= holdsB ? 2u : holdsA >= holdsB ? 0u : 1u;
    const TetrahedronCorner x = left == 2u ? a : left == 0u ? b : c;
    const TetrahedronCorner y = left == 2u ? b : left == 0u ? c : a;
    const float exy = left == 2u ? eab : left == 0u ? ebc : eca;
    const float edx = left == 2u ? eda : left == 0u ? edb : edc;
    const float edy = left == 2u ? edb : left == 0u ? edc : eda;
    crossing.across = acrossFace(vertices, across, entry[left]);

    // Barycentric weights of (x, y, d): e(y, d) = -e(d, y), e(d, x), e(x, y).
    precise float wx = -edy;
    precise float wy = edx;
    precise float sum = wx + wy + exy;
    float t = tCur;
    vec3 weights = vec3(1.0 / 3.0);
    if (sum != 0.0) {
        precise float tScaled = wx * x.position.z + wy * y.position.z + exy * d.position.z;
        t = tScaled / sum;
        precise float inverse = 1.0 / sum;
        precise vec3 w = vec3(wx * inverse, wy * inverse, exy * inverse);
        weights = w;
    }
    crossing.exit = FaceHit(t, leavesBrickCells(crossing.across) ? crossing.across & ~ACROSS_BOUNDARY_BIT : 0u, 0u);
    crossing.exitValue = weights.x * x.value + weights.y * y.value + weights.z * d.value;
    walkEntry = TetrahedronEntry(uvec3(entry[(left + 1u) % 3u], entry[(left + 2u) % 3u], fourth), x, y, d);
    return crossing;
}

// crossCell with the value and the header word where the ray leaves.
CellCrossing crossCellToExit(FaceRef cell, Ray ray, ShearedRay sheared, float tCur, float tolerance, bool findEntry) {
    CellCrossing crossing = crossCell(cell, ray, sheared, tCur, tolerance, findEntry);
    if (samplingMode != SAMPLING_CONSTANT) crossing.exitValue = hitValue(sheared, crossing.exit);
    crossing.exitHeader = TSFSL_WORD(hitAddress(crossing.exit));
    return crossing;
}

// The crossing of a cell after a layer's first: walkTetrahedron of walkCell in bricks of
// tetrahedra, crossCellToExit of `cell` elsewhere.
CellCrossing nextCrossing(FaceRef cell, uint walkCell, Ray ray, ShearedRay sheared, float tCur, float tolerance) {
    if (brickTetrahedra) return walkTetrahedron(walkCell, sheared, tCur);
    return crossCellToExit(cell, ray, sheared, tCur, tolerance, false);
}

// The resume buffer (traversal_resume_pass.h): kResumeRecordWords and kResumeStateWords.
const uint RESUME_RECORD_WORDS = 4u;
const uint RESUME_STATE_WORDS = 20u;
uint resumeRecord(uint dispatchIndex) {
    return RESUME_RECORD_WORDS * (brick.slot_dispatch.x * brick.slot_dispatch.z + dispatchIndex);
}
uint resumeList(uint dispatchIndex) { return brick.resume_layout.x + (dispatchIndex & 1u) * brick.resume_layout.y; }
uint pixelIndex(uvec2 pixel) { return pixel.y * frame.mode_table_size.z + pixel.x; }
uint resumeState(uvec2 pixel) { return brick.resume_layout.z + RESUME_STATE_WORDS * pixelIndex(pixel); }

// The pixel of the waiting ray this invocation carries on, false past the last one.
bool waitingPixel(uint dispatchIndex, out uvec2 pixel) {
    const uint waiting = gl_WorkGroupID.x * (gl_WorkGroupSize.x * gl_WorkGroupSize.y) + gl_LocalInvocationIndex;
    if (waiting >= resume[resumeRecord(dispatchIndex - 1u) + 3u]) return false;
    const uint p = resume[resumeList(dispatchIndex - 1u) + waiting];
    pixel = uvec2(p % frame.mode_table_size.z, p / frame.mode_table_size.z);
    return true;
}

// Leaves the ray waiting for the next dispatch: its state, then its pixel in the list that
// dispatch reads, counted in the indirect arguments (one group per 64 rays).
void suspendRay(uvec2 pixel, uint cellWord, float tCur, vec2 s0, uint steps, vec4 layerAccumulation) {
    const uint state = resumeState(pixel);
    resume[state] = cellWord;
    resume[state + 1u] = floatBitsToUint(tCur);
    resume[state + 2u] = floatBitsToUint(s0.x);
    resume[state + 3u] = floatBitsToUint(s0.y);
    resume[state + 4u] = steps;
    resume[state + 5u] = recentNewer.x;
    resume[state + 6u] = recentNewer.y;
    resume[state + 7u] = recentNewer.z;
    resume[state + 8u] = recentNewer.w;
    resume[state + 9u] = recentOlder.x;
    resume[state + 10u] = recentOlder.y;
    resume[state + 11u] = recentOlder.z;
    resume[state + 12u] = recentOlder.w;
    const uvec4 a = floatBitsToUint(layerAccumulation);
    resume[state + 13u] = a.x;
    resume[state + 14u] = a.y;
    resume[state + 15u] = a.z;
    resume[state + 16u] = a.w;
    resume[state + 17u] = walkEntry.vertices.x;
    resume[state + 18u] = walkEntry.vertices.y;
    resume[state + 19u] = walkEntry.vertices.z;
    const uint record = resumeRecord(brick.slot_dispatch.y);
    const uint i = atomicAdd(resume[record + 3u], 1u);
    resume[resumeList(brick.slot_dispatch.y) + i] = pixelIndex(pixel);
    if (i % (gl_WorkGroupSize.x * gl_WorkGroupSize.y) == 0u) atomicAdd(resume[record], 1u);
    if (i == 0u) {
        resume[record + 1u] = 1u;
        resume[record + 2u] = 1u;
    }
}

void main() {
    loadMarchFrame();
    brick = brickBuffer.values;
    const uint dispatchIndex = brick.slot_dispatch.y;
    uvec2 pixel;
    if (dispatchIndex == 0u) {
        pixel = gl_GlobalInvocationID.xy + uvec2(brick.pixel_rect.xy);
        if (any(greaterThan(ivec2(pixel), brick.pixel_rect.zw))) return;
        imageStore(exit_depth_image, ivec2(pixel), uvec4(NO_FURTHER_LAYER));
    } else if (!waitingPixel(dispatchIndex, pixel)) {
        return;
    }
    const ivec2 texel = ivec2(pixel);

    // A waiting ray passed these tests in the first dispatch and passes them again.
    const uint entryFace = imageLoad(entry_face_image, texel).r;
    if (entryFace == NO_FACE) return;
    const float tEntry = uintBitsToFloat(imageLoad(entry_depth_image, texel).r);
    const Ray ray = cameraRay(frame.camera, pixel);
    // Only the part of the ray before the next surface layer and behind the last one.
    const vec2 interval = imageLoad(ray_interval_image, texel).xy;
    float tb0, tb1;
    if (!startsLayer(ray, brick.box_min.xyz, brick.box_max.xyz, tEntry, interval, tb0, tb1)) return;

    const vec4 accumulation = imageLoad(accumulation_image, texel);
    const bool mip = COMPOSITING_MODE == MARCH_MODE_MAXIMUM_INTENSITY;
    vec3 color = accumulation.rgb;
    float transmittance = 1.0 - accumulation.a;
    float largest = accumulation.r;
    bool sampled = false;
    if (!mip && transmittance < frame.background_and_termination.w) return;

    const uint mode = samplingMode;
    const float inverseUnitDistance = frame.window_and_step.z / frame.window_and_step.w;
    const float diagonal = length(brick.box_max.xyz - brick.box_min.xyz);
    const ShearedRay sheared = shearRay(ray.origin, ray.direction);
    const bool boundary = drawsBoundary();

    FaceRef cell = FaceRef(entryFace & TSFSL_LINK_MASK, (entryFace & TSFSL_FLAG_BIT) != 0u);
    float tCur = tEntry;
    vec2 s0 = vec2(0.0);
    bool first = true;
    uint steps = 0u;
    vec4 layerAccumulation = accumulation;
    uvec3 resumedEntry = uvec3(0u);
    uint walkCell = 0u;  // in a brick of tetrahedra, past the layer's first cell: its local index
    if (dispatchIndex == 0u) {
        addRecent(cell.address);
    } else {
        const uint state = resumeState(pixel);
        const uint cellWord = resume[state];
        cell = FaceRef(cellWord & TSFSL_LINK_MASK, (cellWord & TSFSL_FLAG_BIT) != 0u);
        walkCell = cellWord & ~TETRAHEDRON_CELL_BIT;
        tCur = uintBitsToFloat(resume[state + 1u]);
        s0 = uintBitsToFloat(uvec2(resume[state + 2u], resume[state + 3u]));
        steps = resume[state + 4u];
        recentNewer = uvec4(resume[state + 5u], resume[state + 6u], resume[state + 7u], resume[state + 8u]);
        recentOlder = uvec4(resume[state + 9u], resume[state + 10u], resume[state + 11u], resume[state + 12u]);
        layerAccumulation = uintBitsToFloat(uvec4(resume[state + 13u], resume[state + 14u], resume[state + 15u],
                                                  resume[state + 16u]));
        resumedEntry = uvec3(resume[state + 17u], resume[state + 18u], resume[state + 19u]);
        first = false;
    }
    // The crossing of the cell the ray starts in, before the loop: each iteration crosses the
    // next cell at its end, so that the loop compiles without the first cell's extra work. In
    // the layer's first cell (dispatch 0) that is the entry hit too, where the sampling or the
    // boundary needs it: where the first segment starts and its value there, and the mesh
    // boundary where the ray enters it inside this brick's box (after the checks the loop's
    // first step makes of the same cell, as the reference orders them). A ray that waited in a
    // brick of tetrahedra walks on from the cell it waited in; after its first cell a ray
    // there goes on to the cell the neighbour table names across the exit.
    const bool findEntry = mode != SAMPLING_CONSTANT || boundary;
    CellCrossing crossing;
    if (brickTetrahedra && !first) {
        walkEntry = TetrahedronEntry(resumedEntry, loadTetrahedronCorner(sheared, resumedEntry.x),
                                     loadTetrahedronCorner(sheared, resumedEntry.y),
                                     loadTetrahedronCorner(sheared, resumedEntry.z));
        crossing = walkTetrahedron(walkCell, sheared, tCur);
    } else {
        if (brickTetrahedra) loadTetrahedronEntryFace(cell, sheared);
        crossing = crossCellToExit(cell, ray, sheared, tCur, brick.box_max.w * (abs(tCur) + diagonal), findEntry);
        if (brickTetrahedra) {
            enterThrough(triangleFaceVertices(hitAddress(crossing.exit)));
            const uvec4 vertices = tetrahedronVertices(crossing.cell);
            crossing.across = acrossFace(vertices, tetrahedronAcross(crossing.cell),
                                         vertexOppositeFace(vertices, walkEntry.vertices));
        }
    }
    FaceHit entryHit = FaceHit(-FAR_AWAY, 0u, 0u);
    float firstSegmentStart = tCur;
    bool entryBoundaryTerminated = false;
    if (first && findEntry) {
        entryHit = crossing.entry;
        if (mode != SAMPLING_CONSTANT && hitFound(entryHit)) {
            firstSegmentStart = min(entryHit.t, tCur);
            s0 = hitValue(sheared, entryHit);
        }
        entryBoundaryTerminated = boundary && steps < brick.mode_counts.z && crossing.closed &&
                                  hitFound(crossing.exit) && (entryFace & TSFSL_ON_MESH_BOUNDARY_BIT) != 0u &&
                                  tEntry >= tb0 && hitFound(entryHit) &&
                                  compositeBoundary(color, transmittance, sampled, ray, entryHit, true);
    }
    const uint budget = brick.slot_dispatch.w;
    uint exitDepth = NO_FURTHER_LAYER;
    bool ended = false;      // by one of the breaks below, not by a cut
    bool suspended = false;  // the budget ran out at a cell boundary
    for (;; ++steps) {
        ++work;
        if (steps >= brick.mode_counts.z) {
            exitDepth = STEP_LIMIT_EXCEEDED;
            ended = true;
            break;
        }
        const uint cellIndex = crossing.cell;
        const FaceHit exitHit = crossing.exit;
        if (!crossing.closed) {
            // Open after the face bound (a corrupt array), or cut before it.
            exitDepth = STEP_LIMIT_EXCEEDED;
            ended = true;
            break;
        }
        if (!hitFound(exitHit)) {
            exitDepth = EXIT_NOT_FOUND;
            ended = true;
            break;
        }
        if (first && entryBoundaryTerminated) {
            ended = true;
            break;
        }

        Segment s = Segment(tCur, max(exitHit.t, tCur), vec2(0.0), vec2(0.0), vec2(0.0), false);
        if (mode == SAMPLING_CONSTANT) {
            s.s0 = storedValue(cellIndex);
            s.s1 = s.s0;
        } else {
            s.s1 = crossing.exitValue;
            if (first) s.t0 = firstSegmentStart;
            s.s0 = first && !hitFound(entryHit) ? s.s1 : s0;
            // A tetrahedron's mean value interpolant is the linear one: no mean value sample.
            s.meanValue = !brickTetrahedra && (mode == SAMPLING_MEAN_VALUE ||
                                               (mode == SAMPLING_ADAPTIVE && s.t1 - s.t0 > brick.box_min.w));
            if (s.meanValue) {
                const float tMid = 0.5 * (s.t0 + s.t1);
                s.sMid = meanValueAt(cell, ray.origin + tMid * ray.direction,
                                     MEAN_VALUE_VERTEX_EPSILON * (s.t1 - s.t0), 0.5 * (s.s0 + s.s1));
            }
        }

        if (compositeSegment(color, transmittance, largest, sampled, s, max(tCur, tb0), min(s.t1, tb1),
                             inverseUnitDistance) ||
            s.t1 >= tb1) {
            ended = true;
            break;
        }
        const bool leavesSubmesh = brickTetrahedra ? leavesBrickCells(crossing.across)
                                                   : hitCellInFront(exitHit) &&
                                                         (crossing.exitHeader & TSFSL_LINK_MASK) == TSFSL_NO_LINK;
        if (leavesSubmesh) {
            // Faces without a cell behind them inside the box lie on the mesh boundary.
            if (boundary && s.t1 >= tb0) compositeBoundary(color, transmittance, sampled, ray, exitHit, false);
            if (mayMeetCellsAgain(ray, s.t1, brick.box_max.w * (abs(s.t1) + diagonal)))
                exitDepth = floatBitsToUint(s.t1);
            ended = true;
            break;
        }
        if (brickTetrahedra) {
            walkCell = crossing.across;
        } else {
            cell = FaceRef(hitAddress(exitHit), !hitCellInFront(exitHit));
            addRecent(cell.address);
        }
        tCur = s.t1;
        s0 = s.s1;
        first = false;
        if (budget != 0u && work >= budget) {
            suspended = true;
            ended = true;
            break;
        }
        crossing = nextCrossing(cell, walkCell, ray, sheared, tCur, brick.box_max.w * (abs(tCur) + diagonal));
    }
    if (loopCut || !ended) {
        exitDepth = LOOP_CUT;
        suspended = false;
    }
    const uint cellWord = brickTetrahedra && !first ? walkCell | TETRAHEDRON_CELL_BIT
                                                    : cell.address | (cell.cellInFront ? TSFSL_FLAG_BIT : 0u);
    if (suspended) {
        suspendRay(pixel, cellWord, tCur, s0, steps + 1u, layerAccumulation);
    } else {
        imageStore(exit_depth_image, texel, uvec4(exitDepth));
        if (exitDepth == STEP_LIMIT_EXCEEDED || exitDepth == EXIT_NOT_FOUND || exitDepth == LOOP_CUT)
            recordFailure(pixel, exitDepth, steps, entryFace, imageLoad(entry_depth_image, texel).r, ray, interval,
                          tCur, cellWord, layerAccumulation);
    }
    if (sampled)
        imageStore(accumulation_image, texel, mip ? vec4(largest, 0.0, 0.0, 1.0) : vec4(color, 1.0 - transmittance));
}
