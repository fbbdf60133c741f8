#!/bin/sh
# rampart's entry point on a bare Debian 12 machine: `sh make.sh demo` and
# `sh make.sh test` are `make demo` and `make test`, with `make` itself
# installed first when the machine has none (debootstrap's minbase, a
# fresh container). Every argument is handed to make unchanged.
set -e
cd "$(dirname "$0")"
if ! command -v make >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    sudo=""
  elif command -v sudo >/dev/null 2>&1; then
    sudo="sudo"
  else
    echo "make.sh: make is not installed; run this as root, or with sudo installed" >&2
    exit 2
  fi
  echo "make.sh: installing make (apt)"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends make
fi
exec make "$@"
