// toonalgo/vectorize/topology.h — stage 2 of the vectorization (seed 4.4.2): the topology of a clustered
// drawing. The cluster graph joins points within the local stroke thickness (Euclidean weights); its
// minimum spanning tree (Boost.Graph) is pruned of twigs shorter than the local thickness; loops the MST
// cut are restored by local MSTs around the remaining leaves (range 4·r, global-MST edges weighted zero,
// then pruned again); valence-2 chains collapse into topological segments between endpoints (valence 1)
// and junctions (valence ≥ 3).
#pragma once

#include "toonalgo/vectorize/gradient_clustering.h"

#include <vector>

namespace toonalgo {

struct TopologySegment {
    std::vector<int> points;  // cluster point indices from one topology node to the other
    bool loop = false;        // a closed loop without endpoints or junctions (first == last)
};

struct Topology {
    std::vector<int> endpoints;  // cluster point indices of valence-1 nodes
    std::vector<int> junctions;  // cluster point indices of valence ≥ 3 nodes
    std::vector<TopologySegment> segments;
    std::vector<std::pair<int, int>> skeleton;      // the pruned tree with restored loops, as point index pairs
    std::vector<std::pair<int, int>> clusterEdges;  // the full cluster graph (points within the local thickness)
};

Topology extractTopology(const PixelCluster& cluster);

}  // namespace toonalgo
