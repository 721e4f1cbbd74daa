<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.underglass.Underglass</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Underglass</name>
  <summary>Paint-on-glass animation with physically simulated media</summary>
  <summary xml:lang="nl">Animatie met verf op glas, met fysisch gesimuleerde media</summary>
  <summary xml:lang="fr">Animation de peinture sur verre avec des médiums simulés physiquement</summary>
  <description>
    <p>
      Underglass is a production suite for paint-on-glass animation. Animators paint with
      simulated watercolour, gouache, impasto, pastel and pencil, and make every next frame
      by pushing the wet paint of the current one with fingers, brushes, palette knives or
      tissue, on a multitouch camera table, a tablet or a mouse.
    </p>
    <p>What real glass never gave them, Underglass does:</p>
    <ul>
      <li>layers, masks, onion skin, flipbook and keyframes</li>
      <li>undo of any earlier change and control of the drying time</li>
      <li>a paint library to save and reuse painted elements</li>
      <li>colour-managed image-sequence export (EXR, TIFF, PNG, DPX), in the application and in batch on a render farm</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.underglass.Underglass.desktop</launchable>
  <provides>
    <binary>underglass</binary>
    <binary>underglass-cli</binary>
    <mediatype>application/x-underglass-project</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>2DGraphics</category>
  </categories>
  <keywords>
    <keyword>animation</keyword>
    <keyword>paint</keyword>
    <keyword>watercolour</keyword>
    <keyword>onion skin</keyword>
  </keywords>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
    <control>touch</control>
    <control>tablet</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-12">
      <description>
        <p>First packaged release: DEB and TGZ packages, Dutch and French translations.</p>
      </description>
    </release>
  </releases>
</component>
