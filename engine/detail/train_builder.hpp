// Builds the train of cars in a World.
//
// Frame of every car: +x forward, +y left (the wheel axle), +z up. Car 0 is the head;
// car i+1 stands behind car i, centres 1.1 (r_i + r_{i+1}) apart (2.2 body radii for
// equal cars). Each car: a vertical solid-cylinder body whose centre is at axle height,
// two solid-cylinder wheels on +-y at (body_radius + wheel_width/2), hinged to the body
// about +y. Consecutive cars: a joint midway at axle height with roll locked, pitch (about
// the rear car's y) free and yaw (about the front car's z) within +-yaw_limit; the two
// passive torsion springs are applied by the simulation, not by the constraint.
// A single car gets two frictionless support spheres (radius 0.01 m) front and back
// below its body, the casters of the original, so it cannot tip.
#pragma once

#include "engine/detail/bullet_world.hpp"
#include "engine/robot_spec.hpp"

#include <vector>

namespace snake::detail {

struct Train {
    std::vector<btRigidBody*> bodies;   ///< car bodies, head first
    std::vector<btRigidBody*> wheels;   ///< 2 per car: [2i] left (+y), [2i+1] right (-y)
    std::vector<double> wheel_radius;   ///< per wheel, m
    std::vector<double> wheel_k;        ///< per wheel, N
    std::vector<btGeneric6DofSpring2Constraint*> joints;  ///< cars-1, between car i and i+1
    double total_mass = 0;              ///< kg
};

/// Creates the train standing on the ground z = 0 with the head car at (x, y) heading
/// `heading` (rad from +x). Contacts of the train are given the ground's softness by the
/// arena; the train's own parts never collide with each other.
/// On a soft ground every car starts lowered by its static compression (half its weight
/// normal to the ground over the contact stiffness), so the train starts at rest.
Train build_train(World& world, const SimSpec& spec, double x, double y, double heading);

/// Principal moments of a solid cylinder of mass m, radius r, length h about its centre:
/// {axial, transverse} = {m r^2 / 2, m (3 r^2 + h^2) / 12}, kg m^2.
struct CylinderInertia {
    double axial, transverse;
};
CylinderInertia solid_cylinder_inertia(double m, double r, double h);

}  // namespace snake::detail
