#!/usr/bin/env bash
# The hosts of a multi-host match as network namespaces on one machine, joined
# by a "Wi-Fi" namespace (a bridge) whose links drop packets in both
# directions: the world (simworld), the referee's base station, each team's
# base station (its Discovery Server) and one host per robot.
#
#   deploy/netns/match-hosts.sh up   NAME PER_TEAM LOSS_IN [LOSS_OUT]  # e.g. up mh 3 10
#   ip netns exec NAME_cyan-0 petrel-robot --sim --transport udp ...
#   deploy/netns/match-hosts.sh loss NAME LOSS_IN [LOSS_OUT]          # change it in place
#   deploy/netns/match-hosts.sh plan PER_TEAM                         # HOST ADDRESS PORT lines
#   deploy/netns/match-hosts.sh down NAME
#
# Host HOST is namespace NAME_HOST with one interface, wifi0, at ADDRESS
# (10.79.0.0/24); its link's other end is PORT on the bridge br0 in NAME_wifi.
# Every IPv4 packet a host receives is dropped with probability LOSS_IN
# percent (netdev ingress of wifi0), and every packet it sends with LOSS_OUT
# percent (default LOSS_IN) as it reaches the air (netdev ingress of PORT):
# host to host a packet crosses two drops, 1 - (1 - p)^2 of it is lost (19 %
# at 10 %). UDP (discovery, heartbeats, ACKNACKs, data) and TCP alike; ARP is
# spared. nftables "numgen random" because this kernel has no sch_netem.
# Needs root (CAP_NET_ADMIN). NAME at most 8 characters.
set -euo pipefail

die() {
  echo "match-hosts: $*" >&2
  exit 2
}

check_loss() {
  [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -le 100 ] || die "LOSS must be a percentage 0..100, got '$1'"
}

check_per_team() {
  [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -ge 1 ] && [ "$1" -le 5 ] ||
    die "PER_TEAM must be 1..5 (simworld's teams), got '$1'"
}

# The address plan, the one home of who is where: HOST ADDRESS BRIDGE_PORT.
plan() {  # per_team
  echo "world 10.79.0.1 hw"
  echo "ref 10.79.0.2 hr"
  echo "cyan 10.79.0.10 hc"
  echo "magenta 10.79.0.20 hm"
  for k in $(seq 0 $(($1 - 1))); do
    echo "cyan-$k 10.79.0.$((11 + k)) hc$k"
    echo "magenta-$k 10.79.0.$((21 + k)) hm$k"
  done
}

set_loss() {  # namespace, device, percent: drop that share of IPv4 arriving on device
  ip netns exec "$1" nft flush chain netdev petrel_loss "$2"
  if [ "$3" -gt 0 ]; then
    ip netns exec "$1" nft add rule netdev petrel_loss "$2" \
      meta protocol ip numgen random mod 100 \< "$3" drop
  fi
}

loss_chain() {  # namespace, device
  ip netns exec "$1" nft add chain netdev petrel_loss "$2" \
    "{ type filter hook ingress device \"$2\" priority 0; policy accept; }"
}

hosts_of() {  # name: the host namespaces that exist, as HOST ADDRESS PORT from the widest plan
  plan 5 | while read -r host address port; do
    if ip netns list | awk '{ print $1 }' | grep -qx "${1}_$host"; then echo "$host $address $port"; fi
  done
}

action=${1:?up|loss|plan|down}
case "$action" in
  plan)
    check_per_team "${2:?PER_TEAM}"
    plan "$2"
    ;;
  up)
    name=${2:?namespace prefix}
    per_team=${3:?robots per team}
    loss_in=${4:?loss percent}
    loss_out=${5:-$loss_in}
    check_per_team "$per_team"
    check_loss "$loss_in"
    check_loss "$loss_out"
    [[ "$name" =~ ^[A-Za-z0-9]{1,8}$ ]] || die "NAME must be 1..8 letters or digits, got '$name'"
    wifi="${name}_wifi"
    ip netns list | grep -q "^${wifi}\b" && die "$wifi exists: run '$0 down $name' first"
    ip netns add "$wifi"
    ip -n "$wifi" link set lo up
    ip -n "$wifi" link add br0 type bridge
    ip -n "$wifi" link set br0 up
    ip netns exec "$wifi" nft add table netdev petrel_loss
    while read -r host address port; do
      ns="${name}_$host"
      ip netns add "$ns"
      ip link add wifi0 netns "$ns" type veth peer name "$port" netns "$wifi"
      ip -n "$wifi" link set "$port" master br0
      ip -n "$wifi" link set "$port" up
      ip -n "$ns" link set lo up
      ip -n "$ns" addr add "$address/24" dev wifi0
      ip -n "$ns" link set wifi0 up
      # Multicast on the link, should a participant announce itself that way.
      ip -n "$ns" route add 224.0.0.0/4 dev wifi0
      ip netns exec "$ns" nft add table netdev petrel_loss
      loss_chain "$ns" wifi0
      loss_chain "$wifi" "$port"
      set_loss "$ns" wifi0 "$loss_in"
      set_loss "$wifi" "$port" "$loss_out"
    done < <(plan "$per_team")
    echo "match hosts up: ${name}_{world,ref,cyan,magenta,cyan-0..,magenta-0..} on 10.79.0.0/24," \
      "Wi-Fi ${wifi}; ${loss_in} % of what a host receives and ${loss_out} % of what it sends dropped"
    ;;
  loss)
    name=${2:?namespace prefix}
    loss_in=${3:?loss percent}
    loss_out=${4:-$loss_in}
    check_loss "$loss_in"
    check_loss "$loss_out"
    list=$(hosts_of "$name")
    [ -n "$list" ] || die "no match hosts named $name (run '$0 up $name PER_TEAM LOSS' first)"
    while read -r host _ port; do
      set_loss "${name}_$host" wifi0 "$loss_in"
      set_loss "${name}_wifi" "$port" "$loss_out"
    done <<< "$list"
    echo "match hosts $name: ${loss_in} % in, ${loss_out} % out"
    ;;
  down)
    name=${2:?namespace prefix}
    # Deleting a namespace deletes its veth ends too.
    for ns in $(hosts_of "$name" | awk -v n="$name" '{ print n "_" $1 }') "${name}_wifi"; do
      ip netns del "$ns" 2>/dev/null || true
    done
    ;;
  *) die "usage: $0 up NAME PER_TEAM LOSS_IN [LOSS_OUT] | loss NAME LOSS_IN [LOSS_OUT] | plan PER_TEAM | down NAME" ;;
esac
