#!/usr/bin/env bash
# Makes the DDS Security files of one or more teams (docs/security.md): a CA
# (identity CA and permissions CA in one), an identity (certificate + private
# key + signed permissions) per robot, for the referee, the simulator and the
# tools, and the signed governance document, for Fast DDS 2.9's builtin
# plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC).
#
#   deploy/security/make-pki.sh --out DIR [--team NAME]... [--robots LIST]
#       [--days N] [--domains MIN-MAX] [--key ec|rsa] [--replay]
#
# DIR must not exist or be empty: the script never overwrites a PKI (a new CA
# would lock out every robot that holds the old one). What it writes:
#   DIR/ca.pem                         the CA's certificate (identity_ca, permissions_ca)
#   DIR/governance.xml, governance.p7s the domain rules and their signed copy
#   DIR/identities/NAME/cert.pem       NAME's certificate, signed by the CA
#   DIR/identities/NAME/key.pem        NAME's private key (mode 600)
#   DIR/identities/NAME/permissions.xml, permissions.p7s   what NAME may read and write
#   DIR/private/ca.key                 the CA's key: keep it off the robots
# Identities: robot-TEAM-N for each team and robot number, referee, simulator,
# tools (reads everything: petrel-record, petrel-view, petrel-bus listen) and,
# with --replay, replay (writes everything: petrel-replay on a lab domain).
set -euo pipefail

usage() {
  sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'
  exit "${1:-2}"
}
die() {
  echo "make-pki: $*" >&2
  exit 2
}

out=
teams=()
robots="0-5"
days=365
domains="0-232"
key_type=ec
replay=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --team) teams+=("${2:?--team needs a name}"); shift 2 ;;
    --robots) robots=${2:?--robots needs a list}; shift 2 ;;
    --days) days=${2:?--days needs a number}; shift 2 ;;
    --domains) domains=${2:?--domains needs MIN-MAX}; shift 2 ;;
    --key) key_type=${2:?--key needs ec or rsa}; shift 2 ;;
    --replay) replay=1; shift ;;
    -h | --help) usage 0 ;;
    *) die "unknown argument '$1' (expected --out, --team, --robots, --days, --domains, --key, --replay; --help says more)" ;;
  esac
done
[ -n "$out" ] || die "--out DIR is required"
[ ${#teams[@]} -gt 0 ] || teams=(cyan magenta)
command -v openssl > /dev/null || die "openssl not found (apt-get install openssl)"

# Team names become partition names and fnmatch patterns: no wildcards.
for t in "${teams[@]}"; do
  [[ "$t" =~ ^[A-Za-z0-9_-]{1,31}$ ]] ||
    die "--team '$t': expected 1..31 letters, digits, '_' or '-' (it is a partition name)"
done
[[ "$days" =~ ^[1-9][0-9]{0,4}$ ]] || die "--days '$days': expected a whole number of days, 1..99999"
[[ "$domains" =~ ^([0-9]+)-([0-9]+)$ ]] || die "--domains '$domains': expected MIN-MAX, e.g. 0-232"
dmin=${BASH_REMATCH[1]}
dmax=${BASH_REMATCH[2]}
[ "$dmin" -le "$dmax" ] && [ "$dmax" -le 232 ] ||
  die "--domains '$domains': expected 0 <= MIN <= MAX <= 232 (Fast DDS's domain ids)"
case "$key_type" in
  ec) key_args=(-algorithm EC -pkeyopt ec_paramgen_curve:prime256v1) ;;
  rsa) key_args=(-algorithm RSA -pkeyopt rsa_keygen_bits:2048) ;;
  *) die "--key '$key_type': expected ec (prime256v1) or rsa (2048 bits), the two PKI-DH accepts" ;;
esac

# Robot numbers: "0-5", "1,2,3" or a mix ("0,2-4").
numbers=()
IFS=',' read -r -a parts <<< "$robots"
for p in "${parts[@]}"; do
  if [[ "$p" =~ ^([0-9]+)-([0-9]+)$ ]]; then
    for ((n = BASH_REMATCH[1]; n <= BASH_REMATCH[2]; ++n)); do numbers+=("$n"); done
  elif [[ "$p" =~ ^[0-9]+$ ]]; then
    numbers+=("$p")
  else
    die "--robots '$robots': expected numbers and ranges, e.g. 0-5 or 1,2,4"
  fi
done
[ ${#numbers[@]} -gt 0 ] || die "--robots '$robots' names no robot"
for n in "${numbers[@]}"; do
  [ "$n" -le 255 ] || die "--robots: robot number $n is outside 0..255"
done

if [ -e "$out" ] && [ -n "$(ls -A "$out" 2> /dev/null)" ]; then
  die "$out already exists and is not empty: refusing to overwrite a PKI (remove it, or choose another --out)"
fi
# Made beside DIR and renamed at the end: a failed run leaves nothing behind.
target=$out
mkdir -p "$(dirname "$target")"
target=$(cd "$(dirname "$target")" && pwd)/$(basename "$target")
work=$(mktemp -d "$(dirname "$target")/.make-pki.XXXXXX")
trap 'rm -rf "$work"' EXIT
out=$work/pki
mkdir -p "$out/identities" "$out/private"
chmod 700 "$out/private"

# Validity of certificates and permissions: from now (minus an hour, for robots
# whose clocks lag) for --days.
not_before=$(date -u -d '-1 hour' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
org="Petrel ${teams[*]}"

newkey() { openssl genpkey "${key_args[@]}" -out "$1" 2> /dev/null && chmod 600 "$1"; }

#------------------------------------------------------------------- the CA
newkey "$out/private/ca.key"
openssl req -x509 -new -key "$out/private/ca.key" -sha256 -days "$days" \
  -subj "/O=$org/CN=$org CA" \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
  -out "$out/ca.pem"

cat > "$work/leaf.ext" << 'EOF'
basicConstraints=critical,CA:FALSE
keyUsage=critical,digitalSignature,keyAgreement
EOF

sign() { # sign SOURCE.xml TARGET.p7s: S/MIME, text/plain, as Access-Permissions verifies it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$out/ca.pem" -inkey "$out/private/ca.key"
}

#----------------------------------------------------------------- governance
# Topic protection: the referee's topics (RefereeCommand, BallPlacement) are
# encrypted with origin authentication, so no reader of them can forge one;
# every other topic is encrypted at submessage level (payload, heartbeats and
# acknowledgements in one AES-GCM pass: data_protection NONE would otherwise
# encrypt the payload a second time). docs/security.md says why.
topic_rule() { # topic_rule EXPRESSION METADATA_KIND
  cat << EOF
        <topic_rule>
          <topic_expression>$1</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$2</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
EOF
}
{
  cat << EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- Petrel's DDS Security governance (deploy/security/make-pki.sh; docs/security.md) -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>$dmin</min><max>$dmax</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
EOF
  topic_rule petrel/RefereeCommand ENCRYPT_WITH_ORIGIN_AUTHENTICATION
  topic_rule petrel/BallPlacement ENCRYPT_WITH_ORIGIN_AUTHENTICATION
  topic_rule 'petrel/*' ENCRYPT
  cat << EOF
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} > "$out/governance.xml"
sign "$out/governance.xml" "$out/governance.p7s"

#---------------------------------------------------------------- identities
# Each allow rule has one criterion: Access-Permissions takes, per direction,
# the first rule naming the topic and checks the endpoint's partitions against
# all of that rule's criteria, so one criterion per rule keeps a topic tied to
# its own partitions.
rule() { # rule publish|subscribe "TOPIC..." "PARTITION..."
  local - topic partition
  set -f # the lists hold fnmatch patterns ('*'): no file name expansion
  echo "      <allow_rule>"
  echo "        <domains><id_range><min>$dmin</min><max>$dmax</max></id_range></domains>"
  echo "        <$1>"
  echo "          <topics>"
  for topic in $2; do echo "            <topic>$topic</topic>"; done
  echo "          </topics>"
  echo "          <partitions>"
  for partition in $3; do echo "            <partition>$partition</partition>"; done
  echo "          </partitions>"
  echo "        </$1>"
  echo "      </allow_rule>"
}

# The DDS topic names (comms/src/topics.cpp).
team_topics="petrel/WorldInfo petrel/Commitment petrel/NetState"
command_topics="petrel/WheelVelocityCommand petrel/KickerCommand petrel/BallHandlerCommand petrel/SimTickDone"
reading_topics="petrel/Odometry petrel/CameraFrame petrel/CameraDetections"
all_team_partitions=$(for t in "${teams[@]}"; do printf 'petrel/team/%s ' "$t"; done)
all_device_partitions=$(for t in "${teams[@]}"; do printf 'petrel/robot/%s/* ' "$t"; done)

identity() { # identity NAME RULES: key, certificate, permissions of NAME
  local name=$1 rules=$2 dir="$out/identities/$1"
  mkdir -p "$dir"
  newkey "$dir/key.pem"
  openssl req -new -key "$dir/key.pem" -subj "/O=$org/CN=$name" -out "$work/$name.csr"
  openssl x509 -req -in "$work/$name.csr" -CA "$out/ca.pem" -CAkey "$out/private/ca.key" \
    -set_serial "0x$(openssl rand -hex 16)" -days "$days" -sha256 \
    -extfile "$work/leaf.ext" -out "$dir/cert.pem" 2> /dev/null
  local subject
  subject=$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  cat > "$dir/permissions.xml" << EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- What $name may read and write (deploy/security/make-pki.sh; docs/security.md) -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
$rules
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
}

for t in "${teams[@]}"; do
  for n in "${numbers[@]}"; do
    identity "robot-$t-$n" "$(
      rule publish "$team_topics" "petrel/team/$t"
      rule subscribe "$team_topics" "petrel/team/$t"
      rule publish "$command_topics" "petrel/robot/$t/$n"
      rule subscribe "$reading_topics" "petrel/robot/$t/$n"
      rule subscribe petrel/RefereeCommand petrel/referee
      rule subscribe petrel/SimClock petrel/sim
    )"
  done
done
# The referee bridge, and the automatic referee of simulated matches (it has
# the ball placed and watches the truth).
identity referee "$(
  rule publish petrel/RefereeCommand petrel/referee
  rule publish petrel/BallPlacement petrel/sim
  rule subscribe petrel/WorldInfo "$all_team_partitions"
  rule subscribe "petrel/SimClock petrel/GroundTruth" petrel/sim
)"
identity simulator "$(
  rule publish "petrel/SimClock petrel/GroundTruth" petrel/sim
  rule publish "$reading_topics" "$all_device_partitions"
  rule subscribe "$command_topics" "$all_device_partitions"
  rule subscribe petrel/BallPlacement petrel/sim
)"
identity tools "$(rule subscribe '*' '*')"
if [ "$replay" = 1 ]; then
  identity replay "$(
    rule publish '*' '*'
    rule subscribe '*' '*'
  )"
fi

names=$(ls "$out/identities" | tr '\n' ' ')
[ -d "$target" ] && rmdir "$target"
mv "$out" "$target"
echo "make-pki: $target: CA, governance and identities $names"
echo "make-pki: copy $target without private/ to each host; keep private/ca.key offline"
