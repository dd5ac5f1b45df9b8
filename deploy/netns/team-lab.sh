#!/usr/bin/env bash
# A team's radio in network namespaces: N robot namespaces and a hub, joined
# by a bridge in the hub; every packet a robot receives from another robot is
# dropped with probability LOSS percent (nftables "numgen random", in the
# receiver's namespace: each packet crosses one drop, whichever way it goes;
# discovery, heartbeats, ACKNACKs and data alike). Traffic from the hub (the
# simulated world's devices, a referee box, a recorder) is not dropped.
#
#   deploy/netns/team-lab.sh up   NAME N LOSS_PERCENT   # e.g. up lab 5 30
#   ip netns exec NAME_hub simworld --transport udp ...
#   ip netns exec NAME_1   petrel-robot --sim --transport udp ...
#   deploy/netns/team-lab.sh loss NAME LOSS_PERCENT      # change the loss in place
#   deploy/netns/team-lab.sh down NAME
#
# Robot k is 10.78.0.k, the hub 10.78.0.254 (/24); multicast (SPDP) is routed
# on the link, so Fast DDS's simple discovery works with --transport udp.
# Needs root (CAP_NET_ADMIN); this kernel has no sch_netem, hence nftables.
# Names are kept short: a veth name is at most 15 characters.
set -euo pipefail
action=${1:?up|loss|down}
name=${2:?namespace prefix}
hub="${name}_hub"
hub_ip=10.78.0.254

die() {
  echo "team-lab: $*" >&2
  exit 2
}

check_loss() {
  [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -le 100 ] || die "LOSS_PERCENT must be 0..100, got '$1'"
}

set_loss() {  # namespace, percent
  ip netns exec "$1" nft flush chain inet petrel_loss input
  if [ "$2" -gt 0 ]; then
    ip netns exec "$1" nft add rule inet petrel_loss input \
      iifname "v$1" ip saddr != "$hub_ip" meta l4proto udp numgen random mod 100 \< "$2" drop
  fi
}

robots() {  # the robot namespaces of $name, in order
  ip netns list | awk '{ print $1 }' | grep -E "^${name}_[0-9]+$" | sort -t_ -k2 -n
}

case "$action" in
  up)
    n=${3:?number of robots}
    loss=${4:?loss percent}
    [[ "$n" =~ ^[0-9]+$ ]] && [ "$n" -ge 1 ] && [ "$n" -le 200 ] || die "N must be 1..200, got '$n'"
    check_loss "$loss"
    [ ${#name} -le 8 ] || die "NAME must have at most 8 characters (veth names), got '$name'"
    ip netns list | grep -q "^${hub}\b" && die "$hub exists: run '$0 down $name' first"
    ip netns add "$hub"
    ip -n "$hub" link set lo up
    ip -n "$hub" link add br0 type bridge
    ip -n "$hub" addr add "$hub_ip/24" dev br0
    ip -n "$hub" link set br0 up
    ip -n "$hub" route add 224.0.0.0/4 dev br0
    for k in $(seq 1 "$n"); do
      ns="${name}_$k"
      ip netns add "$ns"
      # v<ns> inside the robot, h<ns> on the hub's bridge
      ip link add "v$ns" netns "$ns" type veth peer name "h$ns" netns "$hub"
      ip -n "$hub" link set "h$ns" master br0
      ip -n "$hub" link set "h$ns" up
      ip -n "$ns" link set lo up
      ip -n "$ns" addr add "10.78.0.$k/24" dev "v$ns"
      ip -n "$ns" link set "v$ns" up
      ip -n "$ns" route add 224.0.0.0/4 dev "v$ns"
      ip netns exec "$ns" nft add table inet petrel_loss
      ip netns exec "$ns" nft add chain inet petrel_loss input \
        '{ type filter hook input priority 0; policy accept; }'
      set_loss "$ns" "$loss"
    done
    echo "team lab up: $n robots ${name}_1..${name}_$n (10.78.0.1..$n), hub $hub ($hub_ip);" \
      "${loss}% of robot-to-robot UDP dropped at the receiver"
    ;;
  loss)
    loss=${3:?loss percent}
    check_loss "$loss"
    list=$(robots)
    [ -n "$list" ] || die "no lab named $name (run '$0 up $name N LOSS' first)"
    for ns in $list; do set_loss "$ns" "$loss"; done
    echo "team lab $name: ${loss}% loss"
    ;;
  down)
    for ns in $(robots) "$hub"; do ip netns del "$ns" 2>/dev/null || true; done
    ;;
  *) die "usage: $0 up NAME N LOSS_PERCENT | loss NAME LOSS_PERCENT | down NAME" ;;
esac
