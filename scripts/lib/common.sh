# Shared set-up for scripts/run and scripts/test: installs missing Debian packages, then
# configures and builds a CMake preset. Sourced, not run.
set -euo pipefail

SHADELAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# Every third-party component comes from one of these Debian 12 packages (third_party.md).
SHADELAB_PACKAGES=(
    build-essential cmake ninja-build pkg-config git
    libvulkan-dev libvulkan-volk-dev vulkan-validationlayers mesa-vulkan-drivers vulkan-tools
    glslc spirv-tools glslang-dev
    libglfw3-dev libglm-dev libtinyobjloader-dev libstb-dev libimgui-dev
    libmeshoptimizer-dev libcli11-dev libgtest-dev libtinygltf-dev nlohmann-json3-dev libtinyexr-dev
    xvfb xauth xdotool x11-utils
    clang clang-format clang-tidy libclang-rt-14-dev
    python3 ccache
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
    # ccache, where installed, lets a second copy of the tree (the package test builds the
    # unpacked archive from scratch) reuse this build's objects: paths under the root are
    # hashed relative to it, so the same sources in another folder hit the cache. Read by
    # CMake when a folder is first configured.
    if command -v ccache >/dev/null; then
        export CCACHE_BASEDIR="$SHADELAB_ROOT"
        export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
    fi
    if [[ ! -f "build/$preset/build.ninja" ]]; then
        cmake --preset "$preset" >/dev/null
    fi
    cmake --build --preset "$preset" -- -j"$(nproc)" | grep -v '^\[' || true
    # grep swallowed ninja's exit status: check the build really finished
    cmake --build --preset "$preset" >/dev/null
}

# shadelab_find_premake5: prints the premake5 to use, or nothing (status 1) where there is none:
# $SHADELAB_PREMAKE5 if set; else the Linux build beside the repository in ../shared/tools
# (where CI keeps it); else premake5 on PATH.
shadelab_find_premake5() {
    local candidate
    for candidate in "${SHADELAB_PREMAKE5:-}" "$SHADELAB_ROOT/../shared/tools/premake5/premake5" \
                     "$(command -v premake5 || true)"; do
        if [[ -n "$candidate" && -x "$candidate" && -f "$candidate" ]]; then
            printf '%s\n' "$(cd "$(dirname "$candidate")" && pwd)/$(basename "$candidate")"
            return 0
        fi
    done
    return 1
}

# The premake stage of scripts/test: the packaged archive (scripts/package, as a user gets it)
# unpacked into build/premake-archive, built there with premake5 gmake2 and make, and the unit
# tests built that way run. The folder is fixed, so ccache (used where installed) finds the
# previous run's objects and a repeated stage takes seconds instead of minutes.
shadelab_premake_stage() {
    local premake5
    if ! premake5="$(shadelab_find_premake5)"; then
        echo "shadelab: premake stage skipped: no premake5 (set SHADELAB_PREMAKE5, put premake5" \
             "on PATH, or keep shared/tools/premake5 beside the repository)" >&2
        return 0
    fi
    echo "shadelab: premake stage: $premake5 gmake2 in the packaged archive" >&2
    local work="$SHADELAB_ROOT/build/premake-archive"
    rm -rf "$work"
    mkdir -p "$work"
    local package=("$SHADELAB_ROOT/scripts/package" --output-dir "$work")
    if [[ -n "$(git -C "$SHADELAB_ROOT" status --porcelain --untracked-files=no)" ]]; then
        package+=(--allow-dirty)
    fi
    local archive
    archive="$("${package[@]}" | tail -n 1)"
    tar -xzf "$archive" -C "$work"
    local compilers=()
    if command -v ccache >/dev/null; then
        compilers=(CC="ccache gcc" CXX="ccache g++")
        export CCACHE_BASEDIR="$work"
    fi
    (
        cd "$work/shadelab"
        "$premake5" gmake2 >/dev/null
        make config=release -j"$(nproc)" "${compilers[@]}" shadelab shadelab_unit_tests \
            >"$work/make.log" 2>&1 || { tail -n 40 "$work/make.log" >&2; exit 1; }
        # The program built this way must render (the built-in scene, headless).
        build/premake/bin/Release/shadelab render --size 64x48 -o "$work/materialtest.png" \
            >/dev/null
        build/premake/bin/Release/shadelab_unit_tests --gtest_brief=1
    )
}
