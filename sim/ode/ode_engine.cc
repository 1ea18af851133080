#include "sim/ode/ode_engine.h"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenes/object_geometry.h"
#include "scenes/shape.h"
#include "sim/ode/ode_contacts.h"

#ifndef FT_ODE_VERSION
#define FT_ODE_VERSION "unknown"
#endif

namespace ft::sim::ode {
namespace {

// Contact model parameters, shared by every contact (see DoSimulate for how they are used).
struct ContactParams {
  // at most this many contact points per geom pair and step (box-box faces give 4..8)
  static constexpr int kMaxContactsPerPair = 8;
  // penetration correction: fraction of the depth removed per step, and constraint softness;
  // at dt = 1/240 s they make a spring of ERP / (dt * CFM) ~ 4.8e6 N/m, so a 7.4 kg large
  // metal cube sinks ~15 um at rest (negligible) while the LCP stays well conditioned
  static constexpr dReal kErp = 0.2;
  static constexpr dReal kCfm = 1e-5;
  // depth allowed without correction, so resting contacts persist from step to step
  // instead of chattering; a resting body sits at most this much below its exact height
  static constexpr dReal kSurfaceLayer = 0.001;  // m
  // cap on the velocity used to push penetrating bodies apart, so a deep contact after a
  // fast impact is resolved over a few steps instead of launching the bodies
  static constexpr dReal kMaxCorrectingVel = 1.0;  // m/s
  // approach speeds below this do not bounce; it is above the speed gained under gravity in
  // one step (10 m/s^2 / 240 s^-1 = 0.042 m/s), so resting bodies do not jitter
  static constexpr dReal kBounceVel = 0.1;  // m/s
  // tangential slip speed above which the first friction direction follows the slip, which
  // makes ODE's friction pyramid isotropic (|f| = mu N along the slip) for sliding bodies
  static constexpr dReal kSlipSpeed = 1e-6;  // m/s
};

// ODE reports a degenerate pivot of its Dantzig LCP solver ("LCP internal error, s <= 0") as
// a message and carries on with the forces found so far; it happens for a step or two when
// bodies are placed in exact resting contact. Those are dropped; any other message is printed.
void OdeMessage(int errnum, const char* msg, va_list ap) {
  if (errnum == d_ERR_LCP) return;
  std::fprintf(stderr, "ODE message %d: ", errnum);
  std::vfprintf(stderr, msg, ap);
  std::fputc('\n', stderr);
}

// ODE needs dInitODE2 once per process and dAllocateODEDataForThread in every thread that
// calls it (collision caches live in thread-local storage). Thread data is released
// automatically when a thread exits (dInitODE2 without dInitFlagManualThreadCleanup). The
// library is never closed: dCloseODE would have to wait for every thread that used it.
void PrepareOdeForThisThread() {
  static std::once_flag init_once;
  std::call_once(init_once, [] {
    if (dInitODE2(0) == 0) throw Error("sim::ode::OdeEngine: dInitODE2() failed");
    dSetMessageHandler(&OdeMessage);
  });
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!allocated) {
    throw Error("sim::ode::OdeEngine: dAllocateODEDataForThread() failed on this thread");
  }
}

// Owns one rollout's ODE objects; destroys them in a valid order on every exit path.
// Geoms live in `space` and are destroyed with it; bodies are destroyed with `world`.
//
// The world gets its own self-threaded stepping implementation: a world without one falls
// back to a threading object that ODE shares between worlds, and two threads stepping their
// own worlds concurrently then trip ODE's internal assertions (seen as "assertion failed in
// WaitWakeup() [threading_fake_sync.h]"). Stepping stays on the calling thread either way.
struct OdeWorld {
  dThreadingImplementationID threading = nullptr;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;

  OdeWorld() {
    threading = dThreadingAllocateSelfThreadedImplementation();
    world = dWorldCreate();
    space = dSimpleSpaceCreate(nullptr);
    contacts = dJointGroupCreate(0);
    if (threading == nullptr || world == nullptr || space == nullptr || contacts == nullptr) {
      Release();
      throw Error("sim::ode::OdeEngine::Simulate(): could not create the ODE world");
    }
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
  }
  ~OdeWorld() { Release(); }
  void Release() {
    if (contacts != nullptr) dJointGroupDestroy(contacts);
    if (space != nullptr) dSpaceDestroy(space);
    if (world != nullptr) dWorldDestroy(world);
    if (threading != nullptr) dThreadingFreeImplementation(threading);
    contacts = nullptr;
    space = nullptr;
    world = nullptr;
    threading = nullptr;
  }
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;
};

// A cylinder of radius r and height 2 h along local z as a closed triangle mesh with
// kSides facets. dTriMeshData keeps pointers to `vertices` and `indices`, so they live as
// long as it does; the data must outlive every geom that uses it (see DoSimulate).
// The facet vertices sit at radius r (1 + d) and the facet midlines at r (1 - d), with
// d = (1 - cos(pi / kSides)) / (1 + cos(pi / kSides)) ~ 0.1% at 48 sides (0.75 mm for
// r = 0.7 m): the mesh is within that distance of the true surface everywhere.
class CylinderMesh {
 public:
  static constexpr int kSides = 48;

  CylinderMesh(double radius, double half_height) {
    const double c = std::cos(M_PI / kSides);
    const double rv = 2.0 * radius / (1.0 + c);
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * M_PI * k / kSides;
      const double x = rv * std::cos(a), y = rv * std::sin(a);
      vertices_.insert(vertices_.end(), {x, y, -half_height, x, y, half_height});
    }
    vertices_.insert(vertices_.end(), {0, 0, -half_height, 0, 0, half_height});
    const dTriIndex bottom = 2 * kSides, top = 2 * kSides + 1;
    // counter-clockwise seen from outside: two side triangles and one per cap per facet
    for (int k = 0; k < kSides; ++k) {
      const dTriIndex b0 = 2 * k, t0 = 2 * k + 1;
      const dTriIndex b1 = 2 * ((k + 1) % kSides), t1 = b1 + 1;
      indices_.insert(indices_.end(), {b0, b1, t1, b0, t1, t0, bottom, b1, b0, top, t0, t1});
    }
    data_ = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(data_, vertices_.data(), 3 * sizeof(dReal),
                                static_cast<int>(vertices_.size() / 3), indices_.data(),
                                static_cast<int>(indices_.size()), 3 * sizeof(dTriIndex));
  }
  ~CylinderMesh() { dGeomTriMeshDataDestroy(data_); }
  CylinderMesh(const CylinderMesh&) = delete;
  CylinderMesh& operator=(const CylinderMesh&) = delete;

  dTriMeshDataID data() const { return data_; }

 private:
  std::vector<dReal> vertices_;
  std::vector<dTriIndex> indices_;
  dTriMeshDataID data_ = nullptr;
};

// One simulated object: its body, exact geom, surface coefficients and, for a cylinder in a
// scene with cubes, a faceted twin of its geom (see CollidePair).
struct OdeObject {
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
  double friction = 0.0;
  double restitution = 0.0;
  dGeomID mesh = nullptr;
  int id = 0;  // instance id, 0 = the floor
};

// The data of an ODE convex geom (dCreateConvex keeps pointers to it): the hull's facet
// planes (outward unit normal n and offset d, n.x = d), its points and its polygons (each a
// vertex count, 3, then indices).
struct ConvexData {
  std::vector<dReal> planes;
  std::vector<dReal> points;
  std::vector<unsigned int> polygons;

  ConvexData(const scenes::TriangleMesh& hull, double scale) {
    for (const auto& v : hull.vertices)
      points.insert(points.end(), {scale * v.x(), scale * v.y(), scale * v.z()});
    for (const auto& t : hull.triangles) {
      const Eigen::Vector3d a = scale * hull.vertices[t[0]], b = scale * hull.vertices[t[1]],
                            c = scale * hull.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      planes.insert(planes.end(), {n.x(), n.y(), n.z(), n.dot(a)});
      polygons.insert(polygons.end(), {3u, static_cast<unsigned>(t[0]), static_cast<unsigned>(t[1]),
                                       static_cast<unsigned>(t[2])});
    }
  }
};

// The collision geom of `object` at its scale, in `space`: exact for primitives, the convex
// hull for mesh shapes (its data is appended to `convex_data`, which must outlive the geom).
dGeomID CreateGeom(const scenes::ObjectSpec& object, dSpaceID space,
                   std::vector<std::unique_ptr<ConvexData>>* convex_data) {
  const double s = object.scale;
  switch (object.shape) {
    case scenes::Shape::kCube:
      return dCreateBox(space, s, s, s);
    case scenes::Shape::kCylinder:
      return dCreateCylinder(space, 0.5 * s, s);  // axis local z
    case scenes::Shape::kSphere:
      return dCreateSphere(space, 0.5 * s);
    case scenes::Shape::kMesh: {
      FT_CHECK(object.mesh != nullptr);
      convex_data->push_back(std::make_unique<ConvexData>(object.mesh->hull, s));
      const ConvexData& d = *convex_data->back();
      return dCreateConvex(space, d.planes.data(), static_cast<unsigned>(d.planes.size() / 4),
                           d.points.data(), static_cast<unsigned>(d.points.size() / 3),
                           d.polygons.data());
    }
  }
  FT_CHECK(false);
}

// True if a box geom and a cylinder geom are separated along one of a few candidate axes
// (the box's face normals, the cylinder's axis, their cross products and the line between the
// centres). Exact when it says true; false means "maybe touching". The projection of a box
// with half extent h onto unit axis d has half length h (|d.x| + |d.y| + |d.z|), that of a
// cylinder with radius r, half height c and axis u has r sqrt(1 - (d.u)^2) + c |d.u|.
bool ProvablySeparated(dGeomID box, dGeomID cylinder) {
  dVector3 lengths;
  dGeomBoxGetLengths(box, lengths);
  dReal radius = 0, length = 0;
  dGeomCylinderGetParams(cylinder, &radius, &length);
  const dReal* pb = dGeomGetPosition(box);
  const dReal* pc = dGeomGetPosition(cylinder);
  const dReal* rb = dGeomGetRotation(box);  // row-major 3x4: column k is local axis k
  const dReal* rc = dGeomGetRotation(cylinder);
  const Eigen::Vector3d centre_offset(pc[0] - pb[0], pc[1] - pb[1], pc[2] - pb[2]);
  Eigen::Vector3d box_axes[3];
  for (int k = 0; k < 3; ++k) box_axes[k] = Eigen::Vector3d(rb[k], rb[4 + k], rb[8 + k]);
  const Eigen::Vector3d u(rc[2], rc[6], rc[10]);
  auto separated_along = [&](Eigen::Vector3d d) {
    const double n = d.norm();
    if (!(n > 1e-9)) return false;
    d /= n;
    const double du = std::min(1.0, std::abs(d.dot(u)));
    const double box_half = 0.5 * (lengths[0] * std::abs(d.dot(box_axes[0])) +
                                   lengths[1] * std::abs(d.dot(box_axes[1])) +
                                   lengths[2] * std::abs(d.dot(box_axes[2])));
    const double cylinder_half = radius * std::sqrt(1.0 - du * du) + 0.5 * length * du;
    return std::abs(d.dot(centre_offset)) > box_half + cylinder_half;
  };
  for (int k = 0; k < 3; ++k) {
    if (separated_along(box_axes[k]) || separated_along(box_axes[k].cross(u))) return true;
  }
  return separated_along(u) || separated_along(centre_offset);
}

// Contact points between objects `a` and `b` into `out`; returns their number.
//
// ODE 0.16's own box-cylinder collider (dCollideCylinderBox) misses real overlaps in some
// orientations: in a fuzz test against sampled ground truth, ~3% of random box/cylinder
// poses overlapping by 1-10 cm gave no contact at all, so bodies sank into each other (it
// never reported a contact for separated bodies). Its libccd alternative (through a convex
// twin of the cube) reports false contacts up to 0.35 m deep for separated bodies. When the
// native collider reports nothing, the pair is therefore asked again against the cylinder's
// faceted twin (ODE's box-trimesh collider: no miss and no false contact in the same fuzz
// test). The native collider stays first because it is exact and gives full contact
// manifolds for face-on-cap contact and a true line contact for a lying cylinder.
int CollidePair(const OdeObject& a, const OdeObject& b, dContactGeom* out) {
  const int flags = ContactParams::kMaxContactsPerPair;
  int count = dCollide(a.geom, b.geom, flags, out, sizeof(dContactGeom));
  if (count != 0) return count;
  const OdeObject* box = nullptr;
  const OdeObject* cylinder = nullptr;
  if (b.mesh != nullptr && dGeomGetClass(a.geom) == dBoxClass) {
    box = &a;
    cylinder = &b;
  } else if (a.mesh != nullptr && dGeomGetClass(b.geom) == dBoxClass) {
    box = &b;
    cylinder = &a;
  } else {
    return 0;
  }
  if (ProvablySeparated(box->geom, cylinder->geom)) return 0;
  // this ODE build keeps its trimesh collider caches in globals, not per thread (its
  // dGetConfiguration() lacks ODE_EXT_mt_collisions), so calls into it are serialised;
  // temporal coherence is off, so the caches carry no state from call to call
  static std::mutex trimesh_mutex;
  std::lock_guard<std::mutex> lock(trimesh_mutex);
  return box == &a ? dCollide(a.geom, b.mesh, flags, out, sizeof(dContactGeom))
                   : dCollide(a.mesh, b.geom, flags, out, sizeof(dContactGeom));
}

// The first friction direction for a contact: along the tangential slip velocity of body 1
// relative to body 2 at the contact point. Returns false when there is (almost) no slip, in
// which case ODE's own deterministic tangent basis (from the normal) is used.
bool SlipDirection(const dContactGeom& g, dBodyID b1, dBodyID b2, dVector3 dir) {
  dVector3 v1 = {0, 0, 0, 0}, v2 = {0, 0, 0, 0};
  if (b1 != nullptr) dBodyGetPointVel(b1, g.pos[0], g.pos[1], g.pos[2], v1);
  if (b2 != nullptr) dBodyGetPointVel(b2, g.pos[0], g.pos[1], g.pos[2], v2);
  dReal rel[3] = {v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
  const dReal vn = rel[0] * g.normal[0] + rel[1] * g.normal[1] + rel[2] * g.normal[2];
  for (int k = 0; k < 3; ++k) rel[k] -= vn * g.normal[k];
  const dReal speed = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
  if (!(speed > ContactParams::kSlipSpeed)) return false;
  for (int k = 0; k < 3; ++k) dir[k] = rel[k] / speed;
  dir[3] = 0;
  return true;
}

bool AabbsOverlap(const std::array<dReal, 6>& a, const std::array<dReal, 6>& b) {
  return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] &&
         b[4] <= a[5];
}

}  // namespace

std::string OdeEngine::name() const { return "ode"; }

std::string OdeEngine::version() const { return std::string("ODE ") + FT_ODE_VERSION; }

void OdeEngine::DoSimulate(const scenes::SceneSpec& scene,
                           const scenes::InitialVelocities& velocities, scenes::Trajectory* out,
                           RolloutDiagnostics* diagnostics, ContactLog* contacts) {
  PrepareOdeForThisThread();
  const int n = static_cast<int>(scene.objects.size());
  bool any_cube = false;
  for (int i = 0; i < n; ++i) {
    const scenes::ObjectSpec& o = scene.objects[i];
    if (!(o.scale > 0.0) || !(o.mass > 0.0) || !std::isfinite(o.scale) || !std::isfinite(o.mass)) {
      throw InputError("sim::ode::OdeEngine::Simulate(): object " + std::to_string(i) +
                       " needs a positive finite scale and mass");
    }
    any_cube = any_cube || o.shape == scenes::Shape::kCube;
  }

  // world: gravity, contact softness, no auto-disable (a disabled body would freeze in
  // place, and re-enabling depends on thresholds that make resting bodies drift). The
  // cylinder meshes are declared first so that they outlive the geoms in w.space.
  std::vector<std::unique_ptr<CylinderMesh>> meshes;
  std::vector<std::unique_ptr<ConvexData>> convex_data;
  OdeWorld w;
  dWorldSetGravity(w.world, scene.gravity.x(), scene.gravity.y(), scene.gravity.z());
  dWorldSetContactSurfaceLayer(w.world, ContactParams::kSurfaceLayer);
  dWorldSetContactMaxCorrectingVel(w.world, ContactParams::kMaxCorrectingVel);
  dWorldSetAutoDisableFlag(w.world, 0);

  // the floor: static plane z = 0 (no body)
  OdeObject floor;
  floor.geom = dCreatePlane(w.space, 0, 0, 1, 0);
  floor.friction = scene.floor.friction;
  floor.restitution = scene.floor.restitution;

  // one body per object: mass and principal inertia from the spec, placement, velocity
  std::vector<OdeObject> objects(n);
  for (int i = 0; i < n; ++i) {
    const scenes::ObjectSpec& o = scene.objects[i];
    OdeObject& obj = objects[i];
    obj.id = i + 1;
    obj.body = dBodyCreate(w.world);
    dMass mass;
    const Eigen::Vector3d inertia = scenes::ObjectPrincipalInertia(o);
    dMassSetParameters(&mass, o.mass, 0, 0, 0, inertia.x(), inertia.y(), inertia.z(), 0, 0, 0);
    dBodySetMass(obj.body, &mass);
    dBodySetPosition(obj.body, o.position.x(), o.position.y(), o.position.z());
    const dQuaternion q = {o.rotation.w(), o.rotation.x(), o.rotation.y(), o.rotation.z()};
    dBodySetQuaternion(obj.body, q);
    dBodySetLinearVel(obj.body, velocities[i].x(), velocities[i].y(), velocities[i].z());
    dBodySetAngularVel(obj.body, 0, 0, 0);
    dBodySetAutoDisableFlag(obj.body, 0);
    obj.geom = CreateGeom(o, w.space, &convex_data);
    dGeomSetBody(obj.geom, obj.body);
    obj.friction = o.material.friction;
    obj.restitution = o.material.restitution;
    if (any_cube && o.shape == scenes::Shape::kCylinder) {
      meshes.push_back(std::make_unique<CylinderMesh>(0.5 * o.scale, 0.5 * o.scale));
      obj.mesh = dCreateTriMesh(w.space, meshes.back()->data(), nullptr, nullptr, nullptr);
      // no temporal coherence: its caches live in thread-local storage and outlast this
      // rollout, which would make the result depend on what the thread simulated before
      for (int cls : {dSphereClass, dBoxClass, dCapsuleClass, dCylinderClass}) {
        dGeomTriMeshEnableTC(obj.mesh, cls, 0);
      }
      dGeomSetBody(obj.mesh, obj.body);
    }
  }

  // frame 0: the initial placement, exactly as specified
  for (int i = 0; i < n; ++i) {
    out->SetPose(0, i, scene.objects[i].position, scene.objects[i].rotation);
  }

  double max_depth = 0.0;
  std::array<dContactGeom, ContactParams::kMaxContactsPerPair> found;
  std::vector<std::array<dReal, 6>> aabbs(n);
  std::unique_ptr<OdeContactRecorder> recorder;
  if (contacts != nullptr) {
    recorder = std::make_unique<OdeContactRecorder>(n, ContactParams::kMaxContactsPerPair);
  }

  // contact joints for one pair (b may be the floor, which has no body); friction and
  // restitution combine by product
  auto add_contacts = [&](const OdeObject& a, const OdeObject& b) {
    const int count = CollidePair(a, b, found.data());
    for (int c = 0; c < count; ++c) {
      const dContactGeom& g = found[c];
      max_depth = std::max(max_depth, static_cast<double>(g.depth));
      dBodyID b1 = dGeomGetBody(g.g1);
      dBodyID b2 = dGeomGetBody(g.g2);
      dContact contact{};
      contact.geom = g;
      contact.surface.mode = dContactBounce | dContactSoftERP | dContactSoftCFM | dContactApprox1;
      contact.surface.mu = a.friction * b.friction;
      contact.surface.bounce = a.restitution * b.restitution;
      contact.surface.bounce_vel = ContactParams::kBounceVel;
      contact.surface.soft_erp = ContactParams::kErp;
      contact.surface.soft_cfm = ContactParams::kCfm;
      if (SlipDirection(g, b1, b2, contact.fdir1)) contact.surface.mode |= dContactFDir1;
      dJointID joint = dJointCreateContact(w.world, w.contacts, &contact);
      dJointAttach(joint, b1, b2);
      if (recorder) dJointSetFeedback(joint, recorder->Add(a.id, b.id, g));
    }
  };

  // fixed steps. Pairs are collided in a fixed order (each object with the floor, then
  // object pairs (i, j), i < j, whose bounding boxes overlap), so the contact joints, and
  // with them the solver's result, depend on the scene only.
  const dReal dt = scene.timing.StepSeconds();
  for (int frame = 1, step = 0; frame < scene.timing.frames; ++frame) {
    for (int sub = 0; sub < scene.timing.substeps; ++sub, ++step) {
      for (int i = 0; i < n; ++i) {
        add_contacts(objects[i], floor);
        dGeomGetAABB(objects[i].geom, aabbs[i].data());
      }
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          if (AabbsOverlap(aabbs[i], aabbs[j])) add_contacts(objects[i], objects[j]);
        }
      }
      if (dWorldStep(w.world, dt) == 0) {
        throw Error("sim::ode::OdeEngine::Simulate(): dWorldStep() ran out of memory");
      }
      if (recorder) recorder->Report(step, dt, contacts);
      dJointGroupEmpty(w.contacts);
    }
    // record: body origin = centre of mass; ODE's quaternion is (w, x, y, z)
    for (int i = 0; i < n; ++i) {
      const dReal* p = dBodyGetPosition(objects[i].body);
      const dReal* q = dBodyGetQuaternion(objects[i].body);
      out->SetPose(frame, i, Eigen::Vector3d(p[0], p[1], p[2]),
                   Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
    }
  }
  diagnostics->max_penetration = max_depth;
}

}  // namespace ft::sim::ode
