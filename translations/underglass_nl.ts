<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nl_NL" sourcelanguage="en_GB">
<context>
    <name>cli</name>
    <message>
        <source>expected one FILE</source>
        <translation>één FILE verwacht</translation>
    </message>
    <message>
        <source>Describe an Underglass project.</source>
        <translation>Beschrijf een Underglass-project.</translation>
    </message>
    <message>
        <source>The .ugproj file.</source>
        <translation>Het .ugproj-bestand.</translation>
    </message>
    <message>
        <source>Print JSON on stdout, for programs.</source>
        <translation>Schrijf JSON naar stdout, voor programma&apos;s.</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>laden</translation>
    </message>
    <message>
        <source>Project:   %1</source>
        <translation>Project:   %1</translation>
    </message>
    <message>
        <source>Canvas:    %1x%2 cells, %3x%4 mm, %5</source>
        <translation>Doek:      %1x%2 cellen, %3x%4 mm, %5</translation>
    </message>
    <message>
        <source>Frame rate: %1 fps</source>
        <translation>Beeldsnelheid: %1 fps</translation>
    </message>
    <message>
        <source>Palette:   %1 pigments</source>
        <translation>Palet:     %1 pigmenten</translation>
    </message>
    <message>
        <source>Scene &apos;%1&apos;</source>
        <translation>Scène &apos;%1&apos;</translation>
    </message>
    <message>
        <source>Shot &apos;%1&apos;: %2 frames, %3 layers</source>
        <translation>Shot &apos;%1&apos;: %2 beelden, %3 lagen</translation>
    </message>
    <message>
        <source>Check an Underglass project; exit 0 when it is sound, 1 naming the first problem.</source>
        <translation>Controleer een Underglass-project; afsluitcode 0 als het in orde is, 1 met het eerste probleem.</translation>
    </message>
    <message>
        <source>%1: ok</source>
        <translation>%1: in orde</translation>
    </message>
    <message>
        <source>Create a project file</source>
        <translation>Maak een projectbestand</translation>
    </message>
    <message>
        <source>Describe a project file (--json for programs)</source>
        <translation>Beschrijf een projectbestand (--json voor programma&apos;s)</translation>
    </message>
    <message>
        <source>Check a project file; exit 1 naming the problem</source>
        <translation>Controleer een projectbestand; afsluitcode 1 met het probleem</translation>
    </message>
    <message>
        <source>Export shots as colour-managed image sequences</source>
        <translation>Exporteer shots als kleurbeheerde beeldreeksen</translation>
    </message>
    <message>
        <source>Build a project by replaying a recorded session</source>
        <translation>Bouw een project door een opgenomen sessie af te spelen</translation>
    </message>
    <message>
        <source>Track an FTIR video; contacts as JSON Lines on stdout</source>
        <translation>Volg een FTIR-video; contacten als JSON Lines op stdout</translation>
    </message>
    <message>
        <source>Usage: underglass-cli COMMAND [options]</source>
        <translation>Gebruik: underglass-cli OPDRACHT [opties]</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Opdrachten:</translation>
    </message>
    <message>
        <source>Run &apos;underglass-cli COMMAND --help&apos; for a command&apos;s options.</source>
        <translation>Voer &apos;underglass-cli OPDRACHT --help&apos; uit voor de opties van een opdracht.</translation>
    </message>
    <message>
        <source>Try &apos;underglass-cli %1 --help&apos;.</source>
        <translation>Probeer &apos;underglass-cli %1 --help&apos;.</translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>onbekende opdracht &apos;%1&apos;</translation>
    </message>
    <message>
        <source>Create an Underglass project file.</source>
        <translation>Maak een Underglass-projectbestand.</translation>
    </message>
    <message>
        <source>The .ugproj file to create.</source>
        <translation>Het .ugproj-bestand dat gemaakt wordt.</translation>
    </message>
    <message>
        <source>Canvas size in cells.</source>
        <translation>Grootte van het doek in cellen.</translation>
    </message>
    <message>
        <source>Canvas size in millimetres.</source>
        <translation>Grootte van het doek in millimeters.</translation>
    </message>
    <message>
        <source>Frame rate.</source>
        <translation>Beeldsnelheid.</translation>
    </message>
    <message>
        <source>Number of scenes.</source>
        <translation>Aantal scènes.</translation>
    </message>
    <message>
        <source>Shots per scene.</source>
        <translation>Shots per scène.</translation>
    </message>
    <message>
        <source>Frames per shot.</source>
        <translation>Beelden per shot.</translation>
    </message>
    <message>
        <source>Layers per shot.</source>
        <translation>Lagen per shot.</translation>
    </message>
    <message>
        <source>glass, hot-press, cold-press or rough.</source>
        <translation>glass, hot-press, cold-press of rough.</translation>
    </message>
    <message>
        <source>Fill every layer with non-trivial paint; each frame changes about 5% of the tiles of its predecessor.</source>
        <translation>Vul elke laag met niet-triviale verf; elk beeld verandert ongeveer 5% van de tegels van het vorige.</translation>
    </message>
    <message>
        <source>Seed for --fill and the paper texture.</source>
        <translation>Startwaarde voor --fill en de papierstructuur.</translation>
    </message>
    <message>
        <source>Overwrite an existing file.</source>
        <translation>Overschrijf een bestaand bestand.</translation>
    </message>
    <message>
        <source>expected one FILE, got %1</source>
        <translation>één FILE verwacht, %1 gekregen</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos; (glass, hot-press, cold-press, rough)</source>
        <translation>onbekende ondergrond &apos;%1&apos; (glass, hot-press, cold-press, rough)</translation>
    </message>
    <message>
        <source>%1: the file exists (use --force to overwrite)</source>
        <translation>%1: het bestand bestaat al (gebruik --force om te overschrijven)</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>opslaan</translation>
    </message>
    <message>
        <source>created %1: %2x%3 cells, %4 scene(s), %5 shot(s), %6 frame(s), %7 layer(s)</source>
        <translation>%1 gemaakt: %2x%3 cellen, %4 scène(s), %5 shot(s), %6 beeld(en), %7 la(a)g(en)</translation>
    </message>
    <message>
        <source>replaying</source>
        <translation>afspelen</translation>
    </message>
    <message>
        <source>Build a project by replaying a recorded session (.ugsession).</source>
        <translation>Bouw een project door een opgenomen sessie (.ugsession) af te spelen.</translation>
    </message>
    <message>
        <source>The .ugsession file.</source>
        <translation>Het .ugsession-bestand.</translation>
    </message>
    <message>
        <source>The .ugproj file to write.</source>
        <translation>Het .ugproj-bestand dat geschreven wordt.</translation>
    </message>
    <message>
        <source>Simulate at K times the recorded resolution (same size in mm).</source>
        <translation>Simuleer op K keer de opgenomen resolutie (zelfde grootte in mm).</translation>
    </message>
    <message>
        <source>Simulation threads (0: all cores). The result does not depend on it.</source>
        <translation>Simulatiethreads (0: alle kernen). Het resultaat hangt er niet van af.</translation>
    </message>
    <message>
        <source>Overwrite an existing output file.</source>
        <translation>Overschrijf een bestaand uitvoerbestand.</translation>
    </message>
    <message>
        <source>expected one SESSION</source>
        <translation>één SESSION verwacht</translation>
    </message>
    <message>
        <source>--out FILE is required</source>
        <translation>--out FILE is verplicht</translation>
    </message>
    <message>
        <source>interrupted; %1 was not written</source>
        <translation>onderbroken; %1 is niet geschreven</translation>
    </message>
    <message>
        <source>replayed %1 events into %2: %3 frame(s), %4x%5 cells</source>
        <translation>%1 gebeurtenissen afgespeeld naar %2: %3 beeld(en), %4x%5 cellen</translation>
    </message>
    <message>
        <source>Simulation backend: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display).</source>
        <translation>Simulatiebackend: cpu (de referentie, standaard) of gl (OpenGL 4.3-compute; vereist een display).</translation>
    </message>
    <message>
        <source>unknown backend &apos;%1&apos; (cpu, gl)</source>
        <translation>onbekende backend &apos;%1&apos; (cpu, gl)</translation>
    </message>
    <message>
        <source>the GL backend is not available: %1</source>
        <translation>de GL-backend is niet beschikbaar: %1</translation>
    </message>
    <message>
        <source>backend: %1</source>
        <translation>backend: %1</translation>
    </message>
    <message>
        <source>%1 is a folder, not a project file</source>
        <translation>%1 is een map, geen projectbestand</translation>
    </message>
    <message>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1: de map %2 is niet schrijfbaar</translation>
    </message>
    <message>
        <source>%1: cannot create the folder %2</source>
        <translation>%1: kan de map %2 niet maken</translation>
    </message>
    <message>
        <source>stdout: cannot write: %1</source>
        <translation>stdout: kan niet schrijven: %1</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: bestand bestaat niet</translation>
    </message>
    <message>
        <source>%1 is not in this folder; replaying the installed %2</source>
        <translation>%1 staat niet in deze map; de geïnstalleerde %2 wordt afgespeeld</translation>
    </message>
    <message>
        <source>the GL backend needs a display, but no X server answers on DISPLAY &apos;%1&apos;</source>
        <translation>de GL-backend heeft een beeldscherm nodig, maar geen X-server antwoordt op DISPLAY &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1 is empty: name the project file to write</source>
        <translation>%1 is leeg: geef de naam van het projectbestand dat geschreven moet worden</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; names a folder: name the project file to write in it</source>
        <translation>%1 &apos;%2&apos; is een map: geef de naam van het projectbestand dat erin moet komen</translation>
    </message>
    <message>
        <source>--out %1 is the session being replayed: it would be replaced by the project</source>
        <translation>--out %1 is de sessie die wordt afgespeeld: die zou door het project worden vervangen</translation>
    </message>
    <message>
        <source>the GL backend needs a display, but no Qt platform starts with %1</source>
        <translation>de GL-backend heeft een beeldscherm nodig, maar geen Qt-platform start met %1</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is not valid UTF-8, which is how file names and options are read: rename the file</source>
        <translation>argument &apos;%1&apos; is geen geldige UTF-8, de codering waarin bestandsnamen en opties worden gelezen: hernoem het bestand</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Paint-on-glass animation</source>
        <translation>Animatie met verf op glas</translation>
    </message>
    <message>
        <source>A project to open (.ugproj)</source>
        <translation>Een project om te openen (.ugproj)</translation>
    </message>
    <message>
        <source>Simulation backend for this run: auto (the GPU unless it is a software renderer), cpu (the reference) or gl (OpenGL 4.3 compute). Default: the Canvas &gt; Simulation Backend choice.</source>
        <translation>Simulatiebackend voor deze run: auto (de GPU, tenzij het een softwarerenderer is), cpu (de referentie) of gl (OpenGL 4.3-compute). Standaard: de keuze bij Doek &gt; Simulatiebackend.</translation>
    </message>
    <message>
        <source>unknown backend &apos;%1&apos; (auto, cpu, gl)</source>
        <translation>onbekende backend &apos;%1&apos; (auto, cpu, gl)</translation>
    </message>
</context>
<context>
    <name>ug::cli</name>
    <message>
        <source>--size &apos;%1&apos; is not WxH (e.g. 1024x1024)</source>
        <translation>--size &apos;%1&apos; is niet BxH (bijv. 1024x1024)</translation>
    </message>
    <message>
        <source>--size %1 is outside 1x1 to 16384x16384</source>
        <translation>--size %1 ligt buiten 1x1 tot 16384x16384</translation>
    </message>
    <message>
        <source>--mm &apos;%1&apos; is not a positive WxH in millimetres (e.g. 200x150)</source>
        <translation>--mm &apos;%1&apos; is geen positieve BxH in millimeters (bijv. 200x150)</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; must be a whole number from %3 to %4</source>
        <translation>%1 &apos;%2&apos; moet een geheel getal van %3 tot %4 zijn</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; must be a number from %3 to %4</source>
        <translation>%1 &apos;%2&apos; moet een getal van %3 tot %4 zijn</translation>
    </message>
    <message>
        <source>Export shots as colour-managed image sequences.</source>
        <translation>Exporteer shots als kleurbeheerde beeldreeksen.</translation>
    </message>
    <message>
        <source>The .ugproj file.</source>
        <translation>Het .ugproj-bestand.</translation>
    </message>
    <message>
        <source>Scene by number (1-based) or name; default 1.</source>
        <translation>Scène op nummer (vanaf 1) of naam; standaard 1.</translation>
    </message>
    <message>
        <source>Shot by number (1-based) or name; default 1.</source>
        <translation>Shot op nummer (vanaf 1) of naam; standaard 1.</translation>
    </message>
    <message>
        <source>Every shot of the scene (the pattern may use {shot}).</source>
        <translation>Elk shot van de scène (het patroon mag {shot} gebruiken).</translation>
    </message>
    <message>
        <source>Timeline frame range A-B (inclusive), or one frame A.</source>
        <translation>Beeldbereik A-B op de tijdlijn (inclusief), of één beeld A.</translation>
    </message>
    <message>
        <source>exr, tiff, png or dpx.</source>
        <translation>exr, tiff, png of dpx.</translation>
    </message>
    <message>
        <source>Output colour space (default: the working space for EXR, sRGB Encoded Rec.709 otherwise).</source>
        <translation>Uitvoerkleurruimte (standaard: de werkruimte voor EXR, anders sRGB Encoded Rec.709).</translation>
    </message>
    <message>
        <source>Apply a display/view transform instead of --colorspace (with --view).</source>
        <translation>Pas een display/view-transformatie toe in plaats van --colorspace (met --view).</translation>
    </message>
    <message>
        <source>The view of --display.</source>
        <translation>De view van --display.</translation>
    </message>
    <message>
        <source>Resolution scale K (with --resimulate: simulate at K times the resolution).</source>
        <translation>Resolutieschaal K (met --resimulate: simuleer op K keer de resolutie).</translation>
    </message>
    <message>
        <source>Output pattern, e.g. frames/shot_####.exr (# = frame number digits).</source>
        <translation>Uitvoerpatroon, bijv. frames/shot_####.exr (# = cijfers van het beeldnummer).</translation>
    </message>
    <message>
        <source>EXR: add water, height, wetness and pigment density channels.</source>
        <translation>EXR: voeg kanalen toe voor water, hoogte, natheid en pigmentdichtheid.</translation>
    </message>
    <message>
        <source>EXR: 32-bit float instead of half.</source>
        <translation>EXR: 32-bit float in plaats van half.</translation>
    </message>
    <message>
        <source>EXR compression (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab).</source>
        <translation>EXR-compressie (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab).</translation>
    </message>
    <message>
        <source>Bits per channel: PNG 8|16, TIFF 8|16|32, DPX 10|16.</source>
        <translation>Bits per kanaal: PNG 8|16, TIFF 8|16|32, DPX 10|16.</translation>
    </message>
    <message>
        <source>Re-run the shot from its recorded input instead of exporting the stored paint.</source>
        <translation>Simuleer het shot opnieuw vanuit de opgenomen invoer in plaats van de opgeslagen verf te exporteren.</translation>
    </message>
    <message>
        <source>expected one FILE</source>
        <translation>één FILE verwacht</translation>
    </message>
    <message>
        <source>--format exr|tiff|png|dpx is required</source>
        <translation>--format exr|tiff|png|dpx is verplicht</translation>
    </message>
    <message>
        <source>--out PATTERN is required</source>
        <translation>--out PATTERN is verplicht</translation>
    </message>
    <message>
        <source>--shot and --all-shots exclude each other</source>
        <translation>--shot en --all-shots sluiten elkaar uit</translation>
    </message>
    <message>
        <source>--display and --view go together</source>
        <translation>--display en --view horen bij elkaar</translation>
    </message>
    <message>
        <source>--display/--view and --colorspace exclude each other</source>
        <translation>--display/--view en --colorspace sluiten elkaar uit</translation>
    </message>
    <message>
        <source>unknown format &apos;%1&apos; (exr, tiff, png, dpx)</source>
        <translation>onbekend formaat &apos;%1&apos; (exr, tiff, png, dpx)</translation>
    </message>
    <message>
        <source>--float is for EXR; use --bits for other formats</source>
        <translation>--float is voor EXR; gebruik --bits voor andere formaten</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not A-B or A (frame numbers from 1)</source>
        <translation>--frames &apos;%1&apos; is niet A-B of A (beeldnummers vanaf 1)</translation>
    </message>
    <message>
        <source>--frames %1 is empty or starts before frame 1</source>
        <translation>--frames %1 is leeg of begint vóór beeld 1</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>laden</translation>
    </message>
    <message>
        <source>%1: no scene &apos;%2&apos; (it has %3)</source>
        <translation>%1: geen scène &apos;%2&apos; (het heeft er %3)</translation>
    </message>
    <message>
        <source>%1: scene &apos;%2&apos; has no shot &apos;%3&apos; (it has %4)</source>
        <translation>%1: scène &apos;%2&apos; heeft geen shot &apos;%3&apos; (ze heeft er %4)</translation>
    </message>
    <message>
        <source>--all-shots needs {shot} in --out so that shots do not overwrite each other</source>
        <translation>--all-shots heeft {shot} in --out nodig, zodat shots elkaar niet overschrijven</translation>
    </message>
    <message>
        <source>re-simulating %1</source>
        <translation>%1 opnieuw simuleren</translation>
    </message>
    <message>
        <source>exporting %1</source>
        <translation>%1 exporteren</translation>
    </message>
    <message>
        <source>interrupted: %1; the frames written are complete</source>
        <translation>onderbroken: %1; de geschreven beelden zijn volledig</translation>
    </message>
    <message>
        <source>%1: %2 frames, %3 .. %4</source>
        <translation>%1: %2 beelden, %3 .. %4</translation>
    </message>
    <message>
        <source>exported %1 frame(s)</source>
        <translation>%1 beeld(en) geëxporteerd</translation>
    </message>
    <message>
        <source>Track fingers, brushes and tissue in an FTIR infrared video; print the contacts as JSON Lines.</source>
        <translation>Volg vingers, penselen en tissues in een infrarood FTIR-video; schrijf de contacten als JSON Lines.</translation>
    </message>
    <message>
        <source>The infrared video (any format OpenCV reads)</source>
        <translation>De infraroodvideo (elk formaat dat OpenCV leest)</translation>
    </message>
    <message>
        <source>Camera-to-canvas calibration (JSON, as saved by Underglass)</source>
        <translation>Kalibratie van camera naar doek (JSON, zoals Underglass die opslaat)</translation>
    </message>
    <message>
        <source>Canvas size in mm when there is no calibration (default: 1 mm per pixel)</source>
        <translation>Grootte van het doek in mm als er geen kalibratie is (standaard: 1 mm per pixel)</translation>
    </message>
    <message>
        <source>Leave the footprint masks out</source>
        <translation>Laat de afdrukmaskers weg</translation>
    </message>
    <message>
        <source>expected exactly one VIDEO</source>
        <translation>precies één VIDEO verwacht</translation>
    </message>
    <message>
        <source>--canvas-mm &apos;%1&apos; is not a positive WxH in millimetres (e.g. 400x300)</source>
        <translation>--canvas-mm &apos;%1&apos; is geen positieve BxH in millimeters (bijv. 400x300)</translation>
    </message>
    <message>
        <source>the calibration is for a %1 x %2 mm canvas, not %3</source>
        <translation>de kalibratie is voor een doek van %1 x %2 mm, niet %3</translation>
    </message>
    <message>
        <source>%1: the calibration is for a %2 x %3 camera, the video is %4 x %5</source>
        <translation>%1: de kalibratie is voor een camera van %2 x %3, de video is %4 x %5</translation>
    </message>
    <message>
        <source>track: frame %1 of %2 (%3%)</source>
        <translation>volgen: beeld %1 van %2 (%3%)</translation>
    </message>
    <message>
        <source>track: frame %1</source>
        <translation>volgen: beeld %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>track: %1 frames, %2 contact events%3</source>
        <translation>volgen: %1 beelden, %2 contactgebeurtenissen%3</translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation> (onderbroken)</translation>
    </message>
    <message>
        <source>the command runs without a window system (start it with a display)</source>
        <translation>de opdracht draait zonder venstersysteem (start haar met een display)</translation>
    </message>
    <message>
        <source>this build has no OpenGL backend</source>
        <translation>deze build heeft geen OpenGL-backend</translation>
    </message>
    <message>
        <source>With --resimulate: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display).</source>
        <translation>Met --resimulate: cpu (de referentie, standaard) of gl (OpenGL 4.3-compute; vereist een display).</translation>
    </message>
    <message>
        <source>--backend chooses the simulation of --resimulate; stored paint is exported as it is</source>
        <translation>--backend kiest de simulatie van --resimulate; opgeslagen verf wordt geëxporteerd zoals ze is</translation>
    </message>
    <message>
        <source>--colorspace needs the name of a colour space</source>
        <translation>--colorspace heeft de naam van een kleurruimte nodig</translation>
    </message>
    <message>
        <source>--float and --bits exclude each other (--float is --bits 32)</source>
        <translation>--float en --bits sluiten elkaar uit (--float is --bits 32)</translation>
    </message>
    <message>
        <source>--compression is for EXR (the other formats have one each)</source>
        <translation>--compression is voor EXR (de andere formaten hebben er elk één)</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; ends in .%2, but --format %3 writes .%4 files</source>
        <translation>--out &apos;%1&apos; eindigt op .%2, maar --format %3 schrijft .%4-bestanden</translation>
    </message>
    <message>
        <source>shots &apos;%1&apos; and &apos;%2&apos; would write the same files (%3): rename one of them</source>
        <translation>de shots &apos;%1&apos; en &apos;%2&apos; zouden dezelfde bestanden schrijven (%3): hernoem er een</translation>
    </message>
    <message>
        <source>stdout: cannot write: %1</source>
        <translation>stdout: kan niet schrijven: %1</translation>
    </message>
    <message>
        <source>interrupted; stdout has the contacts of the first %1 frames only</source>
        <translation>onderbroken; stdout bevat alleen de contacten van de eerste %1 beelden</translation>
    </message>
    <message>
        <source>Overwrite frames that exist already.</source>
        <translation>Bestaande beelden overschrijven.</translation>
    </message>
    <message>
        <source>Paint over a transparent substrate (RGBA: premultiplied in EXR and TIFF, straight in PNG).</source>
        <translation>Verf op een transparante ondergrond (RGBA: voorvermenigvuldigd in EXR en TIFF, recht in PNG).</translation>
    </message>
    <message>
        <source>%1: the frame exists (use --force to overwrite)</source>
        <translation>%1: het beeld bestaat al (gebruik --force om te overschrijven)</translation>
    </message>
    <message>
        <source>interrupted while loading %1; nothing was written</source>
        <translation>onderbroken tijdens het laden van %1; er is niets geschreven</translation>
    </message>
</context>
<context>
    <name>ug::core</name>
    <message>
        <source>%1 stroke</source>
        <translation>%1-streek</translation>
    </message>
    <message>
        <source>cannot compress canvas data: %1</source>
        <translation>kan de doekgegevens niet comprimeren: %1</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: bestand bestaat niet</translation>
    </message>
    <message>
        <source>%1: not a file</source>
        <translation>%1: geen bestand</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1: kan niet lezen: %2</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (not an SQLite database)</source>
        <translation>%1: geen Underglass-project (geen SQLite-database)</translation>
    </message>
    <message>
        <source>%1: the file is truncated (%2 bytes)</source>
        <translation>%1: het bestand is afgekapt (%2 bytes)</translation>
    </message>
    <message>
        <source>%1: the file is truncated (%2 of %3 bytes)</source>
        <translation>%1: het bestand is afgekapt (%2 van %3 bytes)</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (application id 0x%2)</source>
        <translation>%1: geen Underglass-project (application id 0x%2)</translation>
    </message>
    <message>
        <source>%1: written by a newer Underglass (schema %2); this version reads schemas %3 to %4</source>
        <translation>%1: geschreven door een nieuwere Underglass (schema %2); deze versie leest schema&apos;s %3 tot %4</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (schema %2)</source>
        <translation>%1: geen Underglass-project (schema %2)</translation>
    </message>
    <message>
        <source>the guides are not a JSON array</source>
        <translation>de hulplijnen zijn geen JSON-array</translation>
    </message>
    <message>
        <source>more than 1000 guides</source>
        <translation>meer dan 1000 hulplijnen</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has unknown kind &apos;%2&apos;</source>
        <translation>hulplijn &apos;%1&apos; heeft onbekende soort &apos;%2&apos;</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has a malformed outline point</source>
        <translation>hulplijn &apos;%1&apos; heeft een misvormd contourpunt</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has unknown easing &apos;%2&apos;</source>
        <translation>hulplijn &apos;%1&apos; heeft onbekende easing &apos;%2&apos;</translation>
    </message>
    <message>
        <source>is not valid JSON (%1)</source>
        <translation>is geen geldige JSON (%1)</translation>
    </message>
    <message>
        <source>is not a JSON array</source>
        <translation>is geen JSON-array</translation>
    </message>
    <message>
        <source>has %1 presets, at most %2</source>
        <translation>heeft %1 voorinstellingen, hoogstens %2</translation>
    </message>
    <message>
        <source>preset %1 is not an object</source>
        <translation>voorinstelling %1 is geen object</translation>
    </message>
    <message>
        <source>preset %1 has no name</source>
        <translation>voorinstelling %1 heeft geen naam</translation>
    </message>
    <message>
        <source>preset %1 (&apos;%2&apos;): &apos;%3&apos; is missing or not a %4</source>
        <translation>voorinstelling %1 (&apos;%2&apos;): &apos;%3&apos; ontbreekt of is geen %4</translation>
    </message>
    <message>
        <source>boolean</source>
        <translation>booleaanse waarde</translation>
    </message>
    <message>
        <source>whole number</source>
        <translation>geheel getal</translation>
    </message>
    <message>
        <source>number</source>
        <translation>getal</translation>
    </message>
    <message>
        <source>preset %1: %2</source>
        <translation>voorinstelling %1: %2</translation>
    </message>
    <message>
        <source>preset %1: the name &apos;%2&apos; is used twice</source>
        <translation>voorinstelling %1: de naam &apos;%2&apos; wordt twee keer gebruikt</translation>
    </message>
    <message>
        <source>the project has %1 brush presets; at most %2 can be saved</source>
        <translation>het project heeft %1 penseelvoorinstellingen; hoogstens %2 kunnen worden opgeslagen</translation>
    </message>
    <message>
        <source>the canvas data is not a zstd frame</source>
        <translation>de doekgegevens zijn geen zstd-frame</translation>
    </message>
    <message>
        <source>the canvas data declares %1 bytes</source>
        <translation>de doekgegevens geven %1 bytes op</translation>
    </message>
    <message>
        <source>the canvas data is damaged (%1)</source>
        <translation>de doekgegevens zijn beschadigd (%1)</translation>
    </message>
    <message>
        <source>the canvas data has an unknown format</source>
        <translation>de doekgegevens hebben een onbekend formaat</translation>
    </message>
    <message>
        <source>the canvas data has a size of %1x%2 cells</source>
        <translation>de doekgegevens hebben een grootte van %1x%2 cellen</translation>
    </message>
    <message>
        <source>the canvas data has %1 channels</source>
        <translation>de doekgegevens hebben %1 kanalen</translation>
    </message>
    <message>
        <source>the canvas data has %1 pigment slots and %2 channels</source>
        <translation>de doekgegevens hebben %1 pigmentplaatsen en %2 kanalen</translation>
    </message>
    <message>
        <source>the canvas data has %1 tiles where %2x%3 cells need %4</source>
        <translation>de doekgegevens hebben %1 tegels, terwijl %2x%3 cellen er %4 nodig hebben</translation>
    </message>
    <message>
        <source>the canvas data is truncated</source>
        <translation>de doekgegevens zijn afgekapt</translation>
    </message>
    <message>
        <source>the canvas data has %1 bytes too many</source>
        <translation>de doekgegevens hebben %1 bytes te veel</translation>
    </message>
    <message>
        <source>cannot resample frame %1: %2</source>
        <translation>kan beeld %1 niet herbemonsteren: %2</translation>
    </message>
    <message>
        <source>the canvas data is damaged (its header cannot be read)</source>
        <translation>de doekgegevens zijn beschadigd (de kop is onleesbaar)</translation>
    </message>
    <message>
        <source>the canvas data is %1x%2 cells; the canvas is %3x%4</source>
        <translation>de doekgegevens zijn %1x%2 cellen; het doek is %3x%4</translation>
    </message>
    <message>
        <source>the canvas data has a size of %1x%2 cells and %3 channels</source>
        <translation>de doekgegevens hebben een grootte van %1x%2 cellen en %3 kanalen</translation>
    </message>
    <message>
        <source>the canvas data declares %1 bytes for %2x%3 cells with %4 channels</source>
        <translation>de doekgegevens geven %1 bytes op voor %2x%3 cellen met %4 kanalen</translation>
    </message>
    <message>
        <source>the brush presets are %1 characters long, more than the %2 a project holds</source>
        <translation>de penseelvoorinstellingen zijn %1 tekens lang, meer dan de %2 die een project bevat</translation>
    </message>
    <message>
        <source>the project&apos;s name</source>
        <translation>de naam van het project</translation>
    </message>
    <message>
        <source>a pigment&apos;s name</source>
        <translation>de naam van een pigment</translation>
    </message>
    <message>
        <source>the name of scene &apos;%1&apos;</source>
        <translation>de naam van scène &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the name of shot &apos;%1&apos;</source>
        <translation>de naam van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the reference image name of shot &apos;%1&apos;</source>
        <translation>de naam van de referentieafbeelding van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the name of layer &apos;%1&apos;</source>
        <translation>de naam van laag &apos;%1&apos;</translation>
    </message>
    <message>
        <source>a key label of shot &apos;%1&apos;</source>
        <translation>een sleutellabel van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1: %2 is %3 characters long, more than the %4 a project holds</source>
        <translation>%1: %2 is %3 tekens lang, meer dan de %4 die een project bevat</translation>
    </message>
    <message>
        <source>%1: %2 is %3 MB, more than the %4 MB a project holds</source>
        <translation>%1: %2 is %3 MB, meer dan de %4 MB die een project bevat</translation>
    </message>
    <message>
        <source>the reference image of shot &apos;%1&apos;</source>
        <translation>de referentieafbeelding van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the guides of shot &apos;%1&apos;</source>
        <translation>de hulplijnen van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the recorded input of a frame of shot &apos;%1&apos;</source>
        <translation>de opgenomen invoer van een beeld van shot &apos;%1&apos;</translation>
    </message>
    <message>
        <source>another program is using the file and holds it locked; close the project there and try again</source>
        <translation>een ander programma gebruikt het bestand en houdt het vergrendeld; sluit het project daar en probeer het opnieuw</translation>
    </message>
    <message>
        <source>the file, or its folder, may not be written to</source>
        <translation>er mag niet naar het bestand of de map ervan worden geschreven</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>de schijf is vol</translation>
    </message>
    <message>
        <source>the file is damaged: it is not a readable project database</source>
        <translation>het bestand is beschadigd: het is geen leesbare projectdatabase</translation>
    </message>
    <message>
        <source>the file cannot be opened: check that it and its folder exist and may be accessed</source>
        <translation>het bestand kan niet worden geopend: controleer of het bestand en de map ervan bestaan en toegankelijk zijn</translation>
    </message>
    <message>
        <source>reading or writing the disk failed (a failing disk, or a lost network share)</source>
        <translation>lezen van of schrijven naar de schijf is mislukt (een defecte schijf of een verbroken netwerkshare)</translation>
    </message>
    <message>
        <source>access to the file was denied</source>
        <translation>toegang tot het bestand is geweigerd</translation>
    </message>
    <message>
        <source>there is not enough memory</source>
        <translation>er is niet genoeg geheugen</translation>
    </message>
    <message>
        <source>the project database reported an error</source>
        <translation>de projectdatabase meldde een fout</translation>
    </message>
    <message>
        <source>%1: cannot save the project: %2 (SQLite: %3)</source>
        <translation>%1: kan het project niet opslaan: %2 (SQLite: %3)</translation>
    </message>
    <message>
        <source>%1: cannot open the project: %2 (SQLite: %3)</source>
        <translation>%1: kan het project niet openen: %2 (SQLite: %3)</translation>
    </message>
</context>
<context>
    <name>ug::core::Autosaver</name>
    <message>
        <source>could not write &apos;%1&apos;: %2</source>
        <translation>kan &apos;%1&apos; niet schrijven: %2</translation>
    </message>
</context>
<context>
    <name>ug::core::CanvasCodec</name>
    <message>
        <source>the data holds a canvas, not a mask</source>
        <translation>de gegevens bevatten een doek, geen masker</translation>
    </message>
    <message>
        <source>the data holds a mask, not a canvas</source>
        <translation>de gegevens bevatten een masker, geen doek</translation>
    </message>
</context>
<context>
    <name>ug::core::ColorConfig</name>
    <message>
        <source>%1: not a usable OpenColorIO config: %2</source>
        <translation>%1: geen bruikbare OpenColorIO-configuratie: %2</translation>
    </message>
    <message>
        <source>display &apos;%1&apos; view &apos;%2&apos;: %3</source>
        <translation>display &apos;%1&apos; view &apos;%2&apos;: %3</translation>
    </message>
    <message>
        <source>unknown colour space &apos;%1&apos; (the config has: %2)</source>
        <translation>onbekende kleurruimte &apos;%1&apos; (de configuratie heeft: %2)</translation>
    </message>
    <message>
        <source>colour conversion needs 3 or 4 channels, not %1</source>
        <translation>kleurconversie heeft 3 of 4 kanalen nodig, geen %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; to &apos;%2&apos;: %3</source>
        <translation>&apos;%1&apos; naar &apos;%2&apos;: %3</translation>
    </message>
    <message>
        <source>%1: the colour configuration has no role &apos;%2&apos;: Underglass needs it to convert its pixels (&apos;%3&apos; of its built-in configuration) into this configuration</source>
        <translation>%1: de kleurconfiguratie heeft geen rol &apos;%2&apos;: Underglass heeft die nodig om zijn pixels (&apos;%3&apos; van zijn ingebouwde configuratie) naar deze configuratie om te zetten</translation>
    </message>
    <message>
        <source>%1: the colour configuration&apos;s role &apos;%2&apos; is &apos;%3&apos;, not a scene-referred colour space: Underglass needs one to convert its pixels (&apos;%4&apos; of its built-in configuration) into this configuration</source>
        <translation>%1: de rol &apos;%2&apos; van de kleurconfiguratie is &apos;%3&apos;, geen scene-referred kleurruimte: Underglass heeft die nodig om zijn pixels (&apos;%4&apos; van zijn ingebouwde configuratie) naar deze configuratie om te zetten</translation>
    </message>
</context>
<context>
    <name>ug::core::ExportOptions</name>
    <message>
        <source>--out: an output pattern is required, e.g. frames/shot_####.exr</source>
        <translation>--out: een uitvoerpatroon is verplicht, bijv. frames/shot_####.exr</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; has no frame number field (# or %04d)</source>
        <translation>--out &apos;%1&apos; heeft geen veld voor het beeldnummer (# of %04d)</translation>
    </message>
    <message>
        <source>the output folder %1 is not a writable folder</source>
        <translation>de uitvoermap %1 is geen beschrijfbare map</translation>
    </message>
    <message>
        <source>unknown display &apos;%1&apos; (the config has: %2)</source>
        <translation>onbekende display &apos;%1&apos; (de configuratie heeft: %2)</translation>
    </message>
    <message>
        <source>unknown view &apos;%1&apos; for display &apos;%2&apos; (it has: %3)</source>
        <translation>onbekende view &apos;%1&apos; voor display &apos;%2&apos; (die heeft: %3)</translation>
    </message>
    <message>
        <source>unknown colour space &apos;%1&apos; (the config has: %2)</source>
        <translation>onbekende kleurruimte &apos;%1&apos; (de configuratie heeft: %2)</translation>
    </message>
    <message>
        <source>--scale %1 is outside 0..8</source>
        <translation>--scale %1 ligt buiten 0..8</translation>
    </message>
    <message>
        <source>EXR is written as half (16) or float (32), not %1 bits</source>
        <translation>EXR wordt geschreven als half (16) of float (32), niet %1 bits</translation>
    </message>
    <message>
        <source>unknown EXR compression &apos;%1&apos; (%2)</source>
        <translation>onbekende EXR-compressie &apos;%1&apos; (%2)</translation>
    </message>
    <message>
        <source>PNG is written with 8 or 16 bits, not %1</source>
        <translation>PNG wordt geschreven met 8 of 16 bits, niet %1</translation>
    </message>
    <message>
        <source>TIFF is written with 8, 16 or 32 bits, not %1</source>
        <translation>TIFF wordt geschreven met 8, 16 of 32 bits, niet %1</translation>
    </message>
    <message>
        <source>DPX is written with 10 or 16 bits, not %1</source>
        <translation>DPX wordt geschreven met 10 of 16 bits, niet %1</translation>
    </message>
    <message>
        <source>DPX export does not carry alpha; use EXR, TIFF or PNG</source>
        <translation>DPX-export draagt geen alfa; gebruik EXR, TIFF of PNG</translation>
    </message>
    <message>
        <source>AOVs need EXR (they are extra channels of the same file)</source>
        <translation>AOV&apos;s vereisen EXR (het zijn extra kanalen van hetzelfde bestand)</translation>
    </message>
    <message>
        <source>frame range %1-%2 is empty</source>
        <translation>beeldbereik %1-%2 is leeg</translation>
    </message>
    <message>
        <source>the output folder %1 cannot be created</source>
        <translation>de uitvoermap %1 kan niet worden gemaakt</translation>
    </message>
    <message>
        <source>the colour configuration has no colour space &apos;sRGB Encoded Rec.709&apos;, the default for %1 files: name one with --colorspace (the config has: %2)</source>
        <translation>de kleurconfiguratie heeft geen kleurruimte &apos;sRGB Encoded Rec.709&apos;, de standaard voor %1-bestanden: noem er een met --colorspace (de configuratie heeft: %2)</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; has %2 frame number fields (# runs or %04d) in its file name: it may have only one</source>
        <translation>--out &apos;%1&apos; heeft %2 beeldnummervelden (reeksen # of %04d) in de bestandsnaam: er mag er maar één zijn</translation>
    </message>
</context>
<context>
    <name>ug::core::Exporter</name>
    <message>
        <source>no shot with id %1</source>
        <translation>geen shot met id %1</translation>
    </message>
    <message>
        <source>frame range %1-%2 is outside the shot&apos;s frames %3-%4</source>
        <translation>beeldbereik %1-%2 ligt buiten de beelden %3-%4 van het shot</translation>
    </message>
    <message>
        <source>cannot write %1 files: %2</source>
        <translation>kan geen %1-bestanden schrijven: %2</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: kan niet schrijven: %2</translation>
    </message>
    <message>
        <source>%1: cannot rename the finished frame into place</source>
        <translation>%1: kan het voltooide beeld niet naar zijn plaats hernoemen</translation>
    </message>
    <message>
        <source>cancelled after %1 of %2 frames</source>
        <translation>geannuleerd na %1 van %2 beelden</translation>
    </message>
    <message>
        <source>frame %1: the composite has a value that is not a finite number (%2) in channel %3 at pixel (%4, %5)</source>
        <translation>beeld %1: de compositie heeft een waarde die geen eindig getal is (%2) in kanaal %3 op pixel (%4, %5)</translation>
    </message>
    <message>
        <source>frame %1: the frame to write has a value that is not a finite number (%2) in channel %3 at pixel (%4, %5)</source>
        <translation>beeld %1: het te schrijven beeld heeft een waarde die geen eindig getal is (%2) in kanaal %3 op pixel (%4, %5)</translation>
    </message>
    <message>
        <source>%1: cannot create a staging folder: %2</source>
        <translation>%1: kan geen tussenmap maken: %2</translation>
    </message>
    <message>
        <source>%1: a file of this name appeared while exporting; it is kept, and the export stops here</source>
        <translation>%1: tijdens de export verscheen een bestand met deze naam; het blijft bewaard en de export stopt hier</translation>
    </message>
    <message>
        <source>%1: cannot rename the finished frame into place: %2</source>
        <translation>%1: het voltooide beeld kan niet op zijn plaats worden hernoemd: %2</translation>
    </message>
</context>
<context>
    <name>ug::core::FrameSimulation</name>
    <message>
        <source>layer &apos;%1&apos; is locked</source>
        <translation>laag &apos;%1&apos; is vergrendeld</translation>
    </message>
    <message>
        <source>layer &apos;%1&apos; has no free pigment slot</source>
        <translation>laag &apos;%1&apos; heeft geen vrije pigmentplaats</translation>
    </message>
    <message>
        <source>The tool could not act here: %1</source>
        <translation>Het gereedschap kon hier niets doen: %1</translation>
    </message>
</context>
<context>
    <name>ug::core::Guide</name>
    <message>
        <source>guide &apos;%1&apos; has %2 outline points, at most 100000</source>
        <translation>hulplijn &apos;%1&apos; heeft %2 contourpunten, hoogstens 100000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has an outline point outside the canvas range</source>
        <translation>hulplijn &apos;%1&apos; heeft een contourpunt buiten het doek</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: keys must be at increasing frames (%2 after %3)</source>
        <translation>hulplijn &apos;%1&apos;: sleutels moeten op oplopende beelden staan (%2 na %3)</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: key frame %2 is outside 0..1000000</source>
        <translation>hulplijn &apos;%1&apos;: sleutelbeeld %2 ligt buiten 0..1000000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: scale %2 at frame %3 is outside 0..1000</source>
        <translation>hulplijn &apos;%1&apos;: schaal %2 op beeld %3 ligt buiten 0..1000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: opacity %2 at frame %3 is outside 0..1</source>
        <translation>hulplijn &apos;%1&apos;: dekking %2 op beeld %3 ligt buiten 0..1</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: key at frame %2 has a non-finite value</source>
        <translation>hulplijn &apos;%1&apos;: sleutel op beeld %2 heeft een niet-eindige waarde</translation>
    </message>
</context>
<context>
    <name>ug::core::LayerModel</name>
    <message>
        <source>Rename layer</source>
        <translation>Laag hernoemen</translation>
    </message>
    <message>
        <source>Show layer</source>
        <translation>Laag tonen</translation>
    </message>
    <message>
        <source>Hide layer</source>
        <translation>Laag verbergen</translation>
    </message>
    <message>
        <source>Lock layer</source>
        <translation>Laag vergrendelen</translation>
    </message>
    <message>
        <source>Unlock layer</source>
        <translation>Laag ontgrendelen</translation>
    </message>
    <message>
        <source>Layer opacity</source>
        <translation>Dekking van de laag</translation>
    </message>
    <message>
        <source>Layer medium</source>
        <translation>Medium van de laag</translation>
    </message>
    <message>
        <source>Layer drying speed</source>
        <translation>Droogsnelheid van de laag</translation>
    </message>
    <message>
        <source>Keep layer wet</source>
        <translation>Laag nat houden</translation>
    </message>
    <message>
        <source>Let layer dry</source>
        <translation>Laag laten drogen</translation>
    </message>
    <message>
        <source>Enable mask</source>
        <translation>Masker inschakelen</translation>
    </message>
    <message>
        <source>Disable mask</source>
        <translation>Masker uitschakelen</translation>
    </message>
    <message>
        <source>Invert mask</source>
        <translation>Masker omkeren</translation>
    </message>
</context>
<context>
    <name>ug::core::LiveSessionRecorder</name>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>kan &apos;%1&apos; niet schrijven: %2</translation>
    </message>
    <message>
        <source>the recording ended where another shot was opened: a session records one shot</source>
        <translation>de opname is gestopt waar een ander shot werd geopend: een sessie neemt één shot op</translation>
    </message>
    <message>
        <source>the recording ended where its last frame was deleted</source>
        <translation>de opname is gestopt waar het laatste beeld ervan werd verwijderd</translation>
    </message>
    <message>
        <source>the recording ended at frame %1, which was made before the recording began</source>
        <translation>de opname is gestopt bij beeld %1, dat gemaakt is voordat de opname begon</translation>
    </message>
    <message>
        <source>the recording ended where every layer was replaced</source>
        <translation>de opname is gestopt waar alle lagen werden vervangen</translation>
    </message>
    <message>
        <source>the recording ended at frame %1, a frame it had deleted that came back (undo or redo)</source>
        <translation>de opname is gestopt bij beeld %1, een beeld dat de opname had verwijderd en dat terugkwam (ongedaan maken of opnieuw)</translation>
    </message>
    <message>
        <source>the recording ended where a contact could not be recorded: %1</source>
        <translation>de opname stopte waar een contact niet kon worden opgenomen: %1</translation>
    </message>
    <message>
        <source>the recording could not be written: it is cut short in &apos;%1&apos;, and &apos;%2&apos; was left as it was</source>
        <translation>de opname kon niet worden geschreven: ze is afgebroken in &apos;%1&apos;, en &apos;%2&apos; is gebleven zoals het was</translation>
    </message>
    <message>
        <source>cannot rename &apos;%1&apos; to &apos;%2&apos; (%3); the recording is in the first</source>
        <translation>kan &apos;%1&apos; niet hernoemen naar &apos;%2&apos; (%3); de opname staat in het eerste</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>ug::core::Loader</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is missing</source>
        <translation>projectinstelling &apos;%1&apos; ontbreekt</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is %2, expected %3 to %4</source>
        <translation>projectinstelling &apos;%1&apos; is %2, verwacht %3 tot %4</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;</source>
        <translation>onbekende ondergrond &apos;%1&apos;</translation>
    </message>
    <message>
        <source>palette entry %1 is out of sequence</source>
        <translation>paletitem %1 staat niet op volgorde</translation>
    </message>
    <message>
        <source>the palette has more than 256 pigments</source>
        <translation>het palet heeft meer dan 256 pigmenten</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos; has an invalid value %2</source>
        <translation>pigment &apos;%1&apos; heeft een ongeldige waarde %2</translation>
    </message>
    <message>
        <source>too many canvas grids</source>
        <translation>te veel doekrasters</translation>
    </message>
    <message>
        <source>grid %1 is %2x%3 cells, the canvas is %4x%5</source>
        <translation>raster %1 is %2x%3 cellen, het doek is %4x%5</translation>
    </message>
    <message>
        <source>grid %1 has %2 channels</source>
        <translation>raster %1 heeft %2 kanalen</translation>
    </message>
    <message>
        <source>grid %1 has a damaged plane list (%2 bytes declared, %3 expected)</source>
        <translation>raster %1 heeft een beschadigde vlakkenlijst (%2 bytes opgegeven, %3 verwacht)</translation>
    </message>
    <message>
        <source>grid %1 has a damaged plane list</source>
        <translation>raster %1 heeft een beschadigde vlakkenlijst</translation>
    </message>
    <message>
        <source>plane %1 is %2 bytes compressed, more than the %3 allowed</source>
        <translation>vlak %1 is %2 bytes gecomprimeerd, meer dan de toegestane %3</translation>
    </message>
    <message>
        <source>plane %1 is not compressed data</source>
        <translation>vlak %1 bevat geen gecomprimeerde gegevens</translation>
    </message>
    <message>
        <source>plane %1 declares %2 bytes uncompressed, expected %3</source>
        <translation>vlak %1 geeft %2 bytes ongecomprimeerd op, verwacht %3</translation>
    </message>
    <message>
        <source>plane %1 cannot be decompressed: %2</source>
        <translation>vlak %1 kan niet gedecomprimeerd worden: %2</translation>
    </message>
    <message>
        <source>short data</source>
        <translation>te weinig gegevens</translation>
    </message>
    <message>
        <source>plane %1 is damaged (its content does not match its hash)</source>
        <translation>vlak %1 is beschadigd (de inhoud komt niet overeen met de hash)</translation>
    </message>
    <message>
        <source>a plane has a %1-byte key, expected %2</source>
        <translation>een vlak heeft een sleutel van %1 bytes, verwacht %2</translation>
    </message>
    <message>
        <source>plane %1 uses unknown codec %2</source>
        <translation>vlak %1 gebruikt onbekende codec %2</translation>
    </message>
    <message>
        <source>%1 refers to grid %2, which does not exist</source>
        <translation>%1 verwijst naar raster %2, dat niet bestaat</translation>
    </message>
    <message>
        <source>grid %1 has unknown channel &apos;%2&apos;</source>
        <translation>raster %1 heeft onbekend kanaal &apos;%2&apos;</translation>
    </message>
    <message>
        <source>plane %1 of %2 is missing</source>
        <translation>vlak %1 van %2 ontbreekt</translation>
    </message>
    <message>
        <source>more than 10000 scenes</source>
        <translation>meer dan 10000 scènes</translation>
    </message>
    <message>
        <source>the project has no scene</source>
        <translation>het project heeft geen scène</translation>
    </message>
    <message>
        <source>more than 100000 shots</source>
        <translation>meer dan 100000 shots</translation>
    </message>
    <message>
        <source>the reference image of shot %1 is larger than 512 MB</source>
        <translation>de referentieafbeelding van shot %1 is groter dan 512 MB</translation>
    </message>
    <message>
        <source>shot %1 has reference opacity %2, expected 0 to 1</source>
        <translation>shot %1 heeft referentiedekking %2, verwacht 0 tot 1</translation>
    </message>
    <message>
        <source>shot %1 belongs to scene %2, which does not exist</source>
        <translation>shot %1 hoort bij scène %2, die niet bestaat</translation>
    </message>
    <message>
        <source>scene %1 has no shot</source>
        <translation>scène %1 heeft geen shot</translation>
    </message>
    <message>
        <source>too many layers</source>
        <translation>te veel lagen</translation>
    </message>
    <message>
        <source>layer %1 belongs to shot %2, which does not exist</source>
        <translation>laag %1 hoort bij shot %2, dat niet bestaat</translation>
    </message>
    <message>
        <source>shot %1 has more than 256 layers</source>
        <translation>shot %1 heeft meer dan 256 lagen</translation>
    </message>
    <message>
        <source>layer %1 has unknown medium &apos;%2&apos;</source>
        <translation>laag %1 heeft onbekend medium &apos;%2&apos;</translation>
    </message>
    <message>
        <source>layer %1 has opacity %2, expected 0 to 1</source>
        <translation>laag %1 heeft dekking %2, verwacht 0 tot 1</translation>
    </message>
    <message>
        <source>layer %1 has drying speed %2, expected 0 to 100</source>
        <translation>laag %1 heeft droogsnelheid %2, verwacht 0 tot 100</translation>
    </message>
    <message>
        <source>layer %1 has %2 pigment slots, the project %3</source>
        <translation>laag %1 heeft %2 pigmentplaatsen, het project %3</translation>
    </message>
    <message>
        <source>layer %1 refers to pigment %2, which is not in the palette</source>
        <translation>laag %1 verwijst naar pigment %2, dat niet in het palet zit</translation>
    </message>
    <message>
        <source>layer id %1 is used twice</source>
        <translation>laag-id %1 wordt twee keer gebruikt</translation>
    </message>
    <message>
        <source>too many frames</source>
        <translation>te veel beelden</translation>
    </message>
    <message>
        <source>frame %1 belongs to shot %2, which does not exist</source>
        <translation>beeld %1 hoort bij shot %2, dat niet bestaat</translation>
    </message>
    <message>
        <source>frame %1 has hold %2, expected 1 to 1000</source>
        <translation>beeld %1 heeft duur %2, verwacht 1 tot 1000</translation>
    </message>
    <message>
        <source>the recorded input of frame %1 is larger than 256 MB</source>
        <translation>de opgenomen invoer van beeld %1 is groter dan 256 MB</translation>
    </message>
    <message>
        <source>frame id %1 is used twice</source>
        <translation>beeld-id %1 wordt twee keer gebruikt</translation>
    </message>
    <message>
        <source>shot %1 has no frame</source>
        <translation>shot %1 heeft geen beeld</translation>
    </message>
    <message>
        <source>shot %1 has no layer</source>
        <translation>shot %1 heeft geen laag</translation>
    </message>
    <message>
        <source>the mask of layer %1</source>
        <translation>het masker van laag %1</translation>
    </message>
    <message>
        <source>a canvas refers to frame %1, which does not exist</source>
        <translation>een doek verwijst naar beeld %1, dat niet bestaat</translation>
    </message>
    <message>
        <source>a canvas of frame %1 refers to layer %2, which does not exist</source>
        <translation>een doek van beeld %1 verwijst naar laag %2, die niet bestaat</translation>
    </message>
    <message>
        <source>frame %1 and layer %2 belong to different shots</source>
        <translation>beeld %1 en laag %2 horen bij verschillende shots</translation>
    </message>
    <message>
        <source>grid %1 (frame %2, layer %3)</source>
        <translation>raster %1 (beeld %2, laag %3)</translation>
    </message>
    <message>
        <source>frame %1 has no canvas for layer %2</source>
        <translation>beeld %1 heeft geen doek voor laag %2</translation>
    </message>
    <message>
        <source>project setting &apos;next_id&apos; is %1, but id %2 is in use</source>
        <translation>projectinstelling &apos;next_id&apos; is %1, maar id %2 is in gebruik</translation>
    </message>
    <message>
        <source>project setting &apos;brush_presets&apos; %1</source>
        <translation>projectinstelling &apos;brush_presets&apos; %1</translation>
    </message>
    <message>
        <source>the guides of shot %1 are larger than 64 MB</source>
        <translation>de hulplijnen van shot %1 zijn groter dan 64 MB</translation>
    </message>
    <message>
        <source>shot %1: %2</source>
        <translation>shot %1: %2</translation>
    </message>
    <message>
        <source>an integer</source>
        <translation>een geheel getal</translation>
    </message>
    <message>
        <source>a fractional number</source>
        <translation>een gebroken getal</translation>
    </message>
    <message>
        <source>text</source>
        <translation>tekst</translation>
    </message>
    <message>
        <source>binary data</source>
        <translation>binaire gegevens</translation>
    </message>
    <message>
        <source>nothing (NULL)</source>
        <translation>niets (NULL)</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>een getal</translation>
    </message>
    <message>
        <source>table &apos;%1&apos;, row %2: column &apos;%3&apos; holds %4, expected %5</source>
        <translation>tabel &apos;%1&apos;, rij %2: kolom &apos;%3&apos; bevat %4, verwacht %5</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is not text</source>
        <translation>projectinstelling &apos;%1&apos; is geen tekst</translation>
    </message>
    <message>
        <source>project setting &apos;brush_presets&apos; is not text</source>
        <translation>projectinstelling &apos;brush_presets&apos; is geen tekst</translation>
    </message>
    <message>
        <source>%1 is longer than %2 characters</source>
        <translation>%1 is langer dan %2 tekens</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is longer than %2 characters</source>
        <translation>projectinstelling &apos;%1&apos; is langer dan %2 tekens</translation>
    </message>
    <message>
        <source>the name of pigment %1</source>
        <translation>de naam van pigment %1</translation>
    </message>
    <message>
        <source>grid %1 lists channel &apos;%2&apos; twice</source>
        <translation>raster %1 noemt kanaal &apos;%2&apos; twee keer</translation>
    </message>
    <message>
        <source>grid %1 lacks channel &apos;%2&apos;</source>
        <translation>raster %1 mist kanaal &apos;%2&apos;</translation>
    </message>
    <message>
        <source>the name of scene %1</source>
        <translation>de naam van scène %1</translation>
    </message>
    <message>
        <source>the name of shot %1</source>
        <translation>de naam van shot %1</translation>
    </message>
    <message>
        <source>the reference image name of shot %1</source>
        <translation>de naam van de referentieafbeelding van shot %1</translation>
    </message>
    <message>
        <source>the name of layer %1</source>
        <translation>de naam van laag %1</translation>
    </message>
    <message>
        <source>the pigment slots of layer %1</source>
        <translation>de pigmentplaatsen van laag %1</translation>
    </message>
    <message>
        <source>the key label of frame %1</source>
        <translation>het sleutellabel van beeld %1</translation>
    </message>
    <message>
        <source>table &apos;%1&apos;, row %2: column &apos;%3&apos; is %4, expected 0 or 1</source>
        <translation>tabel &apos;%1&apos;, rij %2: kolom &apos;%3&apos; is %4, verwacht 0 of 1</translation>
    </message>
    <message>
        <source>project setting &apos;save_serial&apos; is longer than 64 characters</source>
        <translation>projectinstelling &apos;save_serial&apos; is langer dan 64 tekens</translation>
    </message>
    <message>
        <source>grid %1 is a layer&apos;s mask but has %2 channels; a mask has one</source>
        <translation>raster %1 is het masker van een laag maar heeft %2 kanalen; een masker heeft er één</translation>
    </message>
    <message>
        <source>grid %1 has %2 channels, more than the %3 a canvas of this project has</source>
        <translation>raster %1 heeft %2 kanalen, meer dan de %3 van een doek van dit project</translation>
    </message>
    <message>
        <source>grid %1 is a layer&apos;s mask and also a canvas</source>
        <translation>raster %1 is het masker van een laag en ook een doek</translation>
    </message>
    <message>
        <source>tile (%1, %2), channel &apos;%3&apos;</source>
        <translation>tegel (%1, %2), kanaal &apos;%3&apos;</translation>
    </message>
    <message>
        <source>shot &apos;%1&apos;, the mask of layer &apos;%2&apos;, %3</source>
        <translation>shot &apos;%1&apos;, het masker van laag &apos;%2&apos;, %3</translation>
    </message>
    <message>
        <source>shot &apos;%1&apos;, frame %2, layer &apos;%3&apos;, %4</source>
        <translation>shot &apos;%1&apos;, beeld %2, laag &apos;%3&apos;, %4</translation>
    </message>
    <message>
        <source>scene id %1 is used twice</source>
        <translation>scène-id %1 wordt twee keer gebruikt</translation>
    </message>
    <message>
        <source>shot id %1 is used twice</source>
        <translation>shot-id %1 wordt twee keer gebruikt</translation>
    </message>
    <message>
        <source>its canvases would take about %1 GiB of memory before any paint, more than this machine&apos;s %2 GiB</source>
        <translation>de doeken zouden ongeveer %1 GiB geheugen kosten voordat er verf op staat, meer dan de %2 GiB van deze machine</translation>
    </message>
</context>
<context>
    <name>ug::core::OnionSkin</name>
    <message>
        <source>onion skin %1 %2 is outside %3</source>
        <translation>uienschil %1 %2 ligt buiten %3</translation>
    </message>
    <message>
        <source>frames before</source>
        <translation>beelden ervoor</translation>
    </message>
    <message>
        <source>frames after</source>
        <translation>beelden erna</translation>
    </message>
    <message>
        <source>opacity</source>
        <translation>dekking</translation>
    </message>
    <message>
        <source>falloff</source>
        <translation>afname</translation>
    </message>
    <message>
        <source>step</source>
        <translation>stap</translation>
    </message>
    <message>
        <source>tint</source>
        <translation>tint</translation>
    </message>
</context>
<context>
    <name>ug::core::Palette</name>
    <message>
        <source>not valid JSON at offset %1: %2</source>
        <translation>geen geldige JSON op positie %1: %2</translation>
    </message>
    <message>
        <source>a palette is a JSON array of pigments</source>
        <translation>een palet is een JSON-array van pigmenten</translation>
    </message>
    <message>
        <source>a palette holds at most 256 pigments, this one %1</source>
        <translation>een palet bevat hoogstens 256 pigmenten, dit %1</translation>
    </message>
    <message>
        <source>pigment %1 has no name</source>
        <translation>pigment %1 heeft geen naam</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be a number from 0 to 1e6</source>
        <translation>pigment &apos;%1&apos;: %2 moet een getal van 0 tot 1e6 zijn</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be an array of 3 numbers (r, g, b)</source>
        <translation>pigment &apos;%1&apos;: %2 moet een array van 3 getallen zijn (r, g, b)</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: staining must be in [0.01, 100], got %2</source>
        <translation>pigment &apos;%1&apos;: kleurkracht moet in [0.01, 100] liggen, kreeg %2</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be in [0, 1], got %3</source>
        <translation>pigment &apos;%1&apos;: %2 moet in [0, 1] liggen, kreeg %3</translation>
    </message>
</context>
<context>
    <name>ug::core::Project</name>
    <message>
        <source>Scene %1</source>
        <translation>Scène %1</translation>
    </message>
    <message>
        <source>Shot %1</source>
        <translation>Shot %1</translation>
    </message>
    <message>
        <source>Layer %1</source>
        <translation>Laag %1</translation>
    </message>
    <message>
        <source>scale %1 makes the %2x%3-cell canvas %4x%5 cells, whose cells are not square (%6 x %7 mm); the nearest scale that keeps them square is %8</source>
        <translation>schaal %1 maakt van het doek van %2x%3 cellen %4x%5 cellen, die niet vierkant zijn (%6 x %7 mm); de dichtstbijzijnde schaal die ze vierkant houdt is %8</translation>
    </message>
    <message>
        <source>%1 scene(s) x %2 shot(s) x %3 frame(s) x %4 layer(s) of %5x%6 cells would take about %7 GiB of memory before any paint (at most %8 GiB)</source>
        <translation>%1 scène(s) x %2 shot(s) x %3 beeld(en) x %4 laag/lagen van %5x%6 cellen zouden zonder verf al ongeveer %7 GiB geheugen innemen (hoogstens %8 GiB)</translation>
    </message>
</context>
<context>
    <name>ug::core::ProjectStore</name>
    <message>
        <source>cancelled</source>
        <translation>geannuleerd</translation>
    </message>
    <message>
        <source>%1: written by a newer Underglass (schema %2); this version reads schemas %3 to %4</source>
        <translation>%1: geschreven door een nieuwere Underglass (schema %2); deze versie leest schema&apos;s %3 tot %4</translation>
    </message>
    <message>
        <source>%1: cannot create: %2</source>
        <translation>%1: kan niet maken: %2</translation>
    </message>
    <message>
        <source>%1: is a folder, not a project file</source>
        <translation>%1: is een map, geen projectbestand</translation>
    </message>
    <message>
        <source>recorded input</source>
        <translation>opgenomen invoer</translation>
    </message>
    <message>
        <source>%1: shot &apos;%2&apos;, frame %3: %4</source>
        <translation>%1: shot &apos;%2&apos;, beeld %3: %4</translation>
    </message>
    <message>
        <source>%1: not enough memory for this project</source>
        <translation>%1: niet genoeg geheugen voor dit project</translation>
    </message>
    <message>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1: de map %2 bestaat niet</translation>
    </message>
    <message>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1: de map %2 is niet beschrijfbaar</translation>
    </message>
    <message>
        <source>%1: changed by another program since it was opened or last saved here; save under another name (Save As) to keep both</source>
        <translation>%1: gewijzigd door een ander programma sinds het hier geopend of laatst opgeslagen is; sla op onder een andere naam (Opslaan als) om beide te houden</translation>
    </message>
    <message>
        <source>%1: cannot move the journal %2 aside: %3</source>
        <translation>%1: kan het journaal %2 niet opzij zetten: %3</translation>
    </message>
    <message>
        <source>%1: saved, but its folder could not be synchronised to disk: %2</source>
        <translation>%1: opgeslagen, maar de map kon niet met de schijf worden gesynchroniseerd: %2</translation>
    </message>
</context>
<context>
    <name>ug::core::Resimulator</name>
    <message>
        <source>it has no recorded input</source>
        <translation>het heeft geen opgenomen invoer</translation>
    </message>
    <message>
        <source>recorded input</source>
        <translation>opgenomen invoer</translation>
    </message>
    <message>
        <source>its recording adds a layer, which re-simulation cannot follow</source>
        <translation>de opname voegt een laag toe, wat hersimulatie niet kan volgen</translation>
    </message>
    <message>
        <source>no frame %1 in that shot</source>
        <translation>geen beeld %1 in dat shot</translation>
    </message>
    <message>
        <source>frame %1: %2</source>
        <translation>beeld %1: %2</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>geannuleerd</translation>
    </message>
    <message>
        <source>Re-run forward from frame %1</source>
        <translation>Opnieuw doorrekenen vanaf beeld %1</translation>
    </message>
    <message>
        <source>Layer settings</source>
        <translation>Laaginstellingen</translation>
    </message>
    <message>
        <source>Re-simulate</source>
        <translation>Opnieuw simuleren</translation>
    </message>
    <message>
        <source>no shot with id %1</source>
        <translation>geen shot met id %1</translation>
    </message>
    <message>
        <source>scale %1 is outside 0..16</source>
        <translation>schaal %1 ligt buiten 0..16</translation>
    </message>
    <message>
        <source>it has no recorded input (a blank or imported frame)</source>
        <translation>het heeft geen opgenomen invoer (een leeg of geïmporteerd beeld)</translation>
    </message>
    <message>
        <source>it was recorded on top of another frame than the one now before it (frames were moved, inserted or deleted since)</source>
        <translation>het is opgenomen op een ander beeld dan het beeld dat er nu voor staat (sindsdien zijn beelden verplaatst, ingevoegd of verwijderd)</translation>
    </message>
    <message>
        <source>it was painted on a visit its recording could not follow (while it stood out of place)</source>
        <translation>er is op geschilderd tijdens een bezoek dat de opname niet kon volgen (toen het niet op zijn plaats stond)</translation>
    </message>
    <message>
        <source>the shot&apos;s layers were added, removed or reordered since it was recorded</source>
        <translation>de lagen van het shot zijn sinds de opname toegevoegd, verwijderd of anders geordend</translation>
    </message>
</context>
<context>
    <name>ug::core::Saver</name>
    <message>
        <source>cannot compress canvas data: %1</source>
        <translation>kan de doekgegevens niet comprimeren: %1</translation>
    </message>
</context>
<context>
    <name>ug::core::SessionReplayer</name>
    <message>
        <source>scale %1 is outside 0..16</source>
        <translation>schaal %1 ligt buiten 0..16</translation>
    </message>
    <message>
        <source>the session&apos;s substrate &apos;%1&apos; is unknown</source>
        <translation>de ondergrond &apos;%1&apos; van de sessie is onbekend</translation>
    </message>
    <message>
        <source>the session&apos;s layer %1 has unknown medium &apos;%2&apos;</source>
        <translation>laag %1 van de sessie heeft onbekend medium &apos;%2&apos;</translation>
    </message>
    <message>
        <source>the session&apos;s canvas cannot be made: %1</source>
        <translation>het doek van de sessie kan niet gemaakt worden: %1</translation>
    </message>
    <message>
        <source>tool.state names unknown tool &apos;%1&apos;</source>
        <translation>tool.state noemt onbekend gereedschap &apos;%1&apos;</translation>
    </message>
    <message>
        <source>tool.state selects layer %1 of %2</source>
        <translation>tool.state kiest laag %1 van %2</translation>
    </message>
    <message>
        <source>contact %1 at %2 s: %3</source>
        <translation>contact %1 op %2 s: %3</translation>
    </message>
    <message>
        <source>command &apos;%1&apos; at %2 s: %3</source>
        <translation>opdracht &apos;%1&apos; op %2 s: %3</translation>
    </message>
    <message>
        <source>unknown tool &apos;%1&apos;</source>
        <translation>onbekend gereedschap &apos;%1&apos;</translation>
    </message>
    <message>
        <source>pigment %1 is not in the palette</source>
        <translation>pigment %1 zit niet in het palet</translation>
    </message>
    <message>
        <source>layer %1 does not exist (the shot has %2)</source>
        <translation>laag %1 bestaat niet (het shot heeft er %2)</translation>
    </message>
    <message>
        <source>unknown medium &apos;%1&apos;</source>
        <translation>onbekend medium &apos;%1&apos;</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>Laag</translation>
    </message>
    <message>
        <source>Layer settings</source>
        <translation>Laaginstellingen</translation>
    </message>
    <message>
        <source>frame %1 does not exist (the shot has %2)</source>
        <translation>beeld %1 bestaat niet (het shot heeft er %2)</translation>
    </message>
    <message>
        <source>unknown command</source>
        <translation>onbekende opdracht</translation>
    </message>
    <message>
        <source>the data is not text</source>
        <translation>de gegevens zijn geen tekst</translation>
    </message>
    <message>
        <source>&apos;@parts&apos; with no data.part before it</source>
        <translation>&apos;@parts&apos; zonder data.part ervoor</translation>
    </message>
    <message>
        <source>the data is not base64</source>
        <translation>de gegevens zijn geen base64</translation>
    </message>
    <message>
        <source>the session&apos;s palette is not valid: %1</source>
        <translation>het palet van de sessie is ongeldig: %1</translation>
    </message>
    <message>
        <source>not an array</source>
        <translation>geen array</translation>
    </message>
    <message>
        <source>the session&apos;s brush presets are not valid: %1</source>
        <translation>de penseelvoorinstellingen van de sessie zijn ongeldig: %1</translation>
    </message>
    <message>
        <source>the session&apos;s drying speed %1 is outside 0..100</source>
        <translation>de droogsnelheid %1 van de sessie ligt buiten 0..100</translation>
    </message>
    <message>
        <source>tool.state selects brush %1 of %2</source>
        <translation>tool.state kiest penseel %1 van %2</translation>
    </message>
    <message>
        <source>tool.state: the brush&apos;s carried load is not valid</source>
        <translation>tool.state: de meegedragen lading van het penseel is ongeldig</translation>
    </message>
    <message>
        <source>layer index %1 is outside 0..%2</source>
        <translation>laagindex %1 ligt buiten 0..%2</translation>
    </message>
    <message>
        <source>layer %1 cannot be removed (the shot has %2)</source>
        <translation>laag %1 kan niet worden verwijderd (het shot heeft er %2)</translation>
    </message>
    <message>
        <source>layer move %1 -&gt; %2 is outside 0..%3</source>
        <translation>laagverplaatsing %1 -&gt; %2 ligt buiten 0..%3</translation>
    </message>
    <message>
        <source>%1 pigment slots, at most %2</source>
        <translation>%1 pigmentplaatsen, hoogstens %2</translation>
    </message>
    <message>
        <source>pigment slot names palette entry %1, which does not exist</source>
        <translation>een pigmentplaats noemt paletitem %1, dat niet bestaat</translation>
    </message>
    <message>
        <source>mask: %1</source>
        <translation>masker: %1</translation>
    </message>
    <message>
        <source>the mask is %1x%2 cells with %3 channels; the canvas is %4x%5</source>
        <translation>het masker is %1x%2 cellen met %3 kanalen; het doek is %4x%5</translation>
    </message>
    <message>
        <source>frame index %1 is outside 0..%2</source>
        <translation>beeldindex %1 ligt buiten 0..%2</translation>
    </message>
    <message>
        <source>frame %1 cannot be deleted (the shot has %2)</source>
        <translation>beeld %1 kan niet worden verwijderd (het shot heeft er %2)</translation>
    </message>
    <message>
        <source>frame move %1 -&gt; %2 is outside 0..%3</source>
        <translation>beeldverplaatsing %1 -&gt; %2 ligt buiten 0..%3</translation>
    </message>
    <message>
        <source>data parts exceed %1 bytes</source>
        <translation>de gegevensdelen zijn groter dan %1 bytes</translation>
    </message>
    <message>
        <source>the canvas is %1x%2 cells with %3 pigment slots; the layer&apos;s is %4x%5 with %6</source>
        <translation>het doek is %1x%2 cellen met %3 pigmentplaatsen; dat van de laag is %4x%5 met %6</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;</source>
        <translation>onbekende ondergrond &apos;%1&apos;</translation>
    </message>
    <message>
        <source>brush %1 does not exist (there are %2)</source>
        <translation>penseel %1 bestaat niet (er zijn er %2)</translation>
    </message>
    <message>
        <source>no brush presets</source>
        <translation>geen penseelvoorinstellingen</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not text</source>
        <translation>de sessie-instelling &apos;%1&apos; is geen tekst</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not a number</source>
        <translation>de sessie-instelling &apos;%1&apos; is geen getal</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is %2, not a whole number in %3..%4</source>
        <translation>de sessie-instelling &apos;%1&apos; is %2, geen geheel getal in %3..%4</translation>
    </message>
    <message>
        <source>the session&apos;s frame rate %1 is outside 0.001..1000</source>
        <translation>de beeldsnelheid %1 van de sessie ligt buiten 0.001..1000</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not a list</source>
        <translation>de sessie-instelling &apos;%1&apos; is geen lijst</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; holds an entry that is not text</source>
        <translation>de sessie-instelling &apos;%1&apos; bevat een item dat geen tekst is</translation>
    </message>
    <message>
        <source>tool.state: the settings of tool &apos;%1&apos; are not an object</source>
        <translation>tool.state: de instellingen van gereedschap &apos;%1&apos; zijn geen object</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is missing</source>
        <translation>argument &apos;%1&apos; ontbreekt</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not text</source>
        <translation>argument &apos;%1&apos; is %2, geen tekst</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a number</source>
        <translation>argument &apos;%1&apos; is %2, geen getal</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a number in %3..%4</source>
        <translation>argument &apos;%1&apos; is %2, geen getal in %3..%4</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a whole number in %3..%4</source>
        <translation>argument &apos;%1&apos; is %2, geen geheel getal in %3..%4</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a whole number</source>
        <translation>argument &apos;%1&apos; is %2, geen geheel getal</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not true or false</source>
        <translation>de sessie-instelling &apos;%1&apos; is niet true of false</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not true or false</source>
        <translation>argument &apos;%1&apos; is %2, niet true of false</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a list</source>
        <translation>argument &apos;%1&apos; is %2, geen lijst</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not an object</source>
        <translation>argument &apos;%1&apos; is %2, geen object</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; has length %2, not the %3 of &apos;layers&apos;</source>
        <translation>de sessie-instelling &apos;%1&apos; heeft lengte %2, niet de %3 van &apos;layers&apos;</translation>
    </message>
    <message>
        <source>tool.state: %1</source>
        <translation>tool.state: %1</translation>
    </message>
    <message>
        <source>tool.state: the settings of tool &apos;%1&apos;: %2</source>
        <translation>tool.state: de instellingen van gereedschap &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>tool.state: the brush&apos;s carried load: %1</source>
        <translation>tool.state: de lading van het penseel: %1</translation>
    </message>
    <message>
        <source>argument &apos;pigment_slots&apos; holds %1, not a whole number</source>
        <translation>argument &apos;pigment_slots&apos; bevat %1, geen geheel getal</translation>
    </message>
    <message>
        <source>tool.state: &apos;locked_layers&apos; holds %1, not a layer of the %2</source>
        <translation>tool.state: &apos;locked_layers&apos; bevat %1, geen van de %2 lagen</translation>
    </message>
    <message>
        <source>the new palette has %1 pigments; layer &apos;%2&apos; holds pigment %3</source>
        <translation>het nieuwe palet heeft %1 pigmenten; laag &apos;%2&apos; bevat pigment %3</translation>
    </message>
    <message>
        <source>Dry now</source>
        <translation>Nu drogen</translation>
    </message>
</context>
<context>
    <name>ug::core::Tools</name>
    <message>
        <source>Brush</source>
        <translation>Penseel</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Vinger</translation>
    </message>
    <message>
        <source>Palette knife</source>
        <translation>Paletmes</translation>
    </message>
    <message>
        <source>Tissue</source>
        <translation>Tissue</translation>
    </message>
    <message>
        <source>Sponge</source>
        <translation>Spons</translation>
    </message>
    <message>
        <source>Pencil</source>
        <translation>Potlood</translation>
    </message>
    <message>
        <source>Pastel</source>
        <translation>Pastel</translation>
    </message>
    <message>
        <source>Pigment eraser</source>
        <translation>Pigmentgum</translation>
    </message>
    <message>
        <source>Water eraser</source>
        <translation>Watergum</translation>
    </message>
    <message>
        <source>Dryer</source>
        <translation>Föhn</translation>
    </message>
    <message>
        <source>Water spray</source>
        <translation>Waterverstuiver</translation>
    </message>
    <message>
        <source>Mask brush</source>
        <translation>Maskerpenseel</translation>
    </message>
    <message>
        <source>Mask eraser</source>
        <translation>Maskergum</translation>
    </message>
    <message>
        <source>tool %1 %2 is outside %3</source>
        <translation>gereedschap %1 %2 ligt buiten %3</translation>
    </message>
</context>
<context>
    <name>ug::input</name>
    <message>
        <source>missing field &apos;%1&apos;</source>
        <translation>ontbrekend veld &apos;%1&apos;</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a number</source>
        <translation>veld &apos;%1&apos; is geen getal</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a finite number</source>
        <translation>veld &apos;%1&apos; is geen eindig getal</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not an integer</source>
        <translation>veld &apos;%1&apos; is geen geheel getal</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is out of range (%2)</source>
        <translation>veld &apos;%1&apos; valt buiten het bereik (%2)</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not a number</source>
        <translation>instelling &apos;%1&apos; is %2, geen getal</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, outside %3..%4</source>
        <translation>instelling &apos;%1&apos; is %2, buiten %3..%4</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not a whole number</source>
        <translation>instelling &apos;%1&apos; is %2, geen geheel getal</translation>
    </message>
    <message>
        <source>unknown setting &apos;%1&apos;</source>
        <translation>onbekende instelling &apos;%1&apos;</translation>
    </message>
    <message>
        <source>unknown setting &apos;%1&apos; (did you mean &apos;%2&apos;?)</source>
        <translation>onbekende instelling &apos;%1&apos; (bedoelde u &apos;%2&apos;?)</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not true or false</source>
        <translation>instelling &apos;%1&apos; is %2, niet true of false</translation>
    </message>
</context>
<context>
    <name>ug::input::ContactJson</name>
    <message>
        <source>missing field &apos;phase&apos;</source>
        <translation>ontbrekend veld &apos;phase&apos;</translation>
    </message>
    <message>
        <source>unknown phase &apos;%1&apos;</source>
        <translation>onbekende fase &apos;%1&apos;</translation>
    </message>
    <message>
        <source>unknown tool &apos;%1&apos;</source>
        <translation>onbekend gereedschap &apos;%1&apos;</translation>
    </message>
    <message>
        <source>field &apos;caps&apos; is not an array</source>
        <translation>veld &apos;caps&apos; is geen array</translation>
    </message>
    <message>
        <source>unknown capability &apos;%1&apos;</source>
        <translation>onbekende mogelijkheid &apos;%1&apos;</translation>
    </message>
    <message>
        <source>field &apos;footprint&apos; is not an object</source>
        <translation>veld &apos;footprint&apos; is geen object</translation>
    </message>
    <message>
        <source>footprint: %1</source>
        <translation>afdruk: %1</translation>
    </message>
    <message>
        <source>footprint: cell size %1 mm is absurd</source>
        <translation>afdruk: celgrootte %1 mm is absurd</translation>
    </message>
    <message>
        <source>footprint: mask does not hold %1 x %2 cells</source>
        <translation>afdruk: het masker bevat geen %1 x %2 cellen</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a finite number</source>
        <translation>veld &apos;%1&apos; is geen eindig getal</translation>
    </message>
    <message>
        <source>velocity (%1, %2) mm/s is absurd</source>
        <translation>snelheid (%1, %2) mm/s is absurd</translation>
    </message>
    <message>
        <source>angular velocity %1 rad/s is absurd</source>
        <translation>hoeksnelheid %1 rad/s is absurd</translation>
    </message>
    <message>
        <source>pressure %1 is outside 0..1</source>
        <translation>druk %1 ligt buiten 0..1</translation>
    </message>
    <message>
        <source>tilt (%1, %2) is outside -90..90 degrees</source>
        <translation>kanteling (%1, %2) ligt buiten -90..90 graden</translation>
    </message>
    <message>
        <source>footprint: %1 x %2 cells is more than %3 x %3</source>
        <translation>afdruk: %1 x %2 cellen is meer dan %3 x %3</translation>
    </message>
    <message>
        <source>position (%1, %2) mm is far outside the %3 x %4 mm canvas</source>
        <translation>positie (%1, %2) mm ligt ver buiten het doek van %3 x %4 mm</translation>
    </message>
    <message>
        <source>footprint at (%1, %2) mm, %3 x %4 mm, is far outside the %5 x %6 mm canvas</source>
        <translation>afdruk op (%1, %2) mm, %3 x %4 mm, ligt ver buiten het doek van %5 x %6 mm</translation>
    </message>
    <message>
        <source>footprint at (%1, %2) mm, %3 x %4 mm, is not near the contact at (%5, %6) mm</source>
        <translation>afdruk op (%1, %2) mm, %3 x %4 mm, ligt niet bij het contact op (%5, %6) mm</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirCalibration</name>
    <message>
        <source>the calibration holds a value that is not finite</source>
        <translation>de kalibratie bevat een waarde die niet eindig is</translation>
    </message>
    <message>
        <source>the calibration is degenerate (the points are collinear or coincide)</source>
        <translation>de kalibratie is ontaard (de punten liggen op één lijn of vallen samen)</translation>
    </message>
    <message>
        <source>the calibration puts the horizon across the camera frame (the corner (%1, %2) px maps to w = %3, not in front of the camera)</source>
        <translation>de kalibratie legt de horizon door het camerabeeld (de hoek (%1, %2) px komt op w = %3, niet vóór de camera)</translation>
    </message>
    <message>
        <source>the calibration folds the camera frame: its corners map to (%1, %2), (%3, %4), (%5, %6), (%7, %8) mm, which is not a convex quadrilateral</source>
        <translation>de kalibratie vouwt het camerabeeld: de hoeken komen op (%1, %2), (%3, %4), (%5, %6), (%7, %8) mm, wat geen convexe vierhoek is</translation>
    </message>
    <message>
        <source>the calibration maps the camera frame onto %1 mm², absurd next to the %2 x %3 mm canvas</source>
        <translation>de kalibratie beeldt het camerabeeld af op %1 mm², absurd naast het doek van %2 x %3 mm</translation>
    </message>
    <message>
        <source>the four corners do not form a quadrilateral (touch them in order: top-left, top-right, bottom-right, bottom-left)</source>
        <translation>de vier hoeken vormen geen vierhoek (raak ze in volgorde aan: linksboven, rechtsboven, rechtsonder, linksonder)</translation>
    </message>
    <message>
        <source>a calibration needs at least four point pairs</source>
        <translation>een kalibratie heeft minstens vier puntparen nodig</translation>
    </message>
    <message>
        <source>no homography fits these points</source>
        <translation>geen homografie past bij deze punten</translation>
    </message>
    <message>
        <source>the calibration has no &apos;%1&apos;</source>
        <translation>de kalibratie heeft geen &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a number</source>
        <translation>&apos;%1&apos; van de kalibratie is %2, geen getal</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a whole number of pixels from 1 to %3</source>
        <translation>&apos;%1&apos; van de kalibratie is %2, geen geheel aantal pixels van 1 tot %3</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a size above 0 and up to %3 mm</source>
        <translation>&apos;%1&apos; van de kalibratie is %2, geen grootte boven 0 en tot %3 mm</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;homography&apos; is %1, not a list of 9 numbers</source>
        <translation>&apos;homography&apos; van de kalibratie is %1, geen lijst van 9 getallen</translation>
    </message>
    <message>
        <source>the calibration homography must have 9 numbers, not %1</source>
        <translation>de homografie van de kalibratie moet 9 getallen hebben, niet %1</translation>
    </message>
    <message>
        <source>the calibration homography&apos;s entry %1 is %2, not a finite number</source>
        <translation>element %1 van de homografie van de kalibratie is %2, geen eindig getal</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;fitted&apos; is %1, not true or false</source>
        <translation>&apos;fitted&apos; van de kalibratie is %1, niet true of false</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;residualMm&apos; is %1, not a distance of 0 mm or more</source>
        <translation>&apos;residualMm&apos; van de kalibratie is %1, geen afstand van 0 mm of meer</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1: kan niet lezen: %2</translation>
    </message>
    <message>
        <source>%1: not a JSON calibration: %2</source>
        <translation>%1: geen JSON-kalibratie: %2</translation>
    </message>
    <message>
        <source>%1: not a JSON calibration: the file holds no JSON object</source>
        <translation>%1: geen JSON-kalibratie: het bestand bevat geen JSON-object</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>the calibration is for a %1 x %2 camera, but the camera gives %3 x %4 frames; calibrate again or load a calibration made with this camera</source>
        <translation>de kalibratie is voor een camera van %1 x %2, maar de camera levert beelden van %3 x %4; kalibreer opnieuw of laad een kalibratie die met deze camera is gemaakt</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: kan niet schrijven: %2</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirCapture</name>
    <message>
        <source>cannot open camera /dev/video%1 (is it connected, and may this user read it?)</source>
        <translation>kan camera /dev/video%1 niet openen (is hij aangesloten en mag deze gebruiker hem lezen?)</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: bestand bestaat niet</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1: kan het bestand niet lezen</translation>
    </message>
    <message>
        <source>%1: not a video OpenCV can read</source>
        <translation>%1: geen video die OpenCV kan lezen</translation>
    </message>
    <message>
        <source>the video holds no readable frame</source>
        <translation>de video bevat geen leesbaar beeld</translation>
    </message>
    <message>
        <source>the camera stopped delivering frames (was it unplugged?)</source>
        <translation>de camera levert geen beelden meer (is hij losgekoppeld?)</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirSettings</name>
    <message>
        <source>setting &apos;hotPixelFilter&apos; is %1: it must be 0 or 1 (off) or an odd aperture</source>
        <translation>instelling &apos;hotPixelFilter&apos; is %1: die moet 0 of 1 (uit) zijn, of een oneven apertuur</translation>
    </message>
    <message>
        <source>setting &apos;tools&apos; is %1, not an object</source>
        <translation>instelling &apos;tools&apos; is %1, geen object</translation>
    </message>
    <message>
        <source>tools: %1</source>
        <translation>tools: %1</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirSource</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an FTIR setting (they are %2)</source>
        <translation>&apos;%1&apos; is geen FTIR-instelling (dat zijn %2)</translation>
    </message>
    <message>
        <source>FTIR tracker settings: not a group of settings</source>
        <translation>FTIR-trackerinstellingen: geen groep instellingen</translation>
    </message>
    <message>
        <source>FTIR tracker settings: %1</source>
        <translation>FTIR-trackerinstellingen: %1</translation>
    </message>
</context>
<context>
    <name>ug::input::InputRegistry</name>
    <message>
        <source>%1: the plugin metadata has no id</source>
        <translation>%1: de metadata van de plug-in bevatten geen id</translation>
    </message>
    <message>
        <source>%1: input plugin API version %2, this Underglass needs %3</source>
        <translation>%1: invoerplug-in met API-versie %2, deze Underglass heeft %3 nodig</translation>
    </message>
    <message>
        <source>%1: a plugin with id &apos;%2&apos; is already registered</source>
        <translation>%1: er is al een plug-in met id &apos;%2&apos; geregistreerd</translation>
    </message>
    <message>
        <source>no input source &apos;%1&apos; is installed</source>
        <translation>er is geen invoerbron &apos;%1&apos; geïnstalleerd</translation>
    </message>
    <message>
        <source>cannot load input plugin %1: %2</source>
        <translation>kan invoerplug-in %1 niet laden: %2</translation>
    </message>
    <message>
        <source>input plugin &apos;%1&apos; does not provide a source factory</source>
        <translation>invoerplug-in &apos;%1&apos; levert geen bronfabriek</translation>
    </message>
    <message>
        <source>input plugin &apos;%1&apos; could not create its source</source>
        <translation>invoerplug-in &apos;%1&apos; kon zijn bron niet maken</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionHeader</name>
    <message>
        <source>not an Underglass session (the header has no &quot;format&quot;: &quot;%1&quot;)</source>
        <translation>geen Underglass-sessie (de kop heeft geen &quot;format&quot;: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>invalid format version &apos;%1&apos;</source>
        <translation>ongeldige formaatversie &apos;%1&apos;</translation>
    </message>
    <message>
        <source>session format version %1 is newer than this Underglass reads (%2)</source>
        <translation>sessieformaatversie %1 is nieuwer dan wat deze Underglass leest (%2)</translation>
    </message>
    <message>
        <source>the header has no &apos;canvas&apos;</source>
        <translation>de kop heeft geen &apos;canvas&apos;</translation>
    </message>
    <message>
        <source>header field &apos;canvas&apos; is %1, not an object</source>
        <translation>kopveld &apos;canvas&apos; is %1, geen object</translation>
    </message>
    <message>
        <source>the canvas has no &apos;%1&apos;</source>
        <translation>het doek heeft geen &apos;%1&apos;</translation>
    </message>
    <message>
        <source>canvas field &apos;%1&apos; is %2, not a number</source>
        <translation>doekveld &apos;%1&apos; is %2, geen getal</translation>
    </message>
    <message>
        <source>canvas field &apos;%1&apos; is %2, not a whole number</source>
        <translation>doekveld &apos;%1&apos; is %2, geen geheel getal</translation>
    </message>
    <message>
        <source>canvas size %1 x %2 mm is absurd</source>
        <translation>doekgrootte %1 x %2 mm is absurd</translation>
    </message>
    <message>
        <source>canvas resolution %1 x %2 cells is absurd</source>
        <translation>doekresolutie %1 x %2 cellen is absurd</translation>
    </message>
    <message>
        <source>header field &apos;settings&apos; is not an object</source>
        <translation>kopveld &apos;settings&apos; is geen object</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionReader</name>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1: kan niet lezen: %2</translation>
    </message>
    <message>
        <source>empty file (no session header)</source>
        <translation>leeg bestand (geen sessiekop)</translation>
    </message>
    <message>
        <source>the session header is not a JSON object</source>
        <translation>de sessiekop is geen JSON-object</translation>
    </message>
    <message>
        <source>%1: contact %2 is still down at the end of the file (its last event is line %3)</source>
        <translation>%1: contact %2 raakt aan het eind van het bestand nog steeds aan (de laatste gebeurtenis ervan staat op regel %3)</translation>
    </message>
    <message>
        <source>line longer than %1 bytes</source>
        <translation>regel langer dan %1 bytes</translation>
    </message>
    <message>
        <source>empty line</source>
        <translation>lege regel</translation>
    </message>
    <message>
        <source>the file is cut short: it ends inside this line (the last complete line is %1)</source>
        <translation>het bestand is afgekapt: het eindigt midden in deze regel (de laatste volledige regel is %1)</translation>
    </message>
    <message>
        <source>malformed JSON at column %1: %2</source>
        <translation>misvormde JSON in kolom %1: %2</translation>
    </message>
    <message>
        <source>an event must be a JSON object</source>
        <translation>een gebeurtenis moet een JSON-object zijn</translation>
    </message>
    <message>
        <source>contact %1 goes down twice</source>
        <translation>contact %1 wordt twee keer neergezet</translation>
    </message>
    <message>
        <source>contact %1 %2 before it went down</source>
        <translation>contact %1: %2 voordat het werd neergezet</translation>
    </message>
    <message>
        <source>command without a valid time &apos;t&apos;</source>
        <translation>opdracht zonder geldige tijd &apos;t&apos;</translation>
    </message>
    <message>
        <source>command without a &apos;type&apos;</source>
        <translation>opdracht zonder &apos;type&apos;</translation>
    </message>
    <message>
        <source>command &apos;%1&apos;: &apos;args&apos; is not an object</source>
        <translation>opdracht &apos;%1&apos;: &apos;args&apos; is geen object</translation>
    </message>
    <message>
        <source>event without an &apos;event&apos; type</source>
        <translation>gebeurtenis zonder &apos;event&apos;-type</translation>
    </message>
    <message>
        <source>unknown event type &apos;%1&apos;</source>
        <translation>onbekend gebeurtenistype &apos;%1&apos;</translation>
    </message>
    <message>
        <source>timestamp %1 us is earlier than the previous event (%2 us)</source>
        <translation>tijdstempel %1 µs ligt vóór de vorige gebeurtenis (%2 µs)</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionWriter</name>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: kan niet schrijven: %2</translation>
    </message>
    <message>
        <source>session header: %1</source>
        <translation>sessiekop: %1</translation>
    </message>
    <message>
        <source>cannot write the session header: %1</source>
        <translation>kan de sessiekop niet schrijven: %1</translation>
    </message>
    <message>
        <source>contact %1 goes down twice</source>
        <translation>contact %1 wordt twee keer neergezet</translation>
    </message>
    <message>
        <source>contact %1 %2 before it went down</source>
        <translation>contact %1: %2 voordat het werd neergezet</translation>
    </message>
    <message>
        <source>contact %1 at %2 us: %3</source>
        <translation>contact %1 op %2 µs: %3</translation>
    </message>
    <message>
        <source>a command needs a type</source>
        <translation>een opdracht heeft een type nodig</translation>
    </message>
    <message>
        <source>the session is not open</source>
        <translation>de sessie is niet geopend</translation>
    </message>
    <message>
        <source>timestamp %1 us is earlier than the previous event (%2 us)</source>
        <translation>tijdstempel %1 µs ligt vóór de vorige gebeurtenis (%2 µs)</translation>
    </message>
    <message>
        <source>cannot write the session: %1</source>
        <translation>kan de sessie niet schrijven: %1</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbDeviceInfo</name>
    <message>
        <source>USB device %1:%2</source>
        <translation>USB-apparaat %1:%2</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbDiscovery</name>
    <message>
        <source>USB devices cannot be listed on this system (%1). Cameras and tablets may still work through their system drivers.</source>
        <translation>USB-apparaten kunnen op dit systeem niet worden opgesomd (%1). Camera&apos;s en tablets kunnen nog steeds werken via hun systeemstuurprogramma&apos;s.</translation>
    </message>
    <message>
        <source>No permission to read the USB devices (%1). Install the Underglass udev rules or ask your administrator for access.</source>
        <translation>Geen toestemming om de USB-apparaten te lezen (%1). Installeer de udev-regels van Underglass of vraag de beheerder om toegang.</translation>
    </message>
    <message>
        <source>The last USB scan failed (%1); the devices found before stay listed until a scan works again.</source>
        <translation>De laatste USB-scan is mislukt (%1); de eerder gevonden apparaten blijven vermeld tot een scan weer lukt.</translation>
    </message>
    <message>
        <source>No USB camera or tablet is connected. Connect one and it will appear here.</source>
        <translation>Er is geen USB-camera of -tablet aangesloten. Sluit er een aan, dan verschijnt die hier.</translation>
    </message>
    <message numerus="yes">
        <source>%n USB camera(s) connected, no tablet.</source>
        <translation>
            <numerusform>%n USB-camera aangesloten, geen tablet.</numerusform>
            <numerusform>%n USB-camera&apos;s aangesloten, geen tablet.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected, no camera.</source>
        <translation>
            <numerusform>%n USB-tablet aangesloten, geen camera.</numerusform>
            <numerusform>%n USB-tablets aangesloten, geen camera.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB camera(s) connected.</source>
        <translation>
            <numerusform>%n USB-camera aangesloten.</numerusform>
            <numerusform>%n USB-camera&apos;s aangesloten.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected.</source>
        <translation>
            <numerusform>%n USB-tablet aangesloten.</numerusform>
            <numerusform>%n USB-tablets aangesloten.</numerusform>
        </translation>
    </message>
    <message>
        <source>No permission to open %1; install the Underglass udev rules.</source>
        <translation>Geen toestemming om %1 te openen; installeer de udev-regels van Underglass.</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbScan</name>
    <message>
        <source>there is no USB bus here: /dev/bus/usb does not exist</source>
        <translation>er is hier geen USB-bus: /dev/bus/usb bestaat niet</translation>
    </message>
    <message>
        <source>/dev/bus/usb may not be read by this user</source>
        <translation>/dev/bus/usb mag niet worden gelezen door deze gebruiker</translation>
    </message>
</context>
<context>
    <name>ug::input::VariantValue</name>
    <message>
        <source>a list</source>
        <translation>een lijst</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>een object</translation>
    </message>
</context>
<context>
    <name>ug::ui::BrushPresetDialog</name>
    <message>
        <source>Brushes</source>
        <translation>Penselen</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nieuw</translation>
    </message>
    <message>
        <source>A new brush, copied from the selected one</source>
        <translation>Een nieuw penseel, gekopieerd van het gekozen penseel</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Verwijderen</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Standaardwaarden</translation>
    </message>
    <message>
        <source>Round, flat, filbert, fan, rigger, mop and palette knife as shipped</source>
        <translation>Rond, plat, kattentong, waaier, rigger, mop en paletmes zoals meegeleverd</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Naam</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Lengte</translation>
    </message>
    <message>
        <source>Ferrule to tip, at rest, at the default 4 mm size</source>
        <translation>Van huls tot punt, in rust, bij de standaardgrootte van 4 mm</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breedte</translation>
    </message>
    <message>
        <source>Across the wide side at the ferrule</source>
        <translation>Over de brede kant, bij de huls</translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation>Dikte</translation>
    </message>
    <message>
        <source>Across the thin side (the width, for a round brush)</source>
        <translation>Over de smalle kant (de breedte, bij een rond penseel)</translation>
    </message>
    <message>
        <source>Taper</source>
        <translation>Versmalling</translation>
    </message>
    <message>
        <source>1 comes to a point, 0 stays as wide as the root, below 0 flares like a fan</source>
        <translation>1 loopt uit in een punt, 0 blijft zo breed als de voet, onder 0 waaiert het uit</translation>
    </message>
    <message>
        <source>Tip shape</source>
        <translation>Puntvorm</translation>
    </message>
    <message>
        <source>Larger keeps the width further towards the tip</source>
        <translation>Groter houdt de breedte verder richting de punt aan</translation>
    </message>
    <message>
        <source>Chisel</source>
        <translation>Beitelvorm</translation>
    </message>
    <message>
        <source>How much thinner the tuft gets towards the tip (a flat&apos;s edge)</source>
        <translation>Hoeveel dunner de haarbundel naar de punt toe wordt (de rand van een plat penseel)</translation>
    </message>
    <message>
        <source>Stiffness</source>
        <translation>Stijfheid</translation>
    </message>
    <message>
        <source>Bending stiffness; friction is relative to it</source>
        <translation>Buigstijfheid; de wrijving is daaraan relatief</translation>
    </message>
    <message>
        <source>Flat stiffness</source>
        <translation>Stijfheid plat</translation>
    </message>
    <message>
        <source>How many times harder it bends towards its wide side</source>
        <translation>Hoeveel keer moeilijker het naar zijn brede kant buigt</translation>
    </message>
    <message>
        <source>Rest curve</source>
        <translation>Rustkromming</translation>
    </message>
    <message>
        <source>The tuft&apos;s set over its length, in radians</source>
        <translation>De blijvende kromming van de haarbundel over zijn lengte, in radialen</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>Wrijving</translation>
    </message>
    <message>
        <source>Along the bristles: how much the tuft drags</source>
        <translation>Langs de haren: hoeveel de haarbundel sleept</translation>
    </message>
    <message>
        <source>Friction across</source>
        <translation>Wrijving dwars</translation>
    </message>
    <message>
        <source>Friction across the bristles, times the friction along them</source>
        <translation>Wrijving dwars op de haren, als veelvoud van de wrijving erlangs</translation>
    </message>
    <message>
        <source>Splay</source>
        <translation>Spreiding</translation>
    </message>
    <message>
        <source>How much wider the bundle gets when pressed flat</source>
        <translation>Hoeveel breder de bundel wordt als hij plat wordt gedrukt</translation>
    </message>
    <message>
        <source>Press depth</source>
        <translation>Indrukdiepte</translation>
    </message>
    <message>
        <source>The part of the length the ferrule sinks at full pressure</source>
        <translation>Het deel van de lengte dat de huls zakt bij volle druk</translation>
    </message>
    <message>
        <source>Capacity</source>
        <translation>Capaciteit</translation>
    </message>
    <message>
        <source>Water held per volume of tuft</source>
        <translation>Vastgehouden water per volume haarbundel</translation>
    </message>
    <message>
        <source>Streaks</source>
        <translation>Strepen</translation>
    </message>
    <message>
        <source>How strongly single bristles show in the stroke</source>
        <translation>Hoe sterk afzonderlijke haren in de streek zichtbaar zijn</translation>
    </message>
    <message>
        <source>Streaks across the bundle (0: none)</source>
        <translation>Strepen over de breedte van de bundel (0: geen)</translation>
    </message>
    <message>
        <source>Bristle streaks</source>
        <translation>Haarstrepen</translation>
    </message>
    <message>
        <source>Spine segments of the simulated tuft: more bend more smoothly and cost more</source>
        <translation>Segmenten van de as van de gesimuleerde haarbundel: meer segmenten buigen vloeiender en kosten meer</translation>
    </message>
    <message>
        <source>Segments</source>
        <translation>Segmenten</translation>
    </message>
    <message>
        <source>Rigid (a palette knife&apos;s blade)</source>
        <translation>Star (het blad van een paletmes)</translation>
    </message>
    <message>
        <source>Brush %1 has no name.</source>
        <translation>Penseel %1 heeft geen naam.</translation>
    </message>
    <message>
        <source>Two brushes are called &apos;%1&apos;.</source>
        <translation>Twee penselen heten &apos;%1&apos;.</translation>
    </message>
</context>
<context>
    <name>ug::ui::CameraTableDialog</name>
    <message>
        <source>Camera Table</source>
        <translation>Cameratafel</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Camera</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>Livecamera</translation>
    </message>
    <message>
        <source>Recorded video</source>
        <translation>Opgenomen video</translation>
    </message>
    <message>
        <source>an infrared recording of the table (.mkv, .avi, .mp4)</source>
        <translation>een infraroodopname van de tafel (.mkv, .avi, .mp4)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Bladeren…</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibratie</translation>
    </message>
    <message>
        <source>Calibrate…</source>
        <translation>Kalibreren…</translation>
    </message>
    <message>
        <source>Touch the canvas&apos;s corners on the glass in turn: top left, top right, bottom right, bottom left, holding each still for half a second</source>
        <translation>Raak de hoeken van het doek op het glas een voor een aan: linksboven, rechtsboven, rechtsonder, linksonder, en houd elke hoek een halve seconde stil</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Opslaan…</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Herstellen</translation>
    </message>
    <message>
        <source>Forget the fit: the whole camera frame maps onto the whole canvas</source>
        <translation>Vergeet de kalibratie: het hele camerabeeld valt op het hele doek</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Infrared Recording</source>
        <translation>Infraroodopname</translation>
    </message>
    <message>
        <source>Videos (*.mkv *.avi *.mp4 *.mov);;All files (*)</source>
        <translation>Video&apos;s (*.mkv *.avi *.mp4 *.mov);;Alle bestanden (*)</translation>
    </message>
    <message>
        <source>The camera table stopped: %1</source>
        <translation>De cameratafel is gestopt: %1</translation>
    </message>
    <message numerus="yes">
        <source>The recording ended after %n touch(es).</source>
        <translation>
            <numerusform>De opname is geëindigd na %n aanraking.</numerusform>
            <numerusform>De opname is geëindigd na %n aanrakingen.</numerusform>
        </translation>
    </message>
    <message>
        <source>no camera found (/dev/video0)</source>
        <translation>geen camera gevonden (/dev/video0)</translation>
    </message>
    <message>
        <source>USB cameras: %1</source>
        <translation>USB-camera&apos;s: %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a video file</source>
        <translation>&apos;%1&apos; is geen videobestand</translation>
    </message>
    <message>
        <source>The camera table did not start: %1</source>
        <translation>De cameratafel is niet gestart: %1</translation>
    </message>
    <message>
        <source>Playing %1 as the table&apos;s camera</source>
        <translation>%1 wordt afgespeeld als camera van de tafel</translation>
    </message>
    <message>
        <source>Watching %1</source>
        <translation>Kijken via %1</translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n touch(es).</source>
        <translation>
            <numerusform>Gestopt na %n aanraking.</numerusform>
            <numerusform>Gestopt na %n aanrakingen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibrating: touch the top left corner of the canvas on the glass and hold still.</source>
        <translation>Kalibreren: raak de linkerbovenhoek van het doek op het glas aan en houd stil.</translation>
    </message>
    <message>
        <source>Now the top right corner.</source>
        <translation>Nu de rechterbovenhoek.</translation>
    </message>
    <message>
        <source>Now the bottom right corner.</source>
        <translation>Nu de rechteronderhoek.</translation>
    </message>
    <message>
        <source>Now the bottom left corner.</source>
        <translation>Nu de linkeronderhoek.</translation>
    </message>
    <message>
        <source>Corner %1 of 4 taken. %2</source>
        <translation>Hoek %1 van 4 vastgelegd. %2</translation>
    </message>
    <message>
        <source>The corners do not make a canvas (%1); calibrate again.</source>
        <translation>De hoeken vormen geen doek (%1); kalibreer opnieuw.</translation>
    </message>
    <message>
        <source>Calibrated: the four corners fit within %1 mm.</source>
        <translation>Gekalibreerd: de vier hoeken passen binnen %1 mm.</translation>
    </message>
    <message>
        <source>Load Calibration</source>
        <translation>Kalibratie laden</translation>
    </message>
    <message>
        <source>Calibrations (*.json)</source>
        <translation>Kalibraties (*.json)</translation>
    </message>
    <message>
        <source>Calibration loaded from %1</source>
        <translation>Kalibratie geladen uit %1</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Kalibratie opslaan</translation>
    </message>
    <message>
        <source>Calibration saved to %1</source>
        <translation>Kalibratie opgeslagen in %1</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stoppen</translation>
    </message>
    <message>
        <source>Calibrated from four corners (mean error %1 mm).</source>
        <translation>Gekalibreerd met vier hoeken (gemiddelde fout %1 mm).</translation>
    </message>
    <message>
        <source>Not calibrated: the whole camera frame is mapped onto the whole canvas. Calibrate for a table whose camera sees more than the canvas or sees it at an angle.</source>
        <translation>Niet gekalibreerd: het hele camerabeeld wordt op het hele doek afgebeeld. Kalibreer voor een tafel waarvan de camera meer ziet dan het doek, of het onder een hoek ziet.</translation>
    </message>
</context>
<context>
    <name>ug::ui::DryingDock</name>
    <message>
        <source>Drying</source>
        <translation>Drogen</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Snelheid</translation>
    </message>
    <message>
        <source>Pause drying</source>
        <translation>Drogen pauzeren</translation>
    </message>
    <message>
        <source>Active layer stays wet</source>
        <translation>Actieve laag blijft nat</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>Layer drying speed</source>
        <translation>Droogsnelheid van de laag</translation>
    </message>
    <message>
        <source>Layer speed</source>
        <translation>Laagsnelheid</translation>
    </message>
    <message>
        <source>Dry now</source>
        <translation>Nu drogen</translation>
    </message>
    <message>
        <source>Dry the active layer of this frame at once (undoable)</source>
        <translation>Droog de actieve laag van dit beeld meteen (ongedaan te maken)</translation>
    </message>
    <message>
        <source>Layer stays wet</source>
        <translation>Laag blijft nat</translation>
    </message>
    <message>
        <source>Drying paused</source>
        <translation>Drogen gepauzeerd</translation>
    </message>
    <message>
        <source>Drying ×%1</source>
        <translation>Drogen ×%1</translation>
    </message>
    <message>
        <source>Resume drying</source>
        <translation>Drogen hervatten</translation>
    </message>
    <message>
        <source>Drying speed</source>
        <translation>Droogsnelheid</translation>
    </message>
    <message>
        <source>Keep layer wet</source>
        <translation>Laag nat houden</translation>
    </message>
    <message>
        <source>Let layer dry</source>
        <translation>Laag laten drogen</translation>
    </message>
</context>
<context>
    <name>ug::ui::ExportDialog</name>
    <message>
        <source>Export Image Sequence</source>
        <translation>Beeldreeks exporteren</translation>
    </message>
    <message>
        <source>OpenEXR</source>
        <translation>OpenEXR</translation>
    </message>
    <message>
        <source>TIFF</source>
        <translation>TIFF</translation>
    </message>
    <message>
        <source>PNG</source>
        <translation>PNG</translation>
    </message>
    <message>
        <source>DPX</source>
        <translation>DPX</translation>
    </message>
    <message>
        <source>Default for the format</source>
        <translation>Standaard voor het formaat</translation>
    </message>
    <message>
        <source>Apply a display and view instead</source>
        <translation>In plaats daarvan een display en view toepassen</translation>
    </message>
    <message>
        <source>Paint over a transparent substrate (alpha)</source>
        <translation>Verf op een transparante ondergrond (alfa)</translation>
    </message>
    <message>
        <source>Add water, height, wetness and pigment channels (EXR)</source>
        <translation>Kanalen voor water, hoogte, natheid en pigment toevoegen (EXR)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Bladeren…</translation>
    </message>
    <message>
        <source>to</source>
        <translation>tot</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Formaat:</translation>
    </message>
    <message>
        <source>Bit depth:</source>
        <translation>Bitdiepte:</translation>
    </message>
    <message>
        <source>EXR compression:</source>
        <translation>EXR-compressie:</translation>
    </message>
    <message>
        <source>Colour space:</source>
        <translation>Kleurruimte:</translation>
    </message>
    <message>
        <source>Display:</source>
        <translation>Display:</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>View:</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Beelden:</translation>
    </message>
    <message>
        <source>Resolution scale:</source>
        <translation>Resolutieschaal:</translation>
    </message>
    <message>
        <source>Files:</source>
        <translation>Bestanden:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exporteren</translation>
    </message>
    <message>
        <source>16-bit half</source>
        <translation>16-bit half</translation>
    </message>
    <message>
        <source>32-bit float</source>
        <translation>32-bit float</translation>
    </message>
    <message>
        <source>16-bit</source>
        <translation>16-bit</translation>
    </message>
    <message>
        <source>8-bit</source>
        <translation>8-bit</translation>
    </message>
    <message>
        <source>10-bit</source>
        <translation>10-bit</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Exporteren naar</translation>
    </message>
    <message>
        <source>Image sequence (*.%1)</source>
        <translation>Beeldreeks (*.%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) in %1, from frame %2 to %3</source>
        <translation>
            <numerusform>%n beeld in %1, van beeld %2 tot %3</numerusform>
            <numerusform>%n beelden in %1, van beeld %2 tot %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exporting %n frame(s)…</source>
        <translation>
            <numerusform>%n beeld exporteren…</numerusform>
            <numerusform>%n beelden exporteren…</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n frame(s) written, each one whole.</source>
        <translation>
            <numerusform>Export geannuleerd: %n beeld geschreven, volledig.</numerusform>
            <numerusform>Export geannuleerd: %n beelden geschreven, elk volledig.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) written: %1 … %2</source>
        <translation>
            <numerusform>%n beeld geschreven: %1 … %2</numerusform>
            <numerusform>%n beelden geschreven: %1 … %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Rendering the preview…</source>
        <translation>Voorbeeld wordt berekend…</translation>
    </message>
    <message numerus="yes">
        <source>%n of the frames to export already exist, the first %1. Replace them?</source>
        <translation>
            <numerusform>%n van de te exporteren beelden bestaat al, het eerste %1. Vervangen?</numerusform>
            <numerusform>%n van de te exporteren beelden bestaan al, het eerste %1. Vervangen?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::FlipbookCache</name>
    <message>
        <source>the frame composited to nothing</source>
        <translation>het samenstellen van het beeld leverde niets op</translation>
    </message>
</context>
<context>
    <name>ug::ui::FootprintPreview</name>
    <message>
        <source>%1 mm in %2 mm</source>
        <translation>%1 mm in %2 mm</translation>
    </message>
    <message>
        <source>pressure → strength</source>
        <translation>druk → kracht</translation>
    </message>
</context>
<context>
    <name>ug::ui::FrameOperations</name>
    <message>
        <source>New frame from this one</source>
        <translation>Nieuw beeld uit dit beeld</translation>
    </message>
    <message>
        <source>Duplicate frame</source>
        <translation>Beeld dupliceren</translation>
    </message>
    <message>
        <source>New blank frame</source>
        <translation>Nieuw leeg beeld</translation>
    </message>
    <message>
        <source>No keyframe after this one</source>
        <translation>Geen sleutelbeeld na dit beeld</translation>
    </message>
    <message>
        <source>No keyframe before this one</source>
        <translation>Geen sleutelbeeld vóór dit beeld</translation>
    </message>
    <message>
        <source>No new frame: %1</source>
        <translation>Geen nieuw beeld: %1</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal first</source>
        <translation>Behoud of verwerp eerst de oefening</translation>
    </message>
</context>
<context>
    <name>ug::ui::GuidesDock</name>
    <message>
        <source>Guides</source>
        <translation>Hulplijnen</translation>
    </message>
    <message>
        <source>Draw outline</source>
        <translation>Contour tekenen</translation>
    </message>
    <message>
        <source>Click points on the canvas; click again here to close the outline</source>
        <translation>Klik punten aan op het doek; klik hier opnieuw om de contour te sluiten</translation>
    </message>
    <message>
        <source>Reference image</source>
        <translation>Referentieafbeelding</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Verwijderen</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Lineair</translation>
    </message>
    <message>
        <source>Ease in and out</source>
        <translation>Vloeiend in en uit</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Vasthouden</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Draaiing</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Schaal</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Dekking</translation>
    </message>
    <message>
        <source>To the next key</source>
        <translation>Naar de volgende sleutel</translation>
    </message>
    <message>
        <source>Set key here</source>
        <translation>Sleutel hier zetten</translation>
    </message>
    <message>
        <source>Remove key</source>
        <translation>Sleutel verwijderen</translation>
    </message>
    <message>
        <source>Show guide</source>
        <translation>Hulplijn tonen</translation>
    </message>
    <message>
        <source>Hide guide</source>
        <translation>Hulplijn verbergen</translation>
    </message>
    <message>
        <source>Outline %1</source>
        <translation>Contour %1</translation>
    </message>
    <message>
        <source>Add guide</source>
        <translation>Hulplijn toevoegen</translation>
    </message>
    <message>
        <source>Reference %1</source>
        <translation>Referentie %1</translation>
    </message>
    <message>
        <source>Remove guide</source>
        <translation>Hulplijn verwijderen</translation>
    </message>
    <message>
        <source>Set guide key</source>
        <translation>Hulplijnsleutel zetten</translation>
    </message>
    <message>
        <source>Remove guide key</source>
        <translation>Hulplijnsleutel verwijderen</translation>
    </message>
</context>
<context>
    <name>ug::ui::LanguageSetting</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Taal</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Taal</translation>
    </message>
    <message>
        <source>The language will change the next time Underglass starts.</source>
        <translation>De taal verandert de volgende keer dat Underglass start.</translation>
    </message>
    <message>
        <source>System Language</source>
        <translation>Systeemtaal</translation>
    </message>
</context>
<context>
    <name>ug::ui::LayersDock</name>
    <message>
        <source>Layers</source>
        <translation>Lagen</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>Add a layer above the active one</source>
        <translation>Voeg een laag toe boven de actieve</translation>
    </message>
    <message>
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <source>Delete the active layer</source>
        <translation>Verwijder de actieve laag</translation>
    </message>
    <message>
        <source>Dup</source>
        <translation>Dupl.</translation>
    </message>
    <message>
        <source>Duplicate the active layer</source>
        <translation>Dupliceer de actieve laag</translation>
    </message>
    <message>
        <source>▲</source>
        <translation>▲</translation>
    </message>
    <message>
        <source>Move the layer up</source>
        <translation>Verplaats de laag omhoog</translation>
    </message>
    <message>
        <source>▼</source>
        <translation>▼</translation>
    </message>
    <message>
        <source>Move the layer down</source>
        <translation>Verplaats de laag omlaag</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Slot</translation>
    </message>
    <message>
        <source>Lock the layer against painting</source>
        <translation>Vergrendel de laag tegen schilderen</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Dekking</translation>
    </message>
    <message>
        <source>Medium</source>
        <translation>Medium</translation>
    </message>
    <message>
        <source>Paint mask</source>
        <translation>Masker schilderen</translation>
    </message>
    <message>
        <source>Paint where the paint may not go</source>
        <translation>Schilder waar de verf niet mag komen</translation>
    </message>
    <message>
        <source>Erase mask</source>
        <translation>Masker gummen</translation>
    </message>
    <message>
        <source>Mask on</source>
        <translation>Masker aan</translation>
    </message>
    <message>
        <source>Inverted</source>
        <translation>Omgekeerd</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Tonen</translation>
    </message>
    <message>
        <source>Show the mask as a red overlay on the canvas</source>
        <translation>Toon het masker als rode laag over het doek</translation>
    </message>
    <message>
        <source>Layer %1</source>
        <translation>Laag %1</translation>
    </message>
    <message>
        <source>Clear mask</source>
        <translation>Masker wissen</translation>
    </message>
</context>
<context>
    <name>ug::ui::MainWindow</name>
    <message>
        <source>Underglass projects (*.ugproj)</source>
        <translation>Underglass-projecten (*.ugproj)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Opslaan mislukt</translation>
    </message>
    <message>
        <source>Save cancelled; the file on disk is as it was.</source>
        <translation>Opslaan geannuleerd; het bestand op schijf is ongewijzigd.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 opgeslagen</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Kan niet openen</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geopend</translation>
    </message>
    <message>
        <source>Colour configuration: %1</source>
        <translation>Kleurconfiguratie: %1</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Geschiedenis</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geopend&gt;</translation>
    </message>
    <message>
        <source>&amp;New…</source>
        <translation>&amp;Nieuw…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Openen…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>Op&amp;slaan</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Opslaan &amp;als…</translation>
    </message>
    <message>
        <source>Import &amp;Reference Image…</source>
        <translation>&amp;Referentieafbeelding importeren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Afsluiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Ongedaan maken</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Opnieuw &amp;doen</translation>
    </message>
    <message>
        <source>Undo &amp;Memory Budget…</source>
        <translation>&amp;Geheugen voor ongedaan maken…</translation>
    </message>
    <message>
        <source>&amp;Autosave Interval…</source>
        <translation>Interval voor &amp;automatisch opslaan…</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Inzoomen</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>&amp;Uitzoomen</translation>
    </message>
    <message>
        <source>&amp;Fit Canvas</source>
        <translation>Doek &amp;passend maken</translation>
    </message>
    <message>
        <source>Actual &amp;Size</source>
        <translation>&amp;Werkelijke grootte</translation>
    </message>
    <message>
        <source>Rotate &amp;Left</source>
        <translation>Naar &amp;links draaien</translation>
    </message>
    <message>
        <source>Rotate &amp;Right</source>
        <translation>Naar &amp;rechts draaien</translation>
    </message>
    <message>
        <source>Reset R&amp;otation</source>
        <translation>Draaiing &amp;herstellen</translation>
    </message>
    <message>
        <source>Show &amp;Mask Overlay</source>
        <translation>&amp;Masker over doek tonen</translation>
    </message>
    <message>
        <source>Show R&amp;eference Image</source>
        <translation>R&amp;eferentieafbeelding tonen</translation>
    </message>
    <message>
        <source>Reference &amp;Above Paint</source>
        <translation>Referentie &amp;boven de verf</translation>
    </message>
    <message>
        <source>Reference O&amp;pacity…</source>
        <translation>&amp;Dekking van de referentie…</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>&amp;Volledig scherm</translation>
    </message>
    <message>
        <source>&amp;Pause Simulation</source>
        <translation>Simulatie &amp;pauzeren</translation>
    </message>
    <message>
        <source>&amp;Dry Now</source>
        <translation>Nu &amp;drogen</translation>
    </message>
    <message>
        <source>Pause Dr&amp;ying</source>
        <translation>Drogen pa&amp;uzeren</translation>
    </message>
    <message>
        <source>&amp;Bigger Tool</source>
        <translation>&amp;Groter gereedschap</translation>
    </message>
    <message>
        <source>&amp;Smaller Tool</source>
        <translation>&amp;Kleiner gereedschap</translation>
    </message>
    <message>
        <source>&amp;New Layer</source>
        <translation>&amp;Nieuwe laag</translation>
    </message>
    <message>
        <source>&amp;Duplicate Layer</source>
        <translation>Laag &amp;dupliceren</translation>
    </message>
    <message>
        <source>De&amp;lete Layer</source>
        <translation>Laag &amp;verwijderen</translation>
    </message>
    <message>
        <source>Move Layer &amp;Up</source>
        <translation>Laag &amp;omhoog</translation>
    </message>
    <message>
        <source>Move Layer Do&amp;wn</source>
        <translation>Laag o&amp;mlaag</translation>
    </message>
    <message>
        <source>&amp;Lock / Unlock Layer</source>
        <translation>Laag ver&amp;grendelen / ontgrendelen</translation>
    </message>
    <message>
        <source>&amp;Hide / Show Layer</source>
        <translation>Laag ver&amp;bergen / tonen</translation>
    </message>
    <message>
        <source>&amp;Paint Mask</source>
        <translation>Masker &amp;schilderen</translation>
    </message>
    <message>
        <source>&amp;Erase Mask</source>
        <translation>Masker &amp;gummen</translation>
    </message>
    <message>
        <source>&amp;Invert Mask</source>
        <translation>Masker &amp;omkeren</translation>
    </message>
    <message>
        <source>E&amp;nable Mask</source>
        <translation>Masker &amp;inschakelen</translation>
    </message>
    <message>
        <source>&amp;Clear Mask</source>
        <translation>Masker &amp;wissen</translation>
    </message>
    <message>
        <source>&amp;Previous Frame</source>
        <translation>&amp;Vorig beeld</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>V&amp;olgend beeld</translation>
    </message>
    <message>
        <source>New Frame from &amp;This One</source>
        <translation>Nieuw beeld uit &amp;dit beeld</translation>
    </message>
    <message>
        <source>New &amp;Blank Frame</source>
        <translation>Nieuw &amp;leeg beeld</translation>
    </message>
    <message>
        <source>&amp;Delete Frame</source>
        <translation>Beeld ve&amp;rwijderen</translation>
    </message>
    <message>
        <source>&amp;Flip</source>
        <translation>&amp;Bladeren</translation>
    </message>
    <message>
        <source>Flip through the shot&apos;s frames at the project&apos;s frame rate</source>
        <translation>Blader door de beelden van het shot op de beeldsnelheid van het project</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Sneltoetsen</translation>
    </message>
    <message>
        <source>&amp;About Underglass</source>
        <translation>&amp;Over Underglass</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Bestand</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Recent geopend</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>Be&amp;werken</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>Beel&amp;d</translation>
    </message>
    <message>
        <source>&amp;Display Transform</source>
        <translation>&amp;Weergavetransformatie</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>D&amp;ocks</source>
        <translation>&amp;Panelen</translation>
    </message>
    <message>
        <source>&amp;Canvas</source>
        <translation>&amp;Doek</translation>
    </message>
    <message>
        <source>&amp;Layer</source>
        <translation>&amp;Laag</translation>
    </message>
    <message>
        <source>&amp;Mask</source>
        <translation>&amp;Masker</translation>
    </message>
    <message>
        <source>F&amp;rame</source>
        <translation>&amp;Frame</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Hoofd</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Naamloos</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>%1 &amp;ongedaan maken</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>%1 opnieuw &amp;doen</translation>
    </message>
    <message>
        <source>Underglass</source>
        <translation>Underglass</translation>
    </message>
    <message>
        <source>%1[*] — Underglass</source>
        <translation>%1[*] — Underglass</translation>
    </message>
    <message>
        <source>%1 × %2 px · %3 × %4 mm</source>
        <translation>%1 × %2 px · %3 × %4 mm</translation>
    </message>
    <message>
        <source>Zoom %1%</source>
        <translation>Zoom %1%</translation>
    </message>
    <message>
        <source> · %1°</source>
        <translation> · %1°</translation>
    </message>
    <message>
        <source>Sim paused</source>
        <translation>Simulatie gepauzeerd</translation>
    </message>
    <message>
        <source>Sim at rest</source>
        <translation>Simulatie in rust</translation>
    </message>
    <message>
        <source>Sim %1 steps/s</source>
        <translation>Simulatie %1 stappen/s</translation>
    </message>
    <message>
        <source>Backend: %1</source>
        <translation>Backend: %1</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Niet-opgeslagen wijzigingen</translation>
    </message>
    <message>
        <source>The project has changes that are not saved. Save them first?</source>
        <translation>Het project heeft wijzigingen die niet zijn opgeslagen. Eerst opslaan?</translation>
    </message>
    <message>
        <source>New project</source>
        <translation>Nieuw project</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Project openen</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Project opslaan</translation>
    </message>
    <message>
        <source>Recover work</source>
        <translation>Werk herstellen</translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the work autosaved at %1?</source>
        <translation>Underglass is de vorige keer niet normaal afgesloten. Het werk herstellen dat om %1 automatisch is opgeslagen?</translation>
    </message>
    <message>
        <source>Import Reference Image</source>
        <translation>Referentieafbeelding importeren</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Afbeeldingen (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <source>Reference image</source>
        <translation>Referentieafbeelding</translation>
    </message>
    <message>
        <source>%1 is not an image Underglass can read.</source>
        <translation>%1 is geen afbeelding die Underglass kan lezen.</translation>
    </message>
    <message>
        <source>Reference opacity</source>
        <translation>Dekking van de referentie</translation>
    </message>
    <message>
        <source>Opacity (%)</source>
        <translation>Dekking (%)</translation>
    </message>
    <message>
        <source>Undo memory budget</source>
        <translation>Geheugen voor ongedaan maken</translation>
    </message>
    <message>
        <source>Paint kept for undo, in MiB (0: no limit). Now %1 MiB.</source>
        <translation>Verf die bewaard blijft voor ongedaan maken, in MiB (0: geen limiet). Nu %1 MiB.</translation>
    </message>
    <message>
        <source>Autosave</source>
        <translation>Automatisch opslaan</translation>
    </message>
    <message>
        <source>Autosave every (seconds, 0: never)</source>
        <translation>Automatisch opslaan elke (seconden, 0: nooit)</translation>
    </message>
    <message>
        <source>Only one frame: nothing to flip</source>
        <translation>Maar één beeld: niets om door te bladeren</translation>
    </message>
    <message>
        <source>Middle-drag pans, Shift+middle-drag or right-drag rotates, the wheel zooms (Shift+wheel rotates).</source>
        <translation>Slepen met de middelste knop verschuift, Shift+middelste knop of rechts slepen draait, het wieltje zoomt (Shift+wieltje draait).</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Sneltoetsen</translation>
    </message>
    <message>
        <source>About Underglass</source>
        <translation>Over Underglass</translation>
    </message>
    <message>
        <source>&lt;b&gt;Underglass&lt;/b&gt; %1&lt;p&gt;Paint-on-glass animation with physically simulated media.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Underglass&lt;/b&gt; %1&lt;p&gt;Animatie met verf op glas, met fysisch gesimuleerde media.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Rehearsing: strokes are not kept until you choose Keep</source>
        <translation>Oefenen: streken worden pas bewaard als Behouden wordt gekozen</translation>
    </message>
    <message>
        <source>&amp;Export Image Sequence…</source>
        <translation>Beeldreeks &amp;exporteren…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Insert Blank Frame Before</source>
        <translation>Leeg beeld ervóór &amp;invoegen</translation>
    </message>
    <message>
        <source>D&amp;uplicate Frame</source>
        <translation>Beeld du&amp;pliceren</translation>
    </message>
    <message>
        <source>Move Frame &amp;Earlier</source>
        <translation>Beeld &amp;eerder plaatsen</translation>
    </message>
    <message>
        <source>Move Frame &amp;Later</source>
        <translation>Beeld la&amp;ter plaatsen</translation>
    </message>
    <message>
        <source>&amp;Hold…</source>
        <translation>&amp;Aanhouden…</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Aanhouden</translation>
    </message>
    <message>
        <source>Expose this drawing for (frames)</source>
        <translation>Deze tekening laten staan gedurende (beelden)</translation>
    </message>
    <message>
        <source>&amp;Keyframe</source>
        <translation>&amp;Sleutelbeeld</translation>
    </message>
    <message>
        <source>Key &amp;Label…</source>
        <translation>&amp;Naam van sleutelbeeld…</translation>
    </message>
    <message>
        <source>Key pose</source>
        <translation>Sleutelpose</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Naam</translation>
    </message>
    <message>
        <source>Pre&amp;vious Keyframe</source>
        <translation>Vori&amp;g sleutelbeeld</translation>
    </message>
    <message>
        <source>Next Ke&amp;yframe</source>
        <translation>Volgend sle&amp;utelbeeld</translation>
    </message>
    <message>
        <source>&amp;Freeze Time on New Frame</source>
        <translation>Tijd bevrie&amp;zen bij nieuw beeld</translation>
    </message>
    <message>
        <source>Pause the simulation when a new frame is made, instead of letting wet paint dry on</source>
        <translation>Pauzeer de simulatie wanneer een nieuw beeld wordt gemaakt, in plaats van natte verf verder te laten drogen</translation>
    </message>
    <message>
        <source>&amp;Re-run Forward</source>
        <translation>Vooruit opnieuw doorre&amp;kenen</translation>
    </message>
    <message>
        <source>Re&amp;hearse</source>
        <translation>Oe&amp;fenen</translation>
    </message>
    <message>
        <source>Try pushes on a scratch copy of this frame, then keep or discard them</source>
        <translation>Probeer streken uit op een kladkopie van dit beeld en behoud of verwerp ze daarna</translation>
    </message>
    <message>
        <source>&amp;Keep Rehearsal</source>
        <translation>Oefening be&amp;houden</translation>
    </message>
    <message>
        <source>D&amp;iscard Rehearsal</source>
        <translation>Oefening ver&amp;werpen</translation>
    </message>
    <message>
        <source>&amp;Onion Skin</source>
        <translation>Uiens&amp;chil</translation>
    </message>
    <message>
        <source>Camera &apos;%1&apos; connected: Input &gt; Camera Table uses it</source>
        <translation>Camera &apos;%1&apos; aangesloten: Invoer &gt; Cameratafel gebruikt hem</translation>
    </message>
    <message>
        <source>Camera &apos;%1&apos; disconnected</source>
        <translation>Camera &apos;%1&apos; losgekoppeld</translation>
    </message>
    <message>
        <source>Record Session</source>
        <translation>Sessie opnemen</translation>
    </message>
    <message>
        <source>The session recording stopped: %1.
Everything up to there is in %2.</source>
        <translation>De sessieopname is gestopt: %1.
Alles tot dat moment staat in %2.</translation>
    </message>
    <message>
        <source>The brush is loaded again from the palette</source>
        <translation>Het penseel is opnieuw geladen uit het palet</translation>
    </message>
    <message>
        <source>The brush is clean: the next stroke carries water only</source>
        <translation>Het penseel is schoon: de volgende streek draagt alleen water</translation>
    </message>
    <message>
        <source>Camera &amp;Table…</source>
        <translation>Camera&amp;tafel…</translation>
    </message>
    <message>
        <source>Record &amp;Session…</source>
        <translation>Sessie o&amp;pnemen…</translation>
    </message>
    <message>
        <source>Record everything you do from this frame on into a session file that underglass-cli replay turns back into the same project</source>
        <translation>Neem alles wat vanaf dit beeld gebeurt op in een sessiebestand dat underglass-cli replay weer tot hetzelfde project maakt</translation>
    </message>
    <message>
        <source>Simulation &amp;Backend</source>
        <translation>Simulatie&amp;backend</translation>
    </message>
    <message>
        <source>&amp;Automatic</source>
        <translation>&amp;Automatisch</translation>
    </message>
    <message>
        <source>The GPU when it is a real one, else the CPU</source>
        <translation>De GPU als het een echte is, anders de CPU</translation>
    </message>
    <message>
        <source>&amp;CPU (reference)</source>
        <translation>&amp;CPU (referentie)</translation>
    </message>
    <message>
        <source>The reference simulator on the processor&apos;s cores</source>
        <translation>De referentiesimulator op de kernen van de processor</translation>
    </message>
    <message>
        <source>&amp;GPU (OpenGL compute)</source>
        <translation>&amp;GPU (OpenGL-compute)</translation>
    </message>
    <message>
        <source>OpenGL 4.3 compute shaders, even on a software renderer</source>
        <translation>OpenGL 4.3-compute-shaders, ook op een softwarerenderer</translation>
    </message>
    <message>
        <source>&amp;Input</source>
        <translation>&amp;Invoer</translation>
    </message>
    <message>
        <source>This build has no camera table input</source>
        <translation>Deze build heeft geen invoer via een cameratafel</translation>
    </message>
    <message>
        <source>The simulation runs on %1</source>
        <translation>De simulatie draait op %1</translation>
    </message>
    <message>
        <source>The simulation runs on %1: %2</source>
        <translation>De simulatie draait op %1: %2</translation>
    </message>
    <message>
        <source>Simulation on the CPU: %1</source>
        <translation>Simulatie op de CPU: %1</translation>
    </message>
    <message>
        <source>Edit brushes</source>
        <translation>Penselen bewerken</translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation>Kan de sessie niet opnemen: %1</translation>
    </message>
    <message>
        <source>Recording the session to %1</source>
        <translation>Sessie wordt opgenomen naar %1</translation>
    </message>
    <message>
        <source>Session recorded to %1</source>
        <translation>Sessie opgenomen in %1</translation>
    </message>
    <message>
        <source>The session recording could not be finished: %1</source>
        <translation>De sessieopname kon niet worden afgerond: %1</translation>
    </message>
    <message>
        <source>Underglass sessions (*.ugsession)</source>
        <translation>Underglass-sessies (*.ugsession)</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● REC %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisch opslaan mislukt: %1</translation>
    </message>
    <message>
        <source>%1; using the built-in configuration instead</source>
        <translation>%1; de ingebouwde configuratie wordt gebruikt</translation>
    </message>
    <message>
        <source>Finish the stroke before undoing or redoing</source>
        <translation>Maak de streek af voor je ongedaan maakt of opnieuw doet</translation>
    </message>
    <message>
        <source>%1 already exists. Replace it?</source>
        <translation>%1 bestaat al. Vervangen?</translation>
    </message>
    <message>
        <source>Not saved: the project stays open.</source>
        <translation>Niet opgeslagen: het project blijft open.</translation>
    </message>
    <message>
        <source>Save cancelled: the project stays open, and the file on disk is as it was.</source>
        <translation>Opslaan geannuleerd: het project blijft open en het bestand op schijf is zoals het was.</translation>
    </message>
    <message>
        <source>A save is under way: open %1 again once it is done.</source>
        <translation>Er wordt opgeslagen: open %1 opnieuw als dat klaar is.</translation>
    </message>
    <message>
        <source>Another project is being opened.</source>
        <translation>Er wordt een ander project geopend.</translation>
    </message>
    <message>
        <source>A project is being opened: save again once it is open.</source>
        <translation>Er wordt een project geopend: sla opnieuw op als het open is.</translation>
    </message>
    <message>
        <source>A save is already under way; the latest changes are saved after it.</source>
        <translation>Er wordt al opgeslagen; de laatste wijzigingen worden daarna opgeslagen.</translation>
    </message>
    <message>
        <source>New</source>
        <comment>toolbar</comment>
        <translation>Nieuw</translation>
    </message>
    <message>
        <source>Open</source>
        <comment>toolbar</comment>
        <translation>Openen</translation>
    </message>
    <message>
        <source>Save</source>
        <comment>toolbar</comment>
        <translation>Opslaan</translation>
    </message>
    <message>
        <source>Undo</source>
        <comment>toolbar</comment>
        <translation>Ongedaan maken</translation>
    </message>
    <message>
        <source>Redo</source>
        <comment>toolbar</comment>
        <translation>Opnieuw</translation>
    </message>
    <message>
        <source>Previous</source>
        <comment>toolbar: previous frame</comment>
        <translation>Vorige</translation>
    </message>
    <message>
        <source>Flip</source>
        <comment>toolbar: play the frames</comment>
        <translation>Bladeren</translation>
    </message>
    <message>
        <source>Next</source>
        <comment>toolbar: next frame</comment>
        <translation>Volgende</translation>
    </message>
    <message>
        <source>New Frame</source>
        <comment>toolbar: new frame from this one</comment>
        <translation>Nieuw beeld</translation>
    </message>
    <message>
        <source>Pause</source>
        <comment>toolbar: pause the simulation</comment>
        <translation>Pauzeren</translation>
    </message>
    <message>
        <source>Dry Now</source>
        <comment>toolbar</comment>
        <translation>Nu drogen</translation>
    </message>
    <message>
        <source>Fit</source>
        <comment>toolbar: fit the canvas in the view</comment>
        <translation>Passend</translation>
    </message>
    <message numerus="yes">
        <source>The undo history reached its %1 MiB budget (Edit &gt; Undo Memory Budget): the oldest %n step(s) can no longer be undone</source>
        <translation>
            <numerusform>De geschiedenis voor ongedaan maken heeft haar budget van %1 MiB bereikt (Bewerken &gt; Geheugen voor ongedaan maken): de oudste stap (%n) kan niet meer ongedaan worden gemaakt</numerusform>
            <numerusform>De geschiedenis voor ongedaan maken heeft haar budget van %1 MiB bereikt (Bewerken &gt; Geheugen voor ongedaan maken): de oudste %n stappen kunnen niet meer ongedaan worden gemaakt</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame holds still until you paint on it</source>
        <translation>Het beeld staat stil tot u erop schildert</translation>
    </message>
    <message>
        <source>Flipbook waits for drawing %1 to be composited</source>
        <translation>Het flipboek wacht tot tekening %1 is samengesteld</translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the unsaved changes to %1, autosaved at %2? The file itself is as it was last saved.</source>
        <translation>Underglass is de vorige keer niet normaal afgesloten. De niet-opgeslagen wijzigingen in %1 herstellen, automatisch opgeslagen op %2? Het bestand zelf is zoals het het laatst is opgeslagen.</translation>
    </message>
    <message>
        <source>The flipbook stopped: drawing %1 could not be composited: %2</source>
        <translation>Het flipboek is gestopt: tekening %1 kon niet worden samengesteld: %2</translation>
    </message>
    <message>
        <source>Underglass did not close normally while %1 was open: changes to it were autosaved at %2, but the file has been saved since. Recover those changes as a separate, untitled project?</source>
        <translation>Underglass is niet normaal afgesloten terwijl %1 open was: wijzigingen zijn automatisch opgeslagen op %2, maar het bestand is sindsdien opgeslagen. Die wijzigingen herstellen als een apart, naamloos project?</translation>
    </message>
    <message>
        <source>Underglass did not close normally while %1 was open: changes to it autosaved at %2 were never saved. Recover them? The file opened as it was last saved.</source>
        <translation>Underglass is niet normaal afgesloten terwijl %1 open was: wijzigingen die automatisch zijn opgeslagen op %2 zijn nooit opgeslagen. Herstellen? Het bestand is geopend zoals het het laatst is opgeslagen.</translation>
    </message>
    <message numerus="yes">
        <source>%n older autosaved copies are offered at the next start.</source>
        <translation>
            <numerusform>%n oudere automatische kopie wordt bij de volgende start aangeboden.</numerusform>
            <numerusform>%n oudere automatische kopieën worden bij de volgende start aangeboden.</numerusform>
        </translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the unsaved changes to %1, autosaved at %2? That file is no longer there.</source>
        <translation>Underglass is de vorige keer niet normaal afgesloten. De niet-opgeslagen wijzigingen in %1 herstellen, automatisch opgeslagen op %2? Dat bestand bestaat niet meer.</translation>
    </message>
</context>
<context>
    <name>ug::ui::MediumNames</name>
    <message>
        <source>Watercolour</source>
        <translation>Aquarel</translation>
    </message>
    <message>
        <source>Gouache</source>
        <translation>Gouache</translation>
    </message>
    <message>
        <source>Impasto</source>
        <translation>Impasto</translation>
    </message>
    <message>
        <source>Pastel</source>
        <translation>Pastel</translation>
    </message>
    <message>
        <source>Pencil</source>
        <translation>Potlood</translation>
    </message>
    <message>
        <source>Glass over light table</source>
        <translation>Glas op lichtbak</translation>
    </message>
    <message>
        <source>Hot-pressed paper</source>
        <translation>Warmgeperst papier</translation>
    </message>
    <message>
        <source>Cold-pressed paper</source>
        <translation>Koudgeperst papier</translation>
    </message>
    <message>
        <source>Rough paper</source>
        <translation>Ruw papier</translation>
    </message>
</context>
<context>
    <name>ug::ui::NewProjectDialog</name>
    <message>
        <source>New Project</source>
        <translation>Nieuw project</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Naamloos</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Naam</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Canvas</source>
        <translation>Doek</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Glass</source>
        <translation>Glas</translation>
    </message>
    <message>
        <source>Square cells (height in mm follows the pixels)</source>
        <translation>Vierkante cellen (hoogte in mm volgt de pixels)</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> bps</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Beeldsnelheid</translation>
    </message>
    <message>
        <source>Substrate</source>
        <translation>Ondergrond</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Lagen</translation>
    </message>
    <message>
        <source>One cell is %1 mm (%2 cells per mm).</source>
        <translation>Eén cel is %1 mm (%2 cellen per mm).</translation>
    </message>
    <message>
        <source>Cells must be square: for %1 x %2 cells over %3 mm the glass is %4 mm high.</source>
        <translation>Cellen moeten vierkant zijn: voor %1 x %2 cellen over %3 mm is het glas %4 mm hoog.</translation>
    </message>
</context>
<context>
    <name>ug::ui::OnionSkinDock</name>
    <message>
        <source>Onion Skin</source>
        <translation>Uienschil</translation>
    </message>
    <message>
        <source>Show onion skin</source>
        <translation>Uienschil tonen</translation>
    </message>
    <message>
        <source>Frames before</source>
        <translation>Beelden ervoor</translation>
    </message>
    <message>
        <source>Frames after</source>
        <translation>Beelden erna</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Dekking</translation>
    </message>
    <message>
        <source>Falloff per frame</source>
        <translation>Afname per beeld</translation>
    </message>
    <message>
        <source>Every k-th frame</source>
        <translation>Elk k-de beeld</translation>
    </message>
    <message>
        <source>Past tint</source>
        <translation>Tint ervoor</translation>
    </message>
    <message>
        <source>Future tint</source>
        <translation>Tint erna</translation>
    </message>
    <message>
        <source>Keyframes only</source>
        <translation>Alleen sleutelbeelden</translation>
    </message>
    <message>
        <source>Over the live frame</source>
        <translation>Boven het huidige beeld</translation>
    </message>
    <message>
        <source>Show the neighbours&apos; wet areas</source>
        <translation>Natte plekken van naburige beelden tonen</translation>
    </message>
    <message>
        <source>Past frames&apos; tint</source>
        <translation>Tint van eerdere beelden</translation>
    </message>
    <message>
        <source>Future frames&apos; tint</source>
        <translation>Tint van latere beelden</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaintLibrary</name>
    <message>
        <source>There is no layer to save.</source>
        <translation>Er is geen laag om op te slaan.</translation>
    </message>
    <message>
        <source>There is no layer to stamp into.</source>
        <translation>Er is geen laag om in te stempelen.</translation>
    </message>
    <message>
        <source>The asset &apos;%1&apos; holds no paint.</source>
        <translation>Het element &apos;%1&apos; bevat geen verf.</translation>
    </message>
    <message>
        <source>The asset &apos;%1&apos; is %2 × %3 cells; this canvas is %4 × %5.</source>
        <translation>Het element &apos;%1&apos; is %2 × %3 cellen; dit doek is %4 × %5.</translation>
    </message>
    <message>
        <source>The pigment &apos;%1&apos; of the asset is not in this project&apos;s palette.</source>
        <translation>Het pigment &apos;%1&apos; van het element zit niet in het palet van dit project.</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; has no free pigment slot for &apos;%2&apos;.</source>
        <translation>De laag &apos;%1&apos; heeft geen vrije pigmentplaats voor &apos;%2&apos;.</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaintLibraryDock</name>
    <message>
        <source>Paint Library</source>
        <translation>Verfbibliotheek</translation>
    </message>
    <message>
        <source>Save layer…</source>
        <translation>Laag bewaren…</translation>
    </message>
    <message>
        <source>Keep the active layer of this frame as an asset</source>
        <translation>Bewaar de actieve laag van dit beeld als element</translation>
    </message>
    <message>
        <source>Stamp</source>
        <translation>Stempelen</translation>
    </message>
    <message>
        <source>Stamp the selected asset into the active layer</source>
        <translation>Stempel het gekozen element in de actieve laag</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Verwijderen</translation>
    </message>
    <message>
        <source>Save to Paint Library</source>
        <translation>Bewaren in de verfbibliotheek</translation>
    </message>
    <message>
        <source>Asset name</source>
        <translation>Naam van het element</translation>
    </message>
    <message>
        <source>Wash</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Saved &apos;%1&apos; to the paint library</source>
        <translation>&apos;%1&apos; bewaard in de verfbibliotheek</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; is locked.</source>
        <translation>De laag &apos;%1&apos; is vergrendeld.</translation>
    </message>
    <message>
        <source>Stamp &apos;%1&apos;</source>
        <translation>&apos;%1&apos; stempelen</translation>
    </message>
    <message>
        <source>The paint library already has &apos;%1&apos;. Replace it?</source>
        <translation>De verfbibliotheek heeft al &apos;%1&apos;. Vervangen?</translation>
    </message>
    <message>
        <source>Delete &apos;%1&apos; from the paint library? This cannot be undone.</source>
        <translation>&apos;%1&apos; uit de verfbibliotheek verwijderen? Dit kan niet ongedaan worden gemaakt.</translation>
    </message>
    <message>
        <source>Finish the stroke or the rehearsal before stamping.</source>
        <translation>Maak de streek of de oefening af voordat u stempelt.</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaletteDock</name>
    <message>
        <source>Palette</source>
        <translation>Palet</translation>
    </message>
    <message>
        <source>The medium of the active layer</source>
        <translation>Het medium van de actieve laag</translation>
    </message>
    <message>
        <source>Layer medium</source>
        <translation>Medium van de laag</translation>
    </message>
    <message>
        <source>Medium</source>
        <translation>Medium</translation>
    </message>
    <message>
        <source>Substrate</source>
        <translation>Ondergrond</translation>
    </message>
    <message>
        <source>New pigment…</source>
        <translation>Nieuw pigment…</translation>
    </message>
    <message>
        <source>%1 (user)</source>
        <translation>%1 (eigen)</translation>
    </message>
    <message>
        <source>K %1 %2 %3, S %4 %5 %6</source>
        <translation>K %1 %2 %3, S %4 %5 %6</translation>
    </message>
    <message>
        <source>Add pigment</source>
        <translation>Pigment toevoegen</translation>
    </message>
</context>
<context>
    <name>ug::ui::PigmentDialog</name>
    <message>
        <source>New Pigment</source>
        <translation>Nieuw pigment</translation>
    </message>
    <message>
        <source>My pigment</source>
        <translation>Mijn pigment</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Naam</translation>
    </message>
    <message>
        <source>By absorption K and scattering S</source>
        <translation>Via absorptie K en verstrooiing S</translation>
    </message>
    <message>
        <source>By a swatch over white and over black</source>
        <translation>Via een staal op wit en op zwart</translation>
    </message>
    <message>
        <source>Pick…</source>
        <translation>Kiezen…</translation>
    </message>
    <message>
        <source>Over white</source>
        <translation>Op wit</translation>
    </message>
    <message>
        <source>Over black</source>
        <translation>Op zwart</translation>
    </message>
    <message>
        <source>Red</source>
        <translation>Rood</translation>
    </message>
    <message>
        <source>Green</source>
        <translation>Groen</translation>
    </message>
    <message>
        <source>Blue</source>
        <translation>Blauw</translation>
    </message>
    <message>
        <source>K</source>
        <translation>K</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Density</source>
        <translation>Dichtheid</translation>
    </message>
    <message>
        <source>Staining</source>
        <translation>Kleurkracht</translation>
    </message>
    <message>
        <source>Granulation</source>
        <translation>Granulatie</translation>
    </message>
    <message>
        <source>Swatch over white</source>
        <translation>Staal op wit</translation>
    </message>
    <message>
        <source>Swatch over black</source>
        <translation>Staal op zwart</translation>
    </message>
    <message>
        <source>The pigment needs a name.</source>
        <translation>Het pigment heeft een naam nodig.</translation>
    </message>
    <message>
        <source>This swatch cannot be a paint layer: %1</source>
        <translation>Dit staal kan geen verflaag zijn: %1</translation>
    </message>
    <message>
        <source>K and S cannot all be zero: the pigment would be invisible.</source>
        <translation>K en S kunnen niet allemaal nul zijn: het pigment zou onzichtbaar zijn.</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rood</translation>
    </message>
    <message>
        <source>green</source>
        <translation>groen</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blauw</translation>
    </message>
    <message>
        <source>In %1, the swatch over black must be darker than over white, and neither may be pure black or pure white.</source>
        <translation>In het %1 moet het staal op zwart donkerder zijn dan op wit, en geen van beide mag zuiver zwart of zuiver wit zijn.</translation>
    </message>
</context>
<context>
    <name>ug::ui::ProjectIo</name>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Saving %1…</source>
        <translation>%1 opslaan…</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 openen…</translation>
    </message>
</context>
<context>
    <name>ug::ui::RippleDiffDialog</name>
    <message>
        <source>What the re-run changed</source>
        <translation>Wat het opnieuw doorrekenen veranderde</translation>
    </message>
    <message>
        <source>&lt;b&gt;Frame&lt;/b&gt;</source>
        <translation>&lt;b&gt;Beeld&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Before&lt;/b&gt;</source>
        <translation>&lt;b&gt;Voor&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;After&lt;/b&gt;</source>
        <translation>&lt;b&gt;Na&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Difference (×4)&lt;/b&gt;</source>
        <translation>&lt;b&gt;Verschil (×4)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No frame changed.</source>
        <translation>Geen enkel beeld is veranderd.</translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed none of the %n later frame(s).</source>
        <translation>
            <numerusform>De herberekening heeft het %n latere beeld niet veranderd.</numerusform>
            <numerusform>De herberekening heeft geen van de %n latere beelden veranderd.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); the first %2 are shown.</source>
        <translation>
            <numerusform>De herberekening heeft %1 van het %n latere beeld veranderd; de eerste %2 worden getoond.</numerusform>
            <numerusform>De herberekening heeft %1 van de %n latere beelden veranderd; de eerste %2 worden getoond.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s).</source>
        <translation>
            <numerusform>De herberekening heeft %1 van het %n latere beeld veranderd.</numerusform>
            <numerusform>De herberekening heeft %1 van de %n latere beelden veranderd.</numerusform>
        </translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v van %m beelden</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>&amp;Stoppen</translation>
    </message>
    <message>
        <source>Stop compositing; the frames shown so far stay</source>
        <translation>Stop het samenstellen; de tot nu toe getoonde beelden blijven staan</translation>
    </message>
    <message>
        <source>Stopping after the frame under way…</source>
        <translation>Stoppen na het beeld dat nu bezig is…</translation>
    </message>
    <message>
        <source>No frame was composited.</source>
        <translation>Er is geen beeld samengesteld.</translation>
    </message>
    <message>
        <source>Comparing the re-run frames with the ones they replace…</source>
        <translation>De opnieuw berekende beelden worden vergeleken met de beelden die ze vervangen…</translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); compositing them…</source>
        <translation>
            <numerusform>De herberekening heeft %1 van het %n latere beeld veranderd; het wordt samengesteld…</numerusform>
            <numerusform>De herberekening heeft %1 van de %n latere beelden veranderd; ze worden samengesteld…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); stopped after %2.</source>
        <translation>
            <numerusform>De herberekening heeft %1 van het %n latere beeld veranderd; gestopt na %2.</numerusform>
            <numerusform>De herberekening heeft %1 van de %n latere beelden veranderd; gestopt na %2.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::RippleRunner</name>
    <message>
        <source>nothing to re-run</source>
        <translation>niets om opnieuw door te rekenen</translation>
    </message>
    <message>
        <source>there are no frames after frame %1</source>
        <translation>er zijn geen beelden na beeld %1</translation>
    </message>
    <message>
        <source>Re-running frames %1–%2 from their recorded input…</source>
        <translation>Beelden %1–%2 opnieuw doorrekenen vanuit hun opgenomen invoer…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuleren</translation>
    </message>
    <message>
        <source>Re-run forward</source>
        <translation>Vooruit opnieuw doorrekenen</translation>
    </message>
    <message>
        <source>the shot changed while its frames were re-run</source>
        <translation>het shot is veranderd terwijl de beelden opnieuw werden doorgerekend</translation>
    </message>
    <message>
        <source>Frames %1–%2 were re-run. Frame %3 was not: %4. It and the frames after it are left as they were.</source>
        <translation>Beelden %1–%2 zijn opnieuw berekend. Beeld %3 niet: %4. Het en de beelden erna zijn gebleven zoals ze waren.</translation>
    </message>
    <message>
        <source>keep or discard the rehearsal first</source>
        <translation>behoud of verwerp eerst de oefening</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal first.</source>
        <translation>Behoud of verwerp eerst de oefening.</translation>
    </message>
    <message>
        <source>the project was closed while its frames were re-run</source>
        <translation>het project werd gesloten terwijl de beelden opnieuw werden berekend</translation>
    </message>
</context>
<context>
    <name>ug::ui::SimulationController</name>
    <message>
        <source>Dry now</source>
        <translation>Nu drogen</translation>
    </message>
    <message>
        <source>Rehearsal</source>
        <translation>Oefening</translation>
    </message>
    <message>
        <source>the recording ended where another document was opened</source>
        <translation>de opname is gestopt waar een ander document werd geopend</translation>
    </message>
    <message>
        <source>OpenGL is not available: %1</source>
        <translation>OpenGL is niet beschikbaar: %1</translation>
    </message>
    <message>
        <source>OpenGL 4.3 compute is not available: %1</source>
        <translation>OpenGL 4.3-compute is niet beschikbaar: %1</translation>
    </message>
    <message>
        <source>%1 is a software renderer, slower than the CPU backend (choose GPU to use it anyway)</source>
        <translation>%1 is een softwarerenderer, trager dan de CPU-backend (kies GPU om hem toch te gebruiken)</translation>
    </message>
    <message>
        <source>this build has no OpenGL backend</source>
        <translation>deze build heeft geen OpenGL-backend</translation>
    </message>
    <message>
        <source>the OpenGL backend failed: %1</source>
        <translation>de OpenGL-backend is mislukt: %1</translation>
    </message>
    <message>
        <source>a session is already being recorded to &apos;%1&apos;</source>
        <translation>er wordt al een sessie opgenomen naar &apos;%1&apos;</translation>
    </message>
    <message>
        <source>there is no frame to record on</source>
        <translation>er is geen beeld waarop opgenomen kan worden</translation>
    </message>
    <message>
        <source>the frame is not loaded yet; try again</source>
        <translation>het beeld is nog niet geladen; probeer het opnieuw</translation>
    </message>
    <message>
        <source>the recording ended where no frame or layer was left to paint on</source>
        <translation>de opname is gestopt waar geen beeld of laag meer over was om op te schilderen</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal before changing the simulation backend</source>
        <translation>Behoud of verwerp de oefening voordat de simulatiebackend verandert</translation>
    </message>
    <message>
        <source>Finish the stroke before changing the simulation backend</source>
        <translation>Maak de streek af voordat de simulatiebackend verandert</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; is locked: Dry now leaves it wet</source>
        <translation>De laag &apos;%1&apos; is vergrendeld: Nu drogen laat haar nat</translation>
    </message>
</context>
<context>
    <name>ug::ui::TimelineDelegate</name>
    <message>
        <source>%1 ×%2</source>
        <translation>%1 ×%2</translation>
    </message>
</context>
<context>
    <name>ug::ui::TimelineDock</name>
    <message>
        <source>Timeline</source>
        <translation>Tijdlijn</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Scène</translation>
    </message>
    <message>
        <source>Shot</source>
        <translation>Shot</translation>
    </message>
    <message>
        <source>Once</source>
        <translation>Eenmaal</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Herhalen</translation>
    </message>
    <message>
        <source>Ping-pong</source>
        <translation>Pingpong</translation>
    </message>
    <message>
        <source>First frame the flipbook plays</source>
        <translation>Eerste beeld dat het flipboek afspeelt</translation>
    </message>
    <message>
        <source>Last frame the flipbook plays</source>
        <translation>Laatste beeld dat het flipboek afspeelt</translation>
    </message>
    <message>
        <source>from</source>
        <translation>van</translation>
    </message>
    <message>
        <source>to</source>
        <translation>tot</translation>
    </message>
    <message>
        <source>Scene %1</source>
        <translation>Scène %1</translation>
    </message>
    <message>
        <source>Shot %1</source>
        <translation>Shot %1</translation>
    </message>
    <message>
        <source>Frame %1 of %2</source>
        <translation>Beeld %1 van %2</translation>
    </message>
    <message>
        <source>Frame %1 of %2 (drawing %3 of %4)</source>
        <translation>Beeld %1 van %2 (tekening %3 van %4)</translation>
    </message>
</context>
<context>
    <name>ug::ui::ToolsDock</name>
    <message>
        <source>Tools</source>
        <translation>Gereedschap</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Grootte</translation>
    </message>
    <message>
        <source>Below 1 the tool responds to a light touch, above 1 it needs a firm one</source>
        <translation>Onder 1 reageert het gereedschap op een lichte aanraking, boven 1 vraagt het stevige druk</translation>
    </message>
    <message>
        <source>Pressure response</source>
        <translation>Drukgevoeligheid</translation>
    </message>
    <message>
        <source>How much pigment the tool carries</source>
        <translation>Hoeveel pigment het gereedschap meeneemt</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Lading</translation>
    </message>
    <message>
        <source>Water</source>
        <translation>Water</translation>
    </message>
    <message>
        <source>Hardness</source>
        <translation>Hardheid</translation>
    </message>
    <message>
        <source>Strength</source>
        <translation>Kracht</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Penseel</translation>
    </message>
    <message>
        <source>The virtual brush: its tuft&apos;s shape, stiffness and friction</source>
        <translation>Het virtuele penseel: vorm, stijfheid en wrijving van de haarbundel</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Bewerken…</translation>
    </message>
    <message>
        <source>Edit the project&apos;s brushes</source>
        <translation>Bewerk de penselen van het project</translation>
    </message>
    <message>
        <source>Keep paint between strokes</source>
        <translation>Verf tussen streken behouden</translation>
    </message>
    <message>
        <source>On: the brush carries what is left on it, and what it picked up, into the next stroke until you reload or clean it. Off: every stroke starts freshly loaded.</source>
        <translation>Aan: het penseel neemt wat erop achterbleef, en wat het heeft opgepakt, mee naar de volgende streek, tot het opnieuw geladen of schoongemaakt wordt. Uit: elke streek begint vers geladen.</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Opnieuw laden</translation>
    </message>
    <message>
        <source>Dip the brush in the palette: the next stroke starts with the tool&apos;s load and water</source>
        <translation>Doop het penseel in het palet: de volgende streek begint met de lading en het water van het gereedschap</translation>
    </message>
    <message>
        <source>Clean</source>
        <translation>Schoonmaken</translation>
    </message>
    <message>
        <source>Rinse the brush: the next stroke starts with water only, and picks pigment up from the canvas</source>
        <translation>Spoel het penseel uit: de volgende streek begint met alleen water en neemt pigment op van het doek</translation>
    </message>
    <message>
        <source>Round</source>
        <translation>Rond</translation>
    </message>
    <message>
        <source>Flat</source>
        <translation>Plat</translation>
    </message>
    <message>
        <source>Filbert</source>
        <translation>Kattentong</translation>
    </message>
    <message>
        <source>Fan</source>
        <translation>Waaier</translation>
    </message>
    <message>
        <source>Rigger</source>
        <translation>Rigger</translation>
    </message>
    <message>
        <source>Mop</source>
        <translation>Mop</translation>
    </message>
    <message>
        <source>Palette knife</source>
        <translation>Paletmes</translation>
    </message>
</context>
</TS>
