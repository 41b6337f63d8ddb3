// Denoised raster frames through the frame's splats (seed 3.4.1 with 7.3): see hybrid_denoise.h.
#include "toonalgo/hybrid/hybrid_denoise.h"

#include "toonalgo/hybrid/centerline_frame.h"
#include "toonalgo/hybrid/ewa_render.h"

#include <opencv2/imgproc.hpp>

namespace toonalgo {
namespace {

// A source track shorter than this share of its length at L carries no splats (see below).
constexpr double kCollapsed = 0.25;

bool sameGeometry(const StrokeGraph& a, const StrokeGraph& b)
{
    if (a.strokeCount() != b.strokeCount()) return false;
    for (int i = 0; i < a.strokeCount(); ++i)
        if (a.stroke(i).points != b.stroke(i).points) return false;
    return true;
}

cv::Mat asBgra(const cv::Mat& picture)
{
    cv::Mat out;
    if (picture.channels() == 4) out = picture.clone();
    else cv::cvtColor(picture, out, picture.channels() == 1 ? cv::COLOR_GRAY2BGRA : cv::COLOR_BGR2BGRA);
    if (out.depth() != CV_8U) out.convertTo(out, CV_8U, out.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
    return out;
}

}  // namespace

cv::Mat denoisedFrameTextured(const cv::Mat& picture, const StrokeGraph& frame, const StrokeGraph& noiseFree, const StrokeGraph& output,
                              double level, const LevelParams& params)
{
    if (level <= 0 || sameGeometry(frame, noiseFree) || frame.strokeCount() == 0) return asBgra(picture);
    const InbetweenPair pair = prepareInbetween(frame, noiseFree, params.registration, {}, params.inbetween);
    const double W = picture.cols, H = picture.rows;
    // The tracks at t = 0 (each track's end set to its start), shown as at `level`: same strokes, same ids.
    StrokeTracks still = pair.tracks;
    for (StrokeTrack& t : still.tracks) {
        t.end = t.start;
        t.widthEnd = t.widthStart;
    }
    const StrokeGraph source = trackFrame(still, level, W, H);
    StrokeGraph target = trackFrame(pair.tracks, level, W, H);
    if (source.strokeCount() == 0) return asBgra(picture);
    // Where the guard pulled vertices into the noise band, the output has them and the tracks do not.
    bool sameShape = output.strokeCount() == target.strokeCount();
    for (int i = 0; sameShape && i < target.strokeCount(); ++i) sameShape = output.stroke(i).size() == target.stroke(i).size();
    if (sameShape)
        for (int i = 0; i < target.strokeCount(); ++i) target.stroke(i).points = output.stroke(i).points;
    // A track that is far shorter at t = 0 than at L (an N-held stroke sliding out of F's ink, a spur the
    // vectorizer left) would take F's splats near it and spread them along its whole length at L: a streak
    // across the frame. F's pixels go to the other strokes only.
    StrokeGraph carriers = source;
    std::vector<int> collapsed;
    for (int k = 0; k < source.strokeCount(); ++k) {
        const int t = target.findStroke(source.stroke(k).id);
        if (t >= 0 && CenterlineFrame(source.stroke(k)).length() < kCollapsed * CenterlineFrame(target.stroke(t)).length()) collapsed.push_back(k);
    }
    carriers.removeStrokes(collapsed);
    if (carriers.strokeCount() == 0) return asBgra(picture);
    const HybridDrawing drawing = buildHybrid(picture, carriers);
    return renderCanvas(placeSplats(drawing, target), drawing.splats.kernel, picture.cols, picture.rows, 1.0, {1, 1, 1, 0});
}

}  // namespace toonalgo
