<?xml version="1.0" encoding="UTF-8"?>
<!-- The studio's project files (docs/formats.md, "waymark-project"): JSON, *.waymark. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-waymark-project">
    <comment>Waymark project</comment>
    <comment xml:lang="fr">Projet Waymark</comment>
    <comment xml:lang="ja">Waymark プロジェクト</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="io.waymark.Studio"/>
    <glob pattern="*.waymark"/>
  </mime-type>
</mime-info>
