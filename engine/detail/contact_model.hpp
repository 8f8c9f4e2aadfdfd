// The contact model of the original simulation (ODE, as LPZRobots sets it up), in Bullet:
//
// 1. One substance for every contact (ground, walls, boxes, wheels, bodies): Coulomb
//    friction mu, a soft normal contact of stiffness kp and damping kd (ODE's soft ERP/CFM
//    = Bullet's contact stiffness/damping), and force-dependent slip s on both friction rows.
//    Bullet combines two objects' values as mu0 mu1, kp0 kp1 / (kp0 + kp1), kd0 + kd1, so
//    every object carries sqrt(mu), 2 kp and kd / 2 (give_substance) and every pair gets
//    (mu, kp, kd).
// 2. Force-dependent slip (SlipSolver): ODE puts the slip s (m/(N s)) into each friction
//    row's constraint force mixing, so the converged row satisfies v_t = -s F_t: the contact
//    point creeps at a speed proportional to the friction force. In Bullet's impulse form
//    (P = F dt) a friction row with effective inverse mass A solves (A + s/dt) P = -v_t; the
//    solver's row is set up for A alone, and SlipSolver rescales it after setup:
//      jacDiagABInv = 1 / (A + s/dt),  rhs = -v_t jacDiagABInv,  cfm = (s/dt) jacDiagABInv,
//    the projected Gauss-Seidel update of the regularized row (stable for any s, unlike an
//    explicit creep force, whose time scale m s = 0.2-0.3 ms is below the 1 ms step).
//    The friction directions are ODE's: btPlaneSpace1 of the normal, which equals ODE's
//    dPlaneSpace (for the ground: -y and +x), fixed, not along the momentary slip.
// 3. A cylinder on a plane touches at the lowest point of each rim edge (ODE's
//    cylinder-plane collider): two contacts per rolling wheel, w apart along the axle, each
//    with the full substance; together they resist the wheel's spin about the normal.
//    A cylinder standing (nearly) flat on a cap touches at four points of that cap's rim.
//    (CylinderPlaneAlgorithm; registered for every cylinder against a static plane.)
// 4. The order of solving is a function of the state alone (SlipSolver::solveGroup): Bullet
//    hands the solver its manifolds in the order pairs entered the broadphase's pair cache and
//    its constraints sorted (unstably) by island, both of which depend on the run's history.
//    The solver sorts manifolds by their bodies and contents, each manifold's points by their
//    features, and constraints by the index they were added with, before Gauss-Seidel. So a
//    world rebuilt from a saved state (engine/simulation_state.hpp) continues bit for bit.
// 5. ODE's joint softness (world CFM) on the rows of the constraints typed kSoftJointType
//    (the car-car joints, train_builder.cpp): the same regularized row as the slip, with
//    compliance joint_cfm / dt. Bullet's own joint-row CFM (cfm relative to the row, no
//    rescaling of the row's diagonal) is the over-relaxed update of the same row, which
//    diverges once the compliance exceeds about twice the row's J M^-1 J^T.
// 6. Warm starting of every row (SlipSolver::warm_start). Bullet starts a contact's normal row
//    from its last impulse (times m_warmstartingFactor) but its friction rows and every joint
//    row from zero, so 15 Gauss-Seidel sweeps had to rebuild each step the wheels' traction
//    and the hinges' load from nothing: the result still moved by 0.5 % from 8 to 15
//    iterations at dt = 1 ms, and by 7 % at dt = 4 ms (docs/validation/convergence.md). SlipSolver starts
//    each friction row from its point's last impulse (the rim points carry theirs by slot,
//    like the normal's) and each joint row from the same row's last impulse (kept by
//    constraint id), as Box2D does; a joint row only while it keeps its direction (not when
//    the constraint's row count changed, e.g. a stop engaged, nor when the row turned: the
//    wheel hinges therefore use Bullet's world-axis rows, train_builder.cpp). The converged
//    solution is the same; it is reached in fewer sweeps. A friction row's two axes are ODE's
//    fixed ones (btPlaneSpace1 of the normal, 2. above), so its last impulses still apply
//    while the normal stays: always on the ground; a wall's or a box's contact normal turns
//    slowly, and where btPlaneSpace1 switches branch (a normal 45 degrees from vertical) one
//    step starts from wrong impulses, which costs sweeps, not the solution. A limit, measured: a chain of
//    bodies on hinges along a lever arm (three 1 kg boxes in a row, each hinge's axis along
//    the row), where Gauss-Seidel converges slowly, is unstable warm-started at factors of
//    0.9 and above with 2-10 iterations (the warm impulse carries last step's position
//    correction, which few sweeps cannot take back); the train (the wheels hinged at their
//    centres) is stable at factor 1 down to 2 iterations (docs/validation/convergence.md).
// 7. The sweeps (SlipSolver::solveSingleIteration): Bullet's order (joint rows, contact
//    normals, friction rows with their bounds from the normal's impulse), each row updated by
//    an inlined copy of Bullet's scalar row update (solver_rows.hpp), the same to the last
//    bit (a static body's term, a signed zero, is left out). Used where that equivalence
//    holds (fixed order, no interleaving, no rolling friction, unit linear and angular
//    factors, only hinge and 6-dof-spring constraints, whose per-iteration callback is
//    empty); otherwise Bullet's own sweep runs.
#pragma once

#include "engine/robot_spec.hpp"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <vector>

namespace snake::detail {

/// Contact points of a rolling wheel on the ground.
constexpr int kRimContacts = 2;

/// Numbers kept per joint row for its warm start: the impulse, then the row's direction on
/// body A (linear, angular: the Jacobian's 6 entries).
constexpr int kJointRowValues = 7;
/// A joint row is warm-started only if its direction's cosine to last step's exceeds this.
constexpr double kSameDirection = 0.99;

/// User constraint type of the constraints whose rows get SlipSolver::joint_cfm.
constexpr int kSoftJointType = 0x534a;

/// The one substance of every contact, from ArenaSpec (substance_of, arena_builder.hpp); the
/// defaults are ArenaSpec's, not a copy of them.
struct Substance {
    double friction = ArenaSpec{}.friction;            ///< mu of every pair
    double stiffness = ArenaSpec{}.contact_stiffness;  ///< N/m per contact point; <= 0: rigid contacts
    double damping = ArenaSpec{}.contact_damping;      ///< N s/m per contact point
};

/// Gives `o` its share of the substance, so that any pair of such objects gets `s`.
void give_substance(btCollisionObject* o, const Substance& s);

/// Force-dependent slip on every friction row of every contact, solved in a canonical order.
class SlipSolver : public btSequentialImpulseConstraintSolver {
public:
    double slip = 0;       ///< m/(N s); 0: Bullet's rigid friction rows
    double joint_cfm = 0;  ///< (m/s)/N or (rad/s)/(N m), ODE's CFM of kSoftJointType rows; 0: rigid
    /// Warm starting (see 6. above): each friction and joint row starts from this fraction of
    /// its last step's impulse; 0: from zero (Bullet's own treatment of those rows).
    double warm_start = 0;
    /// The last step's solver rows of every constraint, by user constraint id: kJointRowValues
    /// numbers per row (its impulse, N s or N m s, and its direction); empty: no rows.
    std::vector<std::vector<double>> joint_impulses;
    /// Whether the sweeps use the inlined row update (see 7. above) where it applies; false:
    /// always Bullet's own sweep (the same numbers, slower; for the test of that equivalence).
    bool inline_rows = true;
    /// Whether the last solved group's sweeps were the inlined ones.
    bool sweeps_inlined() const { return inlined_sweep_; }

    /// Sorts manifolds, their points and the constraints (see 4. above), then solves.
    btScalar solveGroup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds, int numManifolds,
                        btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& info,
                        btIDebugDraw* debugDrawer, btDispatcher* dispatcher) override;

protected:
    /// Bullet's setup, then the rows' slip, joint softness and warm start (2., 5., 6.).
    btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies, btPersistentManifold** manifolds,
                                          int numManifolds, btTypedConstraint** constraints, int numConstraints,
                                          const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;
    /// Keeps every joint row's impulse for the next step's warm start, then Bullet's finish
    /// (which keeps the contact rows' impulses in their manifold points).
    btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                           const btContactSolverInfo& info) override;
    /// One Gauss-Seidel sweep over every row (see 7. above).
    btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                  btPersistentManifold** manifolds, int numManifolds, btTypedConstraint** constraints,
                                  int numConstraints, const btContactSolverInfo& info,
                                  btIDebugDraw* debugDrawer) override;

private:
    bool inlined_sweep_applies(const btContactSolverInfo& info, btTypedConstraint** constraints,
                               int numConstraints) const;

    std::vector<btPersistentManifold*> sorted_manifolds_;  // scratch of solveGroup
    std::vector<btTypedConstraint*> sorted_constraints_;
    std::vector<int> solved_ids_;  // user ids of the constraints of the group being solved
    bool inlined_sweep_ = false;   // whether solveSingleIteration's own sweep applies (7.)
};

/// Cylinder against a static plane: the lowest point of each rim edge (see above).
class CylinderPlaneAlgorithm : public btCollisionAlgorithm {
public:
    CylinderPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                           const btCollisionObjectWrapper* w1, bool swapped);
    ~CylinderPlaneAlgorithm() override;

    void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                          const btDispatcherInfo& info, btManifoldResult* result) override;
    btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                   btManifoldResult*) override {
        return 1;
    }
    void getAllContactManifolds(btManifoldArray& out) override {
        if (manifold_ && own_) out.push_back(manifold_);
    }

    struct CreateFunc : public btCollisionAlgorithmCreateFunc {
        btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                       const btCollisionObjectWrapper* w0,
                                                       const btCollisionObjectWrapper* w1) override;
    };

private:
    btPersistentManifold* manifold_ = nullptr;
    bool own_ = false;
    bool swapped_ = false;
};

/// Candidate points (world) where a cylinder touches the plane n.x = c: [0], [1] the lowest
/// point of each rim edge; [2..4] three more points of the rim of the cap facing the plane,
/// a quarter turn apart (they touch only when that cap lies flat). distance[i] is the signed
/// distance of point i from the plane (< 0: penetrating); the caller keeps those within its
/// contact threshold. Returns kMaxCylinderPoints.
constexpr int kMaxCylinderPoints = 5;
int cylinder_plane_points(const btTransform& cylinder, int up_axis, double radius, double half_height,
                          const btVector3& n, double c, btVector3 points[kMaxCylinderPoints],
                          double distance[kMaxCylinderPoints]);

}  // namespace snake::detail
