# The ERS-7's CPU for CMake: 32-bit little-endian MIPS (o32), through Debian's cross
# compiler (g++-mipsel-linux-gnu, libc6-dev-mipsel-cross), with every program the build
# runs (tests, test discovery) run by qemu-user's qemu-mipsel.
#
# The dog's R7000 runs MIPS IV; Sony's gcc 3.3 builds o32 code for it (-mips3 -mabi=32).
# Debian's mipsel libraries are built for MIPS32r2, and an object of a 64-bit ISA (mips3)
# does not link with them, so the programs here are built for MIPS II, the 32-bit subset
# the R4000 family runs, with the FPU in its 32-bit register mode (-mfp32), as o32 on the
# R4000 has it. MIPS I (-march=mips1 -mfp32) links too, but lacks what every R4000-class
# core has (ll/sc, sqrt.d, branch-likely), so its code would not be the dog's. The on-robot
# sources are also compiled with -march=mips3 -mabi=32 (test/robot_cpu) as a compile check.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR mipsel)

set(KLOPFDOG_MIPSEL_PREFIX mipsel-linux-gnu)
set(CMAKE_C_COMPILER ${KLOPFDOG_MIPSEL_PREFIX}-gcc)
set(CMAKE_CXX_COMPILER ${KLOPFDOG_MIPSEL_PREFIX}-g++)
set(CMAKE_C_FLAGS_INIT "-march=mips2 -mfp32")
set(CMAKE_CXX_FLAGS_INIT "-march=mips2 -mfp32")

set(CMAKE_FIND_ROOT_PATH /usr/${KLOPFDOG_MIPSEL_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

find_program(KLOPFDOG_QEMU_MIPSEL qemu-mipsel)
if(NOT KLOPFDOG_QEMU_MIPSEL)
  message(FATAL_ERROR "qemu-mipsel not found: install the Debian package qemu-user (tools/install-deps.sh does)")
endif()
# -L: the dynamic loader and libraries of the MIPS programs are the cross compiler's.
set(CMAKE_CROSSCOMPILING_EMULATOR ${KLOPFDOG_QEMU_MIPSEL} -L /usr/${KLOPFDOG_MIPSEL_PREFIX})
