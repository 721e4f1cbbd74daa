<?xml version="1.0" encoding="UTF-8"?>
<!-- An Underglass project is an SQLite database whose header carries the application id
     0x55475052 ("UGPR", PRAGMA application_id, big-endian at offset 68). Both must match,
     so that other SQLite files stay application/vnd.sqlite3. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-underglass-project">
    <comment>Underglass project</comment>
    <comment xml:lang="nl">Underglass-project</comment>
    <comment xml:lang="fr">projet Underglass</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <icon name="org.underglass.Underglass"/>
    <magic priority="70">
      <match type="string" offset="0" value="SQLite format 3\000">
        <match type="big32" offset="68" value="0x55475052"/>
      </match>
    </magic>
    <glob pattern="*.ugproj"/>
  </mime-type>
</mime-info>
