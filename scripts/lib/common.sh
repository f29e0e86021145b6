# Shared set-up for scripts/run and scripts/test: installs missing Debian packages, then
# configures and builds a CMake preset. Sourced, not run.
set -euo pipefail

SHADELAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# Every third-party component comes from one of these Debian 12 packages (third_party.md).
SHADELAB_PACKAGES=(
    build-essential cmake ninja-build pkg-config git
    libvulkan-dev libvulkan-volk-dev vulkan-validationlayers mesa-vulkan-drivers vulkan-tools
    glslc spirv-tools
    libglfw3-dev libglm-dev libtinyobjloader-dev libstb-dev libimgui-dev
    libmeshoptimizer-dev libcli11-dev libgtest-dev libtinyexr-dev
    xvfb xauth xdotool x11-utils
    clang clang-format clang-tidy libclang-rt-14-dev
    python3
)

shadelab_missing_packages() {
    local missing=()
    local package
    for package in "${SHADELAB_PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$package")
        fi
    done
    echo "${missing[@]:-}"
}

shadelab_install_packages() {
    local missing
    missing="$(shadelab_missing_packages)"
    if [[ -z "$missing" ]]; then
        return 0
    fi
    echo "shadelab: installing Debian packages: $missing" >&2
    local sudo=""
    if [[ "$(id -u)" != 0 ]]; then
        sudo="sudo"
    fi
    # shellcheck disable=SC2086
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    # shellcheck disable=SC2086
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

# shadelab_build PRESET: configure once, then an incremental build (fast when nothing changed).
shadelab_build() {
    local preset="$1"
    cd "$SHADELAB_ROOT"
    if [[ ! -f "build/$preset/build.ninja" ]]; then
        cmake --preset "$preset" >/dev/null
    fi
    cmake --build --preset "$preset" -- -j"$(nproc)" | grep -v '^\[' || true
    # grep swallowed ninja's exit status: check the build really finished
    cmake --build --preset "$preset" >/dev/null
}
