// How a shader declares the parameters of its dispatches (gpu::ComputePipelineDesc,
// parameterBytes): a storage buffer at the binding after the pipeline's own, written before
// each dispatch. Not push constants or a uniform buffer: lavapipe (Mesa 22.3) compiles a
// shader whose branches or loops read those again at every dispatch and keeps what it compiled.
//   DISPATCH_PARAMETERS(3) Params { ivec2 size; ... } params;
// A shader whose loops read them declares the members as a struct, the buffer as holding one,
// and copies it into a private variable at the start of main:
//   struct Params { ivec2 size; ... };
//   DISPATCH_PARAMETERS(3) ParamsBuffer { Params values; } paramsBuffer;
//   Params params;  // main: params = paramsBuffer.values;
// llvmpipe loads a storage-buffer member lane by lane (a loop over the lanes, with a bounds
// check each) wherever it is read, in every iteration; the copy lives in registers.
#ifndef FACETRAY_DISPATCH_PARAMETERS_GLSL
#define FACETRAY_DISPATCH_PARAMETERS_GLSL

#define DISPATCH_PARAMETERS(index) layout(std430, set = 0, binding = index) readonly buffer

#endif
