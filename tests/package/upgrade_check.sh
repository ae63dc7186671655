#!/bin/sh
# Runs inside an amd64 container (tools/package-tests upgrade) where the previous
# release's packages were installed, a motion database enrolled into
# /var/lib/depthcap/motions.db by that release's depthcap, the configuration's camera
# set to the virtual one as a technician would, and then this release's packages
# installed over them (the technician's configuration kept, as dpkg's "N" answer).
#
#   upgrade_check.sh VERSION IDENTITY
#
# VERSION: this release's; IDENTITY: the database's identity before the upgrade.
# Checks: the packages are VERSION; the configuration kept the technician's camera and
# this depthcapd accepts it; the older database verifies and keeps its identity;
# depthcapd, as user depthcap, opens it and streams to oscdump on 127.0.0.1.
set -eu
fail() { echo "FAIL: $*" >&2; exit 1; }
. "$(dirname "$0")/stream_check.sh"
[ $# -eq 2 ] || fail "usage: upgrade_check.sh VERSION IDENTITY"
version=$1
identity=$2
db=/var/lib/depthcap/motions.db

for p in depthcap depthcap-virtualcam; do
    v=$(dpkg-query -W -f='${Version}' "$p")
    [ "$v" = "$version" ] || fail "$p is $v after the upgrade, not $version"
done
echo "ok: depthcap and depthcap-virtualcam upgraded to $version"

grep -q '^uri = "depthcap-virtual://' /etc/depthcap/depthcap.toml ||
    fail "the technician's camera.uri is gone: $(grep '^uri' /etc/depthcap/depthcap.toml)"
depthcapd --check-config /etc/depthcap/depthcap.toml || fail "depthcapd --check-config on the kept configuration"
echo "ok: the kept configuration (the technician's camera) passes depthcapd --check-config"

depthcap db verify "$db" >/tmp/verify.txt 2>&1 || fail "db verify: $(cat /tmp/verify.txt)"
depthcap db info "$db" >/tmp/info.txt 2>&1 || fail "db info: $(cat /tmp/info.txt)"
grep -qx "identity: $identity" /tmp/info.txt || fail "the identity changed: $(cat /tmp/info.txt)"
echo "ok: the previous release's database verifies, identity $identity ($(grep '^schema_version' /tmp/info.txt))"

stream_to_oscdump depthcapd depthcapd --config /etc/depthcap/depthcap.toml --frames 60
grep -q "database $db: identity $identity" /tmp/daemon.txt ||
    fail "the daemon's log names no database of identity $identity: $(cat /tmp/daemon.txt)"
echo "ok: depthcapd (user depthcap) opened the upgraded database and streamed $joints joint messages"
echo "upgrade-check: PASS"
