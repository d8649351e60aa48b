<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.fabricqa.FabricQA</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>Apache-2.0</project_license>
  <name>FabricQA</name>
  <summary>3D grading of fabric wrinkling and pilling</summary>
  <description>
    <p>
      FabricQA is a workstation for textile QA labs. Two tethered cameras form a stereo rig; the
      program calibrates them, reconstructs the specimen's surface by stereo matching, measures
      wrinkles and pills on it and grades the specimen against AATCC TM124, ASTM D3512 / D4970,
      ISO 12945 and the Cotton Incorporated fuzzing scale.
    </p>
  </description>
  <launchable type="desktop-id">fabricqa.desktop</launchable>
  <provides>
    <binary>fabricqa</binary>
    <binary>fabricqa-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
