#!/usr/bin/env bash
# Builds the .deb from a configured build folder (default build/ci), checks it with lintian,
# appstreamcli and desktop-file-validate, installs it with apt-get and runs the installed binaries.
# Usage: packaging/build-deb.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/ci}"

cmake --build "$build" --target all
rm -f "$build"/sins-studio_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/sins-studio_*.deb)
echo "build-deb: built $deb"

appstreamcli validate --no-net resources/org.sinsstudio.SinsStudio.metainfo.xml
desktop-file-validate resources/org.sinsstudio.SinsStudio.desktop
# Errors fail the build; warnings are printed for the record.
lintian --tag-display-limit 0 --fail-on error "$deb"

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --reinstall "./$deb" >/dev/null
echo "build-deb: installed; running the installed binaries"
/usr/bin/sins-studio --version
env -u DISPLAY /usr/bin/sins-studio --headless version
/usr/bin/sins-sim --version
if /usr/bin/sins-studio --headless --help | grep -q '^  demo '; then
  demo_dir=$(mktemp -d)
  env -u DISPLAY /usr/bin/sins-studio --headless demo --out-dir "$demo_dir"
  rm -rf "$demo_dir"
fi
