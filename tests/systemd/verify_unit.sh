#!/bin/sh
# Checks the service files with systemd's own tools (one ctest test per mode):
#
#   verify_unit.sh unit UNIT_FILE [EXECUTABLE]
#       `systemd-analyze verify` on a copy of the unit whose ExecStart= runs
#       EXECUTABLE (default /bin/true; the depthcapd the generated unit names, under
#       the install prefix, need not be installed here). Fails on any line naming the unit. Then proves the check can
#       fail: deliberately broken copies (a misspelt key, a bad Type=, a relative
#       ExecStart=) must each draw a complaint naming them.
#   verify_unit.sh sysusers SYSUSERS_FILE
#       systemd-sysusers creates the user and group in an empty root of our own.
#
# systemd-analyze in a container also complains about things that are not the unit
# (no running systemd, no D-Bus, missing /etc/systemd): only lines naming the unit
# count. Exit 77 (skipped) when the tool is not installed.
set -u
mode=$1
file=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/depthcap-verify-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

if [ "$mode" = sysusers ]; then
    command -v systemd-sysusers >/dev/null 2>&1 || { echo "SKIPPED: systemd-sysusers not installed (tools/deps installs systemd)"; exit 77; }
    mkdir -p "$tmp/root/etc"
    systemd-sysusers --root="$tmp/root" "$file" || { echo "FAIL: systemd-sysusers refused $file"; exit 1; }
    grep -q '^depthcap:' "$tmp/root/etc/passwd" || { echo "FAIL: no depthcap user"; exit 1; }
    grep -q '^depthcap:' "$tmp/root/etc/group" || { echo "FAIL: no depthcap group"; exit 1; }
    echo "OK: $file creates user and group depthcap"
    exit 0
fi

command -v systemd-analyze >/dev/null 2>&1 || { echo "SKIPPED: systemd-analyze not installed (tools/deps installs systemd)"; exit 77; }
exe=${3:-/bin/true}
[ -x "$exe" ] || { echo "FAIL: $exe is not an executable to stand in for depthcapd"; exit 1; }

# verify_copy NAME SED_SCRIPT: writes the unit as $tmp/NAME/depthcapd.service with
# the ExecStart substitution and SED_SCRIPT applied, prints the complaints naming it.
verify_copy() {
    mkdir -p "$tmp/$1"
    unit="$tmp/$1/depthcapd.service"
    sed -e "s|^ExecStart=[^ ]*|ExecStart=$exe|" -e "$2" "$file" >"$unit"
    systemd-analyze verify "$unit" 2>&1 | grep -F "depthcapd.service"
}

grep -q '^ExecStart=/' "$file" || { echo "FAIL: no absolute ExecStart= line in $file"; exit 1; }
complaints=$(verify_copy good '')
if [ -n "$complaints" ]; then
    echo "FAIL: systemd-analyze verify complains about $file:"
    echo "$complaints"
    exit 1
fi
echo "OK: systemd-analyze verify has nothing to say about $file"

# The check must be able to fail: each broken copy must be named.
for broken in 's|^WatchdogSec=|WatchdogSek=|' 's|^Type=notify|Type=notfiy|' \
              "s|^ExecStart=$exe|ExecStart=depthcapd|"; do
    complaints=$(verify_copy broken "$broken")
    if [ -z "$complaints" ]; then
        echo "FAIL: a broken copy ($broken) drew no complaint: this check could not fail"
        exit 1
    fi
    echo "OK: broken copy ($broken) is caught: $(echo "$complaints" | head -n 1)"
done
exit 0
