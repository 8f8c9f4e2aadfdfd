#include "engine/detail/canonical_order.hpp"

#include <algorithm>
#include <array>
#include <tuple>

namespace snake::detail {

namespace {

// -1 before 0 before 1 ...; then the coordinates (exact comparison: equal features of two
// distinct points do not occur, and ties are broken the same way in every world).
int compare_points(const btManifoldPoint& a, const btManifoldPoint& b) {
    const auto ia = std::make_tuple(a.m_partId0, a.m_index0, a.m_partId1, a.m_index1);
    const auto ib = std::make_tuple(b.m_partId0, b.m_index0, b.m_partId1, b.m_index1);
    if (ia != ib) return ia < ib ? -1 : 1;
    for (int k = 0; k < 3; ++k) {
        if (a.m_localPointA[k] != b.m_localPointA[k]) return a.m_localPointA[k] < b.m_localPointA[k] ? -1 : 1;
    }
    for (int k = 0; k < 3; ++k) {
        if (a.m_localPointB[k] != b.m_localPointB[k]) return a.m_localPointB[k] < b.m_localPointB[k] ? -1 : 1;
    }
    return 0;
}

std::pair<int, int> body_indices(const btPersistentManifold* m) {
    const int i = m->getBody0()->getWorldArrayIndex(), j = m->getBody1()->getWorldArrayIndex();
    return {std::min(i, j), std::max(i, j)};
}

}  // namespace

void sort_points(btPersistentManifold* m) {
    const int n = m->getNumContacts();
    if (n < 2) return;
    std::array<btManifoldPoint, MANIFOLD_CACHE_SIZE> p;
    for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = m->getContactPoint(i);
    std::sort(p.begin(), p.begin() + n, [](const btManifoldPoint& a, const btManifoldPoint& b) {
        return compare_points(a, b) < 0;
    });
    for (int i = 0; i < n; ++i) m->getContactPoint(i) = p[static_cast<std::size_t>(i)];
}

bool manifold_before(const btPersistentManifold* a, const btPersistentManifold* b) {
    const auto ka = body_indices(a), kb = body_indices(b);
    if (ka != kb) return ka < kb;
    if (a->getNumContacts() != b->getNumContacts()) return a->getNumContacts() < b->getNumContacts();
    for (int i = 0; i < a->getNumContacts(); ++i) {
        const int c = compare_points(a->getContactPoint(i), b->getContactPoint(i));
        if (c != 0) return c < 0;
    }
    return false;
}

bool constraint_before(const btTypedConstraint* a, const btTypedConstraint* b) {
    return a->getUserConstraintId() < b->getUserConstraintId();
}

}  // namespace snake::detail
