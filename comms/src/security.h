#pragma once
// DDS Security as participant properties (docs/security.md).

#include <fastdds/rtps/attributes/PropertyPolicy.h>

#include "petrel/comms/participant.h"

namespace petrel::comms::internal {

// Adds the properties of Fast DDS's builtin PKI-DH, Access-Permissions and
// AES-GCM-GMAC plugins for @p config's identity to @p properties, after
// CheckSecurityFiles. @pre config.enabled(). @throws CommsError as CheckSecurityFiles.
void ApplySecurity(const SecurityConfig& config,
                   eprosima::fastrtps::rtps::PropertyPolicy* properties);

}  // namespace petrel::comms::internal
