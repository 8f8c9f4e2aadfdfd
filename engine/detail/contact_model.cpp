#include "engine/detail/contact_model.hpp"

#include "engine/detail/canonical_order.hpp"
#include "engine/detail/solver_rows.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <algorithm>
#include <cmath>
#include <new>

namespace snake::detail {

void give_substance(btCollisionObject* o, const Substance& s) {
    o->setFriction(std::sqrt(s.friction));
    o->setRollingFriction(0);
    o->setSpinningFriction(0);
    o->setRestitution(0);
    if (s.stiffness > 0) {
        o->setContactStiffnessAndDamping(2 * s.stiffness, s.damping / 2);  // sets CF_HAS_CONTACT_STIFFNESS_DAMPING
    } else {
        o->setCollisionFlags(o->getCollisionFlags() & ~btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING);
    }
}

namespace {

/// Gives a solver row the compliance s (velocity per impulse): the row, set up for its
/// J M^-1 J^T = A alone, becomes the projected Gauss-Seidel update of (A + s) P = b, whose
/// converged impulse satisfies J v = b_rhs - s P (contact_model.hpp, 2. and 5.).
void regularize(btSolverConstraint& c, double s, double sor) {
    if (!(c.m_jacDiagABInv > 0)) return;
    const double A = sor / c.m_jacDiagABInv;
    const double inv = 1.0 / (A + s);
    c.m_rhs *= inv / c.m_jacDiagABInv;
    c.m_jacDiagABInv = inv;
    c.m_cfm = s * inv;
}

/// Whether the row acts along (nearly) the direction `last` (3 linear, 3 angular components
/// on body A) it had in the last step: rows keep their meaning only while they do.
bool same_direction(const btSolverConstraint& c, const double* last) {
    double dot = 0, now = 0, before = 0;
    for (int a = 0; a < 3; ++a) {
        dot += c.m_contactNormal1[a] * last[a] + c.m_relpos1CrossNormal[a] * last[3 + a];
        now += c.m_contactNormal1[a] * c.m_contactNormal1[a] + c.m_relpos1CrossNormal[a] * c.m_relpos1CrossNormal[a];
        before += last[a] * last[a] + last[3 + a] * last[3 + a];
    }
    return dot > kSameDirection * std::sqrt(now * before);
}

}  // namespace

btScalar SlipSolver::solveGroup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info, btIDebugDraw* debugDrawer, btDispatcher* dispatcher) {
    for (int i = 0; i < numManifolds; ++i) sort_points(manifolds[i]);
    sorted_manifolds_.assign(manifolds, manifolds + numManifolds);
    std::sort(sorted_manifolds_.begin(), sorted_manifolds_.end(), manifold_before);
    sorted_constraints_.assign(constraints, constraints + numConstraints);
    std::sort(sorted_constraints_.begin(), sorted_constraints_.end(), constraint_before);
    return btSequentialImpulseConstraintSolver::solveGroup(bodies, numBodies, sorted_manifolds_.data(), numManifolds,
                                                           sorted_constraints_.data(), numConstraints, info,
                                                           debugDrawer, dispatcher);
}

btScalar SlipSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                                  int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                                  const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
    const btScalar r = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
        bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
    // Bullet's friction rows take the velocity error without this step's applied torques
    // (btSequentialImpulseConstraintSolver::setupFrictionConstraint adds the external force
    // impulse but not the external torque impulse, which its normal rows and joints include):
    // the ground then answers a wheel's drive torque one step late. Add the missing term, so
    // that every row solves for the velocity the step ends with, as ODE's LCP does.
    for (int i = 0; i < m_tmpSolverContactFrictionConstraintPool.size(); ++i) {
        btSolverConstraint& c = m_tmpSolverContactFrictionConstraintPool[i];
        const btSolverBody& a = m_tmpSolverBodyPool[c.m_solverBodyIdA];
        const btSolverBody& b = m_tmpSolverBodyPool[c.m_solverBodyIdB];
        double missing = 0;  // m/s, the rows' relative velocity from the torque impulses
        if (a.m_originalBody) missing += c.m_relpos1CrossNormal.dot(a.m_externalTorqueImpulse);
        if (b.m_originalBody) missing += c.m_relpos2CrossNormal.dot(b.m_externalTorqueImpulse);
        c.m_rhs -= missing * c.m_jacDiagABInv;
    }
    if (slip > 0)
        for (int i = 0; i < m_tmpSolverContactFrictionConstraintPool.size(); ++i)
            regularize(m_tmpSolverContactFrictionConstraintPool[i], slip / info.m_timeStep, info.m_sor);
    if (joint_cfm > 0)
        for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
            btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[i];
            const auto* joint = static_cast<const btTypedConstraint*>(c.m_originalContactPoint);
            if (joint && joint->getUserConstraintType() == kSoftJointType)
                regularize(c, joint_cfm / info.m_timeStep, info.m_sor);
        }
    auto warm = [this](btSolverConstraint& c, double impulse) {
        c.m_appliedImpulse = impulse;
        btSolverBody& a = m_tmpSolverBodyPool[c.m_solverBodyIdA];
        btSolverBody& b = m_tmpSolverBodyPool[c.m_solverBodyIdB];
        a.internalApplyImpulse(c.m_contactNormal1 * a.internalGetInvMass(), c.m_angularComponentA, impulse);
        b.internalApplyImpulse(c.m_contactNormal2 * b.internalGetInvMass(), c.m_angularComponentB, impulse);
    };
    if (warm_start > 0)
        for (int i = 0; i < m_tmpSolverContactConstraintPool.size(); ++i) {
            const btSolverConstraint& n = m_tmpSolverContactConstraintPool[i];
            const auto* p = static_cast<const btManifoldPoint*>(n.m_originalContactPoint);
            warm(m_tmpSolverContactFrictionConstraintPool[n.m_frictionIndex], warm_start * p->m_appliedImpulseLateral1);
            if (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS)
                warm(m_tmpSolverContactFrictionConstraintPool[n.m_frictionIndex + 1],
                     warm_start * p->m_appliedImpulseLateral2);
        }
    inlined_sweep_ = inline_rows && inlined_sweep_applies(info, constraints, numConstraints);
    solved_ids_.clear();
    for (int j = 0; j < numConstraints; ++j) solved_ids_.push_back(constraints[j]->getUserConstraintId());
    if (warm_start > 0) {
        int row = 0;
        for (int j = 0; j < numConstraints; ++j) {
            const int rows = m_tmpConstraintSizesPool[j].m_numConstraintRows;
            const int id = constraints[j]->getUserConstraintId();
            if (id >= 0 && id < static_cast<int>(joint_impulses.size()) &&
                static_cast<int>(joint_impulses[id].size()) == kJointRowValues * rows)
                for (int k = 0; k < rows; ++k) {
                    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[row + k];
                    const double* last = &joint_impulses[id][kJointRowValues * k];
                    if (same_direction(c, last + 1)) warm(c, warm_start * last[0]);
                }
            row += rows;
        }
    }
    return r;
}

bool SlipSolver::inlined_sweep_applies(const btContactSolverInfo& info, btTypedConstraint** constraints,
                                       int numConstraints) const {
    if (info.m_solverMode & (SOLVER_RANDMIZE_ORDER | SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS)) return false;
    if (m_tmpSolverContactRollingFrictionConstraintPool.size() > 0) return false;
    for (int j = 0; j < numConstraints; ++j) {
        const btTypedConstraintType t = constraints[j]->getConstraintType();
        if (t != HINGE_CONSTRAINT_TYPE && t != D6_SPRING_2_CONSTRAINT_TYPE) return false;
    }
    const btVector3 one(1, 1, 1);
    for (int i = 0; i < m_tmpSolverBodyPool.size(); ++i) {
        const btSolverBody& b = m_tmpSolverBodyPool[i];
        if (b.m_originalBody && !(b.m_linearFactor == one && b.m_angularFactor == one)) return false;
    }
    return true;
}

btScalar SlipSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                          btPersistentManifold** manifolds, int numManifolds,
                                          btTypedConstraint** constraints, int numConstraints,
                                          const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
    if (!inlined_sweep_)
        return btSequentialImpulseConstraintSolver::solveSingleIteration(
            iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
    btScalar residual = 0;  // the largest squared row residual, as Bullet's sweep returns it
    auto keep = [&residual](double r) { residual = btMax(residual, r * r); };
    for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
        btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
        if (iteration < c.m_overrideNumSolverIterations) keep(detail::solve_row<false>(m_tmpSolverBodyPool, c));
    }
    if (iteration < info.m_numIterations) {
        // (Bullet calls each constraint's solveConstraintObsolete here: empty for both types.)
        for (int j = 0; j < m_tmpSolverContactConstraintPool.size(); ++j)
            keep(detail::solve_row<true>(m_tmpSolverBodyPool, m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]]));
        for (int j = 0; j < m_tmpSolverContactFrictionConstraintPool.size(); ++j) {
            btSolverConstraint& c = m_tmpSolverContactFrictionConstraintPool[m_orderFrictionConstraintPool[j]];
            const double normal = m_tmpSolverContactConstraintPool[c.m_frictionIndex].m_appliedImpulse;
            if (normal > 0) {
                c.m_lowerLimit = -(c.m_friction * normal);
                c.m_upperLimit = c.m_friction * normal;
                keep(detail::solve_row<false>(m_tmpSolverBodyPool, c));
            }
        }
    }
    return residual;
}

btScalar SlipSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                                   const btContactSolverInfo& info) {
    for (int id : solved_ids_)
        if (id >= 0 && id < static_cast<int>(joint_impulses.size())) joint_impulses[id].clear();
    for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
        const btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[i];
        const auto* joint = static_cast<const btTypedConstraint*>(c.m_originalContactPoint);
        const int id = joint->getUserConstraintId();
        if (id < 0) continue;
        if (id >= static_cast<int>(joint_impulses.size())) joint_impulses.resize(id + 1);
        std::vector<double>& v = joint_impulses[id];
        v.push_back(c.m_appliedImpulse);
        for (int a = 0; a < 3; ++a) v.push_back(c.m_contactNormal1[a]);
        for (int a = 0; a < 3; ++a) v.push_back(c.m_relpos1CrossNormal[a]);
    }
    return btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, info);
}

int cylinder_plane_points(const btTransform& cyl, int up, double radius, double half, const btVector3& n, double c,
                          btVector3 points[kMaxCylinderPoints], double distance[kMaxCylinderPoints]) {
    const btVector3 axis = cyl.getBasis().getColumn(up);
    const btVector3& centre = cyl.getOrigin();
    const btVector3 across = n - n.dot(axis) * axis;  // the normal's part across the axis
    btVector3 down;  // from a cap's centre towards its rim's lowest point
    if (across.length2() > 1e-12) {
        down = -across.normalized();
    } else {
        btVector3 v;
        btPlaneSpace1(axis, down, v);  // a cap lies flat: any rim direction, fixed
    }
    const btVector3 side_dir = axis.cross(down);
    const double lower = n.dot(axis) > 0 ? -1.0 : 1.0;  // the cap that faces the plane
    int count = 0;
    auto add = [&](const btVector3& p) {
        points[count] = p;
        distance[count] = n.dot(p) - c;
        ++count;
    };
    // slots 0, 1: the lowest point of each rim edge (a rolling wheel's two contacts)
    add(centre + half * axis + radius * down);
    add(centre - half * axis + radius * down);
    // slots 2-4: three more points of the lower cap's rim, a quarter turn apart, which
    // touch only when that cap lies (nearly) flat
    const btVector3 cap = centre + lower * half * axis;
    add(cap + radius * side_dir);
    add(cap - radius * down);
    add(cap - radius * side_dir);
    return count;
}

CylinderPlaneAlgorithm::CylinderPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                               const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                                               bool swapped)
    : btCollisionAlgorithm(ci), manifold_(ci.m_manifold), swapped_(swapped) {
    const btCollisionObject* cyl = (swapped ? w1 : w0)->getCollisionObject();
    const btCollisionObject* plane = (swapped ? w0 : w1)->getCollisionObject();
    if (!manifold_ && m_dispatcher->needsCollision(cyl, plane)) {
        manifold_ = m_dispatcher->getNewManifold(cyl, plane);
        own_ = true;
    }
}

CylinderPlaneAlgorithm::~CylinderPlaneAlgorithm() {
    if (own_ && manifold_) m_dispatcher->releaseManifold(manifold_);
}

void CylinderPlaneAlgorithm::processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                                              const btDispatcherInfo&, btManifoldResult* result) {
    if (!manifold_) return;
    const btCollisionObjectWrapper* cw = swapped_ ? w1 : w0;
    const btCollisionObjectWrapper* pw = swapped_ ? w0 : w1;
    const auto* shape = static_cast<const btCylinderShape*>(cw->getCollisionShape());
    const auto* plane = static_cast<const btStaticPlaneShape*>(pw->getCollisionShape());
    const int up = shape->getUpAxis();
    const btVector3 ext = shape->getHalfExtentsWithMargin();
    const double radius = ext[up == 0 ? 1 : 0], half = ext[up];
    const btTransform& pt = pw->getWorldTransform();
    const btVector3 n = pt.getBasis() * plane->getPlaneNormal();
    const double c = plane->getPlaneConstant() + n.dot(pt.getOrigin());

    btVector3 points[kMaxCylinderPoints];
    double dist[kMaxCylinderPoints];
    const int count = cylinder_plane_points(cw->getWorldTransform(), up, radius, half, n, c, points, dist);

    // Fresh points every step (the rim's lowest points move around the wheel as it rolls);
    // each point keeps the warm-start impulses (normal, both friction rows) of the same slot
    // from the last step.
    struct Impulses {
        btScalar normal = 0, lateral1 = 0, lateral2 = 0;
    } kept[kMaxCylinderPoints];
    for (int i = 0; i < manifold_->getNumContacts(); ++i) {
        const btManifoldPoint& p = manifold_->getContactPoint(i);
        if (p.m_index0 >= 0 && p.m_index0 < kMaxCylinderPoints)
            kept[p.m_index0] = {p.m_appliedImpulse, p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2};
    }
    manifold_->clearManifold();
    result->setPersistentManifold(manifold_);
    const double threshold = manifold_->getContactBreakingThreshold();
    for (int i = 0; i < count && manifold_->getNumContacts() < MANIFOLD_CACHE_SIZE; ++i) {
        if (dist[i] >= threshold) continue;
        result->setShapeIdentifiersA(-1, i);
        result->setShapeIdentifiersB(-1, i);
        result->addContactPoint(n, points[i] - dist[i] * n, dist[i]);
        btManifoldPoint& added = manifold_->getContactPoint(manifold_->getNumContacts() - 1);
        added.m_appliedImpulse = kept[i].normal;
        added.m_appliedImpulseLateral1 = kept[i].lateral1;
        added.m_appliedImpulseLateral2 = kept[i].lateral2;
    }
}

btCollisionAlgorithm* CylinderPlaneAlgorithm::CreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                                   const btCollisionObjectWrapper* w0,
                                                                                   const btCollisionObjectWrapper* w1) {
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(CylinderPlaneAlgorithm));
    return new (mem) CylinderPlaneAlgorithm(ci, w0, w1, m_swapped);
}

}  // namespace snake::detail
