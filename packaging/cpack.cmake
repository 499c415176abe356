# CPack: the Debian package `gyroprint` (included at the end of the top-level CMakeLists.txt).
# Build and validate it with packaging/build-deb.sh; decisions and lintian notes in docs/packaging.md.

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "gyroprint")
set(CPACK_PACKAGE_VENDOR "The Gyroprint developers")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
# No one has published a real address for the project yet: the default is an RFC 2606 ".invalid"
# address (lintian accepts it; it can never reach a stranger). Set the real one with
# -DGYROPRINT_MAINTAINER="Name <mail>" (docs/packaging.md).
set(GYROPRINT_MAINTAINER "The Gyroprint developers <maintainers@gyroprint.invalid>" CACHE STRING
  "Maintainer field of the .deb and its changelog")
set(CPACK_PACKAGE_CONTACT "${GYROPRINT_MAINTAINER}")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/gyroprint/gyroprint")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "gyroscope noise characterization (Allan variance, IEEE-952, EMDAV)")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)              # lintian: unstripped-binary-or-object
set(CPACK_THREADS 0)                   # compress with all cores

set(CPACK_DEBIAN_PACKAGE_NAME "gyroprint")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # gyroprint_<version>_<arch>.deb (no Debian revision)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${CPACK_PACKAGE_HOMEPAGE_URL}")
# Library dependencies come from dpkg-shlibdeps on the installed binaries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: SVG icons (Qt's iconengine plugin),
# Mesa's OpenGL drivers (the VTK fingerprint view), desktop/MIME/icon cache triggers.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6svg6, libgl1-mesa-dri, hicolor-icon-theme, shared-mime-info, desktop-file-utils")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "hdf5-tools")
# Extended description (the synopsis line is CPACK_PACKAGE_DESCRIPTION_SUMMARY; repeating it here
# is lintian's description-synopsis-is-duplicated). CPack indents each line; "." separates paragraphs.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Gyroprint measures the noise of a gyroscope from a static recording. It
computes the Allan deviation family with confidence intervals, fits the
IEEE Std 952 noise coefficients (quantization, angle random walk, bias
instability, rate random walk, rate ramp) and draws the EMDAV fingerprint:
the Allan variance of every intrinsic mode function of the recording's
empirical mode decomposition, as a 3D surface.
.
It reads CSV and text exports, HDF5 files, ROS 2 bags and MCAP files, and
exports Kalibr/VINS noise parameters, CSV, JSON and HDF5 results.
.
The package contains the Qt desktop application (gyroprint) and the
command-line tool (gyroprint-cli).")

# Debian policy files: /usr/share/doc/<package>/copyright and changelog.gz (a native package:
# no Debian revision), generated here so the version and date have one source.
set(_gp_pkg_doc "${CMAKE_BINARY_DIR}/packaging-doc")
file(MAKE_DIRECTORY "${_gp_pkg_doc}")
string(TIMESTAMP _gp_year "%Y" UTC)
# Machine-readable (DEP-5) copyright file; the license text is LICENSE, verbatim.
file(READ "${PROJECT_SOURCE_DIR}/LICENSE" _gp_license)
string(REGEX REPLACE "^MIT License\n\n" "" _gp_license "${_gp_license}")
string(REGEX REPLACE "\n+$" "" _gp_license "${_gp_license}")
string(REPLACE "\n\n" "\n.\n" _gp_license "${_gp_license}")
string(REPLACE "\n" "\n " _gp_license "${_gp_license}")
file(WRITE "${_gp_pkg_doc}/copyright"
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: Gyroprint
Upstream-Contact: ${GYROPRINT_MAINTAINER}
Source: ${CPACK_PACKAGE_HOMEPAGE_URL}

Files: *
Copyright: 2026 The Gyroprint developers
License: MIT

Files: packaging/io.github.gyroprint.Gyroprint.metainfo.xml
Copyright: 2026 The Gyroprint developers
License: CC0-1.0
 To the extent possible under law, the authors have waived all copyright and
 related or neighboring rights to this metadata file. On Debian systems the
 complete text of the CC0 1.0 Universal license is in
 /usr/share/common-licenses/CC0-1.0.

License: MIT
 ${_gp_license}
")
# Date of the 0.1.0 release as in the AppStream <release>; keep the two in step.
file(WRITE "${_gp_pkg_doc}/changelog"
"gyroprint (${PROJECT_VERSION}) unstable; urgency=medium

  * First release: Allan analysis, IEEE-952 coefficients, EMD and EMDAV
    fingerprints, Qt desktop application and command-line tool.

 -- ${CPACK_PACKAGE_CONTACT}  Sun, 13 Dec 2026 12:00:00 +0000
")
find_program(GYROPRINT_GZIP gzip)
if(GYROPRINT_GZIP)
  # -n: no name/timestamp in the header (lintian: package-contains-timestamped-gzip)
  execute_process(COMMAND ${GYROPRINT_GZIP} -9nf "${_gp_pkg_doc}/changelog")
  install(FILES "${_gp_pkg_doc}/copyright" "${_gp_pkg_doc}/changelog.gz"
    DESTINATION share/doc/gyroprint)
else()
  install(FILES "${_gp_pkg_doc}/copyright" DESTINATION share/doc/gyroprint)
endif()

# Manual pages (lintian: no-manual-page), compressed like dh_installman does.
foreach(_gp_man gyroprint gyroprint-cli)
  if(GYROPRINT_GZIP)
    configure_file("${CMAKE_CURRENT_LIST_DIR}/man/${_gp_man}.1" "${_gp_pkg_doc}/${_gp_man}.1" COPYONLY)
    execute_process(COMMAND ${GYROPRINT_GZIP} -9nf "${_gp_pkg_doc}/${_gp_man}.1")
    set(_gp_man_file "${_gp_pkg_doc}/${_gp_man}.1.gz")
  else()
    set(_gp_man_file "${CMAKE_CURRENT_LIST_DIR}/man/${_gp_man}.1")
  endif()
  if(_gp_man STREQUAL "gyroprint-cli" OR GYROPRINT_BUILD_GUI)
    install(FILES "${_gp_man_file}" DESTINATION share/man/man1)
  endif()
endforeach()

# lintian binary-has-unneeded-section: CMake's install-time strip is plain `strip`; remove the
# .comment (compiler version strings) and .note sections of every program (bin/ and the HDF5
# helper in libexec/gyroprint/) as dh_strip does, after it. Runs last
# because this file is included after add_subdirectory(app) (policy CMP0082: install rules run
# in declaration order).
install(CODE "
if(CMAKE_INSTALL_DO_STRIP)
  file(GLOB _gp_bins \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/bin/*\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/libexec/gyroprint/*\")
  foreach(_gp_bin \${_gp_bins})
    execute_process(COMMAND \"${CMAKE_OBJCOPY}\" --remove-section=.comment --remove-section=.note
      \"\${_gp_bin}\" RESULT_VARIABLE _gp_rc)
    if(_gp_rc)
      message(FATAL_ERROR \"objcopy failed on \${_gp_bin}\")
    endif()
  endforeach()
endif()")

include(CPack)
