#pragma once
/// @file
/// DDS domain ids of the tests. Every test that opens a participant uses its own
/// domain, so tests running in parallel (ctest -j) never hear each other.
/// Ranges: 1-59 comms and services tests, 60-99 robot/team scenario tests,
/// 100-144 simulator and atlas tests (141, 144: the real robot mode), 150-159 the
/// robot benchmarks. Fast DDS allows 0..232.

namespace petrel::testing::domains {

inline constexpr int kEveryTopicIn = 1;
inline constexpr int kEveryTopicOut = 2;
inline constexpr int kLateJoiner = 3;
inline constexpr int kFiveRobots = 4;
inline constexpr int kTwoTeams = 5;
inline constexpr int kLossHook = 6;
inline constexpr int kDelayHook = 7;
inline constexpr int kDiscoveryServer = 8;
inline constexpr int kXmlProfile = 9;
inline constexpr int kSharedMemoryOnly = 10;
inline constexpr int kUdpLoopbackOnly = 11;
inline constexpr int kWireBounds = 12;
inline constexpr int kTeamBus = 13;
inline constexpr int kEndpointLifetime = 14;
inline constexpr int kDeployProfile = 15;
inline constexpr int kRefboxScript = 16;
inline constexpr int kRefboxBridge = 17;
inline constexpr int kLossyLink = 18;
inline constexpr int kWriterTeardown = 19;
inline constexpr int kWakeup = 20;
inline constexpr int kDiscoveryNames = 21;
inline constexpr int kTeamLab = 22;
inline constexpr int kRecordMatch = 23;     ///< petrel-record on a simulated match
inline constexpr int kRecordReplay = 24;    ///< that recording replayed and recorded again
inline constexpr int kRecordCrash = 25;     ///< petrel-record killed while recording
inline constexpr int kRefereeProcess = 30;  ///< petrel-referee on an empty simulated world (and 31)
// 51-54: petrel-refbox against a fake referee box (tests/services/refbox_test;
// kRefboxBridge: every command relayed).
inline constexpr int kRefboxBadFrames = 51;   ///< bad frames, a 10 MB frame
inline constexpr int kRefboxReconnect = 52;   ///< the box goes away and comes back
inline constexpr int kRefboxUplink = 53;      ///< the worldstate uplink
inline constexpr int kRefboxOptions = 54;     ///< bad options
inline constexpr int kSecurityOutsider = 55;  ///< security_test: an unauthenticated participant
inline constexpr int kSecurityReferee = 56;   ///< security_test: a robot forging a referee STOP
inline constexpr int kSecurityMatch = 57;     ///< security_test: a secured simulated match
inline constexpr int kRejectedSamples = 58;   ///< rejected_samples_test: a raw writer's bad ones
inline constexpr int kRealRobot = 141;        ///< real_robot_mode_test: boards, camera, referee
inline constexpr int kRealRobotBadSamples = 144;  ///< real_robot_mode_test: bad samples to a robot
// 135: tests/sim sim_match_processes; 138: sim_match_lockstep (both sim-match.sh);
// 143: sim_match_series_baseline (deploy/launch/match_series.py).
// 136: tests/view (petrel-view in a browser on a simulated match; a script's argument).
// 137: tests/deploy (the multi-host match, in network namespaces of its own).
// 139, 140, 142: tests/deploy thesis_test01, 02, 03 (deploy/launch/thesis-test.sh).
// 201-204: deploy/launch/thesis-test.sh's default and the documented series.
// 39: tests/find-package (the installed-package consumer). 40-49: bench/comms.

}  // namespace petrel::testing::domains
