#pragma once
// Internal to render/: GLSL core sources of the renderer's programs.
namespace ft::render::shaders {

// Shadow pass: depth only, from the shadow-casting light.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// Shaded pass: one vertex shader; the fragment programs are kShadedCommon and kLightRig
// followed by kObjectShading + kObjectFragment (Lambert + Blinn-Phong per light, hemisphere
// ambient, environment reflection for metals) or kFloorFragment (matte Lambert). The sun is
// shadow mapped. Linear output.
extern const char* const kShadedVertex;
extern const char* const kShadedCommon;
extern const char* const kLightRig;
extern const char* const kObjectShading;
extern const char* const kObjectFragment;
extern const char* const kFloorFragment;
// The sunlit floor lit per vertex of a coarse grid laid out in image space (Renderer: a vertex
// every 32 px): kFloorLitVertexHead + kLightRig + kFloorLitVertexMain, and kFloorLitFragment.
// The floor's light varies slowly over the image, so this matches kFloorFragment to within two
// units of 8-bit colour (measured on eval-id frames) at a fraction of its cost on the pixels
// the floor covers. The grid is coarse on purpose: llvmpipe's cost per small triangle under
// 4x MSAA outweighs the shading it saves at 8 px spacing.
extern const char* const kFloorLitVertexHead;
extern const char* const kFloorLitVertexMain;
extern const char* const kFloorLitFragment;
// The sun's shadows on the floor: each object projected onto z = 0 along the sun direction and
// drawn with kFloorFragment unlit by the sun. A texture lookup is the most expensive thing an
// llvmpipe fragment can do, and the floor covers most of the image; this way only the objects
// sample the shadow map. Overlapping shadows write the same colour, so nothing darkens twice.
extern const char* const kFloorShadowVertex;

// Label pass: instance id (uint) and linear depth (camera z, m) to two colour attachments.
extern const char* const kLabelVertex;
extern const char* const kLabelFragment;

// Spheres and cylinders as ray-cast impostors of their exact shapes, drawn with a proxy mesh
// that contains the shape. Each program gets one Hit() (kSphereHit or kCylinderHit):
// - shaded: kImpostorVertex; kShadedCommon, kLightRig, kObjectShading, "#define SAMPLES n"
//   (the MSAA samples), Hit, kImpostorFragment (per-sample coverage, depth, analytic normal);
// - label: kLabelImpostorVertex; kLabelImpostorHead, Hit, kLabelImpostorFragment (the pixel
//   centre's ray only: id and camera z of the exact surface).
// The shadow map and the shadows projected onto the floor keep using the inscribed
// tessellated meshes (render/mesh.h): a shadow's outline is up to ~3% of a radius smaller.
extern const char* const kImpostorVertex;
extern const char* const kLabelImpostorVertex;
extern const char* const kSphereHit;
extern const char* const kCylinderHit;
extern const char* const kImpostorFragment;
extern const char* const kLabelImpostorHead;
extern const char* const kLabelImpostorFragment;

}  // namespace ft::render::shaders
