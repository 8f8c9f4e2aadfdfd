#include "engine/detail/train_builder.hpp"

#include "base/constants.hpp"

#include <cmath>
#include <mutex>

namespace snake::detail {

namespace {

constexpr int kSupportSphereTag = 0x5355;  // user index of a single car's compound body
constexpr double kSupportRadius = 0.01;    // m
constexpr double kShapeMargin = 0.001;     // m; Bullet's 0.04 default exceeds a wheel's half width

// Support spheres are casters in the original (spheres on ball joints): free rolling,
// so their contacts carry no friction. Children >= 1 of a tagged compound are spheres.
bool support_sphere_friction(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int i0,
                             const btCollisionObjectWrapper* w1, int, int i1) {
    const bool s0 = w0->getCollisionObject()->getUserIndex() == kSupportSphereTag && i0 >= 1;
    const bool s1 = w1->getCollisionObject()->getUserIndex() == kSupportSphereTag && i1 >= 1;
    if (s0 || s1) cp.m_combinedFriction = 0;
    return true;
}

void install_contact_callback() {
    static std::once_flag once;
    std::call_once(once, [] { gContactAddedCallback = support_sphere_friction; });
}

/// The joint's locked axes and yaw stops get ODE's error reduction (JointSpec::erp) here
/// and its compliance (JointSpec::cfm) in the solver, as a kSoftJointType constraint
/// (contact_model.hpp, 5.).
void soften(btGeneric6DofSpring2Constraint& joint, const JointSpec& js) {
    for (int axis = 0; axis < 6; ++axis) joint.setParam(BT_CONSTRAINT_STOP_ERP, js.erp, axis);
    joint.setUserConstraintType(kSoftJointType);
}

}  // namespace

CylinderInertia solid_cylinder_inertia(double m, double r, double h) {
    return {0.5 * m * r * r, m * (3 * r * r + h * h) / 12.0};
}

namespace {

// The parts of build_train, in the order the bodies and constraints are added (the order is
// the solver's and the state hash's: it must not change).

/// How far a car's wheels sink into the ground at rest: each wheel carries half the car's
/// weight on its kRimContacts points, each of which sinks by its share over the stiffness,
/// plus the surface layer (m; 0 for rigid contacts).
double rest_sink(const SimSpec& spec, const CarSpec& c) {
    if (!(spec.arena.contact_stiffness > 0)) return 0.0;
    return 0.5 * (c.body_mass + 2 * c.wheel_mass) * -slope_gravity(spec.arena.gravity, spec.arena.slope).z /
               (kRimContacts * spec.arena.contact_stiffness) +
           spec.arena.contact_layer;
}

/// A car's body: a vertical cylinder (Bullet's Z cylinder), centre at axle height; a single
/// car's with its two support spheres front and back (a tagged compound, frictionless casters).
btRigidBody* add_body(World& world, const CarSpec& c, const btTransform& pose, bool single, int mask, Train& train) {
    auto* cyl = world.make_shape<btCylinderShapeZ>(btVector3(c.body_radius, c.body_radius, c.body_height / 2));
    cyl->setMargin(kShapeMargin);
    btCollisionShape* body_shape = cyl;
    if (single) {
        auto* compound = world.make_shape<btCompoundShape>(false);
        btTransform id;
        id.setIdentity();
        compound->addChildShape(id, cyl);
        auto* sphere = world.make_shape<btSphereShape>(kSupportRadius);
        const double sx = c.body_radius - kSupportRadius;
        const double sz = -(c.wheel_radius - kSupportRadius);
        for (double sgn : {1.0, -1.0}) {
            btTransform t;
            t.setIdentity();
            t.setOrigin(btVector3(sgn * sx, 0, sz));
            compound->addChildShape(t, sphere);
        }
        body_shape = compound;
    }
    const auto bi = solid_cylinder_inertia(c.body_mass, c.body_radius, c.body_height);
    btRigidBody* body = world.add_body(body_shape, c.body_mass, btVector3(bi.transverse, bi.transverse, bi.axial), pose,
                                       kGroupTrain, mask);
    if (single) {
        body->setUserIndex(kSupportSphereTag);
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    }
    train.bodies.push_back(body);
    train.total_mass += c.body_mass;
    return body;
}

/// A car's wheels: Y cylinders (axis = axle), left then right, each on a hinge to the body.
void add_wheels(World& world, const CarSpec& c, btRigidBody* body, const btTransform& pose, int mask, Train& train) {
    auto* wshape = world.make_shape<btCylinderShape>(btVector3(c.wheel_radius, c.wheel_width / 2, c.wheel_radius));
    wshape->setMargin(kShapeMargin);
    const auto wi = solid_cylinder_inertia(c.wheel_mass, c.wheel_radius, c.wheel_width);
    const double lateral = c.body_radius + c.wheel_width / 2;
    for (double side : {1.0, -1.0}) {
        btTransform local;
        local.setIdentity();
        local.setOrigin(btVector3(0, side * lateral, 0));
        btRigidBody* wheel = world.add_body(wshape, c.wheel_mass, btVector3(wi.transverse, wi.axial, wi.transverse),
                                            pose * local, kGroupTrain, mask);
        auto hinge = std::make_unique<btHingeConstraint>(*body, *wheel, btVector3(0, side * lateral, 0), btVector3(0, 0, 0),
                                                         btVector3(0, 1, 0), btVector3(0, 1, 0));
        // Rows along the world axes: the frame-offset rows' directions come from the pivot's
        // offset across the axle, which is zero here, so they turn at random from step to
        // step and could not be warm-started (contact_model.hpp, 6.).
        hinge->setUseFrameOffset(false);
        world.add_constraint(std::move(hinge));
        train.wheels.push_back(wheel);
        train.wheel_radius.push_back(c.wheel_radius);
        train.wheel_k.push_back(c.k);
        train.total_mass += c.wheel_mass;
    }
}

/// The joint between car i-1 (front) and car i (back), midway, at their mean axle height:
/// roll locked, pitch free (lower > upper), yaw within the stops, softened as ODE's.
void add_car_joint(World& world, const SimSpec& spec, int i, btRigidBody* body, Train& train) {
    const CarSpec p = spec.car_at(i - 1), c = spec.car_at(i);
    btRigidBody* front = train.bodies[static_cast<size_t>(i - 1)];
    const double zj = 0.5 * (p.wheel_radius + c.wheel_radius);
    btTransform fa, fb;
    fa.setIdentity();
    fb.setIdentity();
    fa.setOrigin(btVector3(-1.1 * p.body_radius, 0, zj - p.wheel_radius));
    fb.setOrigin(btVector3(1.1 * c.body_radius, 0, zj - c.wheel_radius));
    auto joint = std::make_unique<btGeneric6DofSpring2Constraint>(*front, *body, fa, fb, RO_XYZ);
    joint->setLinearLowerLimit(btVector3(0, 0, 0));
    joint->setLinearUpperLimit(btVector3(0, 0, 0));
    joint->setAngularLowerLimit(btVector3(0, 1, -spec.joint.yaw_limit));
    joint->setAngularUpperLimit(btVector3(0, -1, spec.joint.yaw_limit));
    soften(*joint, spec.joint);
    train.joints.push_back(world.add_constraint(std::move(joint)));
}

}  // namespace

Train build_train(World& world, const SimSpec& spec, double x0, double y0, double heading) {
    Train train;
    world.solver.joint_cfm = spec.joint.cfm;  // of the car-car joints' rows (soften)
    const int mask = kGroupStatic | kGroupProps | kGroupTrain;  // jointed pairs excluded by the constraints
    const btVector3 fwd(std::cos(heading), std::sin(heading), 0);
    const bool single = spec.cars == 1;
    if (single) install_contact_callback();
    double along = 0;  // distance of car i's centre behind the head
    for (int i = 0; i < spec.cars; ++i) {
        const CarSpec c = spec.car_at(i);
        if (i > 0) along += 1.1 * (spec.car_at(i - 1).body_radius + c.body_radius);
        const btVector3 centre = btVector3(x0, y0, 0) - along * fwd;
        const btTransform body_pose = yaw_pose(centre.x(), centre.y(), c.wheel_radius - rest_sink(spec, c), heading);
        btRigidBody* body = add_body(world, c, body_pose, single, mask, train);
        add_wheels(world, c, body, body_pose, mask, train);
        if (i > 0) add_car_joint(world, spec, i, body, train);
    }
    return train;
}

}  // namespace snake::detail
