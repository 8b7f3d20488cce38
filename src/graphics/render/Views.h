// The named views of a scene (top, front, side, iso, or azimuth and elevation) as framings.
#pragma once

#include "graphics/render/Camera.h"

namespace spacearm::graphics::render {

// Directions are world directions, z up. The azimuth is that of the eye seen from the target,
// from +x towards +y; the elevation the eye's angle above the x-y plane.

// Down -z with y up, orthographic: the x-y plane as a plan (Framing's default).
Framing topView();
// Along +y (the eye on -y) with z up, orthographic: the x-z plane, x to the right.
Framing frontView();
// Along -x (the eye on +x) with z up, orthographic: the y-z plane, y to the right.
Framing sideView();
// An eye at azimuth -45 deg and elevation atan(1/sqrt 2) = 35.26 deg (along the diagonal
// (1, -1, 1) of a cube), z up, in perspective: the three axes equally foreshortened.
Framing isoView();
// An eye at the given azimuth and elevation (degrees), z up, in the given projection. At an
// elevation of +-90 deg, where z cannot be up, up is the horizontal direction away from the eye's
// azimuth (+y for azimuth -90 deg looking down, as topView).
Framing angleView(double azimuthDeg, double elevationDeg,
                  Projection projection = Projection::Perspective);

}  // namespace spacearm::graphics::render
