// One projected Gauss-Seidel update of a solver row, inlined into SlipSolver's sweep
// (contact_model.hpp, 7.).
//
// A row with Jacobian (n1, r1 x n1) on body A and (n2, r2 x n2) on body B, effective mass
// 1 / jacDiagABInv, right-hand side rhs (N s) and compliance cfm moves its impulse P by
//
//   dP = rhs - P cfm - jacDiagABInv (n1 . dvA + (r1 x n1) . dwA + n2 . dvB + (r2 x n2) . dwB),
//
// clamped so that P + dP stays within [lower, upper], and applies dP to both bodies' velocity
// changes (dv += n M^-1 dP, dw += I^-1 (r x n) dP: the row's m_angularComponent).
//
// These are the floating-point operations of Bullet's scalar row update
// (btSequentialImpulseConstraintSolver's resolveSingleConstraintRowGeneric / LowerLimit), in
// the same order, for bodies whose linear and angular factors are 1 (SlipSolver checks that
// before it uses them): Bullet multiplies every velocity change by those factors, an exact
// operation when they are 1, so the results are the same to the last bit. What is saved is
// the call through Bullet's function pointer per row and the factors' multiplications.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSolverBody.h>
#include <BulletDynamics/ConstraintSolver/btSolverConstraint.h>

namespace snake::detail {

/// a . b over x, y, z, summed in that order (btVector3::dot's order).
inline double dot3(const btVector3& a, const btVector3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Adds the row's impulse dp to a body's velocity changes (a static body has none).
inline void apply_row_impulse(btSolverBody& body, const btVector3& normal, const btVector3& angular, double dp) {
    if (!body.m_originalBody) return;
    btVector3& dv = body.internalGetDeltaLinearVelocity();
    btVector3& dw = body.internalGetDeltaAngularVelocity();
    const btVector3& inv_mass = body.internalGetInvMass();
    for (int i = 0; i < 3; ++i) dv[i] += normal[i] * inv_mass[i] * dp;
    for (int i = 0; i < 3; ++i) dw[i] += angular[i] * dp;
}

/// One update of row c between bodies a and b; kLowerOnly: a contact normal (no upper bound).
/// Returns the impulse change over the row's inverse effective mass (Bullet's residual).
template <bool kLowerOnly>
inline double solve_row(btSolverBody& a, btSolverBody& b, btSolverConstraint& c) {
    double dp = c.m_rhs - c.m_appliedImpulse * c.m_cfm;
    const double va = dot3(c.m_contactNormal1, a.internalGetDeltaLinearVelocity()) +
                      dot3(c.m_relpos1CrossNormal, a.internalGetDeltaAngularVelocity());
    const double vb = dot3(c.m_contactNormal2, b.internalGetDeltaLinearVelocity()) +
                      dot3(c.m_relpos2CrossNormal, b.internalGetDeltaAngularVelocity());
    dp -= va * c.m_jacDiagABInv;
    dp -= vb * c.m_jacDiagABInv;
    const double sum = c.m_appliedImpulse + dp;
    if (sum < c.m_lowerLimit) {
        dp = c.m_lowerLimit - c.m_appliedImpulse;
        c.m_appliedImpulse = c.m_lowerLimit;
    } else if (!kLowerOnly && sum > c.m_upperLimit) {
        dp = c.m_upperLimit - c.m_appliedImpulse;
        c.m_appliedImpulse = c.m_upperLimit;
    } else {
        c.m_appliedImpulse = sum;
    }
    apply_row_impulse(a, c.m_contactNormal1, c.m_angularComponentA, dp);
    apply_row_impulse(b, c.m_contactNormal2, c.m_angularComponentB, dp);
    return dp * (1. / c.m_jacDiagABInv);
}

}  // namespace snake::detail
