// Reading a brick's packed TSFSL array (docs/tsfsl-layout.md) in GLSL: the same operations
// as engine/mesh/tsfsl/layout.h, engine/volume/unstructured_face_geometry.cpp and the
// nextFace step of engine/volume/unstructured_traversal.cpp. The including shader declares
// `uint words[]` and `vec4 vertices[]` (x, y, z per vertex and a value in w, as
// engine/volume/device_vertices.h lays them out) first, or defines TSFSL_WORD(i) and
// TSFSL_VERTEX(v) to read them another way (texel buffers).
#ifndef FACETRAY_TSFSL_GLSL
#define FACETRAY_TSFSL_GLSL

#ifndef TSFSL_WORD
#define TSFSL_WORD(i) words[i]
#endif
#ifndef TSFSL_VERTEX
#define TSFSL_VERTEX(v) vertices[v].xyz
#endif

// Whether the array may hold fans (faces of more than TSFSL_MAX_PLAIN_VERTICES vertices): a
// shader that knows a brick has none defines it false (a specialization constant) first.
#ifndef TSFSL_HAS_FANS
#define TSFSL_HAS_FANS true
#endif

const uint TSFSL_LINK_MASK = 0x00FFFFFFu;
const uint TSFSL_NO_LINK = 0x00FFFFFFu;
const uint TSFSL_FLAG_BIT = 0x40000000u;
const uint TSFSL_LAST_BIT = 0x80000000u;
// In boundary-face entries and face references (not headers): the face lies on the mesh boundary.
const uint TSFSL_ON_MESH_BOUNDARY_BIT = 0x80000000u;
const uint TSFSL_MAX_PLAIN_VERTICES = 4u;
const uint TSFSL_FAN_EXTRA_WORDS = 2u;

uint tsfslSize(uint header) { return (header >> 24) & 0x3Fu; }

// A face reference as traversal holds it: header address and whether the cell meant lies
// in front of the face.
struct FaceRef {
    uint address;
    bool cellInFront;
};

// The face after `face` (whose header word is `header`) in its cell's cycle; sets cellIndex
// when it passes the terminator.
FaceRef nextFace(FaceRef face, uint header, inout uint cellIndex) {
    if (!face.cellInFront) return FaceRef(header & TSFSL_LINK_MASK, (header & TSFSL_FLAG_BIT) != 0u);
    const uint after = face.address + 1u + tsfslSize(header);
    if ((header & TSFSL_LAST_BIT) == 0u) return FaceRef(after, true);
    const uint terminator = TSFSL_WORD(after);
    cellIndex = TSFSL_WORD(after + 1u);
    return FaceRef(terminator & TSFSL_LINK_MASK, (terminator & TSFSL_FLAG_BIT) != 0u);
}

// 1 for a triangle, 2 for a quad, ring n for a fan.
uint faceTriangleCount(uint header) {
    const uint size = tsfslSize(header);
    return TSFSL_HAS_FANS && size > TSFSL_MAX_PLAIN_VERTICES ? size - TSFSL_FAN_EXTRA_WORDS : size - 2u;
}

// A face's triangles share its first word's vertex, the apex (v0, or a fan's centroid):
// triangle i is (apex, ring[i], ring[ringVertexAfter(i)]), so walking them meets each vertex
// once. faceRingWord is the word of ring[0]: after the apex, and in a fan after the radius too.
uint faceRingWord(uint address, bool fan) { return address + (fan ? 3u : 2u); }
// i + 1, except that the last triangle of a fan closes the ring at ring[0].
uint ringVertexAfter(uint i, uint triangles, bool fan) { return fan && i + 1u == triangles ? 0u : i + 1u; }

// Triangle i in the stored orientation: (v0, v1, v2), (v0, v2, v3) for quads,
// (centroid, ring[i], ring[i + 1 mod n]) for fans.
uvec3 faceTriangle(uint address, uint header, uint i) {
    const bool fan = TSFSL_HAS_FANS && tsfslSize(header) > TSFSL_MAX_PLAIN_VERTICES;
    const uint ring = faceRingWord(address, fan);
    return uvec3(TSFSL_WORD(address + 1u), TSFSL_WORD(ring + i),
                 TSFSL_WORD(ring + ringVertexAfter(i, faceTriangleCount(header), fan)));
}

vec3 vertexPosition(uint v) { return TSFSL_VERTEX(v); }

#endif
