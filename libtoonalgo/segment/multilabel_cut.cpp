// Multi-label minimisation of the Smart Scribbles energy: the seed's successive cuts and α-expansion.
#include "toonalgo/segment/multilabel_cut.h"

#include <algorithm>

namespace toonalgo {

double pottsEnergy(const std::vector<CutEdge>& edges, const Affinities& A, double lambda, const std::vector<int>& labelOf)
{
    double e = 0;
    for (const CutEdge& c : edges)
        if (labelOf[c.a] != labelOf[c.b]) e += c.weight;
    for (size_t i = 0; i < labelOf.size(); ++i) e += lambda * (1.0 - A[labelOf[i]][i]);
    return e;
}

std::vector<int> successiveCuts(const CutGraph& graph, const Affinities& A, double lambda, const std::vector<int>& order)
{
    const size_t n = static_cast<size_t>(graph.nodes());
    std::vector<int> out(n, order.empty() ? 0 : order.back());
    std::vector<char> active(n, 1);  // segments not labelled yet
    std::vector<double> source(n, 0.0), sink(n, 0.0);
    for (size_t k = 0; k + 1 < order.size(); ++k) {
        const int label = order[k];
        for (size_t i = 0; i < n; ++i) {
            if (!active[i]) continue;
            double rest = 0;
            for (size_t r = k + 1; r < order.size(); ++r) rest = std::max(rest, A[order[r]][i]);
            source[i] = lambda * A[label][i];  // w_il = λ(1 − D_i(l)) = λ·A_l(i)
            sink[i] = lambda * rest;
        }
        const std::vector<bool> side = graph.cut(source, sink, active);
        for (size_t i = 0; i < n; ++i)
            if (side[i]) {
                out[i] = label;
                active[i] = 0;
            }
    }
    return out;
}

std::vector<int> alphaExpansion(const CutGraph& graph, const std::vector<CutEdge>& edges, const Affinities& A, double lambda,
                                const std::vector<int>& labels, std::vector<int> cur, int maxCycles)
{
    const size_t n = static_cast<size_t>(graph.nodes());
    if (labels.size() < 2) return cur;
    std::vector<char> active(n);
    std::vector<double> keep(n), take(n), weight(edges.size());
    double energy = pottsEnergy(edges, A, lambda, cur);
    size_t sinceChange = 0;  // labels expanded since the last move that lowered the energy
    for (int cycle = 0; cycle < maxCycles && sinceChange < labels.size(); ++cycle)
        for (int alpha : labels) {
            if (sinceChange >= labels.size()) break;
            // x_i = 1 (source side): i takes α; 0: i keeps its label. Unaries: keeping costs λ(1 − A_cur),
            // taking α costs λ(1 − A_α).
            for (size_t i = 0; i < n; ++i) {
                active[i] = cur[i] != alpha;
                keep[i] = lambda * (1.0 - A[cur[i]][i]);
                take[i] = lambda * (1.0 - A[alpha][i]);
            }
            // Potts pairs as a cut: equal labels, w·[x_a ≠ x_b]; different labels (neither α), E(0,0) = E(0,1) =
            // E(1,0) = w, E(1,1) = 0, which is w/2·[x_a ≠ x_b] plus w/2 on keeping each; one end α: w on keeping
            // the other.
            for (size_t e = 0; e < edges.size(); ++e) {
                const CutEdge& c = edges[e];
                weight[e] = 0;
                const bool aOn = active[c.a], bOn = active[c.b];
                if (aOn && bOn) {
                    if (cur[c.a] == cur[c.b]) weight[e] = c.weight;
                    else {
                        weight[e] = 0.5 * c.weight;
                        keep[c.a] += 0.5 * c.weight;
                        keep[c.b] += 0.5 * c.weight;
                    }
                } else if (aOn) keep[c.a] += c.weight;
                else if (bOn) keep[c.b] += c.weight;
            }
            // cut(): a node on the sink side pays source[i], so source = the cost of keeping.
            const std::vector<bool> side = graph.cut(keep, take, active, weight);
            std::vector<int> next = cur;
            for (size_t i = 0; i < n; ++i)
                if (side[i]) next[i] = alpha;
            const double e = pottsEnergy(edges, A, lambda, next);
            if (e < energy - 1e-12 * std::max(1.0, energy)) {
                cur.swap(next);
                energy = e;
                sinceChange = 1;
            } else ++sinceChange;
        }
    return cur;
}

}  // namespace toonalgo
