#!/bin/sh
# Runs inside a booted container (systemd-nspawn -b, tools/package-tests boot) where
# the depthcap packages are installed and /etc/depthcap/depthcap.toml names the
# virtual camera. Checks what a technician would, with bounded waits:
#   depthcapd reaches active (running) by itself, as user depthcap, STATUS= shows a
#   frame rate and that there is no database; depthcap-sync push to
#   /var/lib/depthcap/ + systemctl reload loads a database (the identity file
#   names it), a second push + reload swaps it; systemctl stop is clean. Then with
#   camera.uri naming a camera that is not there (freenect://0, no Kinect): the
#   service is active (running) all the same, STATUS= says it waits for the camera,
#   the log says so once, and it is neither restarted nor killed by the watchdog
#   (WatchdogSec=10) for 15 s; systemctl stop is clean again.
# Writes its lines to the console and /var/log/depthcap-boot-check.txt; the last
# line is "boot-check: PASS" or "boot-check: FAIL: why".
set -u
result=/var/log/depthcap-boot-check.txt
: >"$result"
say() { echo "$*" | tee -a "$result"; }
fail() {
    say "boot-check: details:"
    systemctl status depthcapd --no-pager 2>&1 | tee -a "$result"
    journalctl -u depthcapd --no-pager -n 30 2>&1 | tee -a "$result"
    say "boot-check: FAIL: $*"
    exit 1
}
prop() { systemctl show -p "$1" --value depthcapd.service; }
# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND every 0.5 s.
wait_for() {
    limit=$1 what=$2
    shift 2
    i=0
    while [ "$i" -lt $((limit * 2)) ]; do
        "$@" >/dev/null 2>&1 && return 0
        sleep 0.5
        i=$((i + 1))
    done
    fail "$what: not within $limit s"
}
is_running() { [ "$(prop ActiveState)/$(prop SubState)" = active/running ]; }
has_fps() { prop StatusText | grep -Eq '([1-9][0-9]*|0)\.[0-9] fps' && ! prop StatusText | grep -q ' 0\.0 fps'; }
identity_is() { [ "$(cat /run/depthcapd/database.identity 2>/dev/null)" = "$1" ]; }
db_identity() { depthcap db info "$1" | sed -n 's/^identity: //p'; }

wait_for 90 "depthcapd active (running)" is_running
say "ok: depthcapd is active (running), enabled: $(systemctl is-enabled depthcapd)"
user=$(ps -o user= -p "$(prop MainPID)")
[ "$user" = depthcap ] || fail "depthcapd runs as '$user', not depthcap"
say "ok: depthcapd runs as user depthcap"
wait_for 30 "a frame rate in STATUS=" has_fps
say "ok: STATUS=$(prop StatusText)"
prop StatusText | grep -q 'no motion database' || fail "STATUS= does not say that there is no database"
journalctl -u depthcapd --no-pager | grep -q 'no motion database at /var/lib/depthcap/motions.db' ||
    fail "the log does not say that there is no database"
[ ! -e /run/depthcapd/database.identity ] || fail "an identity file without a database"
say "ok: no database: live skeleton, said in STATUS= and the log"

work=$(mktemp -d)
depthcap db enroll "$work/first.db" --synthetic squat,high_wave >/dev/null || fail "depthcap db enroll first.db"
depthcap db enroll "$work/second.db" --synthetic squat,high_wave,punch >/dev/null || fail "depthcap db enroll second.db"
for db in first second; do
    id=$(db_identity "$work/$db.db")
    [ -n "$id" ] || fail "no identity for $db.db"
    depthcap-sync push "$work/$db.db" /var/lib/depthcap/ >"$work/push.txt" 2>&1 ||
        fail "depthcap-sync push $db.db: $(cat "$work/push.txt")"
    say "$(cat "$work/push.txt")"
    systemctl reload depthcapd || fail "systemctl reload depthcapd"
    wait_for 60 "identity $id in /run/depthcapd/database.identity" identity_is "$id"
    is_running || fail "not running after the reload"
    say "ok: push + reload: /run/depthcapd/database.identity is $id ($db.db)"
done

systemctl stop depthcapd || fail "systemctl stop depthcapd"
state=$(prop ActiveState) res=$(prop Result) code=$(prop ExecMainStatus)
[ "$state" = inactive ] && [ "$res" = success ] && [ "$code" = 0 ] ||
    fail "after stop: ActiveState=$state Result=$res ExecMainStatus=$code"
say "ok: systemctl stop: inactive, Result=success, exit status 0"

# No camera: a fresh appliance whose Kinect is not plugged in.
config=/etc/depthcap/depthcap.toml
sed -i 's|^uri = .*|uri = "freenect://0"|' "$config" && grep -q '^uri = "freenect://0"$' "$config" ||
    fail "cannot set camera.uri in $config"
since=$(date '+%Y-%m-%d %H:%M:%S')
systemctl start depthcapd || fail "systemctl start depthcapd without a camera"
waiting() { prop StatusText | grep -q '^waiting for camera (freenect://0): '; }
wait_for 30 "STATUS= waiting for camera (freenect://0)" waiting
[ "$(systemctl is-active depthcapd)" = active ] || fail "without a camera: is-active says $(systemctl is-active depthcapd)"
is_running || fail "without a camera: not active (running)"
pid=$(prop MainPID) restarts=$(prop NRestarts)
sleep 15
[ "$(prop MainPID)" = "$pid" ] && [ "$(prop NRestarts)" = "$restarts" ] && is_running ||
    fail "without a camera the service was restarted (MainPID $pid -> $(prop MainPID), NRestarts $restarts -> $(prop NRestarts))"
told=$(journalctl -u depthcapd --since "$since" --no-pager | grep -c 'waiting for camera (freenect://0)')
[ "$told" = 1 ] || fail "the wait for the camera is logged $told times, not once"
say "ok: no camera: is-active active, running for 15 s without a restart, STATUS=$(prop StatusText)"
systemctl stop depthcapd || fail "systemctl stop depthcapd (no camera)"
[ "$(prop Result)" = success ] && [ "$(prop ExecMainStatus)" = 0 ] ||
    fail "after stop without a camera: Result=$(prop Result) ExecMainStatus=$(prop ExecMainStatus)"
say "ok: systemctl stop without a camera: Result=success, exit status 0"
say "boot-check: PASS"
