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

port=$(( 20000 + $$ % 20000 ))
run=/tmp/depthcapd-run
install -d -o depthcap -g depthcap "$run"
oscdump -L "$port" >/tmp/osc.txt 2>&1 &
dump=$!
trap 'kill $dump 2>/dev/null || true' EXIT
sleep 1
runuser -u depthcap -- qemu-aarch64-static -L / /usr/bin/depthcapd --config /etc/depthcap/depthcap.toml \
    --set 'camera.uri=depthcap-virtual://synthetic?motion=squat&distance=3000' \
    --set "target.0.port=$port" --runtime-dir "$run" --frames 30 >/tmp/daemon.txt 2>&1 ||
    fail "depthcapd (arm64): $(cat /tmp/daemon.txt)"
i=0
while [ $i -lt 20 ] && ! grep -q '/joint/' /tmp/osc.txt; do sleep 0.25; i=$((i + 1)); done
grep -q '/depthcap/user/[0-9]*/joint/' /tmp/osc.txt || fail "oscdump got no joints: $(head -c 2000 /tmp/osc.txt)"
grep -q 'no motion database' /tmp/daemon.txt || fail "the log does not say there is no database"
echo "ok: depthcapd (arm64, user depthcap) streamed $(grep -c '/joint/' /tmp/osc.txt) joint messages, no database"
