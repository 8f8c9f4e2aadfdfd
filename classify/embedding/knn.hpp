// Nearest neighbours in a delay embedding with a kd-tree (nanoflann), never a dense
// distance matrix: O(N log N) to build, O(log N) per query.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <nanoflann.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace snake::cls {

/// Row-major N x m points.
struct Cloud {
    const double* data;
    std::size_t n, m;
    std::size_t kdtree_get_point_count() const { return n; }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return data[i * m + d]; }
    template <class B>
    bool kdtree_get_bbox(B&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, -1, std::size_t>;

/// Result set keeping the single nearest point whose index differs from `self` by more
/// than the Theiler window w (temporally correlated neighbours are not neighbours).
class TheilerNearest {
public:
    TheilerNearest(std::size_t self, std::size_t w) : self_(self), w_(w) {}
    void init() {}
    std::size_t size() const { return found_ ? 1 : 0; }
    bool full() const { return found_; }
    bool addPoint(double dist, std::size_t index) {
        const std::size_t gap = index > self_ ? index - self_ : self_ - index;
        if (gap > w_ && dist < best_) {
            best_ = dist;
            index_ = index;
            found_ = true;
        }
        return true;
    }
    double worstDist() const { return best_; }
    std::size_t index() const { return index_; }
    double dist2() const { return best_; }

private:
    std::size_t self_, w_;
    double best_ = std::numeric_limits<double>::max();
    std::size_t index_ = 0;
    bool found_ = false;
};

/// The k nearest points outside the Theiler window (k small), sorted by distance.
class TheilerKNearest {
public:
    TheilerKNearest(std::size_t self, std::size_t w, std::size_t k) : self_(self), w_(w), k_(k) {}
    void init() {}
    std::size_t size() const { return idx_.size(); }
    bool full() const { return idx_.size() == k_; }
    bool addPoint(double dist, std::size_t index) {
        const std::size_t gap = index > self_ ? index - self_ : self_ - index;
        if (gap <= w_) return true;
        if (idx_.size() == k_ && dist >= d_.back()) return true;
        std::size_t pos = d_.size();
        while (pos > 0 && d_[pos - 1] > dist) --pos;
        d_.insert(d_.begin() + static_cast<long>(pos), dist);
        idx_.insert(idx_.begin() + static_cast<long>(pos), index);
        if (idx_.size() > k_) {
            d_.pop_back();
            idx_.pop_back();
        }
        return true;
    }
    double worstDist() const { return full() ? d_.back() : std::numeric_limits<double>::max(); }
    const std::vector<std::size_t>& indices() const { return idx_; }

private:
    std::size_t self_, w_, k_;
    std::vector<double> d_;
    std::vector<std::size_t> idx_;
};

}  // namespace snake::cls
