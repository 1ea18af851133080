#include "sim/bullet/bullet_engine.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scenes/object_geometry.h"
#include "sim/bullet/bullet_contacts.h"
#include "sim/bullet/hull_shape.h"

static_assert(sizeof(btScalar) == sizeof(double),
              "compile with BT_USE_DOUBLE_PRECISION to match Debian's float64 Bullet");

namespace ft::sim::bullet {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

// The collision shapes of mesh objects by mesh shape and scale, with their support trees over
// one checked surface per mesh shape, kept from rollout to rollout (a shape holds no state of
// a world; building one copies and scans every vertex); past kMaxPoints vertices in all,
// emptied before the next is added (a world holds its shapes until it ends).
struct BulletEngine::HullCache {
  static constexpr std::size_t kMaxPoints = std::size_t{1} << 21;
  struct Entry {
    std::shared_ptr<const scenes::MeshShape> mesh;  // held, so the address stays its own
    double scale = 1.0;
    std::shared_ptr<HullShape> shape;
  };
  struct Surface {
    std::shared_ptr<const scenes::MeshShape> mesh;
    std::shared_ptr<const HullSurface> surface;  // null: not walked
  };
  std::vector<Entry> entries;
  std::vector<Surface> surfaces;
  std::size_t points = 0;

  // the vertices of `mesh`'s convex hull, scaled by `scale`
  static std::vector<btVector3> HullVertices(const scenes::MeshShape& mesh, double scale) {
    std::vector<btVector3> vertices;
    vertices.reserve(mesh.hull.vertices.size());
    for (const auto& v : mesh.hull.vertices) vertices.push_back(ToBt(scale * v));
    return vertices;
  }

  std::shared_ptr<btCollisionShape> Get(const scenes::ObjectSpec& o) {
    for (const Entry& e : entries) {
      if (e.mesh.get() == o.mesh.get() && e.scale == o.scale) return e.shape;
    }
    std::vector<btVector3> vertices = HullVertices(*o.mesh, o.scale);
    if (points + vertices.size() > kMaxPoints) {
      entries.clear();
      surfaces.clear();
      points = 0;
    }
    points += vertices.size();
    // the convex hull of the normalised mesh; Bullet inflates hulls by their margin, so the
    // margin is kept at 1 mm (the surface error it adds) instead of the default 4 cm
    std::shared_ptr<HullShape> shape(
        new HullShape(std::make_shared<const HullTree>(std::move(vertices), SurfaceOf(o))));
    shape->setMargin(0.001);
    entries.push_back({o.mesh, o.scale, shape});
    return shape;
  }

  std::shared_ptr<const HullSurface> SurfaceOf(const scenes::ObjectSpec& o) {
    for (const Surface& s : surfaces) {
      if (s.mesh.get() == o.mesh.get()) return s.surface;
    }
    const std::vector<btVector3> vertices = HullVertices(*o.mesh, 1.0);
    std::vector<std::array<int, 3>> faces;
    faces.reserve(o.mesh->hull.triangles.size());
    for (const auto& t : o.mesh->hull.triangles) faces.push_back({t.x(), t.y(), t.z()});
    surfaces.push_back({o.mesh, HullSurface::Check(vertices, faces)});
    return surfaces.back().surface;
  }
};

namespace {

// The collision shape of a primitive `o` (mesh objects' come from the HullCache).
std::shared_ptr<btCollisionShape> MakePrimitiveShape(const scenes::ObjectSpec& o) {
  const double h = 0.5 * o.scale;
  switch (o.shape) {
    case scenes::Shape::kCube:
      return std::make_shared<btBoxShape>(btVector3(h, h, h));
    case scenes::Shape::kCylinder:
      // btCylinderShapeZ: axis along local z, half extents (radius, radius, half height)
      return std::make_shared<btCylinderShapeZ>(btVector3(h, h, h));
    case scenes::Shape::kSphere:
      return std::make_shared<btSphereShape>(h);
    case scenes::Shape::kMesh:
      break;
  }
  FT_CHECK(false);
}

// Bullet's pools for contact manifolds and collision algorithms, sized for `bodies` bodies
// (the floor included): one of each per pair at most, with room to spare; Bullet takes more
// from the heap should a rollout need it. (Its default, 4096 of each, is megabytes that every
// rollout would allocate and touch for a scene of a few objects.)
btDefaultCollisionConstructionInfo PoolSizes(int bodies) {
  btDefaultCollisionConstructionInfo info;
  const int pairs = std::max(1, bodies * (bodies - 1) / 2);
  info.m_defaultMaxPersistentManifoldPoolSize = 2 * pairs;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 4 * pairs;
  return info;
}

// Everything one rollout owns, destroyed in reverse order of creation.
struct World {
  explicit World(int bodies) : config(PoolSizes(bodies)) {}

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::shared_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  ~World() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btRigidBody* AddBody(std::shared_ptr<btCollisionShape> shape, double mass,
                       const btVector3& inertia, const btTransform& pose, double friction,
                       double restitution) {
    motion_states.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion_states.back().get(), shape.get(),
                                                  inertia);
    info.m_friction = friction;
    info.m_restitution = restitution;
    info.m_rollingFriction = 0.0;
    info.m_spinningFriction = 0.0;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    shapes.push_back(std::move(shape));
    bodies.push_back(std::make_unique<btRigidBody>(info));
    // Only touching or penetrating contacts enter the solver. Bullet's speculative contacts
    // (found up to a few mm before touching) subtract the remaining gap / dt from the
    // restitution target, which swallows most of a bounce; restricting the solver to real
    // contacts gives post-impact normal speed = e * impact speed, as the conformance suite checks.
    bodies.back()->setContactProcessingThreshold(0.0);
    world.addRigidBody(bodies.back().get());
    return bodies.back().get();
  }

  // Deepest penetration among the current contact manifolds (m, >= 0).
  double MaxPenetration() {
    double deepest = 0.0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        deepest = std::max(deepest, -manifold->getContactPoint(c).getDistance());
      }
    }
    return deepest;
  }
};

}  // namespace

BulletEngine::BulletEngine() : hulls_(std::make_unique<HullCache>()) {}

BulletEngine::~BulletEngine() = default;

std::string BulletEngine::version() const {
  return std::string("Bullet ") + FT_BULLET_VERSION + " (float64)";
}

void BulletEngine::DoSimulate(const scenes::SceneSpec& scene,
                              const scenes::InitialVelocities& velocities, scenes::Trajectory* out,
                              RolloutDiagnostics* diagnostics, ContactLog* contacts) {
  World w(static_cast<int>(scene.objects.size()) + 1);
  w.world.setGravity(ToBt(scene.gravity));
  // Contact solver settings (see tests/sim/conformance_test.cc for what they buy):
  // - Penetration is always removed by split impulse, a position-only correction, so it
  //   never adds velocity: post-impact normal speed is exactly restitution * impact speed.
  //   (Bullet's default resolves shallow penetrations with Baumgarte velocity instead, which
  //   adds up to erp * impact speed to every bounce.)
  // - The SIMD solver path is off: in Debian's float64 build its split-impulse routine does
  //   not move bodies at all (measured: a sphere that lands stays sunk into the floor).
  btContactSolverInfo& solver = w.world.getSolverInfo();
  solver.m_splitImpulse = 1;
  solver.m_splitImpulsePenetrationThreshold = std::numeric_limits<double>::infinity();
  solver.m_solverMode &= ~SOLVER_SIMD;

  // the floor: a static plane z = 0
  btTransform identity;
  identity.setIdentity();
  w.AddBody(std::make_shared<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0), 0.0, btVector3(0, 0, 0),
            identity, scene.floor.friction, scene.floor.restitution)
      ->setUserIndex(0);  // instance ids, for contact reports

  // the objects, with exact mass and inertia from the scene spec
  std::vector<btRigidBody*> bodies;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scenes::ObjectSpec& o = scene.objects[i];
    btTransform pose;
    pose.setOrigin(ToBt(o.position));
    const Eigen::Quaterniond q = o.rotation.normalized();
    pose.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    const Eigen::Vector3d inertia = scenes::ObjectPrincipalInertia(o);
    FT_CHECK(o.shape != scenes::Shape::kMesh || o.mesh != nullptr);
    auto shape = o.shape == scenes::Shape::kMesh ? hulls_->Get(o) : MakePrimitiveShape(o);
    btRigidBody* body = w.AddBody(std::move(shape), o.mass, ToBt(inertia), pose,
                                  o.material.friction, o.material.restitution);
    body->setLinearVelocity(ToBt(velocities[i]));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setUserIndex(static_cast<int>(i) + 1);
    bodies.push_back(body);
  }

  auto record = [&](int t) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const btTransform& x = bodies[i]->getCenterOfMassTransform();
      const btVector3& p = x.getOrigin();
      const btQuaternion r = x.getRotation();
      out->SetPose(t, static_cast<int>(i), Eigen::Vector3d(p.x(), p.y(), p.z()),
                   Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z()));
    }
  };

  // frame 0 is the initial state; each later frame follows `substeps` fixed steps
  const double dt = scene.timing.StepSeconds();
  record(0);
  int step = 0;
  for (int t = 1; t < scene.timing.frames; ++t) {
    for (int s = 0; s < scene.timing.substeps; ++s, ++step) {
      // maxSubSteps = 0: exactly one internal step of length dt, no interpolation
      w.world.stepSimulation(dt, 0, dt);
      diagnostics->max_penetration = std::max(diagnostics->max_penetration, w.MaxPenetration());
      if (contacts != nullptr) ReportContacts(w.dispatcher, step, contacts);
    }
    record(t);
  }
}

}  // namespace ft::sim::bullet
