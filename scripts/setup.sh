#!/usr/bin/env bash
# setup.sh: install everything toonflect needs on a fresh Debian 12 machine, idempotently.
#   1. Debian packages: glslang, SPIRV-Tools (pinned), lavapipe, EGL/GLES, validation layers; what
#      a fresh machine lacks besides: python3-venv, g++ (the compiler server's C++ shim),
#      ca-certificates (the registries), chromium (the report test, the browser runtimes); and,
#      only when none is found, Rust (Debian's cargo-web/rustc-web, 1.96 from bookworm-security:
#      /usr/bin/cargo and /usr/bin/rustc) and Node (nodejs, npm)
#   2. toolchain/native (Rust: glslang + SPIRV-Tools + the pinned naga crate), cargo --locked
#   3. .venv with the toonflect package (editable) and its pinned Python dependencies
#   4. harness/dawn node modules (npm ci, pinned by package-lock.json)
#   5. examples/threejs node modules (npm ci: three, pinned by package-lock.json)
# Each step is skipped when its result is already up to date, so a second run takes about a
# second and prints nothing. Needs root or sudo for step 1 only. A failed step exits non-zero
# with one line naming what failed; `make fresh-check` (scripts/fresh_check.sh) proves the
# whole list on a new Debian 12 root.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '[setup] %s\n' "$*"; }

# --- 1. Debian packages ---------------------------------------------------------------
APT_PACKAGES=(
  glslang-tools=12.0.0-2 glslang-dev=12.0.0-2 libshaderc-dev spirv-tools=2023.1-2 spirv-cross
  mesa-vulkan-drivers libvulkan1 libvulkan-dev vulkan-tools vulkan-validationlayers
  libegl1 libegl-mesa0 libgles2 libgl1-mesa-dri libegl-dev libgles-dev
  python3 python3-venv g++ ca-certificates chromium
)
# Rust and Node: a toolchain already on PATH (rustup's ~/.cargo/bin, NodeSource's nodejs) is
# used as it is; otherwise Debian's. rustup itself cannot be reached from every machine.
if ! command -v cargo >/dev/null && [ -x "$HOME/.cargo/bin/cargo" ]; then export PATH="$HOME/.cargo/bin:$PATH"; fi
command -v cargo >/dev/null || APT_PACKAGES+=(cargo-web)
command -v node >/dev/null || APT_PACKAGES+=(nodejs)
command -v npm >/dev/null || APT_PACKAGES+=(npm)
missing=()
for spec in "${APT_PACKAGES[@]}"; do
  name=${spec%%=*}
  want=${spec#*=}; [ "$want" = "$spec" ] && want=""
  have=$(dpkg-query -W -f='${Status} ${Version}' "$name" 2>/dev/null || true)
  case "$have" in
    "install ok installed "*) [ -z "$want" ] || [ "${have##* }" = "$want" ] || missing+=("$spec") ;;
    *) missing+=("$spec") ;;
  esac
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  [ -z "$SUDO" ] || command -v sudo >/dev/null || { echo "setup: Debian packages missing (${missing[*]}); run as root or install sudo" >&2; exit 2; }
  apt_q=(-qq -o DPkg::Lock::Timeout=300)     # wait for another apt (a second setup) instead of failing
  $SUDO apt-get update "${apt_q[@]}" || { echo "setup: apt-get update failed (see above)" >&2; exit 2; }
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y "${apt_q[@]}" --no-install-recommends "${missing[@]}" >/dev/null \
    || { echo "setup: apt-get install failed for: ${missing[*]}" >&2; exit 2; }
fi

# --- 2. the native compiler server --------------------------------------------------------
NATIVE=toolchain/native/target/release/toonflect-native
if [ ! -x "$NATIVE" ] || [ -n "$(find toolchain/native/src toolchain/native/Cargo.toml toolchain/native/Cargo.lock toolchain/native/build.rs -newer "$NATIVE" 2>/dev/null | head -1)" ]; then
  command -v cargo >/dev/null || { echo "setup: cargo not found after installing cargo-web" >&2; exit 2; }
  say "building toolchain/native (cargo build --release --locked)"
  (cd toolchain/native && cargo build --release --locked --quiet) \
    || { echo "setup: cargo build of toolchain/native failed (its errors are above)" >&2; exit 2; }
  touch "$NATIVE"
fi

# --- 3. Python virtual environment ---------------------------------------------------------
STAMP=.venv/.toonflect-installed
if [ ! -x .venv/bin/python ]; then
  say "creating .venv"
  python3 -m venv .venv
fi
if [ ! -f "$STAMP" ] || [ pyproject.toml -nt "$STAMP" ]; then
  say "installing the toonflect package into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test]' 2>&1 | grep -v '^\s*$' | grep -iv 'warning\|!!\|\*\*\*\|precedence\|strategy\|wheel_obj' || true
  # setuptools' editable install puts an import-hook "finder" in a .pth file; importing it
  # costs ~19 ms at every interpreter start (pathlib, importlib.util), a third of a no-op
  # build. Our two package roots as plain sys.path entries import the same modules.
  pth=$(ls .venv/lib/python3*/site-packages/__editable__.toonflect-*.pth)
  printf '%s\n%s\n' "$PWD/toolchain" "$PWD/harness" > "$pth"
  .venv/bin/python -c 'import toonflect.cli, toonflect_harness.cli' || { echo "setup: the toonflect package does not import" >&2; exit 2; }
  touch "$STAMP"
fi

# --- 4. Dawn (npm webgpu) for the dawn-wgsl runtime ----------------------------------------
if [ -f harness/dawn/package-lock.json ]; then
  if [ ! -d harness/dawn/node_modules/webgpu ] || [ harness/dawn/package-lock.json -nt harness/dawn/node_modules/.package-lock.json ]; then
    if command -v npm >/dev/null; then
      say "installing harness/dawn node modules (npm ci)"
      npm ci --prefix harness/dawn --silent --no-audit --no-fund >/dev/null
    else
      say "npm not found: the dawn-wgsl runtime will be unavailable"
    fi
  fi
fi

# --- 5. three.js (npm three) for examples/threejs and its test ----------------------------------
if [ -f examples/threejs/package-lock.json ]; then
  if [ ! -d examples/threejs/node_modules/three ] || [ examples/threejs/package-lock.json -nt examples/threejs/node_modules/.package-lock.json ]; then
    if command -v npm >/dev/null; then
      say "installing examples/threejs node modules (npm ci)"
      npm ci --prefix examples/threejs --silent --no-audit --no-fund >/dev/null
    else
      say "npm not found: the three.js example cannot be installed"
    fi
  fi
fi
