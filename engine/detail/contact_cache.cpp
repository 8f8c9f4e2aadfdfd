#include "engine/detail/contact_cache.hpp"

#include <map>
#include <stdexcept>
#include <tuple>

namespace snake::detail {

namespace {

using Key = std::tuple<int, int, int>;

// Every manifold of every pair, named (object0, object1, ordinal).
std::map<Key, btPersistentManifold*> named_manifolds(btCollisionWorld& world) {
    std::map<Key, btPersistentManifold*> out;
    btBroadphasePairArray& pairs = world.getBroadphase()->getOverlappingPairCache()->getOverlappingPairArray();
    btManifoldArray list;
    for (int i = 0; i < pairs.size(); ++i) {
        btBroadphasePair& p = pairs[i];
        if (!p.m_algorithm) continue;
        list.resize(0);
        p.m_algorithm->getAllContactManifolds(list);
        const int a = static_cast<const btCollisionObject*>(p.m_pProxy0->m_clientObject)->getWorldArrayIndex();
        const int b = static_cast<const btCollisionObject*>(p.m_pProxy1->m_clientObject)->getWorldArrayIndex();
        for (int j = 0; j < list.size(); ++j) out[Key{std::min(a, b), std::max(a, b), j}] = list[j];
    }
    return out;
}

}  // namespace

ContactCache save_contacts(btCollisionWorld& world) {
    const auto named = named_manifolds(world);
    if (static_cast<int>(named.size()) != world.getDispatcher()->getNumManifolds())
        throw std::logic_error("save_contacts: " + std::to_string(world.getDispatcher()->getNumManifolds()) +
                               " manifolds in the dispatcher, " + std::to_string(named.size()) +
                               " reported by the pairs");
    ContactCache c;
    for (const auto& [key, m] : named) {
        if (m->getNumContacts() == 0) continue;
        ContactCache::Manifold s;
        std::tie(s.object0, s.object1, s.ordinal) = key;
        for (int i = 0; i < m->getNumContacts(); ++i) s.points.push_back(m->getContactPoint(i));
        c.manifolds.push_back(std::move(s));
    }
    return c;
}

void restore_contacts(btCollisionWorld& world, const ContactCache& cache) {
    const auto named = named_manifolds(world);
    for (const auto& [key, m] : named) m->clearManifold();
    for (const ContactCache::Manifold& s : cache.manifolds) {
        const auto it = named.find(Key{s.object0, s.object1, s.ordinal});
        if (it == named.end())
            throw std::logic_error("restore_contacts: no manifold " + std::to_string(s.ordinal) + " of objects " +
                                   std::to_string(s.object0) + " and " + std::to_string(s.object1));
        for (const btManifoldPoint& p : s.points) it->second->addManifoldPoint(p);
    }
}

}  // namespace snake::detail
