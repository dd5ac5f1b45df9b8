#pragma once
// The DDS side of a Participant, shared by its endpoints: an endpoint holds it
// alive, so a writer or reader may outlive the Participant object that made it.

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "petrel/comms/participant.h"

namespace petrel::comms::internal {

class ParticipantCore {
 public:
  /// @p listener (nullable) hears discovery from the participant's creation on.
  explicit ParticipantCore(const ParticipantConfig& config,
                           eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~ParticipantCore();
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  const ParticipantConfig& config() const { return config_; }
  const wisdom::Clock& clock() const { return *clock_; }
  eprosima::fastdds::dds::DomainParticipant* dds() { return participant_; }

  // Publisher / subscriber of one partition, created on first use.
  // @pre mutex() is held.
  eprosima::fastdds::dds::Publisher* PublisherFor(const std::string& partition);
  eprosima::fastdds::dds::Subscriber* SubscriberFor(const std::string& partition);
  // The topic @p id with type @p type, registering the type on first use.
  // @pre mutex() is held.
  eprosima::fastdds::dds::Topic* TopicFor(TopicId id, eprosima::fastdds::dds::TypeSupport type);

  // Why DDS may have refused an endpoint that would @p direction ("publish" or
  // "subscribe") in @p partition with the XML profile @p profile ("": no
  // profile, its QoS are the code's): a sentence
  // for a CommsError, naming the security identity's permissions when secured.
  std::string RefusalReason(const std::string& direction, const std::string& partition,
                            const std::string& profile) const;

  // The partition for a topic of @p scope, as @p options selects.
  std::string Partition(TopicScope scope, const EndpointOptions& options) const;

  std::mutex& mutex() { return mutex_; }

 private:
  ParticipantConfig config_;
  const wisdom::Clock* clock_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> subscribers_;
  std::map<TopicId, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex mutex_;
};

// Parses "host:port[;host:port...]" (ROS_DISCOVERY_SERVER's form; an empty
// entry skips a server id). @throws CommsError on a malformed entry.
struct DiscoveryServerAddress {
  int id = 0;
  std::string host;
  int port = 11811;
};
std::vector<DiscoveryServerAddress> ParseDiscoveryServers(const std::string& list);

// A GUID as Fast DDS prints it, "prefix|entity" in hex.
std::string GuidText(const eprosima::fastrtps::rtps::GUID_t& guid);

}  // namespace petrel::comms::internal

namespace petrel::comms {
class Participant::Impl {
 public:
  std::shared_ptr<internal::ParticipantCore> core;
};
}  // namespace petrel::comms
