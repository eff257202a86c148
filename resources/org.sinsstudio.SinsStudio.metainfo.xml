<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright 2026 SINS Studio developers -->
<component type="desktop-application">
  <id>org.sinsstudio.SinsStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>SINS Studio</name>
  <summary>Calibrate and monitor an IMU and magnetometer navigation system</summary>
  <description>
    <p>
      SINS Studio connects to a microcontroller that streams an Analog Devices ADIS16470 IMU and a
      PNI RM3100 magnetometer over a serial port. It guides a 3-D rotation capture to calibrate
      the magnetometer (ellipsoid fit with hard- and soft-iron correction), estimates attitude
      with an extended Kalman filter with loosely coupled accelerometer and magnetometer
      corrections, and dead-reckons the position with zero-velocity updates.
    </p>
    <p>Features:</p>
    <ul>
      <li>Guided magnetometer calibration with a live 3-D point cloud and coverage sphere</li>
      <li>Live quaternion, direction cosine matrix and dead-reckoning track plots</li>
      <li>Recording and replay of the raw sensor stream</li>
      <li>A headless mode for scripts and continuous integration</li>
      <li>A built-in simulated sensor to try everything without hardware</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.sinsstudio.SinsStudio.desktop</launchable>
  <url type="homepage">https://example.invalid/sins-studio</url>
  <developer_name>SINS Studio developers</developer_name>
  <provides>
    <binary>sins-studio</binary>
    <binary>sins-sim</binary>
    <!-- USB serial adapters that packaging/udev/60-sins-studio.rules opens to the user -->
    <modalias>usb:v0403p6001d*</modalias>
    <modalias>usb:v0403p6010d*</modalias>
    <modalias>usb:v0403p6014d*</modalias>
    <modalias>usb:v0403p6015d*</modalias>
    <modalias>usb:v10C4pEA60d*</modalias>
    <modalias>usb:v10C4pEA70d*</modalias>
    <modalias>usb:v1A86p7523d*</modalias>
    <modalias>usb:v1A86p5523d*</modalias>
    <modalias>usb:v0D28p0204d*</modalias>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release.</p>
      </description>
    </release>
  </releases>
</component>
