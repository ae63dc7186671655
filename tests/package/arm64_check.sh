#!/bin/sh
# Runs inside an amd64 container with the arm64 depthcap packages installed (arm64 a
# foreign architecture; tools/package-tests arm64): their binaries under
# qemu-aarch64-static -L / (the arm64 loader and libraries the packages pulled in).
#   depthcap devices lists the virtual camera driver; a database takes the packaged
#   joint model (depthcap-joint-model, Architecture: all); depthcapd --check-config
#   accepts the shipped configuration; depthcapd, as user depthcap, streams the
#   virtual camera to oscdump on 127.0.0.1 for a few frames and stops by itself.
set -eu
fail() { echo "FAIL: $*" >&2; exit 1; }
. "$(dirname "$0")/stream_check.sh"
q() { qemu-aarch64-static -L / "$@"; }

for p in depthcap depthcap-virtualcam; do
    a=$(dpkg-query -W -f='${Architecture}' "$p")
    [ "$a" = arm64 ] || fail "$p is $a, not arm64"
done
file_arch=$(od -An -tx1 -j18 -N2 /usr/bin/depthcapd | tr -d ' ')
[ "$file_arch" = b700 ] || fail "/usr/bin/depthcapd is not an aarch64 ELF (e_machine $file_arch)"
echo "ok: depthcap and depthcap-virtualcam are arm64, depthcapd is aarch64"

q /usr/bin/depthcap devices >/tmp/devices.txt 2>&1 || fail "depthcap devices: $(cat /tmp/devices.txt)"
grep -q 'aarch64-linux-gnu/OpenNI2/Drivers' /tmp/devices.txt || fail "not the arm64 drivers folder: $(cat /tmp/devices.txt)"
grep -q libDepthcapVirtual.so.0 /tmp/devices.txt || fail "no virtual camera driver: $(cat /tmp/devices.txt)"
grep -q 'uri: depthcap-virtual://' /tmp/devices.txt || fail "OpenNI2 lists no virtual camera device: $(cat /tmp/devices.txt)"
echo "ok: depthcap devices (arm64) lists libDepthcapVirtual.so.0 and its device"

model=/usr/share/depthcap/joint-model.model
q /usr/bin/depthcap db create /tmp/learned.db --joint-model "$model" >/tmp/db.txt 2>&1 || fail "db create --joint-model: $(cat /tmp/db.txt)"
q /usr/bin/depthcap db info /tmp/learned.db | grep -q 'joint_model: [0-9a-f]\{16\}' || fail "db info names no joint model"
echo "ok: a database with the packaged joint model (arm64)"

q /usr/bin/depthcapd --check-config /etc/depthcap/depthcap.toml || fail "depthcapd --check-config"
echo "ok: depthcapd --check-config /etc/depthcap/depthcap.toml (arm64)"

stream_to_oscdump "depthcapd (arm64)" qemu-aarch64-static -L / /usr/bin/depthcapd \
    --config /etc/depthcap/depthcap.toml --set 'camera.uri=depthcap-virtual://synthetic?motion=squat&distance=3000' \
    --frames 30
grep -q 'no motion database' /tmp/daemon.txt || fail "the log does not say there is no database"
echo "ok: depthcapd (arm64, user depthcap) streamed $joints joint messages, no database"
