#!/usr/bin/env bash
# Starts or stops the Xvfb server that the GLX tests use: xvfb.sh start|stop DISPLAY
set -u
action=$1 display=$2
pidfile="/tmp/xvfb-test${display//:/-}.pid"
case "$action" in
  start)
    if [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2>/dev/null; then exit 0; fi
    command -v Xvfb >/dev/null || { echo "xvfb.sh: error: Xvfb not installed (apt-get install xvfb)" >&2; exit 1; }
    Xvfb "$display" -screen 0 640x480x24 -nolisten tcp >/dev/null 2>&1 &
    echo $! >"$pidfile"
    for _ in $(seq 50); do
      [ -e "/tmp/.X11-unix/X${display#:}" ] && exit 0
      sleep 0.1
    done
    echo "xvfb.sh: error: Xvfb $display did not start" >&2; exit 1 ;;
  stop)
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
    rm -f "$pidfile"; exit 0 ;;
esac
echo "usage: xvfb.sh start|stop DISPLAY" >&2; exit 2
