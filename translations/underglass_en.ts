<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>ug::input::UsbDiscovery</name>
    <message numerus="yes">
        <source>%n USB camera(s) connected, no tablet.</source>
        <translation>
            <numerusform>%n USB camera connected, no tablet.</numerusform>
            <numerusform>%n USB cameras connected, no tablet.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected, no camera.</source>
        <translation>
            <numerusform>%n USB tablet connected, no camera.</numerusform>
            <numerusform>%n USB tablets connected, no camera.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB camera(s) connected.</source>
        <translation>
            <numerusform>%n USB camera connected.</numerusform>
            <numerusform>%n USB cameras connected.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected.</source>
        <translation>
            <numerusform>%n USB tablet connected.</numerusform>
            <numerusform>%n USB tablets connected.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::CameraTableDialog</name>
    <message numerus="yes">
        <source>The recording ended after %n touch(es).</source>
        <translation>
            <numerusform>The recording ended after %n touch.</numerusform>
            <numerusform>The recording ended after %n touches.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n touch(es).</source>
        <translation>
            <numerusform>Stopped after %n touch.</numerusform>
            <numerusform>Stopped after %n touches.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::ExportDialog</name>
    <message numerus="yes">
        <source>%n frame(s) in %1, from frame %2 to %3</source>
        <translation>
            <numerusform>%n frame in %1, from frame %2 to %3</numerusform>
            <numerusform>%n frames in %1, from frame %2 to %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of the frames to export already exist, the first %1. Replace them?</source>
        <translation>
            <numerusform>%n of the frames to export already exists: %1. Replace it?</numerusform>
            <numerusform>%n of the frames to export already exist, the first %1. Replace them?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exporting %n frame(s)…</source>
        <translation>
            <numerusform>Exporting %n frame…</numerusform>
            <numerusform>Exporting %n frames…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n frame(s) written, each one whole.</source>
        <translation>
            <numerusform>Export cancelled: %n frame written, whole.</numerusform>
            <numerusform>Export cancelled: %n frames written, each one whole.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) written: %1 … %2</source>
        <translation>
            <numerusform>%n frame written: %1 … %2</numerusform>
            <numerusform>%n frames written: %1 … %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::MainWindow</name>
    <message numerus="yes">
        <source>The undo history reached its %1 MiB budget (Edit &gt; Undo Memory Budget): the oldest %n step(s) can no longer be undone</source>
        <translation>
            <numerusform>The undo history reached its %1 MiB budget (Edit &gt; Undo Memory Budget): the oldest %n step can no longer be undone</numerusform>
            <numerusform>The undo history reached its %1 MiB budget (Edit &gt; Undo Memory Budget): the oldest %n steps can no longer be undone</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n older autosaved copies are offered at the next start.</source>
        <translation>
            <numerusform>%n older autosaved copy is offered at the next start.</numerusform>
            <numerusform>%n older autosaved copies are offered at the next start.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::RippleDiffDialog</name>
    <message numerus="yes">
        <source>The re-run changed none of the %n later frame(s).</source>
        <translation>
            <numerusform>The re-run did not change the %n later frame.</numerusform>
            <numerusform>The re-run changed none of the %n later frames.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); the first %2 are shown.</source>
        <translation>
            <numerusform>The re-run changed %1 of the %n later frame; the first %2 are shown.</numerusform>
            <numerusform>The re-run changed %1 of the %n later frames; the first %2 are shown.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s).</source>
        <translation>
            <numerusform>The re-run changed %1 of the %n later frame.</numerusform>
            <numerusform>The re-run changed %1 of the %n later frames.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); compositing them…</source>
        <translation>
            <numerusform>The re-run changed %1 of the %n later frame; compositing it…</numerusform>
            <numerusform>The re-run changed %1 of the %n later frames; compositing them…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); stopped after %2.</source>
        <translation>
            <numerusform>The re-run changed %1 of the %n later frame; stopped after %2.</numerusform>
            <numerusform>The re-run changed %1 of the %n later frames; stopped after %2.</numerusform>
        </translation>
    </message>
</context>
</TS>
