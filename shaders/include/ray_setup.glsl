// Brick ray setup on the GPU: a compute "rasteriser" over the submesh boundary, as the
// C++ reference engine/volume/ray_setup_reference.cpp (read the rules there). One
// invocation per boundaryFaces entry fetches its face record from the TSFSL words,
// splits it into triangles (quads as (v0,v1,v2)+(v0,v2,v3), fans around the centroid),
// bounds each triangle's projection and tests the ray of every pixel centre inside: alone
// for a triangle of a few pixels, with the other lanes of its subgroup for a larger one.
// The including shader defines recordHit(), which receives every entering hit with
// t > the pixel's start depth (moved on by sizes.w ulps), and pixelMayTake(), which lets it skip a triangle at a pixel
// where it cannot win: that only saves work, so the reference has no counterpart.
// Bricks whose rays are walked to their box (box_min.w = 1, referenceRaySetup's walkTo):
// a shader that defines RAY_SETUP_CROSSINGS_BEFORE_BOX gets the crossings of the submesh
// boundary before the ray meets the box in recordCrossingBeforeBox() instead, leaving ones
// (faces turned away from the camera, tested turned around) included; recordHit() gets the
// entering hits from the box on. Without it (or the flag) every entering hit is recordHit's.
//
// Descriptor set 0, shared by ray_setup_depth.comp and ray_setup_face.comp:
//   binding 0  storage buffer  uint words[]          the brick's TSFSL array
//   binding 1  storage buffer  vec4 vertices[]       x, y, z per vertex (w: its scalar, unread;
//                                                    engine/volume/device_vertices.h)
//   binding 2  storage buffer  uint boundaryFaces[]  the brick's boundary entries (faces marked
//                                                    turned around are rasterised reversed)
//   binding 3  storage image   r32ui start depth     floatBitsToUint(tMin); not finite (0xFFFFFFFF): skip
//   binding 4  storage image   r32ui start tiles     per LAYER_TILE_SIZE^2 pixels (tile (x, y) at (x, y)):
//                                                    nonzero where a start depth is finite; read
//                                                    where rows.y is 1 (a layer after the first)
//   binding RAY_SETUP_PARAMETERS_BINDING (defined by the including shader, after its own)
//              storage buffer  RaySetupPush (engine/volume/ray_setup_pass.h, 160 bytes): the
//                              dispatch's parameters
// Local size 64; dispatch ceil(boundary faces / 64) groups.
#ifndef FACETRAY_RAY_SETUP_GLSL
#define FACETRAY_RAY_SETUP_GLSL

#extension GL_KHR_shader_subgroup_vote : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_ballot : require

#include "camera.glsl"
#include "dispatch_parameters.glsl"
#include "ray_box.glsl"
#include "ray_face_intersection.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

#ifndef RAY_SETUP_PARAMETERS_BINDING
#error "define RAY_SETUP_PARAMETERS_BINDING before including ray_setup.glsl"
#endif
struct RaySetupPush {
    PackedCamera camera;
    uvec4 sizes;  // image width, image height, boundary face count, start offset in ulps
    ivec4 rect;   // x0, y0, x1, y1: the only pixels written (inclusive)
    uvec4 rows;   // x: row slices; invocation (face, slice) takes the rows y = slice mod rows.x;
                  // y: 1 where the start tiles tell which pixels may start, 0 where all may
    vec4 box_min;  // xyz: the box rays are walked to; w: 1 where they are, 0 where not
    vec4 box_max;  // xyz
};
DISPATCH_PARAMETERS(RAY_SETUP_PARAMETERS_BINDING) RaySetupPushBuffer { RaySetupPush values; } setupBuffer;
// A copy made at the start of main (march_frame.glsl says why).
RaySetupPush setup;

layout(std430, set = 0, binding = 0) readonly buffer Words { uint words[]; };
layout(std430, set = 0, binding = 1) readonly buffer Vertices { vec4 vertices[]; };
layout(std430, set = 0, binding = 2) readonly buffer BoundaryFaces { uint boundaryFaces[]; };
layout(set = 0, binding = 3, r32ui) uniform readonly uimage2D startDepth;
layout(set = 0, binding = 4, r32ui) uniform readonly uimage2D startTiles;

#include "tsfsl.glsl"

const uint FIRST_NON_FINITE_BITS = 0x7F800000u;  // floatBitsToUint(+infinity)
const float PIXEL_MARGIN = 0.01;
const float EYE_PLANE_TOLERANCE = 1e-6;
const int MAX_CLIPPED_VERTICES = 7;  // a triangle clipped by four planes
const float BACK_FACING_COSINE = 1e-3;
const float NEAREST_T_MARGIN = 1e-3;
// kBoundaryEntryTurnedAroundBit: rasterise the face turned around (a boundary shell's exit list).
const uint BOUNDARY_ENTRY_TURNED_AROUND_BIT = 0x20000000u;

void recordHit(ivec2 pixel, uint tBits, uint faceReference);
#ifdef RAY_SETUP_CROSSINGS_BEFORE_BOX
void recordCrossingBeforeBox(ivec2 pixel, uint tBits, bool leaving);
const bool crossingsBeforeBox = true;
#else
const bool crossingsBeforeBox = false;
#endif
// Whether a hit with t bits >= tLowerBits could still change the pixel (an early-z test
// on what the including shader has found so far; it must never drop a possible winner).
bool pixelMayTake(ivec2 pixel, uint tLowerBits);

// pixelsCovering of ray_setup_reference.cpp: x0, y0, x1, y1.
ivec4 pixelsCovering(vec2 lo, vec2 hi) {
    const vec2 size = vec2(setup.sizes.xy);
    const ivec2 first = ivec2(floor(clamp(lo - 0.5 - PIXEL_MARGIN, vec2(-1.0), size)));
    const ivec2 last = ivec2(ceil(clamp(hi - 0.5 + PIXEL_MARGIN, vec2(-1.0), size)));
    return ivec4(max(first, ivec2(0)), min(last, ivec2(setup.sizes.xy) - 1));
}

// projectedTriangleRect of ray_setup_reference.cpp: x0, y0, x1, y1 (empty: x0 > x1).
ivec4 projectedTriangleRect(vec3 p[3]) {
    const ivec4 empty = ivec4(0, 0, -1, -1);
    const vec3 dx = setup.camera.pixel_dx.xyz, dy = setup.camera.pixel_dy.xyz;
    const float dxx = dot(dx, dx), dyy = dot(dy, dy);
    const bool orthographic = setup.camera.eye.w != 0.0;
    vec2 lo = vec2(3.0e38), hi = vec2(-3.0e38);
    bool anyInFront = false, allInFront = true;
    for (int k = 0; k < 3; ++k) {
        const vec3 q = p[k] - setup.camera.eye.xyz;
        const float depth = dot(q, setup.camera.forward.xyz);
        anyInFront = anyInFront || depth > 0.0;
        allInFront = allInFront && depth > EYE_PLANE_TOLERANCE * length(q);
        // Orthographic: offset from the top-left corner; perspective: on the image plane.
        const vec3 onPlane = (orthographic ? q : q / depth) - setup.camera.corner.xyz;
        const vec2 uv = vec2(dot(onPlane, dx) / dxx, dot(onPlane, dy) / dyy);
        lo = min(lo, uv);
        hi = max(hi, uv);
    }
    if (!anyInFront) return empty;
    if (orthographic || allInFront) return pixelsCovering(lo, hi);
    // Perspective across the eye plane: (u * depth, v * depth, depth) per vertex, clipped to
    // the widened frustum.
    lo = vec2(3.0e38);
    hi = vec2(-3.0e38);
    const vec3 corner = setup.camera.corner.xyz;
    const float cornerU = dot(corner, dx) / dxx, cornerV = dot(corner, dy) / dyy;
    vec3 polygon[MAX_CLIPPED_VERTICES], clipped[MAX_CLIPPED_VERTICES];
    for (int k = 0; k < 3; ++k) {
        const vec3 q = p[k] - setup.camera.eye.xyz;
        const float depth = dot(q, setup.camera.forward.xyz);
        polygon[k] = vec3(dot(q, dx) / dxx - depth * cornerU, dot(q, dy) / dyy - depth * cornerV, depth);
    }
    const vec3 planes[4] = vec3[4](vec3(1.0, 0.0, 1.0), vec3(-1.0, 0.0, float(setup.sizes.x) + 1.0),
                                   vec3(0.0, 1.0, 1.0), vec3(0.0, -1.0, float(setup.sizes.y) + 1.0));
    int n = 3;
    for (int j = 0; j < 4; ++j) {
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const vec3 current = polygon[i], next = polygon[(i + 1) % n];
            const float fc = dot(planes[j], current), fn = dot(planes[j], next);
            if (fc >= 0.0) clipped[m++] = current;
            if ((fc >= 0.0) != (fn >= 0.0)) clipped[m++] = current + (fc / (fc - fn)) * (next - current);
        }
        n = m;
        for (int i = 0; i < n; ++i) polygon[i] = clipped[i];
    }
    if (n == 0) return empty;
    for (int i = 0; i < n; ++i) {
        // In the widened frustum depth >= 0, and depth 0 only at the eye.
        if (!(polygon[i].z > 0.0)) return ivec4(0, 0, ivec2(setup.sizes.xy) - 1);
        const vec2 uv = polygon[i].xy / polygon[i].z;
        lo = min(lo, uv);
        hi = max(hi, uv);
    }
    return pixelsCovering(lo, hi);
}

// facesAwayFromCamera of ray_setup_reference.cpp.
bool facesAwayFromCamera(vec3 p0, vec3 p1, vec3 p2) {
    const vec3 n = cross(p1 - p0, p2 - p0);
    const vec3 view = setup.camera.eye.w != 0.0 ? setup.camera.forward.xyz : p0 - setup.camera.eye.xyz;
    return dot(n, view) < -BACK_FACING_COSINE * length(n) * length(view);
}

// Bits of a t no hit on the triangle can lie below: every point's t is at least its depth
// along the view direction, less a margin a thousand times the rounding of t. 0: no bound.
uint triangleNearestTBits(vec3 p[3]) {
    float nearest = 3.0e38, farthest = 0.0;
    for (int k = 0; k < 3; ++k) {
        const float depth = dot(p[k] - setup.camera.eye.xyz, setup.camera.forward.xyz);
        nearest = min(nearest, depth);
        farthest = max(farthest, abs(depth));
    }
    const float perimeter = distance(p[0], p[1]) + distance(p[1], p[2]) + distance(p[2], p[0]);
    const float lower = nearest - NEAREST_T_MARGIN * (farthest + perimeter);
    return lower > 0.0 ? floatBitsToUint(lower) : 0u;
}

// crossesBeforeBox: the triangle reaches outside the box rays are walked to, so that its hits
// may lie before the ray meets the box.
void testPixel(vec3 p0, vec3 p1, vec3 p2, uint faceReference, uint tLowerBits, bool leaving, bool crossesBeforeBox,
               ivec2 pixel) {
    // Only a finite t >= 0 starts a layer; 0xFFFFFFFF (done) and the traversal's other
    // markers are NaN patterns, skipped without relying on NaN comparisons.
    const uint start = imageLoad(startDepth, pixel).r;
    if (start >= FIRST_NON_FINITE_BITS) return;
    const Ray ray = cameraRay(setup.camera, uvec2(pixel));
    // Where the ray meets the brick's box: hits before it are crossings, not entries.
    float tBox = 0.0;
    if (crossesBeforeBox) {
        float tBoxExit;
        if (!intersectBox(ray, setup.box_min.xyz, setup.box_max.xyz, tBox, tBoxExit)) return;
    }
    const bool crossings = uintBitsToFloat(start) < tBox;
    if (leaving && !crossings) return;
    if (!crossings && !pixelMayTake(pixel, tLowerBits)) return;
    float t;
    if (!intersectAlongNormal(shearRay(ray.origin, ray.direction), p0, p1, p2, t)) return;
    if (!(t > uintBitsToFloat(start + setup.sizes.w))) return;
#ifdef RAY_SETUP_CROSSINGS_BEFORE_BOX
    if (t < tBox) {
        recordCrossingBeforeBox(pixel, floatBitsToUint(t), leaving);
        return;
    }
#endif
    if (!leaving) recordHit(pixel, floatBitsToUint(t), faceReference);
}

// A lane tests the pixels of a triangle of at most this many alone; the subgroup's lanes
// test those of each larger one together, in turn: a lane looping over its own large
// triangle's pixels would hold the others for as long as the largest. (sharedRowSlices
// counts the loops' iterations with this bound.)
#define SHARED_TRIANGLE_PIXELS gl_SubgroupSize

// The tiles of the pixels that go on (traversal_check.comp): a layer after the first starts
// few rays, and a triangle whose pixel box holds none of them is not looked at further. A box
// of more than MAX_SCANNED_TILES tiles is taken as holding some (sharedRowSlices counts the
// scan's iterations with this bound).
const int LAYER_TILE_SIZE_LOG2 = 3;  // kLayerTileSize 8 of traversal_check_pass.h
const int MAX_SCANNED_TILES = 16;

bool startsInTiles(ivec4 r) {
    if (setup.rows.y == 0u) return true;
    const ivec4 tiles = r >> LAYER_TILE_SIZE_LOG2;
    if ((tiles.z - tiles.x + 1) * (tiles.w - tiles.y + 1) > MAX_SCANNED_TILES) return true;
    for (int y = tiles.y; y <= tiles.w; ++y)
        for (int x = tiles.x; x <= tiles.z; ++x)
            if (imageLoad(startTiles, ivec2(x, y)).r != 0u) return true;
    return false;
}

// Every lane of the subgroup calls this, those with a triangle with hasTriangle set.
void rasteriseTriangle(bool hasTriangle, vec3 p0, vec3 p1, vec3 p2, uint faceReference, uint slice) {
    // A face turned away from the camera is only crossed leaving the submesh: tested turned
    // around (the ray moves along that normal), it counts only before the box.
    const bool leaving = facesAwayFromCamera(p0, p1, p2);
    // A triangle in the box (closed) has its hits there, from where the ray meets it on.
    const bool walked = crossingsBeforeBox && setup.box_min.w != 0.0;
    const vec3 lo = setup.box_min.xyz, hi = setup.box_max.xyz;
    const bool crossesBeforeBox = walked && !(all(greaterThanEqual(min(min(p0, p1), p2), lo)) &&
                                              all(lessThanEqual(max(max(p0, p1), p2), hi)));
    if (leaving) {
        const vec3 swapped = p1;
        p1 = p2;
        p2 = swapped;
    }
    const vec3 p[3] = vec3[3](p0, p1, p2);
    const uint tLowerBits = triangleNearestTBits(p);
    // This invocation's rows only (sharedRowSlices in driver_loop_limit.h): the driver cuts longer loops short.
    const int slices = int(setup.rows.x);
    ivec2 origin = ivec2(0);
    uint width = 0u, rows = 0u;
    if (hasTriangle && (!leaving || crossesBeforeBox)) {
        const ivec4 tri = projectedTriangleRect(p);
        const ivec4 r = ivec4(max(tri.xy, setup.rect.xy), min(tri.zw, setup.rect.zw));
        origin = ivec2(r.x, r.y + int((slice + uint(slices) - uint(r.y) % uint(slices)) % uint(slices)));
        if (r.x <= r.z && origin.y <= r.w && startsInTiles(r)) {
            width = uint(r.z - r.x + 1);
            rows = uint(r.w - origin.y) / uint(slices) + 1u;
        }
    }
    const uint pixels = width * rows;
    if (pixels <= SHARED_TRIANGLE_PIXELS)
        for (int row = 0; row < int(rows); ++row)
            for (int column = 0; column < int(width); ++column)
                testPixel(p0, p1, p2, faceReference, tLowerBits, leaving, crossesBeforeBox,
                          origin + ivec2(column, row * slices));
    uvec4 sharedLanes = subgroupBallot(pixels > SHARED_TRIANGLE_PIXELS);
    while (subgroupBallotBitCount(sharedLanes) > 0u) {
        const uint lane = subgroupBallotFindLSB(sharedLanes);
        sharedLanes[lane / 32u] &= ~(1u << (lane % 32u));
        const vec3 q0 = subgroupShuffle(p0, lane), q1 = subgroupShuffle(p1, lane), q2 = subgroupShuffle(p2, lane);
        const uint qReference = subgroupShuffle(faceReference, lane), qLowerBits = subgroupShuffle(tLowerBits, lane);
        const ivec2 qOrigin = subgroupShuffle(origin, lane);
        const uint qPixels = subgroupShuffle(pixels, lane);
        const bool qLeaving = subgroupShuffle(leaving, lane), qCrosses = subgroupShuffle(crossesBeforeBox, lane);
        // Lane i takes pixels i, i + n, ... (n lanes) of the triangle's, row-major; the
        // divisions once per triangle (integer division does not vectorise).
        const int qWidth = int(subgroupShuffle(width, lane)), lanes = int(gl_SubgroupSize);
        const int rowStep = lanes / qWidth, columnStep = lanes % qWidth;
        int row = int(gl_SubgroupInvocationID) / qWidth, column = int(gl_SubgroupInvocationID) % qWidth;
        for (uint k = gl_SubgroupInvocationID; k < qPixels; k += gl_SubgroupSize) {
            testPixel(q0, q1, q2, qReference, qLowerBits, qLeaving, qCrosses, qOrigin + ivec2(column, row * slices));
            row += rowStep;
            column += columnStep;
            if (column >= qWidth) {
                column -= qWidth;
                ++row;
            }
        }
    }
}

void main() {
    setup = setupBuffer.values;
    // Dispatched (face groups, row slices): gl_WorkGroupID.y is the slice. Lanes past the
    // last face take part in their subgroup's loops with no triangles of their own.
    const bool hasFace = gl_GlobalInvocationID.x < setup.sizes.z;
    const uint entry = hasFace ? boundaryFaces[gl_GlobalInvocationID.x] : 0u;
    const uint address = entry & TSFSL_LINK_MASK;
    const uint faceReference = entry & (TSFSL_LINK_MASK | TSFSL_FLAG_BIT | TSFSL_ON_MESH_BOUNDARY_BIT);
    const bool turned = (entry & BOUNDARY_ENTRY_TURNED_AROUND_BIT) != 0u;
    const uint header = hasFace ? words[address] : 0u;
    const uint triangles = hasFace ? faceTriangleCount(header) : 0u;
    // Fans need no bounding-sphere test here: each triangle's projected box culls pixels.
    for (uint i = 0u; subgroupAny(i < triangles); ++i) {
        const uvec3 v = i < triangles ? faceTriangle(address, header, i) : uvec3(0u);
        rasteriseTriangle(i < triangles, vertexPosition(v.x), vertexPosition(turned ? v.z : v.y),
                          vertexPosition(turned ? v.y : v.z), faceReference, gl_WorkGroupID.y);
    }
}

#endif
