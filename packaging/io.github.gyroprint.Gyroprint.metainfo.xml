<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo for Gyroprint, installed to share/metainfo; checked by packaging/build-deb.sh. -->
<component type="desktop-application">
  <id>io.github.gyroprint.Gyroprint</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Gyroprint</name>
  <summary>Characterize gyroscopes from static recordings</summary>
  <developer_name>The Gyroprint developers</developer_name>
  <description>
    <p>
      Gyroprint measures the noise of a gyroscope from a static recording. It computes the
      Allan deviation family (overlapping, modified, total, Hadamard) with confidence intervals,
      fits the IEEE Std 952 noise coefficients (quantization, angle random walk, bias
      instability, rate random walk and rate ramp) and shows the EMDAV fingerprint: the
      recording split into intrinsic mode functions by empirical mode decomposition and the
      Allan variance of every level, drawn as a 3D surface.
    </p>
    <p>Features:</p>
    <ul>
      <li>Reads CSV and text exports of loggers and robots, HDF5 files, ROS 2 bags and MCAP files</li>
      <li>Coefficients in IEEE and SI units, with uncertainties and observability checks</li>
      <li>Side-by-side comparison of two gyroscopes</li>
      <li>Exports for Kalibr and VINS, CSV, JSON, HDF5 results and reports</li>
      <li>The same engine on the command line: gyroprint-cli, for batch runs on test benches</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.gyroprint.Gyroprint.desktop</launchable>
  <icon type="stock">io.github.gyroprint.Gyroprint</icon>
  <url type="homepage">https://github.com/gyroprint/gyroprint</url>
  <url type="bugtracker">https://github.com/gyroprint/gyroprint/issues</url>
  <url type="vcs-browser">https://github.com/gyroprint/gyroprint</url>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
    <category>Education</category>
    <category>DataVisualization</category>
  </categories>
  <keywords>
    <keyword>gyroscope</keyword>
    <keyword>IMU</keyword>
    <keyword>Allan variance</keyword>
    <keyword>noise</keyword>
    <keyword>EMD</keyword>
    <keyword>calibration</keyword>
  </keywords>
  <screenshots>
    <screenshot type="default">
      <caption>The main window: ADEV chart, noise coefficients and the EMDAV fingerprint of a gyroscope</caption>
      <image type="source" width="1600" height="1000">https://github.com/gyroprint/gyroprint/raw/main/docs/images/main-window.png</image>
    </screenshot>
    <screenshot>
      <caption>Comparing a fibre-optic gyro with a MEMS gyro</caption>
      <image type="source" width="1600" height="1000">https://github.com/gyroprint/gyroprint/raw/main/docs/images/compare.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>gyroprint</binary>
    <binary>gyroprint-cli</binary>
    <mediatype>application/x-gyroprint-results+hdf5</mediatype>
  </provides>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: Allan analysis, IEEE-952 coefficients, EMD and EMDAV fingerprints, GUI and command line.</p>
      </description>
    </release>
  </releases>
</component>
