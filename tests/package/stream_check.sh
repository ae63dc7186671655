# Sourced by the package checks that run inside containers (arm64_check.sh,
# upgrade_check.sh; tools/package-tests installs it beside them): depthcapd, as user
# depthcap, streaming to oscdump on 127.0.0.1. Needs fail() defined by the caller.
#
#   stream_to_oscdump LABEL DEPTHCAPD [ARG...]
#
# Runs DEPTHCAPD ARG... (a depthcapd command line ending in --frames N) as user
# depthcap with target 0 sent to an oscdump listening on 127.0.0.1 and a runtime
# folder of its own; fails (naming LABEL) unless it exits 0 and oscdump got joint
# messages within 5 s after. The daemon's output: /tmp/daemon.txt; what oscdump got:
# /tmp/osc.txt; $joints: how many joint messages.
stream_to_oscdump() {
    label=$1
    shift
    port=$(( 20000 + $$ % 20000 ))
    run=/tmp/depthcapd-run
    install -d -o depthcap -g depthcap "$run"
    oscdump -L "$port" >/tmp/osc.txt 2>&1 &
    dump=$!
    trap 'kill $dump 2>/dev/null || true' EXIT
    sleep 1
    runuser -u depthcap -- "$@" --set "target.0.port=$port" --runtime-dir "$run" >/tmp/daemon.txt 2>&1 ||
        fail "$label: $(cat /tmp/daemon.txt)"
    i=0
    while [ $i -lt 20 ] && ! grep -q '/joint/' /tmp/osc.txt; do sleep 0.25; i=$((i + 1)); done
    grep -q '/depthcap/user/[0-9]*/joint/' /tmp/osc.txt || fail "oscdump got no joints: $(head -c 2000 /tmp/osc.txt)"
    joints=$(grep -c '/joint/' /tmp/osc.txt)
}
