#pragma once
// Internal to render/: GLSL 3.30 core sources of the renderer's three programs.
namespace ft::render::shaders {

// Shadow pass: depth only, from the shadow-casting light.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// Shaded pass: one vertex shader; the fragment programs are kShadedCommon followed by
// kObjectFragment (Lambert + Blinn-Phong per light, hemisphere ambient, environment reflection
// for metals) or kFloorFragment (matte Lambert). The sun is shadow mapped. Linear output.
extern const char* const kShadedVertex;
extern const char* const kShadedCommon;
extern const char* const kObjectFragment;
extern const char* const kFloorFragment;
// The sun's shadows on the floor: each object projected onto z = 0 along the sun direction and
// drawn with kFloorFragment unlit by the sun. A texture lookup is the most expensive thing an
// llvmpipe fragment can do, and the floor covers most of the image; this way only the objects
// sample the shadow map. Overlapping shadows write the same colour, so nothing darkens twice.
extern const char* const kFloorShadowVertex;

// Label pass: instance id (uint) and linear depth (camera z, m) to two colour attachments.
extern const char* const kLabelVertex;
extern const char* const kLabelFragment;

}  // namespace ft::render::shaders
