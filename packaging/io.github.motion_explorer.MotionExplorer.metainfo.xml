<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.motion_explorer.MotionExplorer</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>Motion Explorer</name>
  <summary>Explore the local minima of multi-robot motion planning problems</summary>
  <description>
    <p>
      Motion Explorer finds the local minima of the path space of a
      multi-robot motion-planning problem, organised in a local-minima tree
      over a sequence of simplified levels (fewer robots, robots shrunk to
      spheres, fewer links). Click a minimum to expand it, edit the
      fiber-bundle sequence, and animate minima in a 3D view.
    </p>
    <p>
      It implements the multi-robot motion explorer of Orthey and Toussaint
      (WAFR 2020) on OMPL, with FCL collision checking and OpenSceneGraph.
    </p>
  </description>
  <launchable type="desktop-id">motion-explorer.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <provides>
    <binary>motion-explorer</binary>
    <binary>motion-explorer-cli</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-14"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
