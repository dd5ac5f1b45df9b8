#include "sim_to_atlas.h"

namespace petrel::simworld {

atlas::PanoramicCameraParams CameraParamsOf(const sim::CameraRigSpec& rig) {
  atlas::PanoramicCameraParams p;
  p.height = rig.height;
  p.pitch_down_deg = rig.pitch_down_deg;
  p.horizontal_fov_deg = rig.horizontal_fov_deg;
  p.num_panels = rig.num_panels;
  p.columns = rig.columns;
  p.width = rig.width;
  p.height_px = rig.height_px;
  return p;
}

}  // namespace petrel::simworld
