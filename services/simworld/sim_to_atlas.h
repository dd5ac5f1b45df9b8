#pragma once
/// @file
/// What atlas needs to know of the simulated robot, from the sim's spec: one
/// home for the mappings, with no DDS (simworld's benchmark mode, the lockstep
/// harness and the camera-video test use it).

#include "petrel/atlas/camera_model.h"
#include "petrel/sim/world_spec.h"

namespace petrel::simworld {

/// The camera model atlas needs for the sim's rig (the same geometry and image).
atlas::PanoramicCameraParams CameraParamsOf(const sim::CameraRigSpec& rig);

}  // namespace petrel::simworld
