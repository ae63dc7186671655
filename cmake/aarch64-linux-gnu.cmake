# Cross toolchain for the appliance (arm64: Raspberry Pi 4/5, Jetson class), with
# Debian's crossbuild-essential-arm64 and the :arm64 library packages (tools/deps
# --arm64). Test binaries run through qemu-aarch64-static.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
# The emulator's prefix is / so that the dynamic loader and libc.so.6 come from the
# same glibc build: the :arm64 packages' /lib/ld-linux-aarch64.so.1 and
# /usr/lib/aarch64-linux-gnu. With -L /usr/aarch64-linux-gnu the loader was the cross
# toolchain's (libc6-arm64-cross) while libc.so.6 and every other library were still
# found in /usr/lib/aarch64-linux-gnu (a newer libc6:arm64), and a mismatched pair
# made the first pthread_create after OpenNI2 loaded its drivers spin forever in the
# loader's symbol lookup (docs/virtual-camera.md, "Under qemu").
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static -L /)
