#include "engine/detail/arena_builder.hpp"

#include "base/constants.hpp"

#include <cmath>

namespace snake::detail {

Substance substance_of(const ArenaSpec& spec) { return {spec.friction, spec.contact_stiffness, spec.contact_damping}; }

Arena build_arena(World& world, const ArenaSpec& spec) {
    Arena arena;
    const SlopeGravity g = slope_gravity(spec.gravity, spec.slope);
    arena.gravity = btVector3(g.x, 0, g.z);
    arena.uphill = btVector3(1, 0, 0);
    world.dynamics.setGravity(arena.gravity);

    auto* plane = world.make_shape<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    arena.ground = world.add_body(plane, 0, btVector3(0, 0, 0), yaw_pose(0, 0, 0, 0), kGroupStatic,
                                  kGroupTrain | kGroupProps);

    for (const WallSpec& w : spec.walls) {
        auto* shape = world.make_shape<btBoxShape>(btVector3(w.length / 2, w.thickness / 2, w.height / 2));
        shape->setMargin(0.001);
        btRigidBody* wall = world.add_body(shape, 0, btVector3(0, 0, 0), yaw_pose(w.x, w.y, w.height / 2, w.angle),
                                           kGroupStatic, kGroupTrain | kGroupProps);
        arena.walls.push_back(wall);
    }
    for (const RampSpec& r : spec.ramps) {
        // the solid below z = grade ((p - foot) . d): normal (-grade d, 1) / |.|, through the foot
        const double cx = std::cos(r.angle), cy = std::sin(r.angle);
        const btVector3 normal = btVector3(-r.grade * cx, -r.grade * cy, 1).normalized();
        auto* shape = world.make_shape<btStaticPlaneShape>(normal, 0);
        arena.ramps.push_back(world.add_body(shape, 0, btVector3(0, 0, 0), yaw_pose(r.x, r.y, 0, 0), kGroupStatic,
                                             kGroupTrain | kGroupProps));
    }
    for (const BoxSpec& b : spec.boxes) {
        auto* shape = world.make_shape<btBoxShape>(btVector3(b.size_x / 2, b.size_y / 2, b.size_z / 2));
        shape->setMargin(0.001);
        btVector3 inertia;
        shape->calculateLocalInertia(b.mass, inertia);  // exact for a box
        btRigidBody* box = world.add_body(shape, b.mass, inertia, yaw_pose(b.x, b.y, b.size_z / 2, b.angle),
                                          kGroupProps, kGroupStatic | kGroupTrain | kGroupProps);
        arena.boxes.push_back(box);
    }
    return arena;
}

}  // namespace snake::detail
