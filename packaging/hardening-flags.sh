# Sourced by packaging/build.sh and packaging/build-deb.sh: Debian's hardening flags from
# dpkg-buildflags (stack protector, _FORTIFY_SOURCE=2, -Wformat -Werror=format-security,
# RELRO + BIND_NOW; PIE is GCC's default on Debian) without dpkg's "-g -O2", so the Release
# flags (-O3 -DNDEBUG) stay in charge. Sets GYROPRINT_HARDENING_ARGS to the CMake arguments.
# The test tree (./build) gets them too, so the binaries CI tests are the ones it packages
# (packaging/ci-package.sh) and lintian's hardening-* checks hold for them.
# Without dpkg-buildflags (not Debian) the array stays empty.
GYROPRINT_HARDENING_ARGS=()
if command -v dpkg-buildflags >/dev/null 2>&1; then
  # fixfilepath off: -ffile-prefix-map would rewrite __FILE__ relative to the working directory.
  export DEB_BUILD_MAINT_OPTIONS="hardening=+bindnow reproducible=-fixfilepath"
  export DEB_CFLAGS_MAINT_STRIP="-g -O2" DEB_CXXFLAGS_MAINT_STRIP="-g -O2"
  _gp_cppflags="$(dpkg-buildflags --get CPPFLAGS)"
  _gp_ldflags="$(dpkg-buildflags --get LDFLAGS)"
  GYROPRINT_HARDENING_ARGS=(
    "-DCMAKE_C_FLAGS=$_gp_cppflags $(dpkg-buildflags --get CFLAGS)"
    "-DCMAKE_CXX_FLAGS=$_gp_cppflags $(dpkg-buildflags --get CXXFLAGS)"
    "-DCMAKE_EXE_LINKER_FLAGS=$_gp_ldflags" "-DCMAKE_SHARED_LINKER_FLAGS=$_gp_ldflags")
  unset _gp_cppflags _gp_ldflags
fi
