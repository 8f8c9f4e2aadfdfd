// A canonical order for what Bullet's solver sees (contact_model.hpp, 4.): contact points
// within a manifold, manifolds, constraints. Each order is a function of the objects' contents
// and of indices fixed when the world was built, never of the run's history.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace snake::detail {

/// Sorts the manifold's points by feature (part and index ids of both shapes), then by their
/// local positions on A and B.
void sort_points(btPersistentManifold* m);

/// Strict order of manifolds (their points already sorted): by the two bodies' indices in the
/// world, the number of points, then the points themselves.
bool manifold_before(const btPersistentManifold* a, const btPersistentManifold* b);

/// Strict order of constraints: by the user constraint id World::add_constraint gives each.
bool constraint_before(const btTypedConstraint* a, const btTypedConstraint* b);

}  // namespace snake::detail
