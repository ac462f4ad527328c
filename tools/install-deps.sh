#!/usr/bin/env bash
# Installs the Debian bookworm packages klopfdog builds and tests with, and the
# one thing Debian lacks (LCM's Python bindings) from PyPI.
# Idempotent: when everything is present it only checks, and returns in about a second.
set -euo pipefail

DEBIAN_PACKAGES=(
  build-essential g++-12-multilib gcc-12-multilib cmake ninja-build pkg-config clang-format
  g++-mipsel-linux-gnu libc6-dev-mipsel-cross qemu-user
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libode-dev libosmesa6-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jdk-headless libjchart2d-java
  libssl-dev zlib1g-dev clang libclang-rt-14-dev
  python3 python3-pip python3-matplotlib python3-numpy python3-scipy
  iproute2
  tmux
  slurm-wlm munge
  libboost-dev nlohmann-json3-dev chromium chromium-driver python3-selenium
)
PYPI_PACKAGES=(lcm)

missing=()
for pkg in "${DEBIAN_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "klopfdog: missing Debian packages: ${missing[*]}" >&2
    echo "klopfdog: run this script as root (or: sudo $0) to install them." >&2
    exit 1
  fi
  echo "klopfdog: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# -m32 needs the kernel's x86 asm headers at /usr/include/asm. Debian's g++-multilib only adds
# that link, and conflicts with every cross compiler (g++-mipsel-linux-gnu, for the dog's CPU),
# so the link is made here as that package makes it; cross compilers never search /usr/include.
if [[ ! -e /usr/include/asm && -d /usr/include/x86_64-linux-gnu/asm ]]; then
  if [[ $(id -u) -ne 0 ]]; then
    echo "klopfdog: /usr/include/asm is missing (for g++ -m32): run this script as root" >&2
    exit 1
  fi
  ln -s x86_64-linux-gnu/asm /usr/include/asm
fi

python_has() { python3 -c "import $1" >/dev/null 2>&1; }
for pkg in "${PYPI_PACKAGES[@]}"; do
  if ! python_has "$pkg"; then
    echo "klopfdog: installing Python package $pkg from PyPI"
    python3 -m pip install --quiet "$pkg" 2>/dev/null ||
      python3 -m pip install --quiet --break-system-packages "$pkg"
  fi
done
echo "klopfdog: all dependencies present"
