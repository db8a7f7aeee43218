// The water's vertex arrays, built without GL: the near field (the snapshot's free-surface mesh,
// or a grid of the incident wave around the hull) with its wireframe and points, split at the
// hull, and the far field's rings from the near field's boundary out to the horizon. Near- and
// far-field vertices are position, unit normal and elevation (7 floats); lines and points are
// positions (3 floats).
#pragma once

#include <cstddef>
#include <vector>

#include "core/types.hpp"
#include "scene/snapshot.hpp"

namespace bs::render {

inline constexpr int kWaterStride = 7;  // floats per near- or far-field vertex

struct NearField {
  std::vector<float> v;                // vertices (kWaterStride floats each)
  std::vector<unsigned> idx;           // triangles into v
  std::vector<float> lines, pts, src;  // wireframe segments (2 vertices each), nodes, sources
  std::vector<Vec2> loop;              // boundary loop (counter-clockwise) the far field grows from
  Vec2 centre = Vec2::Zero();
  int idx_clip = 0, line_clip = 0;  // leading indices / line vertices that may meet the hull
  int loop_points = 0;    // points of the finest far-field ring (at most; the loop may be coarser)
  double wavelength = 1;  // shortest wavelength the far field must resolve
  double line_lift = 0;   // bound of the surface below the wireframe (a coarser surface), m
  Vec3 grid = Vec3::Zero();  // a regular wireframe grid: origin x, y and cell size (0: none)
};

// The snapshot's free surface (source mesh of a BIM run): nodes lifted by the disturbance, its
// triangles (or, without any, two per cell of the nx x ny grid), each edge once as a line, the
// nodes lifted by 1e-3 r as points, the sources; the loop is the nodes' bounding rectangle.
// r: the hull radius.
NearField near_from_free_surface(const FreeSurfaceSnapshot& fs, double r);

// No free-surface solution: a fixed Eulerian grid of the incident wave, centre snapped to the
// cell size under the hull (`position`); the wireframe and nodes on it. half_width 0: max(4 r,
// half the wavelength); `cells` cells (at least 2) across. The surface itself is drawn on every
// k-th node (k = 4 or 2 where the cells stay within a tenth of the shortest wavelength):
// llvmpipe shades whole 4x4 pixel blocks, so small triangles cost several times their pixels.
// Its chords lie within line_lift of the waves; the wireframe is lifted toward the eye by that.
NearField near_from_incident(const WaveDescriptor& waves, const Vec3& position, double half_width,
                             int cells, double r);

// Puts the triangles and segments that may meet the hull (some vertex within `bound` of the
// hull's centre, widened by the element's longest edge) first and counts them (idx_clip,
// line_clip): only they need the per-fragment clipping. Every triangle and segment stays, once.
void split_at_hull(NearField& nf, const Vec3& centre, double bound);

// Far field: rings scaled from the boundary loop out to ~3 km; fine rings while the waves still
// displace the surface (spaced geometrically, cells about as long as wide, but never closer
// than a tenth of the wavelength: the rings near the loop need not be finer than the waves;
// a loop coarser than max_points is refined, each ring's points doubled, once its points lie
// more than a tenth of the wavelength apart), then rings with a quarter of the points (beyond
// the fade) growing fast (by 4 from ring to ring): far fewer tiny triangles to rasterize. Every
// transition is a fan (no T-junctions). Everything from the coarse transition on lies beyond the
// fade (flat_first).
struct FarField {
  std::vector<float> v;  // vertices (kWaterStride floats each, on z = 0, normal +z)
  std::vector<unsigned> idx;
  int flat_first = 0;  // the indices from here on lie beyond the fade
};
FarField far_field(const std::vector<Vec2>& loop, const Vec2& centre, double fade_end,
                   size_t max_points, double wavelength);

}  // namespace bs::render
