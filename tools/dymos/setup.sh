#!/usr/bin/env bash
# Create tools/dymos/.venv and install requirements.txt into it.
# cyipopt has no wheel for this platform on the index; pip builds it (about a
# minute) against IPOPT from Debian's coinor-libipopt-dev, found by pkg-config.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here"
debian_packages=(coinor-libipopt-dev liblapack-dev libblas-dev pkg-config)
if ! pkg-config --exists ipopt 2>/dev/null; then
    if [ "$(id -u)" -eq 0 ]; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${debian_packages[@]}"
    else
        echo "IPOPT not found by pkg-config; run: sudo apt-get install -y ${debian_packages[*]}" >&2
        exit 1
    fi
fi
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
.venv/bin/python -W ignore -c "import cyipopt, dymos, openmdao; print('dymos', dymos.__version__, 'openmdao', openmdao.__version__, 'cyipopt', cyipopt.__version__, 'ipopt', '.'.join(map(str, cyipopt.IPOPT_VERSION)))"
