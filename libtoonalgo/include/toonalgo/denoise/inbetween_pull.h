// toonalgo/denoise/inbetween_pull.h — the inbetweens' pull onto their windows, smoothed over time
// (issue 15, fifth session).
//
// Each inbetween c of the noise-free sequence is pulled onto the mode of the ink of the input frames
// around it (windowMean without its own ink). Taken frame by frame, that correction is each window's own
// estimate, which moves from frame to frame (a stronger pull cost flicker). Here the corrections are
// averaged over time per track vertex: the same vertex of the same stroke track in the neighbouring
// inbetweens of the interval that show it (Gaussian in frames, out to 3σ), the representative frames at
// either end counting as a correction of zero (they are window means already, and the inbetweens must
// meet them) whether or not the frames between show the track.
//
// In: frames[c] the inbetweens as built (canvas px); pulled[c] the same frames moved fully onto their
// windows (same strokes, same vertex counts); trackOf[c][s] the track that stroke s of frame c shows
// (empty: not known, the frame keeps its own correction); interval[c] the interval's index, −1 for a
// representative frame. Out: frames[c] + strength × the smoothed correction (representative frames as
// they are), joins kept.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <vector>

namespace toonalgo {

std::vector<StrokeGraph> pullOverTime(const std::vector<StrokeGraph>& frames, const std::vector<StrokeGraph>& pulled,
                                      const std::vector<std::vector<int>>& trackOf, const std::vector<int>& interval, double strength,
                                      double sigmaFrames);

// Strokes that meet keep meeting: each node at the mean of its strokes' ends, and those ends on it.
void rejoinEnds(StrokeGraph& g);

}  // namespace toonalgo
