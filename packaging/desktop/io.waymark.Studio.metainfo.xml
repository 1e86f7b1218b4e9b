<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.waymark.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Waymark Studio</name>
  <summary>Teach indoor robots their routes</summary>
  <description>
    <p>
      Robots that navigate by landmarks (ceiling lights, DataMatrix codes on walls, corridor
      junctions) learn maps that odometry drift distorts. Waymark Studio shows the robot's map
      beside the corrected user map, lets the operator click a route in a local view of the
      user map, converts it into the robot's coordinates, uploads it as a mission and follows
      the robot live.
    </p>
    <ul>
      <li>Robot map, user map and local view side by side and linked</li>
      <li>Routes with jumps where the robot map holds a light twice</li>
      <li>Live learning and missions against a real or simulated robot</li>
      <li>Code placement planning with a coverage heat map</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.waymark.Studio.desktop</launchable>
  <provides>
    <binary>waymark</binary>
    <mediatype>application/x-waymark-project</mediatype>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <url type="homepage">https://waymark.example.org/</url>
  <developer_name>The Waymark developers</developer_name>
  <screenshots>
    <screenshot type="default">
      <caption>The robot map beside the user map, a route in the local view</caption>
      <image>https://waymark.example.org/images/linked-views.png</image>
    </screenshot>
    <screenshot>
      <caption>A mission driven by the simulated robot</caption>
      <image>https://waymark.example.org/images/mission-driven.png</image>
    </screenshot>
    <screenshot>
      <caption>Code placement: coverage of the reachable places</caption>
      <image>https://waymark.example.org/images/coverage-sample.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-24"/>
  </releases>
</component>
