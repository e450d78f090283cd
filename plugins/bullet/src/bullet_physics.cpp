// The `bullet` physics plugin: a WorldSpec as Bullet 3 rigid bodies (double precision) with hinge
// and slider constraints, their velocity motors and limits, and Bullet's contact solver.
#include <simox/core/exception.hpp>
#include <simox/physics/physics_engine.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace
{

using namespace simox::physics;

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform bt(const simox::Pose& pose)
{
    const Eigen::Matrix3d& r = pose.linear();
    btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
    return btTransform(basis, bt(Eigen::Vector3d(pose.translation())));
}

simox::Pose eigen(const btTransform& t)
{
    simox::Pose pose = simox::Pose::Identity();
    const btMatrix3x3& b = t.getBasis();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            pose.linear()(r, c) = b[r][c];
    pose.translation() = eigen(t.getOrigin());
    return pose;
}

/// Bodies that the core's CollisionFilter keeps apart never reach the narrow phase.
struct Filter final : btOverlapFilterCallback
{
    const CollisionFilter* filter = nullptr;
    bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override
    {
        const auto* oa = static_cast<const btCollisionObject*>(a->m_clientObject);
        const auto* ob = static_cast<const btCollisionObject*>(b->m_clientObject);
        return filter->collides(oa->getUserIndex(), ob->getUserIndex());
    }
};

struct Motor
{
    MotorMode mode = MotorMode::Free;
    double value = 0.0;
    double maxEffort = 0.0;
};

class BulletWorld final : public BackendWorld
{
  public:
    BulletWorld(const WorldSpec& spec, int solverIterations, double margin)
        : spec_(spec), filter_(spec), motors_(spec.joints.size())
    {
        dispatcher_ = std::make_unique<btCollisionDispatcher>(&configuration_);
        world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), &broadphase_,
                                                           &solver_, &configuration_);
        world_->setGravity(bt(spec.gravity));
        world_->getSolverInfo().m_numIterations = solverIterations;
        overlapFilter_.filter = &filter_;
        world_->getPairCache()->setOverlapFilterCallback(&overlapFilter_);

        if (spec.floor)
        {
            floorShape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), spec.floorHeight);
            btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, floorShape_.get());
            floor_ = std::make_unique<btRigidBody>(info);
            floor_->setFriction(spec.floorFriction);
            floor_->setRestitution(0.0);
            floor_->setUserIndex(-1);
            world_->addRigidBody(floor_.get());
        }
        for (std::size_t i = 0; i < spec.bodies.size(); ++i)
            addBody(static_cast<int>(i), spec.bodies[i], margin);
        for (std::size_t j = 0; j < spec.joints.size(); ++j)
            addJoint(spec.joints[j]);
    }

    ~BulletWorld() override
    {
        for (auto& c : constraints_)
            world_->removeConstraint(c.get());
        for (auto& b : bodies_)
            world_->removeRigidBody(b.get());
        if (floor_)
            world_->removeRigidBody(floor_.get());
    }

    void step() override
    {
        for (std::size_t j = 0; j < spec_.joints.size(); ++j)
            applyMotor(j);
        world_->stepSimulation(spec_.timeStep, 0, spec_.timeStep);
    }

    void setMotor(int joint, MotorMode mode, double value, double maxEffort) override
    {
        motors_[static_cast<std::size_t>(joint)] = {mode, value, maxEffort};
    }

    BodyState bodyState(int index) const override
    {
        const btRigidBody& body = *bodies_[static_cast<std::size_t>(index)];
        BodyState s;
        const btTransform& t = body.isKinematicObject() ? kinematic_[static_cast<std::size_t>(index)]
                                                        : body.getWorldTransform();
        s.pose = eigen(t) * comInBody_[static_cast<std::size_t>(index)].inverse();
        s.angularVelocity = eigen(body.getAngularVelocity());
        s.linearVelocity = eigen(body.getLinearVelocity()) +
                           s.angularVelocity.cross(s.pose.translation() - eigen(t.getOrigin()));
        return s;
    }

    void setBodyState(int index, const BodyState& state) override
    {
        btRigidBody& body = *bodies_[static_cast<std::size_t>(index)];
        const btTransform t = bt(state.pose * comInBody_[static_cast<std::size_t>(index)]);
        kinematic_[static_cast<std::size_t>(index)] = t;
        body.getMotionState()->setWorldTransform(t);
        body.setWorldTransform(t);
        body.setLinearVelocity(bt(state.linearVelocity));
        body.setAngularVelocity(bt(state.angularVelocity));
    }

    JointFeedback jointFeedback(int joint) const override
    {
        const btJointFeedback& f = feedback_[static_cast<std::size_t>(joint)];
        // Body A of every constraint is the child.
        return {eigen(f.m_appliedForceBodyA), eigen(f.m_appliedTorqueBodyA)};
    }

    std::vector<ContactPoint> contacts() const override
    {
        std::vector<ContactPoint> result;
        const int n = dispatcher_->getNumManifolds();
        for (int m = 0; m < n; ++m)
        {
            const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
            const int a = manifold->getBody0()->getUserIndex();
            const int b = manifold->getBody1()->getUserIndex();
            for (int p = 0; p < manifold->getNumContacts(); ++p)
            {
                const btManifoldPoint& point = manifold->getContactPoint(p);
                if (point.getDistance() > 0.0)
                    continue;
                ContactPoint c;
                c.bodyA = a;
                c.bodyB = b;
                c.position = 0.5 * (eigen(point.getPositionWorldOnA()) + eigen(point.getPositionWorldOnB()));
                c.normal = -eigen(point.m_normalWorldOnB); // Bullet's points from B to A
                c.depth = -point.getDistance();
                c.normalForce = point.getAppliedImpulse() / spec_.timeStep;
                result.push_back(c);
            }
        }
        return result;
    }

  private:
    void addBody(int index, const BodySpec& spec, double margin)
    {
        auto compound = std::make_unique<btCompoundShape>();
        const bool dynamic = spec.type == BodyType::Dynamic;
        const PrincipalFrame principal = dynamic ? principalFrame(spec) : PrincipalFrame{};
        const simox::Pose comInBody = principal.inBody;
        for (const ShapeSpec& s : spec.shapes)
        {
            std::unique_ptr<btCollisionShape> shape;
            switch (s.kind)
            {
            case ShapeSpec::Kind::Box:
                shape = std::make_unique<btBoxShape>(bt(s.halfExtents));
                break;
            case ShapeSpec::Kind::Sphere:
                shape = std::make_unique<btSphereShape>(s.radius);
                break;
            case ShapeSpec::Kind::Cylinder:
                shape = std::make_unique<btCylinderShape>(btVector3(s.radius, 0.5 * s.height, s.radius));
                break;
            case ShapeSpec::Kind::ConvexHull:
            {
                auto hull = std::make_unique<btConvexHullShape>();
                for (const Eigen::Vector3d& v : s.vertices)
                    hull->addPoint(bt(v), false);
                hull->recalcLocalAabb();
                shape = std::move(hull);
                break;
            }
            case ShapeSpec::Kind::TriMesh:
            {
                auto mesh = std::make_unique<btTriangleMesh>(true, false);
                for (const auto& t : s.triangles)
                    mesh->addTriangle(bt(s.vertices[t[0]]), bt(s.vertices[t[1]]), bt(s.vertices[t[2]]));
                if (dynamic)
                {
                    // A moving triangle mesh: Bullet collides it as its convex hull.
                    auto hull = std::make_unique<btConvexHullShape>();
                    for (const Eigen::Vector3d& v : s.vertices)
                        hull->addPoint(bt(v), false);
                    hull->recalcLocalAabb();
                    shape = std::move(hull);
                }
                else
                    shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
                meshes_.push_back(std::move(mesh));
                break;
            }
            }
            if (s.kind != ShapeSpec::Kind::Sphere)
                shape->setMargin(margin);
            compound->addChildShape(bt(comInBody.inverse() * s.pose), shape.get());
            shapes_.push_back(std::move(shape));
        }
        const btTransform start = bt(spec.pose * comInBody);
        auto motion = std::make_unique<btDefaultMotionState>(start);
        const double mass = dynamic ? spec.mass : 0.0;
        btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), compound.get(),
                                                      dynamic ? bt(principal.moments) : btVector3(0, 0, 0));
        info.m_friction = spec.friction;
        info.m_restitution = 0.0;
        info.m_linearDamping = 0.0;
        info.m_angularDamping = 0.0;
        auto body = std::make_unique<btRigidBody>(info);
        body->setUserIndex(index);
        body->setActivationState(DISABLE_DEACTIVATION);
        if (spec.type == BodyType::Kinematic)
            body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
        if (dynamic)
        {
            const Eigen::Vector3d com = spec.pose * spec.com;
            body->setAngularVelocity(bt(spec.angularVelocity));
            body->setLinearVelocity(bt(Eigen::Vector3d(
                spec.linearVelocity + spec.angularVelocity.cross(com - spec.pose.translation()))));
        }
        world_->addRigidBody(body.get());
        comInBody_.push_back(comInBody);
        kinematic_.push_back(start);
        compounds_.push_back(std::move(compound));
        motions_.push_back(std::move(motion));
        bodies_.push_back(std::move(body));
    }

    btRigidBody& parentBody(int parent)
    {
        return parent < 0 ? btTypedConstraint::getFixedBody() : *bodies_[static_cast<std::size_t>(parent)];
    }

    btTransform frameOf(int body)
    {
        return body < 0 ? btTransform::getIdentity()
                        : bodies_[static_cast<std::size_t>(body)]->getWorldTransform();
    }

    void addJoint(const JointSpec& spec)
    {
        btRigidBody& child = *bodies_[static_cast<std::size_t>(spec.child)];
        btRigidBody& parent = parentBody(spec.parent);
        const btTransform childFrame = frameOf(spec.child);
        const btTransform parentFrame = frameOf(spec.parent);
        const Eigen::Vector3d axis = spec.axis.normalized();
        std::unique_ptr<btTypedConstraint> constraint;
        if (spec.kind == JointKind::Revolute)
        {
            // Bullet measures hinge angles in (-pi, pi] from the frames' relative turn: the frames
            // are set so that angle 0 is the middle of the limits, q = qz (angle = q - qz).
            const bool limited = spec.limited && spec.hi - spec.lo < 2.0 * M_PI;
            const double qz = limited ? 0.5 * (spec.lo + spec.hi) : spec.position;
            const simox::Pose joint = jointFrame(spec.anchor, axis);
            const simox::Pose parentJoint =
                joint * simox::Pose(Eigen::AngleAxisd(qz - spec.position, Eigen::Vector3d::UnitZ()));
            auto hinge = std::make_unique<btHingeConstraint>(child, parent, childFrame.inverse() * bt(joint),
                                                             parentFrame.inverse() * bt(parentJoint));
            if (limited)
                hinge->setLimit(spec.lo - qz, spec.hi - qz, 0.9, 0.3, 1.0);
            constraint = std::move(hinge);
        }
        else
        {
            // A slider moves along its frames' x axis.
            const simox::Pose world = jointFrame(spec.anchor, axis) *
                                      simox::Pose(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY())); // x = axis
            auto slider = std::make_unique<btSliderConstraint>(
                child, parent, childFrame.inverse() * bt(world), parentFrame.inverse() * bt(world), true);
            if (spec.limited)
            {
                // The slider position is the parent's (B's) offset along the axis: -(q - q0).
                slider->setLowerLinLimit(-(spec.hi - spec.position));
                slider->setUpperLinLimit(-(spec.lo - spec.position));
            }
            else
            {
                slider->setLowerLinLimit(1.0);
                slider->setUpperLinLimit(-1.0);
            }
            slider->setLowerAngLimit(0.0);
            slider->setUpperAngLimit(0.0);
            constraint = std::move(slider);
        }
        feedback_.emplace_back();
        world_->addConstraint(constraint.get(), true);
        constraints_.push_back(std::move(constraint));
    }

    void applyMotor(std::size_t j)
    {
        const JointSpec& spec = spec_.joints[j];
        const Motor& m = motors_[j];
        btTypedConstraint& c = *constraints_[j];
        c.setJointFeedback(&feedback_[j]);
        c.enableFeedback(true);
        btRigidBody& child = *bodies_[static_cast<std::size_t>(spec.child)];
        btRigidBody& parent = parentBody(spec.parent);
        const btVector3 axis = spec.parent < 0 ? bt(spec.axis.normalized())
                                               : parent.getWorldTransform().getBasis() *
                                                     bt(parentAxis(spec));
        const bool velocity = m.mode == MotorMode::Velocity;
        if (spec.kind == JointKind::Revolute)
        {
            auto& hinge = static_cast<btHingeConstraint&>(c);
            // The motor drives the child's turn relative to the parent (A relative to B).
            hinge.enableAngularMotor(velocity, m.value, m.maxEffort * spec_.timeStep);
            if (m.mode == MotorMode::Torque)
            {
                child.applyTorque(axis * m.value);
                if (spec.parent >= 0)
                    parent.applyTorque(-axis * m.value);
            }
        }
        else
        {
            auto& slider = static_cast<btSliderConstraint&>(c);
            slider.setPoweredLinMotor(velocity);
            slider.setTargetLinMotorVelocity(-m.value);
            slider.setMaxLinMotorForce(m.maxEffort);
            if (m.mode == MotorMode::Torque)
            {
                child.applyCentralForce(axis * m.value);
                if (spec.parent >= 0)
                    parent.applyForce(-axis * m.value, child.getCenterOfMassPosition() -
                                                           parent.getCenterOfMassPosition());
            }
        }
    }

    /// A frame at `anchor` whose z axis is `axis`.
    static simox::Pose jointFrame(const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis)
    {
        const Eigen::Vector3d helper = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        simox::Pose frame = simox::Pose::Identity();
        frame.linear().col(2) = axis;
        frame.linear().col(0) = helper.cross(axis).normalized();
        frame.linear().col(1) = axis.cross(frame.linear().col(0));
        frame.translation() = anchor;
        return frame;
    }

    /// The joint axis in the parent's simulated (CoM) frame at the start.
    Eigen::Vector3d parentAxis(const JointSpec& spec) const
    {
        if (spec.parent < 0)
            return spec.axis.normalized();
        const simox::Pose start = spec_.bodies[static_cast<std::size_t>(spec.parent)].pose *
                                  comInBody_[static_cast<std::size_t>(spec.parent)];
        return start.linear().transpose() * spec.axis.normalized();
    }

    WorldSpec spec_;
    CollisionFilter filter_;
    Filter overlapFilter_;
    btDefaultCollisionConfiguration configuration_;
    std::unique_ptr<btCollisionDispatcher> dispatcher_;
    btDbvtBroadphase broadphase_;
    btSequentialImpulseConstraintSolver solver_;
    std::unique_ptr<btDiscreteDynamicsWorld> world_;
    std::unique_ptr<btCollisionShape> floorShape_;
    std::unique_ptr<btRigidBody> floor_;
    std::vector<std::unique_ptr<btCollisionShape>> shapes_;
    std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
    std::vector<std::unique_ptr<btCompoundShape>> compounds_;
    std::vector<std::unique_ptr<btDefaultMotionState>> motions_;
    std::vector<std::unique_ptr<btRigidBody>> bodies_;
    std::vector<simox::Pose> comInBody_;
    std::vector<btTransform> kinematic_;
    std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
    std::vector<btJointFeedback> feedback_;
    std::vector<Motor> motors_;
};

class BulletPhysics final : public PhysicsEngine
{
  public:
    BulletPhysics()
    {
        declareParam("solver_iterations", "sequential-impulse iterations per step", iterations_, {1, 10000});
        declareParam("margin", "collision margin of boxes, cylinders and hulls (m)", margin_, {0.0, 0.1});
    }
    std::string name() const override { return "bullet"; }

  protected:
    std::unique_ptr<BackendWorld> doCreateWorld(const WorldSpec& spec) override
    {
        return std::make_unique<BulletWorld>(spec, iterations_, margin_);
    }

  private:
    int iterations_ = 100;
    double margin_ = 0.0005;
};

} // namespace

SIMOX_PLUGIN(simox::physics::PhysicsEngine, BulletPhysics, "bullet",
             "Bullet 3 rigid bodies, hinge and slider motors (double precision)");
