#!/usr/bin/env bash
# One entry point that sets itself up: Debian packages, a virtual environment, the project.
#
#   bash run.sh matrix [ARGS]   the conformance matrix (python -m conformance run ARGS): report/index.html
#   bash run.sh test [ARGS]     the test suite (pytest ARGS)
#   bash run.sh bench [ARGS]    timings (python -m conformance bench ARGS): report/bench.json
#   bash run.sh clients [ARGS]  PyOpenGL-Demo's GLUT programs on softrender and Mesa: report/clients.html
#   bash run.sh replay ARGS     python -m conformance replay ARGS
#   bash run.sh setup           only the set-up
#
# The set-up is idempotent and quick once done: packages are installed only when missing (needs
# root, or sudo), .venv is created only when absent, and pip runs again only when pyproject.toml
# has changed since the last install.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"

# What Mesa needs at run time (kept in step with reference/mesa.py DEBIAN_PACKAGES), and Python.
BASE_PACKAGES=(python3 python3-venv
               libosmesa6 libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0 libgl1 libglu1-mesa libglut3.12)
# The report test opens the HTML report in a headless browser; the GLUT test compares with
# freeglut on Xvfb; the apitrace test builds a freeglut program and traces it and a PyOpenGL one.
TEST_PACKAGES=(chromium fonts-liberation xvfb apitrace gcc freeglut3-dev)

VENV=.venv
STAMP="$VENV/.softrender-setup"

log() { printf 'run.sh: %s\n' "$*" >&2; }

missing_packages() {
    local pkg
    for pkg in "$@"; do
        if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
            printf '%s\n' "$pkg"
        fi
    done
}

install_packages() {
    local missing
    mapfile -t missing < <(missing_packages "$@")
    [ "${#missing[@]}" -eq 0 ] && return 0
    if ! command -v apt-get >/dev/null 2>&1; then
        log "missing packages ${missing[*]}, and no apt-get to install them; install them by hand"
        return 1
    fi
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            log "missing packages ${missing[*]}; run as root or install them by hand"
            return 1
        fi
    fi
    log "installing ${missing[*]}"
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

setup_venv() {
    if [ ! -x "$VENV/bin/python" ]; then
        log "creating $VENV"
        python3 -m venv "$VENV"
    fi
    local want
    want="$(sha256sum pyproject.toml | cut -d' ' -f1)"
    if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$want" ]; then
        log "installing the project and its dependencies into $VENV"
        "$VENV/bin/python" -m pip install -q --disable-pip-version-check -e '.[conformance,test]'
        printf '%s\n' "$want" > "$STAMP"
    fi
}

# The real-client suite's programs (python -m conformance clients): PyOpenGL-Demo's sdist from PyPI,
# extracted once into .cache (not in git). Without it the suite reports them as not available.
DEMO=PyOpenGL-Demo-3.1.1
DEMO_CACHE=.cache/pyopengl-demo

fetch_demo() {
    [ -d "$DEMO_CACHE/$DEMO/OpenGL_Demo" ] && return 0
    log "fetching $DEMO (pyopengl-demo==3.1.1) into $DEMO_CACHE"
    mkdir -p "$DEMO_CACHE"
    if ! "$VENV/bin/python" -m pip download -q --disable-pip-version-check --no-deps --no-binary :all: \
            -d "$DEMO_CACHE" pyopengl-demo==3.1.1 >&2 \
       || ! tar -xzf "$DEMO_CACHE/$DEMO.tar.gz" -C "$DEMO_CACHE"; then
        log "could not fetch $DEMO from PyPI; the real-client programs will be reported as not available"
        rm -rf "${DEMO_CACHE:?}/$DEMO"
    fi
    return 0
}

setup() {
    install_packages "${BASE_PACKAGES[@]}" "$@"
    setup_venv
    fetch_demo
}

command="${1:-}"
[ $# -gt 0 ] && shift
case "$command" in
    matrix) setup; exec "$VENV/bin/python" -m conformance run "$@" ;;
    test)   setup "${TEST_PACKAGES[@]}"; exec "$VENV/bin/python" -m pytest -rs "$@" ;;
    clients) setup; exec "$VENV/bin/python" -m conformance clients "$@" ;;
    bench)  setup; exec "$VENV/bin/python" -m conformance bench "$@" ;;
    replay) setup; exec "$VENV/bin/python" -m conformance replay "$@" ;;
    setup)  setup "${TEST_PACKAGES[@]}" ;;
    *)
        sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
        [ -z "$command" ] || [ "$command" = help ] || [ "$command" = -h ] || exit 2
        ;;
esac
