#include "petrel/comms/participant.h"

#include <cstdlib>
#include <sstream>

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "participant_core.h"
#include "security.h"

namespace petrel::comms {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace transport = eprosima::fastdds::rtps;
using eprosima::fastrtps::types::ReturnCode_t;

namespace internal {
namespace {

constexpr const char* kLoopbackAddress = "127.0.0.1";
// Participants one host may hold per domain that unicast discovery reaches
// (Fast DDS's default is 4: too few for five robots and a referee on one host).
constexpr std::uint32_t kMaxParticipantsPerHost = 32;
// A camera frame of 640 x 480 RGB is 900 KiB: the default 512 KiB segment is too small.
constexpr std::uint32_t kSharedMemorySegmentBytes = 16u * 1024u * 1024u;

std::shared_ptr<transport::UDPv4TransportDescriptor> LoopbackUdp() {
  auto udp = std::make_shared<transport::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(kLoopbackAddress);
  udp->maxInitialPeersRange = kMaxParticipantsPerHost;
  return udp;
}

std::shared_ptr<transport::SharedMemTransportDescriptor> SharedMemory() {
  auto shm = std::make_shared<transport::SharedMemTransportDescriptor>();
  shm->segment_size(kSharedMemorySegmentBytes);
  shm->max_message_size(kSharedMemorySegmentBytes / 2);
  return shm;
}

void AddLoopbackInitialPeer(dds::DomainParticipantQos* qos) {
  rtps::Locator_t peer;
  rtps::IPLocator::setIPv4(peer, kLoopbackAddress);
  qos->wire_protocol().builtin.initialPeersList.push_back(peer);
}

void ConfigureTransport(const ParticipantConfig& config, dds::DomainParticipantQos* qos) {
  switch (config.transport) {
    case Transport::kLoopback:
      qos->transport().use_builtin_transports = false;
      qos->transport().user_transports.push_back(SharedMemory());
      qos->transport().user_transports.push_back(LoopbackUdp());
      AddLoopbackInitialPeer(qos);
      break;
    case Transport::kSharedMemory:
      qos->transport().use_builtin_transports = false;
      qos->transport().user_transports.push_back(SharedMemory());
      break;
    case Transport::kUdpLoopback:
      qos->transport().use_builtin_transports = false;
      qos->transport().user_transports.push_back(LoopbackUdp());
      AddLoopbackInitialPeer(qos);
      break;
    case Transport::kUdp: {
      qos->transport().use_builtin_transports = false;
      auto udp = std::make_shared<transport::UDPv4TransportDescriptor>();
      udp->maxInitialPeersRange = kMaxParticipantsPerHost;
      qos->transport().user_transports.push_back(udp);
      break;
    }
    case Transport::kNetwork: qos->transport().use_builtin_transports = true; break;
    case Transport::kProfile: break;
  }
}

// @p host as a dotted IPv4 address: itself if it is one, else the first IPv4
// address the resolver gives (a robot laptop's name on the team's Wi-Fi).
std::string ResolveIPv4(const std::string& host) {
  in_addr parsed{};
  if (inet_pton(AF_INET, host.c_str(), &parsed) == 1) return host;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw CommsError("discovery server host '" + host +
                     "' is not an IPv4 address and does not resolve (" + gai_strerror(rc) +
                     "): expected a dotted IPv4 address or a host name with an IPv4 address");
  }
  char text[INET_ADDRSTRLEN] = {};
  const auto* in = reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text));
  freeaddrinfo(found);
  return text;
}

void ConfigureDiscoveryServer(const ParticipantConfig& config, dds::DomainParticipantQos* qos) {
  std::string list = config.discovery_servers;
  if (list.empty()) {
    const char* env = std::getenv("ROS_DISCOVERY_SERVER");
    if (env == nullptr || *env == '\0') {
      throw CommsError(
          "Discovery::kServer needs a server: set ParticipantConfig::discovery_servers or "
          "ROS_DISCOVERY_SERVER (e.g. 127.0.0.1:11811)");
    }
    list = env;
  }
  auto& builtin = qos->wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  builtin.discovery_config.m_DiscoveryServers.clear();
  // Clients also stop announcing by multicast; the server relays everything.
  builtin.initialPeersList.clear();
  for (const DiscoveryServerAddress& address : ParseDiscoveryServers(list)) {
    rtps::RemoteServerAttributes server;
    if (!rtps::get_server_client_default_guidPrefix(address.id, server.guidPrefix)) {
      throw CommsError("discovery server id " + std::to_string(address.id) +
                       " is outside Fast DDS's range 0..255");
    }
    rtps::Locator_t locator;
    const std::string ip = ResolveIPv4(address.host);
    rtps::IPLocator::setIPv4(locator, ip);
    locator.port = static_cast<std::uint32_t>(address.port);
    server.metatrafficUnicastLocatorList.push_back(locator);
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
  if (builtin.discovery_config.m_DiscoveryServers.empty()) {
    throw CommsError("discovery server list '" + list + "' names no server");
  }
}

}  // namespace

std::vector<DiscoveryServerAddress> ParseDiscoveryServers(const std::string& list) {
  std::vector<DiscoveryServerAddress> out;
  std::stringstream stream(list);
  std::string entry;
  int id = 0;
  while (std::getline(stream, entry, ';')) {
    if (!entry.empty()) {
      DiscoveryServerAddress address;
      address.id = id;
      const auto colon = entry.rfind(':');
      address.host = entry.substr(0, colon);
      if (colon != std::string::npos) {
        const std::string port = entry.substr(colon + 1);
        char* end = nullptr;
        const long value = std::strtol(port.c_str(), &end, 10);
        if (port.empty() || *end != '\0' || value <= 0 || value > 65535) {
          throw CommsError("discovery server '" + entry + "': port must be a number in 1..65535");
        }
        address.port = static_cast<int>(value);
      }
      if (address.host.empty()) {
        throw CommsError("discovery server '" + entry + "': expected host:port");
      }
      out.push_back(address);
    }
    ++id;
  }
  return out;
}

ParticipantCore::ParticipantCore(const ParticipantConfig& config,
                                 dds::DomainParticipantListener* listener)
    : config_(config),
      clock_(config.clock != nullptr ? config.clock : &wisdom::SteadyClock::Instance()) {
  if (config_.domain_id < 0 || config_.domain_id > 232) {
    throw CommsError("domain id " + std::to_string(config_.domain_id) +
                     " is outside 0..232 (Fast DDS's UDP port mapping)");
  }
  if (config_.team.empty() || config_.team.size() > wisdom::kMaxNameLength) {
    throw CommsError("team name '" + config_.team + "' must have 1.." +
                     std::to_string(wisdom::kMaxNameLength) + " characters");
  }
  if (config_.robot < 0 || config_.robot > 255) {
    throw CommsError("robot number " + std::to_string(config_.robot) + " is outside 0..255");
  }
  if (config_.team_size < 0 || config_.team_size > 256) {
    throw CommsError("team size " + std::to_string(config_.team_size) +
                     " is outside 0..256 (0: unknown)");
  }
  if (config_.max_stamp_lead.count() < 0) {
    throw CommsError("max_stamp_lead must not be negative (0: stamps are not checked)");
  }
  if (config_.name.empty()) {
    config_.name = "petrel/" + config_.team + "/" + std::to_string(config_.robot);
  }

  auto* factory = dds::DomainParticipantFactory::get_instance();
  // The default QoS already holds the XML default profile (FASTRTPS_DEFAULT_PROFILES_FILE).
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(config_.name);
  ConfigureTransport(config_, &qos);
  if (config_.discovery == Discovery::kServer) ConfigureDiscoveryServer(config_, &qos);
  if (config_.security.enabled()) ApplySecurity(config_.security, &qos.properties());

  // Discovery callbacks come whatever the mask; an empty mask leaves every
  // data and status event to the endpoints' own listeners.
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config_.domain_id), qos,
                                             listener, dds::StatusMask::none());
  if (participant_ == nullptr) {
    throw CommsError("Fast DDS refused to create participant '" + config_.name + "' on domain " +
                     std::to_string(config_.domain_id) +
                     (config_.security.enabled()
                          ? " with security identity '" + config_.security.identity + "' of " +
                                config_.security.directory
                          : std::string()) +
                     " (see Fast DDS's log above for the reason)");
  }
}

ParticipantCore::~ParticipantCore() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

std::string ParticipantCore::RefusalReason(const std::string& direction,
                                           const std::string& partition,
                                           const std::string& profile) const {
  std::string reason;
  if (config_.security.enabled()) {
    reason = "security identity '" + config_.security.identity + "' may not " + direction +
             " it in partition '" + partition + "' (its permissions.p7s in " +
             config_.security.directory + "), or ";
  }
  return reason + (profile.empty() ? std::string("its QoS?")
                                   : "inconsistent QoS in profile " + profile + "?");
}

std::string ParticipantCore::Partition(TopicScope scope, const EndpointOptions& options) const {
  const std::string& team = options.team.empty() ? config_.team : options.team;
  const int robot = options.robot < 0 ? config_.robot : options.robot;
  return PartitionFor(scope, team, robot);
}

dds::Publisher* ParticipantCore::PublisherFor(const std::string& partition) {
  auto it = publishers_.find(partition);
  if (it != publishers_.end()) return it->second;
  dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  dds::Publisher* publisher = participant_->create_publisher(qos);
  if (publisher == nullptr) {
    throw CommsError("Fast DDS refused a publisher in partition '" + partition + "'");
  }
  publishers_.emplace(partition, publisher);
  return publisher;
}

dds::Subscriber* ParticipantCore::SubscriberFor(const std::string& partition) {
  auto it = subscribers_.find(partition);
  if (it != subscribers_.end()) return it->second;
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  qos.partition().push_back(partition.c_str());
  dds::Subscriber* subscriber = participant_->create_subscriber(qos);
  if (subscriber == nullptr) {
    throw CommsError("Fast DDS refused a subscriber in partition '" + partition + "'");
  }
  subscribers_.emplace(partition, subscriber);
  return subscriber;
}

dds::Topic* ParticipantCore::TopicFor(TopicId id, dds::TypeSupport type) {
  auto it = topics_.find(id);
  if (it != topics_.end()) return it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw CommsError(std::string("Fast DDS refused to register type ") + type.get_type_name());
  }
  const TopicInfo& info = GetTopicInfo(id);
  dds::Topic* topic =
      participant_->create_topic(info.name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw CommsError(std::string("Fast DDS refused to create topic ") + info.name);
  }
  topics_.emplace(id, topic);
  return topic;
}

std::string GuidText(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

}  // namespace internal

Participant::Participant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Participant::~Participant() = default;

std::unique_ptr<Participant> Participant::Create(const ParticipantConfig& config) {
  auto impl = std::make_unique<Impl>();
  impl->core = std::make_shared<internal::ParticipantCore>(config);
  return std::unique_ptr<Participant>(new Participant(std::move(impl)));
}

const ParticipantConfig& Participant::config() const {
  return impl_->core->config();
}

}  // namespace petrel::comms

namespace petrel::comms {

void LoadXmlProfiles(const std::string& file) {
  const auto rc =
      eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(
          file);
  if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw CommsError(file +
                     ": error: not a loadable Fast DDS XML profiles file (Fast DDS's "
                     "log above names the line)");
  }
}

}  // namespace petrel::comms
