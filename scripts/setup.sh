#!/usr/bin/env bash
# Installs everything tauwalk needs to build and test, from Debian's packages and the npm registry.
# Idempotent and non-interactive: packages already present are left alone; `apt-get update` runs once,
# only when something is missing; `npm ci` runs only where a node_modules is missing or
# older than its lock file.
set -euo pipefail

root_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# What each package is for: the library and CLI need the first group; the rest is what the tests
# use (tried on a bare Debian bookworm, debootstrap --variant=minbase, as root; README, "Tests").
#   build-essential cmake pkg-config  the build (pkg-config finds cpp-httplib)
#   lib*-dev, nlohmann-json3-dev      the libraries of DESIGN.md, from Debian
#   googletest libgtest-dev libgmock-dev libbenchmark-dev  every GoogleTest suite; bench/
#   python3                           tools/check_layers.py (ctest `layers`); the reference checkers
#                                     (ReferenceCheckerTest, BvhCheckTest, ...TracecheckReadsTheOutput,
#                                     ...AnimationFiguresAgreeWithBvhcheck, PoseSynthesisTest...), which
#                                     import only Python's standard library
#   blender                           BlenderBvhTest.*, BlenderGltfTest.* (tests/consumers)
#   python3-numpy                     BlenderGltfTest.ImportsEveryActorAsAnAnimatedArmatureWithItsBody:
#                                     Blender's glTF importer imports numpy; blender only recommends it
#   chromium                          browser.report, browser.viewer (driven by playwright-core)
#   nodejs npm                        GltfValidatorTest.* (Khronos glTF-Validator), the browser tests,
#                                     and `npm ci` below; Debian's Node.js 18 is enough (playwright-core
#                                     is pinned to 1.61.1, the last that runs on 18)
#   curl ca-certificates              scripts/get_steersuite_cases.sh, fetching SteerSuite's cases
#                                     (the SteerSuite tests; README, "Tests that need files ...")
# Not installed: a de_DE or fr_FR locale (BvhTest.NumbersIgnoreTheLocale skips without one), git
# (the tests need none; a clone has it already).
packages=(
  build-essential cmake
  libeigen3-dev nlohmann-json3-dev libcli11-dev libfmt-dev libtinygltf-dev
  librecast-dev libtinyxml2-dev
  # `tauwalk view`'s web server.
  libcpp-httplib-dev pkg-config
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  python3
  # Real consumers of our exports, run by tests/consumers: Blender imports the BVH files and
  # scene.glb; its glTF importer needs numpy, which blender only recommends.
  blender python3-numpy
  # The browser the report and viewer tests drive headless (tests/browser, through playwright-core).
  chromium
  # scripts/get_steersuite_cases.sh fetches SteerSuite's cases over https.
  curl ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Node.js and npm run the Khronos glTF-Validator. A machine may already have them from elsewhere
# (another vendor's nodejs package bundles npm): install Debian's only when the command is absent.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# The npm packages pinned by a folder's package-lock.json, installed into its node_modules.
npm_ci() {
  local dir="${root_dir}/$1"
  [[ -f "${dir}/package-lock.json" ]] || return 0
  if [[ ! -d "${dir}/node_modules" || "${dir}/package-lock.json" -nt "${dir}/node_modules" ]]; then
    echo "setup: npm ci in $1"
    (cd "${dir}" && npm ci --no-audit --no-fund)
    # npm ci may leave the folder's time older than the lock file; mark it as up to date.
    touch "${dir}/node_modules"
  else
    echo "setup: $1/node_modules up to date"
  fi
}
# The glTF validator and playwright-core, which the tests use to drive Chromium.
npm_ci tools/consumers
# three.js, which `tauwalk view` serves to the browser.
npm_ci viewer
