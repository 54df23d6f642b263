#pragma once
// A static 3D k-d tree over a subset of points for exact nearest-neighbour
// queries with a filter. Built once; queries are const and thread-safe.
// Deterministic: among members at the same distance the lowest index wins,
// independently of the tree layout.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

class KdTree {
public:
    KdTree() = default;

    /// Tree over `members` (indices into `points`); the positions are copied.
    KdTree(const std::vector<Vec3>& points, std::vector<std::int32_t> members) : ids_(std::move(members)) {
        std::sort(ids_.begin(), ids_.end());
        if (ids_.empty()) return;
        // Built on (position, index) pairs side by side: the partitions read
        // contiguous memory instead of gathering positions through the indices.
        std::vector<Member> work(ids_.size());
        for (std::size_t j = 0; j < ids_.size(); ++j) work[j] = {points[static_cast<std::size_t>(ids_[j])], ids_[j]};
        nodes_.reserve(4 * ids_.size() / kLeaf + 2);
        nodes_.emplace_back();
        build(work, 0, 0, static_cast<std::int32_t>(ids_.size()), 0);
        pts_.resize(work.size());
        for (std::size_t j = 0; j < work.size(); ++j) pts_[j] = work[j].p, ids_[j] = work[j].id;
    }

    bool empty() const { return ids_.empty(); }
    std::size_t size() const { return ids_.size(); }

    struct Hit {
        std::int32_t index = -1;                                 ///< -1 when no member is accepted
        double dist2 = std::numeric_limits<double>::infinity();  ///< squared distance
    };

    /// Nearest member `i` with keep(i) true.
    template <class Keep>
    Hit nearest(const Vec3& x, Keep&& keep) const {
        return nearest(x, keep, std::numeric_limits<double>::infinity());
    }
    /// Nearest member with keep(i) true at squared distance below `bound2`;
    /// {-1, bound2} when there is none (a bound prunes most of the tree).
    template <class Keep>
    Hit nearest(const Vec3& x, Keep&& keep, double bound2) const {
        Hit best;
        best.dist2 = bound2;
        if (nodes_.empty()) return best;
        std::array<std::int32_t, 128> stack{};
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
            if (box_dist2(node, x) > best.dist2) continue;
            if (node.left < 0) {
                for (std::int32_t j = node.begin; j < node.end; ++j) {
                    const Vec3& p = pts_[static_cast<std::size_t>(j)];
                    const double d0 = p[0] - x[0], d1 = p[1] - x[1], d2 = p[2] - x[2];
                    const double d = d0 * d0 + d1 * d1 + d2 * d2;
                    const std::int32_t id = ids_[static_cast<std::size_t>(j)];
                    if ((d < best.dist2 || (d == best.dist2 && id < best.index)) && keep(id)) best = {id, d};
                }
                continue;
            }
            // Visit the nearer child first (pushed last).
            const std::int32_t near = x[node.axis] < node.split ? node.left : node.left + 1;
            const std::int32_t far = near == node.left ? node.left + 1 : node.left;
            stack[top++] = far;
            stack[top++] = near;
        }
        return best;
    }
    Hit nearest(const Vec3& x) const {
        return nearest(x, [](std::int32_t) { return true; });
    }

private:
    static constexpr std::int32_t kLeaf = 8;
    struct Node {
        Vec3 lo{}, hi{};
        double split = 0;
        std::int32_t begin = 0, end = 0;
        std::int32_t left = -1;  ///< children at left and left + 1; -1 for a leaf
        int axis = 0;
    };

    static double box_dist2(const Node& n, const Vec3& x) {
        double d = 0;
        for (int c = 0; c < 3; ++c) {
            const double e = std::max({n.lo[c] - x[c], 0.0, x[c] - n.hi[c]});
            d += e * e;
        }
        return d;
    }

    struct Member {
        Vec3 p;
        std::int32_t id;
    };

    // Fills node `slot` for work[begin, end). The median split orders ties by
    // index, so the layout depends only on the input.
    void build(std::vector<Member>& work, std::int32_t slot, std::int32_t begin, std::int32_t end, int depth) {
        Node n;
        n.begin = begin;
        n.end = end;
        n.lo = n.hi = work[static_cast<std::size_t>(begin)].p;
        for (std::int32_t j = begin; j < end; ++j) {
            const Vec3& p = work[static_cast<std::size_t>(j)].p;
            for (int c = 0; c < 3; ++c) n.lo[c] = std::min(n.lo[c], p[c]), n.hi[c] = std::max(n.hi[c], p[c]);
        }
        if (end - begin > kLeaf && depth < 60) {
            int axis = 0;
            for (int c = 1; c < 3; ++c)
                if (n.hi[c] - n.lo[c] > n.hi[axis] - n.lo[axis]) axis = c;
            const std::int32_t mid = begin + (end - begin) / 2;
            auto less = [axis](const Member& a, const Member& b) {
                return a.p[axis] < b.p[axis] || (a.p[axis] == b.p[axis] && a.id < b.id);
            };
            std::nth_element(work.begin() + begin, work.begin() + mid, work.begin() + end, less);
            n.axis = axis;
            n.split = work[static_cast<std::size_t>(mid)].p[axis];
            n.left = static_cast<std::int32_t>(nodes_.size());  // children are adjacent
            nodes_.emplace_back();
            nodes_.emplace_back();
            build(work, n.left, begin, mid, depth + 1);
            build(work, n.left + 1, mid, end, depth + 1);
        }
        nodes_[static_cast<std::size_t>(slot)] = n;
    }

    std::vector<std::int32_t> ids_;  ///< member indices, in tree order
    std::vector<Vec3> pts_;          ///< member positions, in tree order
    std::vector<Node> nodes_;
};

}  // namespace dmo
