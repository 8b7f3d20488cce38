// Two images pixel by pixel: how many pixels differ beyond a channel tolerance, and a difference
// image that shows where (amplified, so that a one-level change is visible).
#pragma once

#include <string>

#include "report/compare/Comparison.h"
#include "report/compare/Tolerances.h"
#include "report/raster/Image.h"

namespace spacearm::report::compare {

// The difference of `changed` from `baseline`. Where the sizes differ only the sizes are set.
// The difference image is the baseline in faded grey, pixels that moved within the tolerance in
// amber and those beyond it in red, the redder the larger the difference.
ImageChange imageDifference(const std::string& path, const raster::Image& baseline,
                            const raster::Image& changed, const ImageTolerance& tolerance);

// A resized image, or more differing pixels than the tolerance's share.
bool imageMoved(const ImageChange& change, const ImageTolerance& tolerance);

}  // namespace spacearm::report::compare
