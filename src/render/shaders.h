#pragma once

// GLSL 3.30 sources of the renderer's programs (render/shaders.cpp). Internal to render/.
namespace mien::shaders {

extern const char* const kMeshVertex;
extern const char* const kMeshFragment;
extern const char* const kMeshLitFragment;
extern const char* const kDepthVertex;
extern const char* const kDepthFragment;
extern const char* const kBackgroundVertex;
extern const char* const kBackgroundFragment;

// Values of the mesh program's u_shading, one per way of shading a part.
enum Shading : int {
    kShadingPlain = 0,
    kShadingSkin = 1,
    kShadingEye = 2,
    kShadingTeeth = 3,
    kShadingTongue = 4,
    kShadingCavity = 5,
};

}  // namespace mien::shaders
