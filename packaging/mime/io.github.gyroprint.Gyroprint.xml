<?xml version="1.0" encoding="UTF-8"?>
<!-- Shared MIME-info for Gyroprint's own HDF5 files (installed to share/mime/packages). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-gyroprint-results+hdf5">
    <comment>Gyroprint analysis results</comment>
    <acronym>HDF5</acronym>
    <expanded-acronym>Hierarchical Data Format 5</expanded-acronym>
    <sub-class-of type="application/x-hdf"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.gyroprint.h5" weight="60"/>
  </mime-type>
</mime-info>
