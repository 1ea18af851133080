#pragma once
// Internal to render/ (the Renderer's implementation files): the GL objects of a Renderer.
// Include only from render/*.cc: it pulls in <GL/glcorearb.h>.
#include <cstddef>
#include <vector>

#include "render/gl_api.h"
#include "render/renderer.h"
#include "scenes/shape.h"

namespace ft::render {

// Mesh ranges: 0 the floor quad, 1 + int(shape) the primitive shapes' meshes, then the
// impostor proxies of the cylinder and the sphere, then the scene meshes.
inline constexpr int kFloorRange = 0;
inline int ShapeRange(scenes::Shape shape) { return 1 + static_cast<int>(shape); }
inline int ProxyRange(scenes::Shape shape) {
  return 1 + static_cast<int>(scenes::AllShapes().size()) +
         (shape == scenes::Shape::kSphere ? 1 : 0);
}
inline int SceneMeshRange(int index) {
  return 3 + static_cast<int>(scenes::AllShapes().size()) + index;
}

struct Renderer::Gl {
  const GlApi* api = nullptr;

  // geometry: one interleaved (position, normal) buffer holding the floor and every shape
  GLuint vao = 0, vbo = 0, ibo = 0;
  struct Range {
    GLint base_vertex = 0;
    GLsizei index_count = 0;
    std::size_t index_offset = 0;  // bytes
  };
  std::vector<Range> ranges;

  // programs and their uniforms
  GLuint shadow_program = 0;
  GLint u_light_mvp = -1;
  struct Label {  // meshes, and the sphere and cylinder impostors (u_eye)
    GLuint program = 0;
    GLint u_mvp = -1, u_id = -1, u_eye = -1;
  };
  Label label, label_sphere, label_cylinder;
  struct Shaded {  // the object, impostor and floor programs share their uniforms
    GLuint program = 0;
    GLint u_model = -1, u_normal_matrix = -1, u_view_projection = -1, u_shadow_matrix = -1,
          u_sun_direction = -1, u_sun_color = -1, u_point_position = -1, u_point_color = -1,
          u_sky = -1, u_ground = -1, u_camera = -1, u_albedo = -1, u_shadow_enabled = -1,
          u_shadow_map = -1, u_metallic = -1, u_sunlit = -1, u_eye = -1;
  };
  Shaded object, sphere, cylinder, floor, floor_shadow, floor_lit;
  // The shaded and the label program that draw an object of `kind` (ObjectDraw::impostor).
  const Shaded& ShadedFor(int kind) const {
    return kind == 1 ? sphere : kind == 2 ? cylinder : object;
  }
  const Label& LabelFor(int kind) const {
    return kind == 1 ? label_sphere : kind == 2 ? label_cylinder : label;
  }

  // the current scene's floor grid (world positions of image-space grid points)
  GLuint floor_vao = 0, floor_vbo = 0, floor_ibo = 0;
  GLsizei floor_index_count = 0;

  // render targets
  GLuint shadow_fbo = 0, shadow_texture = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0;
  GLuint label_fbo = 0, label_id = 0, label_depth = 0, label_zbuffer = 0;
  int width = 0, height = 0;

  // Draws mesh range `range` with the bound program and vertex array.
  void Draw(int range) const {
    const Range& r = ranges[range];
    api->DrawElementsBaseVertex(GL_TRIANGLES, r.index_count, GL_UNSIGNED_INT,
                                reinterpret_cast<const void*>(r.index_offset), r.base_vertex);
  }
};

}  // namespace ft::render
