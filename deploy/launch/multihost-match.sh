#!/usr/bin/env bash
# A simulated match across hosts: network namespaces on this machine
# (deploy/netns/match-hosts.sh) stand for the world's computer (simworld), the
# referee's base station, each team's base station (its own Fast DDS Discovery
# Server) and one computer per robot, all on one "Wi-Fi" bridge that drops
# packets both ways. Every process talks UDP on its host's interface
# (--transport udp: shared memory would cross the namespaces past the loss).
# docs/deploy.md ("Multi-host match") draws it.
#   deploy/launch/multihost-match.sh [BUILD_DIR] [PER_TEAM] [LOSS] [GAME] [SECONDS]
# LOSS: percent of every packet a host receives and sends that is dropped,
# "P" (both directions) or "IN,OUT" (default 10). GAME: the length of a half in
# seconds (default 40, the automatic referee) or a referee script the box
# plays (petrel-referee --script). Either way the box runs on the referee's
# host, an MSL RefBox that the bridge on cyan's base station connects to over
# the lossy Wi-Fi, as at a tournament. SECONDS: how long the world
# runs at most (default the game's length + 60). Needs root.
# Environment: PETREL_DOMAIN (default 0), PETREL_SENSOR_HZ (default 50),
# PETREL_SIMWORLD_ARGS (more simworld options), PETREL_LOGS (the logs folder;
# default a new temporary one), PETREL_NETNS (the namespaces' prefix, at most
# 8 letters or digits; default mh<pid>), PETREL_MIN_COMMITMENTS (the report
# fails if a team made fewer; default 0). Exit status: the report's (0: every
# robot played the game to its end), 1 if a robot failed, 2 if the set-up did.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build/release}
per_team=${2:-3}
loss=${3:-10}
game=${4:-40}
bin="$build/bin"
domain=${PETREL_DOMAIN:-0}
sensor_hz=${PETREL_SENSOR_HZ:-50}
net=${PETREL_NETNS:-mh$(($$ % 100000))}
hosts="$here/deploy/netns/match-hosts.sh"
# shellcheck source=deploy/launch/match-lib.sh
source "$here/deploy/launch/match-lib.sh"

die() {
  echo "multihost-match: $*" >&2
  exit 2
}
[ "$(id -u)" -eq 0 ] || die "needs root: it makes network namespaces and nftables rules (run it with sudo)"
[ -x "$bin/simworld" ] && [ -x "$bin/petrel-robot" ] && [ -x "$bin/petrel-refbox" ] &&
  [ -x "$bin/petrel-referee" ] ||
  die "no simworld, petrel-robot, petrel-refbox and petrel-referee in $bin (expected BUILD_DIR/bin)"
match_game "$game" || exit 2
command -v fast-discovery-server > /dev/null || die "fast-discovery-server is missing (apt install fastdds-tools)"
IFS=, read -r loss_in loss_out <<< "$loss"
loss_out=${loss_out:-$loss_in}
game_s=$match_game_s
seconds=${5:-$((game_s + 60))}

# Who is where: HOST ADDRESS (deploy/netns/match-hosts.sh plan).
declare -A address
while read -r host ip _; do address[$host]=$ip; done < <("$hosts" plan "$per_team")
# Each team's Discovery Server on its base station, UDP 11811. The position in
# a client's list is the server's id: cyan's is id 0, magenta's id 1.
ds_port=11811
# shellcheck disable=SC2034 # servers_<team> is read by name in multihost_robot
servers_cyan="${address[cyan]}:$ds_port"
# shellcheck disable=SC2034
servers_magenta=";${address[magenta]}:$ds_port"
servers_both="${address[cyan]}:$ds_port;${address[magenta]}:$ds_port"

logs=$(match_logs_dir)
teardown() {
  match_stop_all
  # Give them a moment to leave their namespaces, then force it.
  for _ in $(seq 1 30); do
    local alive=0 p
    for p in "${match_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${match_pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  "$hosts" down "$net"
}
trap teardown EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# in_host HOST COMMAND...: COMMAND on that host (exec: the pid stays the program's).
in_host() {
  local host=$1
  shift
  exec ip netns exec "${net}_$host" "$@"
}
# Robots: on their own hosts, clients of their team's Discovery Server.
multihost_robot() {  # TEAM ROBOT COMMAND...
  local team=$1 robot=$2 servers
  shift 2
  servers="servers_$team"
  in_host "$team-$robot" "$@" --transport udp --discovery-server "${!servers}"
}
# shellcheck disable=SC2034 # read by match_start_robots
match_robot_launcher=multihost_robot

# The referee: petrel-referee on the referee's host ("ref", a client of both
# teams' servers) watches the world's ground truth over DDS and serves the MSL
# RefBox protocol on TCP 28097; the bridge on cyan's base station connects to
# it across the lossy Wi-Fi (its TCP crosses the loss too), relays the
# commands onto the bus for both teams and uplinks cyan's world state;
# magenta's base station uplinks magenta's. It connects once every robot's referee
# reader has matched its writer (discovery under loss takes seconds), so no
# robot misses the first commands. The bridge's writer lives until the
# robots have left: Fast DDS does not repair a sample after its writer is
# gone, and the referee topic is keep-last-1 transient-local, so while the
# bridge lives the newest command (END_GAME at the end) reaches every robot.
on_ref() { in_host ref "$@"; }
on_cyan() { in_host cyan "$@"; }
on_magenta() { in_host magenta "$@"; }

echo "match: cyan vs magenta, $per_team robots each, ${game_s} s, domain $domain," \
  "${loss_in} % in / ${loss_out} % out on every host link (logs in $logs)"
"$hosts" up "$net" "$per_team" "$loss_in" "$loss_out" > "$logs/hosts.log" 2>&1 ||
  die "cannot make the hosts: $(cat "$logs/hosts.log")"
"$hosts" plan "$per_team" > "$logs/hosts.txt"

match_clock_start
for team in cyan magenta; do
  id=0
  [ $team = magenta ] && id=1
  in_host "$team" "$here/deploy/launch/discovery-server.sh" -i $id \
    > "$logs/discovery-$team.log" 2>&1 &
  match_pids+=("$!")
done
for team in cyan magenta; do
  for _ in $(seq 1 50); do grep -q "Server is running" "$logs/discovery-$team.log" && break; sleep 0.1; done
  grep -q "Server is running" "$logs/discovery-$team.log" ||
    die "$team's Discovery Server did not start: $(cat "$logs/discovery-$team.log")"
done

# The world: a client of both servers (simworld takes them from the environment).
in_host world env ROS_DISCOVERY_SERVER="$servers_both" "$bin/simworld" --per-team "$per_team" \
  --camera synthetic --rtf 1 --transport udp --sensor-hz "$sensor_hz" \
  ${PETREL_SIMWORLD_ARGS:-} --seconds "$seconds" --domain "$domain" \
  > "$logs/simworld.jsonl" 2> "$logs/simworld.log" &
world=$!
match_pids+=("$world")
match_start_referee on_ref "$bin" "$logs" --domain "$domain" --transport udp \
  --discovery-server "$servers_both" --listen 28097 --bind 0.0.0.0 ||
  die "petrel-referee did not start (see $logs/referee.log)"

match_start_robots "$bin" "$per_team" "$logs" --domain "$domain"

match_wait_ready "$logs" $((2 * per_team))
echo "match: $match_ready robots ready in $match_ready_s s (discovery across the hosts); kick-off"
match_start_bridges "$bin" "$logs" "${address[ref]}:$match_referee_port" $((2 * per_team)) \
  on_cyan on_magenta --domain "$domain" --transport udp --discovery-server "$servers_both"

match_end "$world" "$logs"
match_report "$logs" "$per_team" --min-commitments "${PETREL_MIN_COMMITMENTS:-0}"
