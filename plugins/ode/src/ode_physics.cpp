// The `ode` physics plugin: a WorldSpec as Open Dynamics Engine bodies (Debian libode-dev, double
// precision) with hinge and slider joints, their velocity motors and stops, and contact joints
// with Coulomb friction (the friction pyramid scaled by the normal force).
#include <simox/core/exception.hpp>
#include <simox/physics/physics_engine.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

#include <ode/ode.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace
{

using namespace simox::physics;

void initOde()
{
    static std::once_flag once;
    std::call_once(once, [] { dInitODE2(0); });
    dAllocateODEDataForThread(dAllocateMaskAll);
}

void toOde(const Eigen::Matrix3d& r, dMatrix3 out)
{
    for (int i = 0; i < 3; ++i)
    {
        for (int j = 0; j < 3; ++j)
            out[i * 4 + j] = r(i, j);
        out[i * 4 + 3] = 0.0;
    }
}

Eigen::Matrix3d fromOde(const dReal* r)
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = r[i * 4 + j];
    return m;
}

Eigen::Vector3d vec(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

void* tag(int body) { return reinterpret_cast<void*>(static_cast<std::intptr_t>(body + 1)); }
int untag(dGeomID geom) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(geom))) - 1; }

struct Motor
{
    MotorMode mode = MotorMode::Free;
    double value = 0.0;
    double maxEffort = 0.0;
};

struct StoredContact
{
    ContactPoint point;
    std::size_t feedback = 0;
};

/// Mesh data ODE keeps pointers into.
struct MeshData
{
    std::vector<dReal> vertices;
    std::vector<dTriIndex> indices;
    std::vector<dReal> planes;
    std::vector<unsigned> polygons;
    dTriMeshDataID trimesh = nullptr;
    ~MeshData()
    {
        if (trimesh)
            dGeomTriMeshDataDestroy(trimesh);
    }
};

class OdeWorld final : public BackendWorld
{
  public:
    struct Settings
    {
        bool quickStep = false;
        int iterations = 50;
        double erp = 0.2;
        double cfm = 1e-9;
        double surfaceLayer = 1e-4;
        int maxContacts = 16;
        double fudgeFactor = 0.0;
    };

    OdeWorld(const WorldSpec& spec, const Settings& settings)
        : spec_(spec), filter_(spec), settings_(settings), motors_(spec.joints.size()),
          jointFeedback_(spec.joints.size())
    {
        initOde();
        world_ = dWorldCreate();
        space_ = dHashSpaceCreate(nullptr);
        contactGroup_ = dJointGroupCreate(0);
        dWorldSetGravity(world_, spec.gravity.x(), spec.gravity.y(), spec.gravity.z());
        dWorldSetERP(world_, settings.erp);
        dWorldSetCFM(world_, settings.cfm);
        dWorldSetContactSurfaceLayer(world_, settings.surfaceLayer);
        dWorldSetQuickStepNumIterations(world_, settings.iterations);
        dWorldSetAutoDisableFlag(world_, 0);
        if (spec.floor)
        {
            dGeomID plane = dCreatePlane(space_, 0, 0, 1, spec.floorHeight);
            dGeomSetData(plane, tag(-1));
        }
        for (std::size_t i = 0; i < spec.bodies.size(); ++i)
            addBody(static_cast<int>(i), spec.bodies[i]);
        for (std::size_t j = 0; j < spec.joints.size(); ++j)
            addJoint(j);
    }

    ~OdeWorld() override
    {
        dJointGroupDestroy(contactGroup_);
        dSpaceDestroy(space_); // destroys the geoms
        dWorldDestroy(world_); // destroys bodies and joints
        meshes_.clear();
    }

    void step() override
    {
        for (std::size_t j = 0; j < spec_.joints.size(); ++j)
            applyMotor(j);
        dJointGroupEmpty(contactGroup_);
        found_.clear();
        dSpaceCollide(space_, this, &OdeWorld::nearCallback);
        contactFeedback_.assign(found_.size(), dJointFeedback{});
        contacts_.clear();
        for (std::size_t i = 0; i < found_.size(); ++i)
        {
            dJointID c = dJointCreateContact(world_, contactGroup_, &found_[i].contact);
            dJointAttach(c, dGeomGetBody(found_[i].contact.geom.g1), dGeomGetBody(found_[i].contact.geom.g2));
            dJointSetFeedback(c, &contactFeedback_[i]);
            ContactPoint p;
            p.bodyA = found_[i].a;
            p.bodyB = found_[i].b;
            p.position = vec(found_[i].contact.geom.pos);
            // ODE's normal points from g2 into g1.
            p.normal = -vec(found_[i].contact.geom.normal);
            p.depth = found_[i].contact.geom.depth;
            contacts_.push_back({p, i});
        }
        if (settings_.quickStep)
            dWorldQuickStep(world_, spec_.timeStep);
        else
            dWorldStep(world_, spec_.timeStep);
    }

    void setMotor(int joint, MotorMode mode, double value, double maxEffort) override
    {
        motors_[static_cast<std::size_t>(joint)] = {mode, value, maxEffort};
    }

    BodyState bodyState(int index) const override
    {
        BodyState s;
        dBodyID body = bodies_[static_cast<std::size_t>(index)];
        if (!body)
        {
            s.pose = spec_.bodies[static_cast<std::size_t>(index)].pose;
            return s;
        }
        simox::Pose com = simox::Pose::Identity();
        com.linear() = fromOde(dBodyGetRotation(body));
        com.translation() = vec(dBodyGetPosition(body));
        s.pose = com * comInBody_[static_cast<std::size_t>(index)].inverse();
        s.angularVelocity = vec(dBodyGetAngularVel(body));
        s.linearVelocity = vec(dBodyGetLinearVel(body)) +
                           s.angularVelocity.cross(s.pose.translation() - com.translation());
        return s;
    }

    void setBodyState(int index, const BodyState& state) override
    {
        dBodyID body = bodies_[static_cast<std::size_t>(index)];
        const simox::Pose com = state.pose * comInBody_[static_cast<std::size_t>(index)];
        dMatrix3 r;
        toOde(com.linear(), r);
        dBodySetPosition(body, com.translation().x(), com.translation().y(), com.translation().z());
        dBodySetRotation(body, r);
        dBodySetLinearVel(body, state.linearVelocity.x(), state.linearVelocity.y(), state.linearVelocity.z());
        dBodySetAngularVel(body, state.angularVelocity.x(), state.angularVelocity.y(), state.angularVelocity.z());
    }

    JointFeedback jointFeedback(int joint) const override
    {
        const dJointFeedback& f = jointFeedback_[static_cast<std::size_t>(joint)];
        return {vec(f.f1), vec(f.t1)}; // body 1 is the child
    }

    std::vector<ContactPoint> contacts() const override
    {
        std::vector<ContactPoint> result;
        for (const StoredContact& c : contacts_)
        {
            ContactPoint p = c.point;
            const dJointFeedback& f = contactFeedback_[c.feedback];
            // The force on g1's body, or the opposite of g2's when g1 is static.
            const Eigen::Vector3d force = p.bodyA >= 0 && bodies_[static_cast<std::size_t>(p.bodyA)]
                                              ? vec(f.f1)
                                              : Eigen::Vector3d(-vec(f.f2));
            p.normalForce = std::abs(force.dot(p.normal));
            result.push_back(p);
        }
        return result;
    }

  private:
    struct Found
    {
        dContact contact;
        int a, b;
    };

    static void nearCallback(void* data, dGeomID g1, dGeomID g2)
    {
        auto* self = static_cast<OdeWorld*>(data);
        const int a = untag(g1);
        const int b = untag(g2);
        if (!self->filter_.collides(a, b))
            return;
        std::vector<dContactGeom> geoms(static_cast<std::size_t>(self->settings_.maxContacts));
        const int n = dCollide(g1, g2, self->settings_.maxContacts, geoms.data(), sizeof(dContactGeom));
        const double mu = self->frictionOf(a) * self->frictionOf(b);
        for (int i = 0; i < n; ++i)
        {
            Found f;
            f.contact = dContact{};
            f.contact.surface.mode = dContactApprox1;
            f.contact.surface.mu = mu;
            f.contact.surface.bounce = 0.0;
            f.contact.geom = geoms[static_cast<std::size_t>(i)];
            f.a = a;
            f.b = b;
            self->found_.push_back(f);
        }
    }

    double frictionOf(int body) const
    {
        return body < 0 ? spec_.floorFriction : spec_.bodies[static_cast<std::size_t>(body)].friction;
    }

    dGeomID makeGeom(const ShapeSpec& s)
    {
        switch (s.kind)
        {
        case ShapeSpec::Kind::Box:
            return dCreateBox(space_, 2 * s.halfExtents.x(), 2 * s.halfExtents.y(), 2 * s.halfExtents.z());
        case ShapeSpec::Kind::Sphere:
            return dCreateSphere(space_, s.radius);
        case ShapeSpec::Kind::Cylinder:
            return dCreateCylinder(space_, s.radius, s.height);
        case ShapeSpec::Kind::ConvexHull:
        {
            // ODE wants the geom's origin inside the hull: vertices relative to their centroid
            // (odeShapePose moves the geom there).
            const Eigen::Vector3d c = centroid(s);
            auto mesh = std::make_unique<MeshData>();
            for (const Eigen::Vector3d& v : s.vertices)
                mesh->vertices.insert(mesh->vertices.end(), {v.x() - c.x(), v.y() - c.y(), v.z() - c.z()});
            for (const auto& t : s.triangles)
            {
                const Eigen::Vector3d n =
                    (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).normalized();
                mesh->planes.insert(mesh->planes.end(), {n.x(), n.y(), n.z(), n.dot(s.vertices[t[0]] - c)});
                mesh->polygons.insert(mesh->polygons.end(), {3u, t[0], t[1], t[2]});
            }
            dGeomID geom = dCreateConvex(space_, mesh->planes.data(),
                                         static_cast<unsigned>(s.triangles.size()), mesh->vertices.data(),
                                         static_cast<unsigned>(s.vertices.size()), mesh->polygons.data());
            meshes_.push_back(std::move(mesh));
            return geom;
        }
        case ShapeSpec::Kind::TriMesh:
        {
            auto mesh = std::make_unique<MeshData>();
            for (const Eigen::Vector3d& v : s.vertices)
                mesh->vertices.insert(mesh->vertices.end(), {v.x(), v.y(), v.z()});
            for (const auto& t : s.triangles)
                mesh->indices.insert(mesh->indices.end(), {t[0], t[1], t[2]});
            mesh->trimesh = dGeomTriMeshDataCreate();
            dGeomTriMeshDataBuildDouble(mesh->trimesh, mesh->vertices.data(), 3 * sizeof(dReal),
                                        static_cast<int>(s.vertices.size()), mesh->indices.data(),
                                        static_cast<int>(mesh->indices.size()), 3 * sizeof(dTriIndex));
            dGeomID geom = dCreateTriMesh(space_, mesh->trimesh, nullptr, nullptr, nullptr);
            meshes_.push_back(std::move(mesh));
            return geom;
        }
        }
        throw simox::Exception("ode: unknown shape kind");
    }

    /// The shape's pose with ODE's cylinder axis (z) turned onto Simox's (y), a hull's at its centroid.
    static Eigen::Vector3d centroid(const ShapeSpec& s)
    {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& v : s.vertices)
            c += v;
        return s.vertices.empty() ? c : Eigen::Vector3d(c / static_cast<double>(s.vertices.size()));
    }

    static simox::Pose odeShapePose(const ShapeSpec& s)
    {
        if (s.kind == ShapeSpec::Kind::ConvexHull)
            return s.pose * simox::Pose(Eigen::Translation3d(centroid(s)));
        if (s.kind != ShapeSpec::Kind::Cylinder)
            return s.pose;
        return s.pose * simox::Pose(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
    }

    void addBody(int index, const BodySpec& spec)
    {
        const bool moves = spec.type != BodyType::Static;
        const PrincipalFrame principal =
            spec.type == BodyType::Dynamic ? principalFrame(spec) : PrincipalFrame{};
        comInBody_.push_back(principal.inBody);
        dBodyID body = nullptr;
        if (moves)
        {
            body = dBodyCreate(world_);
            const simox::Pose com = spec.pose * principal.inBody;
            dMatrix3 r;
            toOde(com.linear(), r);
            dBodySetPosition(body, com.translation().x(), com.translation().y(), com.translation().z());
            dBodySetRotation(body, r);
            if (spec.type == BodyType::Dynamic)
            {
                dMass m;
                dMassSetParameters(&m, spec.mass, 0, 0, 0, principal.moments.x(), principal.moments.y(),
                                   principal.moments.z(), 0, 0, 0);
                dBodySetMass(body, &m);
                const Eigen::Vector3d v =
                    spec.linearVelocity + spec.angularVelocity.cross(com.translation() - spec.pose.translation());
                dBodySetLinearVel(body, v.x(), v.y(), v.z());
                dBodySetAngularVel(body, spec.angularVelocity.x(), spec.angularVelocity.y(),
                                   spec.angularVelocity.z());
            }
            else
                dBodySetKinematic(body);
        }
        bodies_.push_back(body);
        for (const ShapeSpec& s : spec.shapes)
        {
            dGeomID geom = makeGeom(s);
            dGeomSetData(geom, tag(index));
            if (body)
            {
                dGeomSetBody(geom, body);
                const simox::Pose offset = principal.inBody.inverse() * odeShapePose(s);
                dMatrix3 r;
                toOde(offset.linear(), r);
                dGeomSetOffsetPosition(geom, offset.translation().x(), offset.translation().y(),
                                       offset.translation().z());
                dGeomSetOffsetRotation(geom, r);
            }
            else
            {
                const simox::Pose world = spec.pose * odeShapePose(s);
                dMatrix3 r;
                toOde(world.linear(), r);
                dGeomSetPosition(geom, world.translation().x(), world.translation().y(), world.translation().z());
                dGeomSetRotation(geom, r);
            }
        }
    }

    static void setBodyPose(dBodyID body, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position)
    {
        dMatrix3 r;
        toOde(rotation, r);
        dBodySetRotation(body, r);
        dBodySetPosition(body, position.x(), position.y(), position.z());
    }

    dBodyID bodyOf(int index) const { return index < 0 ? nullptr : bodies_[static_cast<std::size_t>(index)]; }

    void addJoint(std::size_t j)
    {
        const JointSpec& spec = spec_.joints[j];
        const Eigen::Vector3d axis = spec.axis.normalized();
        dJointID joint = nullptr;
        if (spec.kind == JointKind::Revolute)
        {
            // ODE measures hinge angles in (-pi, pi] from the bodies' relative pose when the axis
            // is set: the child is turned to the middle of the limits, qz, for that moment, so
            // that the stops (lo - qz, hi - qz) lie within half a turn.
            const bool limited = spec.limited && spec.hi - spec.lo < 2.0 * M_PI;
            const double qz = limited ? 0.5 * (spec.lo + spec.hi) : spec.position;
            joint = dJointCreateHinge(world_, nullptr);
            dJointAttach(joint, bodyOf(spec.child), bodyOf(spec.parent));
            dBodyID child = bodyOf(spec.child);
            const Eigen::Vector3d position = vec(dBodyGetPosition(child));
            const Eigen::Matrix3d rotation = fromOde(dBodyGetRotation(child));
            const Eigen::Matrix3d turn = Eigen::AngleAxisd(qz - spec.position, axis).toRotationMatrix();
            setBodyPose(child, turn * rotation, spec.anchor + turn * (position - spec.anchor));
            dJointSetHingeAnchor(joint, spec.anchor.x(), spec.anchor.y(), spec.anchor.z());
            dJointSetHingeAxis(joint, axis.x(), axis.y(), axis.z());
            setBodyPose(child, rotation, position);
            if (limited)
            {
                dJointSetHingeParam(joint, dParamLoStop, spec.lo - qz);
                dJointSetHingeParam(joint, dParamHiStop, spec.hi - qz);
            }
            dJointSetHingeParam(joint, dParamFudgeFactor, settings_.fudgeFactor);
        }
        else
        {
            joint = dJointCreateSlider(world_, nullptr);
            dJointAttach(joint, bodyOf(spec.child), bodyOf(spec.parent));
            dJointSetSliderAxis(joint, axis.x(), axis.y(), axis.z());
            if (spec.limited)
            {
                dJointSetSliderParam(joint, dParamLoStop, spec.lo - spec.position);
                dJointSetSliderParam(joint, dParamHiStop, spec.hi - spec.position);
            }
            dJointSetSliderParam(joint, dParamFudgeFactor, settings_.fudgeFactor);
        }
        dJointSetFeedback(joint, &jointFeedback_[j]);
        joints_.push_back(joint);
    }

    void applyMotor(std::size_t j)
    {
        const JointSpec& spec = spec_.joints[j];
        const Motor& m = motors_[j];
        dJointID joint = joints_[j];
        const bool velocity = m.mode == MotorMode::Velocity;
        if (spec.kind == JointKind::Revolute)
        {
            dJointSetHingeParam(joint, dParamVel, velocity ? m.value : 0.0);
            dJointSetHingeParam(joint, dParamFMax, velocity ? m.maxEffort : 0.0);
            if (m.mode == MotorMode::Torque)
                dJointAddHingeTorque(joint, m.value);
        }
        else
        {
            dJointSetSliderParam(joint, dParamVel, velocity ? m.value : 0.0);
            dJointSetSliderParam(joint, dParamFMax, velocity ? m.maxEffort : 0.0);
            if (m.mode == MotorMode::Torque)
                dJointAddSliderForce(joint, m.value);
        }
    }

    WorldSpec spec_;
    CollisionFilter filter_;
    Settings settings_;
    dWorldID world_ = nullptr;
    dSpaceID space_ = nullptr;
    dJointGroupID contactGroup_ = nullptr;
    std::vector<dBodyID> bodies_;
    std::vector<simox::Pose> comInBody_;
    std::vector<dJointID> joints_;
    std::vector<std::unique_ptr<MeshData>> meshes_;
    std::vector<Motor> motors_;
    std::vector<dJointFeedback> jointFeedback_;
    std::vector<Found> found_;
    std::vector<dJointFeedback> contactFeedback_;
    std::vector<StoredContact> contacts_;
};

class OdePhysics final : public PhysicsEngine
{
  public:
    OdePhysics()
    {
        declareParam("quick_step", "iterative solver (dWorldQuickStep) instead of the exact dWorldStep",
                     settings_.quickStep);
        declareParam("iterations", "dWorldQuickStep iterations", settings_.iterations, {1, 10000});
        declareParam("erp", "error reduction per step", settings_.erp, {0.0, 1.0});
        declareParam("cfm", "constraint force mixing", settings_.cfm, {0.0, 1.0});
        declareParam("surface_layer", "contact depth allowed without correction (m)",
                     settings_.surfaceLayer, {0.0, 0.1});
        declareParam("fudge_factor",
                     "scales the motor force of a joint at a stop that moves away from it (ODE's dParamFudgeFactor)",
                     settings_.fudgeFactor, {0.0, 1.0});
        declareParam("max_contacts", "contact points per pair of shapes", settings_.maxContacts, {1, 256});
    }
    std::string name() const override { return "ode"; }

  protected:
    std::unique_ptr<BackendWorld> doCreateWorld(const WorldSpec& spec) override
    {
        return std::make_unique<OdeWorld>(spec, settings_);
    }

  private:
    OdeWorld::Settings settings_;
};

} // namespace

SIMOX_PLUGIN(simox::physics::PhysicsEngine, OdePhysics, "ode",
             "Open Dynamics Engine bodies, hinge and slider motors, Coulomb contacts");
