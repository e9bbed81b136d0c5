// PNG previews of simulated data, for people to look at what was made:
//   * a frame: depth colourised (near = warm, far = cold, no return =
//     black) with the outline of every labelled person pixel region in
//     white;
//   * a patrol: the occupancy map (free white, occupied black, unknown
//     grey), the driven path (blue), the start (green) and the fallen
//     people (red discs of 1 m radius = the matching criterion, centre dot).
//
//   RasterImage img = DepthPreview(depth, &labels, 4.5);
//   FW_RETURN_IF_ERROR(WritePng("frame.png", img));
#ifndef FLOORWATCH_CORE_SIM_PREVIEW_H_
#define FLOORWATCH_CORE_SIM_PREVIEW_H_

#include <vector>

#include <Eigen/Core>

#include "core/geometry/types.h"
#include "core/io/image_io.h"
#include "core/io/map_io.h"
#include "core/io/text_formats.h"

namespace floorwatch::sim {

// 8-bit RGB, same size as the depth image. `max_depth_m` maps to the cold
// end of the colour scale.
RasterImage DepthPreview(const DepthImage& depth, const LabelImage* labels, double max_depth_m = 5.0);

// 8-bit RGB, the map scaled up by `scale` (pixels per cell).
RasterImage PatrolPreview(const OccupancyMap& map, const std::vector<Eigen::Vector2d>& path,
                          const std::vector<PersonLocation>& people, int scale = 3);

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_PREVIEW_H_
