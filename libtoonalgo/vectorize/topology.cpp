// Topology extraction and loop fixing (seed 4.4.2).
#include "toonalgo/vectorize/topology.h"

#include "toonalgo/core/point_grid.h"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <unordered_set>

namespace toonalgo {
namespace {

using Edge = std::pair<int, int>;

// The edge indices ordered by (weight, index). Weights are distances (≥ 0), so their float bit patterns
// order as the numbers do: a stable LSD radix sort on those 32 bits, three passes of 11 bits, replaces a
// comparison sort of 10^6–10^7 edges (a quarter of the topology time at 2048²). Small inputs use std::sort.
std::vector<int> edgeOrder(const std::vector<double>& weights)
{
    const size_t m = weights.size();
    std::vector<uint64_t> keys(m), spare(m);
    for (size_t k = 0; k < m; ++k) {
        const float w = static_cast<float>(std::max(0.0, weights[k]));
        uint32_t bits;
        std::memcpy(&bits, &w, sizeof bits);
        keys[k] = (static_cast<uint64_t>(bits) << 32) | static_cast<uint32_t>(k);
    }
    if (m < 4096) {
        std::sort(keys.begin(), keys.end());
    } else {
        constexpr int kBits = 11, kBuckets = 1 << kBits;
        for (int pass = 0; pass < 3; ++pass) {
            const int shift = 32 + pass * kBits;
            std::vector<size_t> start(kBuckets + 1, 0);
            for (uint64_t key : keys) ++start[((key >> shift) & (kBuckets - 1)) + 1];
            for (int b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
            for (uint64_t key : keys) spare[start[(key >> shift) & (kBuckets - 1)]++] = key;
            keys.swap(spare);  // stable: equal weights keep ascending indices
        }
    }
    std::vector<int> order(m);
    for (size_t k = 0; k < m; ++k) order[k] = static_cast<int>(keys[k] & 0xffffffffu);
    return order;
}

// Kruskal's MST: edges ordered once by weight, Boost's disjoint sets for the components. (Boost.Graph's
// kruskal_minimum_spanning_tree pops a binary heap of all edges, which was half the vectorization time
// on a 10^6-edge cluster graph.)
std::vector<Edge> mst(int n, const std::vector<Edge>& edges, const std::vector<double>& weights)
{
    std::vector<int> rank(n, 0), parent(n);
    boost::disjoint_sets<int*, int*> sets(rank.data(), parent.data());
    for (int v = 0; v < n; ++v) sets.make_set(v);
    std::vector<Edge> out;
    out.reserve(n > 0 ? n - 1 : 0);
    for (int k : edgeOrder(weights)) {
        const int a = sets.find_set(edges[k].first), b = sets.find_set(edges[k].second);
        if (a == b) continue;
        sets.link(a, b);
        out.push_back(edges[k]);
        if (static_cast<int>(out.size()) == n - 1) break;
    }
    return out;
}

// Neighbour lists kept sorted (the order a std::set gave, at a fraction of its allocations).
struct Adjacency {
    std::vector<std::vector<int>> list;
    explicit Adjacency(int n) : list(n) {}
    size_t size() const { return list.size(); }
    const std::vector<int>& operator[](int i) const { return list[i]; }
    void insert(int a, int b)
    {
        auto& l = list[a];
        const auto it = std::lower_bound(l.begin(), l.end(), b);
        if (it == l.end() || *it != b) l.insert(it, b);
    }
    void erase(int a, int b)
    {
        auto& l = list[a];
        const auto it = std::lower_bound(l.begin(), l.end(), b);
        if (it != l.end() && *it == b) l.erase(it);
    }
};

Adjacency adjacency(int n, const std::vector<Edge>& edges)
{
    Adjacency adj(n);
    for (const auto& [a, b] : edges) {
        adj.insert(a, b);
        adj.insert(b, a);
    }
    return adj;
}

uint64_t edgeKey(int a, int b) { return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b)); }

// Iterative leaf pruning (4.4.2): all leaves are removed together, round after round; each carries the
// length already removed from its branch, and a leaf stays once removing it would make that length
// exceed the local stroke thickness (2·r). Twigs vanish; real branches only lose their tip.
void pruneLeaves(Adjacency& adj, const PixelCluster& c)
{
    const int n = static_cast<int>(adj.size());
    std::vector<double> removed(n, 0.0), carry(n, 0.0);
    std::vector<char> frozen(n, 0), touched(n, 0);
    std::vector<int> leaves;  // this round's leaves: at first all, then the neighbours of those cut
    for (int i = 0; i < n; ++i)
        if (adj[i].size() == 1) leaves.push_back(i);
    std::vector<std::pair<int, int>> cut;  // (leaf, its neighbour)
    while (!leaves.empty()) {
        cut.clear();
        for (int leaf : leaves) {
            if (adj[leaf].size() != 1 || frozen[leaf]) continue;
            const int nb = adj[leaf].front();
            if (adj[nb].size() == 1) { frozen[leaf] = 1; continue; }  // the last edge of a path: keep it
            const double length = removed[leaf] + (c.points[leaf] - c.points[nb]).norm();
            if (length > 2.0 * c.radius[leaf]) { frozen[leaf] = 1; continue; }
            cut.emplace_back(leaf, nb);
            carry[nb] = std::max(carry[nb], length);
            touched[nb] = 1;
        }
        leaves.clear();
        for (auto [leaf, nb] : cut) {
            adj.erase(leaf, nb);
            adj.erase(nb, leaf);
        }
        for (auto [leaf, nb] : cut) {
            if (touched[nb]) {
                removed[nb] = std::max(removed[nb], carry[nb]);
                carry[nb] = 0;
                touched[nb] = 0;
                if (adj[nb].size() == 1) leaves.push_back(nb);
            }
        }
        std::sort(leaves.begin(), leaves.end());  // in index order, as a full scan would meet them
    }
}

}  // namespace

Topology extractTopology(const PixelCluster& c)
{
    Topology out;
    const int n = static_cast<int>(c.points.size());
    if (n == 0) return out;
    // Cells half the typical query radius: the radius queries below scan about twice their disk.
    const PointGrid tree(c.points, 0.5 * std::max(1.0, c.medianRadius()));
    // Cluster graph: each point to its neighbours within the local stroke thickness, symmetric — i–j is
    // an edge when either point's radius reaches the other (the loop-fixing rule below is the same).
    std::vector<Edge> edges;
    std::vector<std::pair<size_t, double>> found;
    for (int i = 0; i < n; ++i) {
        const double ri = std::max(1.0, c.radius[i]);
        tree.within(c.points[i], ri, found);
        std::sort(found.begin(), found.end());  // by index: the edges' order (it breaks MST ties) is not the cells'
        for (const auto& [jj, d2] : found) {
            const int j = static_cast<int>(jj);
            // Each pair once: from the lower index, or from the higher one when only its radius reaches.
            if (j > i || (j < i && d2 > std::max(1.0, c.radius[j]) * std::max(1.0, c.radius[j]))) edges.emplace_back(std::min(i, j), std::max(i, j));
        }
    }
    std::vector<double> weights;
    weights.reserve(edges.size());
    for (auto [a, b] : edges) weights.push_back((c.points[a] - c.points[b]).norm());
    out.clusterEdges = edges;
    const std::vector<Edge> global = mst(n, edges, weights);
    Adjacency adj = adjacency(n, global);
    pruneLeaves(adj, c);

    // Loop fixing: a local MST around every leaf (range 4·r), global-MST edges at weight zero so it
    // follows the tree and only grows across the cut; the union is pruned again.
    std::vector<uint64_t> inGlobal;
    for (auto [a, b] : global) inGlobal.push_back(edgeKey(a, b));
    std::sort(inGlobal.begin(), inGlobal.end());
    std::vector<Edge> extra, le;
    std::vector<int> local;
    std::vector<double> lw;
    for (int leaf = 0; leaf < n; ++leaf) {
        if (adj[leaf].size() != 1) continue;
        tree.within(c.points[leaf], 4.0 * std::max(1.0, c.radius[leaf]), found);
        std::sort(found.begin(), found.end());
        local.clear();
        le.clear();
        lw.clear();
        for (const auto& [j, d2] : found) local.push_back(static_cast<int>(j));
        for (size_t a = 0; a < local.size(); ++a)
            for (size_t b = a + 1; b < local.size(); ++b) {
                const int i = local[a], j = local[b];
                const double reach = std::max(1.0, std::max(c.radius[i], c.radius[j])), d2 = (c.points[i] - c.points[j]).squaredNorm();
                if (d2 > reach * reach * (1 + 1e-9)) continue;  // surely beyond: no square root (most pairs)
                const double d = std::sqrt(d2);
                if (d > reach) continue;
                le.emplace_back(static_cast<int>(a), static_cast<int>(b));
                lw.push_back(std::binary_search(inGlobal.begin(), inGlobal.end(), edgeKey(i, j)) ? 0.0 : d);
            }
        for (auto [a, b] : mst(static_cast<int>(local.size()), le, lw)) extra.emplace_back(local[a], local[b]);
    }
    for (auto [a, b] : extra) {
        adj.insert(a, b);
        adj.insert(b, a);
    }
    pruneLeaves(adj, c);
    for (int i = 0; i < n; ++i)
        for (int j : adj[i])
            if (j > i) out.skeleton.emplace_back(i, j);

    // Collapse valence-2 chains into segments between topology nodes.
    std::vector<char> isNode(n, 0);
    for (int i = 0; i < n; ++i) {
        if (adj[i].size() == 1) { isNode[i] = 1; out.endpoints.push_back(i); }
        else if (adj[i].size() >= 3) isNode[i] = 1;
    }
    // Neighbouring valence-≥3 points are one junction, not a junction and a zero-length segment: merge
    // them (flood fill over junction–junction edges) and let the group's first point stand for it.
    std::vector<int> rep(n);
    for (int i = 0; i < n; ++i) rep[i] = i;
    std::unordered_set<uint64_t> used;
    used.reserve(4 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        if (adj[i].size() < 3 || rep[i] != i) continue;
        out.junctions.push_back(i);
        std::vector<int> stack = {i};
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            for (int v : adj[u])
                if (adj[v].size() >= 3) {
                    used.insert(edgeKey(u, v));
                    if (v != i && rep[v] == v) { rep[v] = i; stack.push_back(v); }
                }
        }
    }
    auto walk = [&](int from, int first) {
        TopologySegment seg;
        seg.points = {rep[from]};
        int prev = from, cur = first;
        used.insert(edgeKey(from, first));
        while (true) {
            if (isNode[cur] || cur == from) { seg.points.push_back(rep[cur]); break; }
            seg.points.push_back(cur);
            int next = -1;
            for (int nb : adj[cur])
                if (nb != prev) { next = nb; break; }
            if (next < 0) break;
            used.insert(edgeKey(cur, next));
            prev = cur;
            cur = next;
        }
        seg.loop = seg.points.back() == from && !isNode[from];
        out.segments.push_back(std::move(seg));
    };
    for (int i = 0; i < n; ++i)
        if (isNode[i])
            for (int nb : adj[i])
                if (!used.count(edgeKey(i, nb))) walk(i, nb);
    // Loops with no node at all: start anywhere on them.
    for (int i = 0; i < n; ++i)
        if (adj[i].size() == 2)
            for (int nb : adj[i])
                if (!used.count(edgeKey(i, nb))) {
                    walk(i, nb);
                    break;
                }
    return out;
}

}  // namespace toonalgo
