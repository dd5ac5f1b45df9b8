#pragma once
/// @file
/// One sample of every bus message, with every field set to a value that
/// differs from its default, so a round trip that drops or mixes a field shows.

#include <string>

#include "petrel/comms/sim_messages.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/net_state_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::testing {

/// A sample of type T whose values derive from @p seed (two seeds, two samples).
template <typename T>
T Sample(int seed = 1);

/// A WorldInfo of robot @p robot of team @p team.
wisdom::WorldInfo SampleWorldInfo(const std::string& team, int robot, int seed = 1);

}  // namespace petrel::testing
