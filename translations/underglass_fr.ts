<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR" sourcelanguage="en_GB">
<context>
    <name>cli</name>
    <message>
        <source>expected one FILE</source>
        <translation>un seul FILE attendu</translation>
    </message>
    <message>
        <source>Describe an Underglass project.</source>
        <translation>Décrire un projet Underglass.</translation>
    </message>
    <message>
        <source>The .ugproj file.</source>
        <translation>Le fichier .ugproj.</translation>
    </message>
    <message>
        <source>Print JSON on stdout, for programs.</source>
        <translation>Écrire du JSON sur la sortie standard, pour les programmes.</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>chargement</translation>
    </message>
    <message>
        <source>Project:   %1</source>
        <translation>Projet :   %1</translation>
    </message>
    <message>
        <source>Canvas:    %1x%2 cells, %3x%4 mm, %5</source>
        <translation>Support :  %1x%2 cellules, %3x%4 mm, %5</translation>
    </message>
    <message>
        <source>Frame rate: %1 fps</source>
        <translation>Cadence : %1 i/s</translation>
    </message>
    <message>
        <source>Palette:   %1 pigments</source>
        <translation>Palette :  %1 pigments</translation>
    </message>
    <message>
        <source>Scene &apos;%1&apos;</source>
        <translation>Scène « %1 »</translation>
    </message>
    <message>
        <source>Shot &apos;%1&apos;: %2 frames, %3 layers</source>
        <translation>Plan « %1 » : %2 images, %3 calques</translation>
    </message>
    <message>
        <source>Check an Underglass project; exit 0 when it is sound, 1 naming the first problem.</source>
        <translation>Vérifier un projet Underglass ; code de sortie 0 s&apos;il est sain, 1 en nommant le premier problème.</translation>
    </message>
    <message>
        <source>%1: ok</source>
        <translation>%1 : ok</translation>
    </message>
    <message>
        <source>Create a project file</source>
        <translation>Créer un fichier de projet</translation>
    </message>
    <message>
        <source>Describe a project file (--json for programs)</source>
        <translation>Décrire un fichier de projet (--json pour les programmes)</translation>
    </message>
    <message>
        <source>Check a project file; exit 1 naming the problem</source>
        <translation>Vérifier un fichier de projet ; code de sortie 1 en nommant le problème</translation>
    </message>
    <message>
        <source>Export shots as colour-managed image sequences</source>
        <translation>Exporter des plans en séquences d&apos;images à gestion des couleurs</translation>
    </message>
    <message>
        <source>Build a project by replaying a recorded session</source>
        <translation>Construire un projet en rejouant une session enregistrée</translation>
    </message>
    <message>
        <source>Track an FTIR video; contacts as JSON Lines on stdout</source>
        <translation>Suivre une vidéo FTIR ; contacts en JSON Lines sur la sortie standard</translation>
    </message>
    <message>
        <source>Usage: underglass-cli COMMAND [options]</source>
        <translation>Usage : underglass-cli COMMANDE [options]</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Commandes :</translation>
    </message>
    <message>
        <source>Run &apos;underglass-cli COMMAND --help&apos; for a command&apos;s options.</source>
        <translation>Lancez « underglass-cli COMMANDE --help » pour les options d&apos;une commande.</translation>
    </message>
    <message>
        <source>Try &apos;underglass-cli %1 --help&apos;.</source>
        <translation>Essayez « underglass-cli %1 --help ».</translation>
    </message>
    <message>
        <source>unknown command &apos;%1&apos;</source>
        <translation>commande inconnue « %1 »</translation>
    </message>
    <message>
        <source>Create an Underglass project file.</source>
        <translation>Créer un fichier de projet Underglass.</translation>
    </message>
    <message>
        <source>The .ugproj file to create.</source>
        <translation>Le fichier .ugproj à créer.</translation>
    </message>
    <message>
        <source>Canvas size in cells.</source>
        <translation>Taille du support en cellules.</translation>
    </message>
    <message>
        <source>Canvas size in millimetres.</source>
        <translation>Taille du support en millimètres.</translation>
    </message>
    <message>
        <source>Frame rate.</source>
        <translation>Cadence d&apos;images.</translation>
    </message>
    <message>
        <source>Number of scenes.</source>
        <translation>Nombre de scènes.</translation>
    </message>
    <message>
        <source>Shots per scene.</source>
        <translation>Plans par scène.</translation>
    </message>
    <message>
        <source>Frames per shot.</source>
        <translation>Images par plan.</translation>
    </message>
    <message>
        <source>Layers per shot.</source>
        <translation>Calques par plan.</translation>
    </message>
    <message>
        <source>glass, hot-press, cold-press or rough.</source>
        <translation>glass, hot-press, cold-press ou rough.</translation>
    </message>
    <message>
        <source>Fill every layer with non-trivial paint; each frame changes about 5% of the tiles of its predecessor.</source>
        <translation>Remplir chaque calque de peinture non triviale ; chaque image change environ 5 % des tuiles de la précédente.</translation>
    </message>
    <message>
        <source>Seed for --fill and the paper texture.</source>
        <translation>Graine pour --fill et la texture du papier.</translation>
    </message>
    <message>
        <source>Overwrite an existing file.</source>
        <translation>Écraser un fichier existant.</translation>
    </message>
    <message>
        <source>expected one FILE, got %1</source>
        <translation>un seul FILE attendu, %1 reçus</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos; (glass, hot-press, cold-press, rough)</source>
        <translation>support inconnu « %1 » (glass, hot-press, cold-press, rough)</translation>
    </message>
    <message>
        <source>%1: the file exists (use --force to overwrite)</source>
        <translation>%1 : le fichier existe (utilisez --force pour l&apos;écraser)</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>enregistrement</translation>
    </message>
    <message>
        <source>created %1: %2x%3 cells, %4 scene(s), %5 shot(s), %6 frame(s), %7 layer(s)</source>
        <translation>%1 créé : %2x%3 cellules, %4 scène(s), %5 plan(s), %6 image(s), %7 calque(s)</translation>
    </message>
    <message>
        <source>replaying</source>
        <translation>relecture</translation>
    </message>
    <message>
        <source>Build a project by replaying a recorded session (.ugsession).</source>
        <translation>Construire un projet en rejouant une session enregistrée (.ugsession).</translation>
    </message>
    <message>
        <source>The .ugsession file.</source>
        <translation>Le fichier .ugsession.</translation>
    </message>
    <message>
        <source>The .ugproj file to write.</source>
        <translation>Le fichier .ugproj à écrire.</translation>
    </message>
    <message>
        <source>Simulate at K times the recorded resolution (same size in mm).</source>
        <translation>Simuler à K fois la résolution enregistrée (même taille en mm).</translation>
    </message>
    <message>
        <source>Simulation threads (0: all cores). The result does not depend on it.</source>
        <translation>Threads de simulation (0 : tous les cœurs). Le résultat n&apos;en dépend pas.</translation>
    </message>
    <message>
        <source>Overwrite an existing output file.</source>
        <translation>Écraser un fichier de sortie existant.</translation>
    </message>
    <message>
        <source>expected one SESSION</source>
        <translation>une seule SESSION attendue</translation>
    </message>
    <message>
        <source>--out FILE is required</source>
        <translation>--out FILE est obligatoire</translation>
    </message>
    <message>
        <source>interrupted; %1 was not written</source>
        <translation>interrompu ; %1 n&apos;a pas été écrit</translation>
    </message>
    <message>
        <source>replayed %1 events into %2: %3 frame(s), %4x%5 cells</source>
        <translation>%1 événements rejoués dans %2 : %3 image(s), %4x%5 cellules</translation>
    </message>
    <message>
        <source>Simulation backend: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display).</source>
        <translation>Moteur de simulation : cpu (la référence, par défaut) ou gl (calcul OpenGL 4.3 ; exige un affichage).</translation>
    </message>
    <message>
        <source>unknown backend &apos;%1&apos; (cpu, gl)</source>
        <translation>moteur inconnu « %1 » (cpu, gl)</translation>
    </message>
    <message>
        <source>the GL backend is not available: %1</source>
        <translation>le moteur GL n&apos;est pas disponible : %1</translation>
    </message>
    <message>
        <source>backend: %1</source>
        <translation>moteur : %1</translation>
    </message>
    <message>
        <source>%1 is a folder, not a project file</source>
        <translation>%1 est un dossier, pas un fichier de projet</translation>
    </message>
    <message>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1 : le dossier %2 n&apos;est pas accessible en écriture</translation>
    </message>
    <message>
        <source>%1: cannot create the folder %2</source>
        <translation>%1 : impossible de créer le dossier %2</translation>
    </message>
    <message>
        <source>stdout: cannot write: %1</source>
        <translation>stdout : écriture impossible : %1</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1 : fichier introuvable</translation>
    </message>
    <message>
        <source>%1 is not in this folder; replaying the installed %2</source>
        <translation>%1 n&apos;est pas dans ce dossier ; relecture de %2, installé</translation>
    </message>
    <message>
        <source>the GL backend needs a display, but no X server answers on DISPLAY &apos;%1&apos;</source>
        <translation>le moteur GL a besoin d&apos;un affichage, mais aucun serveur X ne répond sur DISPLAY &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1 is empty: name the project file to write</source>
        <translation>%1 est vide : nommez le fichier de projet à écrire</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; names a folder: name the project file to write in it</source>
        <translation>%1 « %2 » désigne un dossier : nommez le fichier de projet à y écrire</translation>
    </message>
    <message>
        <source>--out %1 is the session being replayed: it would be replaced by the project</source>
        <translation>--out %1 est la session rejouée : elle serait remplacée par le projet</translation>
    </message>
    <message>
        <source>the GL backend needs a display, but no Qt platform starts with %1</source>
        <translation>le moteur GL a besoin d&apos;un affichage, mais aucune plateforme Qt ne démarre avec %1</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is not valid UTF-8, which is how file names and options are read: rename the file</source>
        <translation>l&apos;argument « %1 » n&apos;est pas de l&apos;UTF-8 valide, l&apos;encodage dans lequel les noms de fichiers et les options sont lus : renommez le fichier</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Paint-on-glass animation</source>
        <translation>Animation de peinture sur verre</translation>
    </message>
    <message>
        <source>A project to open (.ugproj)</source>
        <translation>Un projet à ouvrir (.ugproj)</translation>
    </message>
    <message>
        <source>Simulation backend for this run: auto (the GPU unless it is a software renderer), cpu (the reference) or gl (OpenGL 4.3 compute). Default: the Canvas &gt; Simulation Backend choice.</source>
        <translation>Moteur de simulation pour cette exécution : auto (le GPU, sauf s&apos;il s&apos;agit d&apos;un moteur de rendu logiciel), cpu (la référence) ou gl (calcul OpenGL 4.3). Par défaut : le choix de Support &gt; Moteur de simulation.</translation>
    </message>
    <message>
        <source>unknown backend &apos;%1&apos; (auto, cpu, gl)</source>
        <translation>moteur inconnu « %1 » (auto, cpu, gl)</translation>
    </message>
</context>
<context>
    <name>ug::cli</name>
    <message>
        <source>--size &apos;%1&apos; is not WxH (e.g. 1024x1024)</source>
        <translation>--size « %1 » n&apos;est pas LxH (p. ex. 1024x1024)</translation>
    </message>
    <message>
        <source>--size %1 is outside 1x1 to 16384x16384</source>
        <translation>--size %1 est hors de 1x1 à 16384x16384</translation>
    </message>
    <message>
        <source>--mm &apos;%1&apos; is not a positive WxH in millimetres (e.g. 200x150)</source>
        <translation>--mm « %1 » n&apos;est pas un LxH positif en millimètres (p. ex. 200x150)</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; must be a whole number from %3 to %4</source>
        <translation>%1 « %2 » doit être un nombre entier de %3 à %4</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; must be a number from %3 to %4</source>
        <translation>%1 « %2 » doit être un nombre de %3 à %4</translation>
    </message>
    <message>
        <source>Export shots as colour-managed image sequences.</source>
        <translation>Exporter des plans en séquences d&apos;images à gestion des couleurs.</translation>
    </message>
    <message>
        <source>The .ugproj file.</source>
        <translation>Le fichier .ugproj.</translation>
    </message>
    <message>
        <source>Scene by number (1-based) or name; default 1.</source>
        <translation>Scène par numéro (à partir de 1) ou nom ; 1 par défaut.</translation>
    </message>
    <message>
        <source>Shot by number (1-based) or name; default 1.</source>
        <translation>Plan par numéro (à partir de 1) ou nom ; 1 par défaut.</translation>
    </message>
    <message>
        <source>Every shot of the scene (the pattern may use {shot}).</source>
        <translation>Tous les plans de la scène (le motif peut utiliser {shot}).</translation>
    </message>
    <message>
        <source>Timeline frame range A-B (inclusive), or one frame A.</source>
        <translation>Plage d&apos;images A-B de la ligne temporelle (incluse), ou une image A.</translation>
    </message>
    <message>
        <source>exr, tiff, png or dpx.</source>
        <translation>exr, tiff, png ou dpx.</translation>
    </message>
    <message>
        <source>Output colour space (default: the working space for EXR, sRGB Encoded Rec.709 otherwise).</source>
        <translation>Espace colorimétrique de sortie (par défaut : l&apos;espace de travail pour EXR, sinon sRGB Encoded Rec.709).</translation>
    </message>
    <message>
        <source>Apply a display/view transform instead of --colorspace (with --view).</source>
        <translation>Appliquer une transformation display/view au lieu de --colorspace (avec --view).</translation>
    </message>
    <message>
        <source>The view of --display.</source>
        <translation>La vue de --display.</translation>
    </message>
    <message>
        <source>Resolution scale K (with --resimulate: simulate at K times the resolution).</source>
        <translation>Échelle de résolution K (avec --resimulate : simuler à K fois la résolution).</translation>
    </message>
    <message>
        <source>Output pattern, e.g. frames/shot_####.exr (# = frame number digits).</source>
        <translation>Motif de sortie, p. ex. frames/shot_####.exr (# = chiffres du numéro d&apos;image).</translation>
    </message>
    <message>
        <source>EXR: add water, height, wetness and pigment density channels.</source>
        <translation>EXR : ajouter les canaux d&apos;eau, de hauteur, d&apos;humidité et de densité des pigments.</translation>
    </message>
    <message>
        <source>EXR: 32-bit float instead of half.</source>
        <translation>EXR : flottant 32 bits au lieu de half.</translation>
    </message>
    <message>
        <source>EXR compression (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab).</source>
        <translation>Compression EXR (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab).</translation>
    </message>
    <message>
        <source>Bits per channel: PNG 8|16, TIFF 8|16|32, DPX 10|16.</source>
        <translation>Bits par canal : PNG 8|16, TIFF 8|16|32, DPX 10|16.</translation>
    </message>
    <message>
        <source>Re-run the shot from its recorded input instead of exporting the stored paint.</source>
        <translation>Recalculer le plan à partir de ses entrées enregistrées au lieu d&apos;exporter la peinture stockée.</translation>
    </message>
    <message>
        <source>expected one FILE</source>
        <translation>un seul FILE attendu</translation>
    </message>
    <message>
        <source>--format exr|tiff|png|dpx is required</source>
        <translation>--format exr|tiff|png|dpx est obligatoire</translation>
    </message>
    <message>
        <source>--out PATTERN is required</source>
        <translation>--out PATTERN est obligatoire</translation>
    </message>
    <message>
        <source>--shot and --all-shots exclude each other</source>
        <translation>--shot et --all-shots s&apos;excluent mutuellement</translation>
    </message>
    <message>
        <source>--display and --view go together</source>
        <translation>--display et --view vont ensemble</translation>
    </message>
    <message>
        <source>--display/--view and --colorspace exclude each other</source>
        <translation>--display/--view et --colorspace s&apos;excluent mutuellement</translation>
    </message>
    <message>
        <source>unknown format &apos;%1&apos; (exr, tiff, png, dpx)</source>
        <translation>format inconnu « %1 » (exr, tiff, png, dpx)</translation>
    </message>
    <message>
        <source>--float is for EXR; use --bits for other formats</source>
        <translation>--float est pour EXR ; utilisez --bits pour les autres formats</translation>
    </message>
    <message>
        <source>--frames &apos;%1&apos; is not A-B or A (frame numbers from 1)</source>
        <translation>--frames « %1 » n&apos;est pas A-B ou A (numéros d&apos;image à partir de 1)</translation>
    </message>
    <message>
        <source>--frames %1 is empty or starts before frame 1</source>
        <translation>--frames %1 est vide ou commence avant l&apos;image 1</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>chargement</translation>
    </message>
    <message>
        <source>%1: no scene &apos;%2&apos; (it has %3)</source>
        <translation>%1 : pas de scène « %2 » (il en a %3)</translation>
    </message>
    <message>
        <source>%1: scene &apos;%2&apos; has no shot &apos;%3&apos; (it has %4)</source>
        <translation>%1 : la scène « %2 » n&apos;a pas de plan « %3 » (elle en a %4)</translation>
    </message>
    <message>
        <source>--all-shots needs {shot} in --out so that shots do not overwrite each other</source>
        <translation>--all-shots exige {shot} dans --out pour que les plans ne s&apos;écrasent pas</translation>
    </message>
    <message>
        <source>re-simulating %1</source>
        <translation>recalcul de %1</translation>
    </message>
    <message>
        <source>exporting %1</source>
        <translation>export de %1</translation>
    </message>
    <message>
        <source>interrupted: %1; the frames written are complete</source>
        <translation>interrompu : %1 ; les images écrites sont complètes</translation>
    </message>
    <message>
        <source>%1: %2 frames, %3 .. %4</source>
        <translation>%1 : %2 images, %3 .. %4</translation>
    </message>
    <message>
        <source>exported %1 frame(s)</source>
        <translation>%1 image(s) exportée(s)</translation>
    </message>
    <message>
        <source>Track fingers, brushes and tissue in an FTIR infrared video; print the contacts as JSON Lines.</source>
        <translation>Suivre doigts, pinceaux et mouchoirs dans une vidéo infrarouge FTIR ; écrire les contacts en JSON Lines.</translation>
    </message>
    <message>
        <source>The infrared video (any format OpenCV reads)</source>
        <translation>La vidéo infrarouge (tout format lu par OpenCV)</translation>
    </message>
    <message>
        <source>Camera-to-canvas calibration (JSON, as saved by Underglass)</source>
        <translation>Calibration caméra-support (JSON, telle qu&apos;enregistrée par Underglass)</translation>
    </message>
    <message>
        <source>Canvas size in mm when there is no calibration (default: 1 mm per pixel)</source>
        <translation>Taille du support en mm sans calibration (par défaut : 1 mm par pixel)</translation>
    </message>
    <message>
        <source>Leave the footprint masks out</source>
        <translation>Omettre les masques d&apos;empreinte</translation>
    </message>
    <message>
        <source>expected exactly one VIDEO</source>
        <translation>exactement une VIDEO attendue</translation>
    </message>
    <message>
        <source>--canvas-mm &apos;%1&apos; is not a positive WxH in millimetres (e.g. 400x300)</source>
        <translation>--canvas-mm « %1 » n&apos;est pas un LxH positif en millimètres (p. ex. 400x300)</translation>
    </message>
    <message>
        <source>the calibration is for a %1 x %2 mm canvas, not %3</source>
        <translation>la calibration est pour un support de %1 x %2 mm, pas %3</translation>
    </message>
    <message>
        <source>%1: the calibration is for a %2 x %3 camera, the video is %4 x %5</source>
        <translation>%1 : la calibration est pour une caméra %2 x %3, la vidéo fait %4 x %5</translation>
    </message>
    <message>
        <source>track: frame %1 of %2 (%3%)</source>
        <translation>suivi : image %1 sur %2 (%3 %)</translation>
    </message>
    <message>
        <source>track: frame %1</source>
        <translation>suivi : image %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>track: %1 frames, %2 contact events%3</source>
        <translation>suivi : %1 images, %2 événements de contact%3</translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation> (interrompu)</translation>
    </message>
    <message>
        <source>the command runs without a window system (start it with a display)</source>
        <translation>la commande s&apos;exécute sans système de fenêtrage (lancez-la avec un affichage)</translation>
    </message>
    <message>
        <source>this build has no OpenGL backend</source>
        <translation>cette version compilée n&apos;a pas de moteur OpenGL</translation>
    </message>
    <message>
        <source>With --resimulate: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display).</source>
        <translation>Avec --resimulate : cpu (la référence, par défaut) ou gl (calcul OpenGL 4.3 ; exige un affichage).</translation>
    </message>
    <message>
        <source>--backend chooses the simulation of --resimulate; stored paint is exported as it is</source>
        <translation>--backend choisit la simulation de --resimulate ; la peinture stockée est exportée telle quelle</translation>
    </message>
    <message>
        <source>--colorspace needs the name of a colour space</source>
        <translation>--colorspace exige le nom d&apos;un espace colorimétrique</translation>
    </message>
    <message>
        <source>--float and --bits exclude each other (--float is --bits 32)</source>
        <translation>--float et --bits s&apos;excluent mutuellement (--float vaut --bits 32)</translation>
    </message>
    <message>
        <source>--compression is for EXR (the other formats have one each)</source>
        <translation>--compression est pour EXR (les autres formats en ont une chacun)</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; ends in .%2, but --format %3 writes .%4 files</source>
        <translation>--out « %1 » se termine par .%2, mais --format %3 écrit des fichiers .%4</translation>
    </message>
    <message>
        <source>shots &apos;%1&apos; and &apos;%2&apos; would write the same files (%3): rename one of them</source>
        <translation>les plans « %1 » et « %2 » écriraient les mêmes fichiers (%3) : renommez l&apos;un d&apos;eux</translation>
    </message>
    <message>
        <source>stdout: cannot write: %1</source>
        <translation>stdout : écriture impossible : %1</translation>
    </message>
    <message>
        <source>interrupted; stdout has the contacts of the first %1 frames only</source>
        <translation>interrompu ; stdout ne contient que les contacts des %1 premières images</translation>
    </message>
    <message>
        <source>Overwrite frames that exist already.</source>
        <translation>Remplacer les images qui existent déjà.</translation>
    </message>
    <message>
        <source>Paint over a transparent substrate (RGBA: premultiplied in EXR and TIFF, straight in PNG).</source>
        <translation>Peinture sur un support transparent (RVBA : prémultiplié en EXR et TIFF, non prémultiplié en PNG).</translation>
    </message>
    <message>
        <source>%1: the frame exists (use --force to overwrite)</source>
        <translation>%1 : l&apos;image existe (--force pour la remplacer)</translation>
    </message>
    <message>
        <source>interrupted while loading %1; nothing was written</source>
        <translation>interrompu pendant le chargement de %1 ; rien n&apos;a été écrit</translation>
    </message>
</context>
<context>
    <name>ug::core</name>
    <message>
        <source>%1 stroke</source>
        <translation>trait %1</translation>
    </message>
    <message>
        <source>cannot compress canvas data: %1</source>
        <translation>impossible de compresser les données du support : %1</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1 : fichier introuvable</translation>
    </message>
    <message>
        <source>%1: not a file</source>
        <translation>%1 : pas un fichier</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1 : lecture impossible : %2</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (not an SQLite database)</source>
        <translation>%1 : pas un projet Underglass (pas une base de données SQLite)</translation>
    </message>
    <message>
        <source>%1: the file is truncated (%2 bytes)</source>
        <translation>%1 : le fichier est tronqué (%2 octets)</translation>
    </message>
    <message>
        <source>%1: the file is truncated (%2 of %3 bytes)</source>
        <translation>%1 : le fichier est tronqué (%2 octets sur %3)</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (application id 0x%2)</source>
        <translation>%1 : pas un projet Underglass (application id 0x%2)</translation>
    </message>
    <message>
        <source>%1: written by a newer Underglass (schema %2); this version reads schemas %3 to %4</source>
        <translation>%1 : écrit par un Underglass plus récent (schéma %2) ; cette version lit les schémas %3 à %4</translation>
    </message>
    <message>
        <source>%1: not an Underglass project (schema %2)</source>
        <translation>%1 : pas un projet Underglass (schéma %2)</translation>
    </message>
    <message>
        <source>the guides are not a JSON array</source>
        <translation>les guides ne sont pas un tableau JSON</translation>
    </message>
    <message>
        <source>more than 1000 guides</source>
        <translation>plus de 1000 guides</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has unknown kind &apos;%2&apos;</source>
        <translation>le guide « %1 » a un type inconnu « %2 »</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has a malformed outline point</source>
        <translation>le guide « %1 » a un point de contour mal formé</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has unknown easing &apos;%2&apos;</source>
        <translation>le guide « %1 » a un lissage inconnu « %2 »</translation>
    </message>
    <message>
        <source>is not valid JSON (%1)</source>
        <translation>n&apos;est pas du JSON valide (%1)</translation>
    </message>
    <message>
        <source>is not a JSON array</source>
        <translation>n&apos;est pas un tableau JSON</translation>
    </message>
    <message>
        <source>has %1 presets, at most %2</source>
        <translation>a %1 préréglages, au plus %2</translation>
    </message>
    <message>
        <source>preset %1 is not an object</source>
        <translation>le préréglage %1 n&apos;est pas un objet</translation>
    </message>
    <message>
        <source>preset %1 has no name</source>
        <translation>le préréglage %1 n&apos;a pas de nom</translation>
    </message>
    <message>
        <source>preset %1 (&apos;%2&apos;): &apos;%3&apos; is missing or not a %4</source>
        <translation>préréglage %1 (« %2 ») : « %3 » manque ou n&apos;est pas un %4</translation>
    </message>
    <message>
        <source>boolean</source>
        <translation>booléen</translation>
    </message>
    <message>
        <source>whole number</source>
        <translation>nombre entier</translation>
    </message>
    <message>
        <source>number</source>
        <translation>nombre</translation>
    </message>
    <message>
        <source>preset %1: %2</source>
        <translation>préréglage %1 : %2</translation>
    </message>
    <message>
        <source>preset %1: the name &apos;%2&apos; is used twice</source>
        <translation>préréglage %1 : le nom « %2 » est utilisé deux fois</translation>
    </message>
    <message>
        <source>the project has %1 brush presets; at most %2 can be saved</source>
        <translation>le projet a %1 préréglages de pinceau ; au plus %2 peuvent être enregistrés</translation>
    </message>
    <message>
        <source>the canvas data is not a zstd frame</source>
        <translation>les données du support ne sont pas une trame zstd</translation>
    </message>
    <message>
        <source>the canvas data declares %1 bytes</source>
        <translation>les données du support déclarent %1 octets</translation>
    </message>
    <message>
        <source>the canvas data is damaged (%1)</source>
        <translation>les données du support sont endommagées (%1)</translation>
    </message>
    <message>
        <source>the canvas data has an unknown format</source>
        <translation>les données du support ont un format inconnu</translation>
    </message>
    <message>
        <source>the canvas data has a size of %1x%2 cells</source>
        <translation>les données du support ont une taille de %1x%2 cellules</translation>
    </message>
    <message>
        <source>the canvas data has %1 channels</source>
        <translation>les données du support ont %1 canaux</translation>
    </message>
    <message>
        <source>the canvas data has %1 pigment slots and %2 channels</source>
        <translation>les données du support ont %1 emplacements de pigment et %2 canaux</translation>
    </message>
    <message>
        <source>the canvas data has %1 tiles where %2x%3 cells need %4</source>
        <translation>les données du support ont %1 tuiles alors que %2x%3 cellules en demandent %4</translation>
    </message>
    <message>
        <source>the canvas data is truncated</source>
        <translation>les données du support sont tronquées</translation>
    </message>
    <message>
        <source>the canvas data has %1 bytes too many</source>
        <translation>les données du support ont %1 octets de trop</translation>
    </message>
    <message>
        <source>cannot resample frame %1: %2</source>
        <translation>impossible de rééchantillonner l&apos;image %1 : %2</translation>
    </message>
    <message>
        <source>the canvas data is damaged (its header cannot be read)</source>
        <translation>les données du support sont endommagées (leur en-tête est illisible)</translation>
    </message>
    <message>
        <source>the canvas data is %1x%2 cells; the canvas is %3x%4</source>
        <translation>les données du support font %1x%2 cellules ; le support fait %3x%4</translation>
    </message>
    <message>
        <source>the canvas data has a size of %1x%2 cells and %3 channels</source>
        <translation>les données du support ont une taille de %1x%2 cellules et %3 canaux</translation>
    </message>
    <message>
        <source>the canvas data declares %1 bytes for %2x%3 cells with %4 channels</source>
        <translation>les données du support déclarent %1 octets pour %2x%3 cellules et %4 canaux</translation>
    </message>
    <message>
        <source>the brush presets are %1 characters long, more than the %2 a project holds</source>
        <translation>les préréglages de pinceau font %1 caractères, plus que les %2 qu&apos;un projet contient</translation>
    </message>
    <message>
        <source>the project&apos;s name</source>
        <translation>le nom du projet</translation>
    </message>
    <message>
        <source>a pigment&apos;s name</source>
        <translation>le nom d&apos;un pigment</translation>
    </message>
    <message>
        <source>the name of scene &apos;%1&apos;</source>
        <translation>le nom de la scène « %1 »</translation>
    </message>
    <message>
        <source>the name of shot &apos;%1&apos;</source>
        <translation>le nom du plan « %1 »</translation>
    </message>
    <message>
        <source>the reference image name of shot &apos;%1&apos;</source>
        <translation>le nom de l&apos;image de référence du plan « %1 »</translation>
    </message>
    <message>
        <source>the name of layer &apos;%1&apos;</source>
        <translation>le nom du calque « %1 »</translation>
    </message>
    <message>
        <source>a key label of shot &apos;%1&apos;</source>
        <translation>une étiquette de clé du plan « %1 »</translation>
    </message>
    <message>
        <source>%1: %2 is %3 characters long, more than the %4 a project holds</source>
        <translation>%1 : %2 fait %3 caractères, plus que les %4 qu&apos;un projet contient</translation>
    </message>
    <message>
        <source>%1: %2 is %3 MB, more than the %4 MB a project holds</source>
        <translation>%1 : %2 fait %3 Mo, plus que les %4 Mo qu&apos;un projet contient</translation>
    </message>
    <message>
        <source>the reference image of shot &apos;%1&apos;</source>
        <translation>l&apos;image de référence du plan « %1 »</translation>
    </message>
    <message>
        <source>the guides of shot &apos;%1&apos;</source>
        <translation>les guides du plan « %1 »</translation>
    </message>
    <message>
        <source>the recorded input of a frame of shot &apos;%1&apos;</source>
        <translation>les entrées enregistrées d&apos;une image du plan « %1 »</translation>
    </message>
    <message>
        <source>another program is using the file and holds it locked; close the project there and try again</source>
        <translation>un autre programme utilise le fichier et le verrouille ; fermez-y le projet et réessayez</translation>
    </message>
    <message>
        <source>the file, or its folder, may not be written to</source>
        <translation>le fichier, ou son dossier, n&apos;est pas accessible en écriture</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>le disque est plein</translation>
    </message>
    <message>
        <source>the file is damaged: it is not a readable project database</source>
        <translation>le fichier est endommagé : ce n&apos;est pas une base de données de projet lisible</translation>
    </message>
    <message>
        <source>the file cannot be opened: check that it and its folder exist and may be accessed</source>
        <translation>le fichier ne peut pas être ouvert : vérifiez que le fichier et son dossier existent et sont accessibles</translation>
    </message>
    <message>
        <source>reading or writing the disk failed (a failing disk, or a lost network share)</source>
        <translation>la lecture ou l&apos;écriture sur le disque a échoué (disque défaillant ou partage réseau perdu)</translation>
    </message>
    <message>
        <source>access to the file was denied</source>
        <translation>l&apos;accès au fichier a été refusé</translation>
    </message>
    <message>
        <source>there is not enough memory</source>
        <translation>la mémoire est insuffisante</translation>
    </message>
    <message>
        <source>the project database reported an error</source>
        <translation>la base de données du projet a signalé une erreur</translation>
    </message>
    <message>
        <source>%1: cannot save the project: %2 (SQLite: %3)</source>
        <translation>%1 : impossible d&apos;enregistrer le projet : %2 (SQLite : %3)</translation>
    </message>
    <message>
        <source>%1: cannot open the project: %2 (SQLite: %3)</source>
        <translation>%1 : impossible d&apos;ouvrir le projet : %2 (SQLite : %3)</translation>
    </message>
</context>
<context>
    <name>ug::core::Autosaver</name>
    <message>
        <source>could not write &apos;%1&apos;: %2</source>
        <translation>impossible d&apos;écrire « %1 » : %2</translation>
    </message>
</context>
<context>
    <name>ug::core::CanvasCodec</name>
    <message>
        <source>the data holds a canvas, not a mask</source>
        <translation>les données contiennent un support, pas un masque</translation>
    </message>
    <message>
        <source>the data holds a mask, not a canvas</source>
        <translation>les données contiennent un masque, pas un support</translation>
    </message>
</context>
<context>
    <name>ug::core::ColorConfig</name>
    <message>
        <source>%1: not a usable OpenColorIO config: %2</source>
        <translation>%1 : configuration OpenColorIO inutilisable : %2</translation>
    </message>
    <message>
        <source>display &apos;%1&apos; view &apos;%2&apos;: %3</source>
        <translation>display « %1 » vue « %2 » : %3</translation>
    </message>
    <message>
        <source>unknown colour space &apos;%1&apos; (the config has: %2)</source>
        <translation>espace colorimétrique inconnu « %1 » (la configuration a : %2)</translation>
    </message>
    <message>
        <source>colour conversion needs 3 or 4 channels, not %1</source>
        <translation>la conversion des couleurs exige 3 ou 4 canaux, pas %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; to &apos;%2&apos;: %3</source>
        <translation>« %1 » vers « %2 » : %3</translation>
    </message>
    <message>
        <source>%1: the colour configuration has no role &apos;%2&apos;: Underglass needs it to convert its pixels (&apos;%3&apos; of its built-in configuration) into this configuration</source>
        <translation>%1 : la configuration des couleurs n&apos;a pas de rôle &apos;%2&apos; : Underglass en a besoin pour convertir ses pixels (&apos;%3&apos; de sa configuration intégrée) dans cette configuration</translation>
    </message>
    <message>
        <source>%1: the colour configuration&apos;s role &apos;%2&apos; is &apos;%3&apos;, not a scene-referred colour space: Underglass needs one to convert its pixels (&apos;%4&apos; of its built-in configuration) into this configuration</source>
        <translation>%1 : le rôle &apos;%2&apos; de la configuration des couleurs est &apos;%3&apos;, pas un espace de couleur de scène : Underglass en a besoin pour convertir ses pixels (&apos;%4&apos; de sa configuration intégrée) dans cette configuration</translation>
    </message>
</context>
<context>
    <name>ug::core::ExportOptions</name>
    <message>
        <source>--out: an output pattern is required, e.g. frames/shot_####.exr</source>
        <translation>--out : un motif de sortie est obligatoire, p. ex. frames/shot_####.exr</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; has no frame number field (# or %04d)</source>
        <translation>--out « %1 » n&apos;a pas de champ de numéro d&apos;image (# ou %04d)</translation>
    </message>
    <message>
        <source>the output folder %1 is not a writable folder</source>
        <translation>le dossier de sortie %1 n&apos;est pas accessible en écriture</translation>
    </message>
    <message>
        <source>unknown display &apos;%1&apos; (the config has: %2)</source>
        <translation>display inconnu « %1 » (la configuration a : %2)</translation>
    </message>
    <message>
        <source>unknown view &apos;%1&apos; for display &apos;%2&apos; (it has: %3)</source>
        <translation>vue inconnue « %1 » pour le display « %2 » (il a : %3)</translation>
    </message>
    <message>
        <source>unknown colour space &apos;%1&apos; (the config has: %2)</source>
        <translation>espace colorimétrique inconnu « %1 » (la configuration a : %2)</translation>
    </message>
    <message>
        <source>--scale %1 is outside 0..8</source>
        <translation>--scale %1 est hors de 0..8</translation>
    </message>
    <message>
        <source>EXR is written as half (16) or float (32), not %1 bits</source>
        <translation>l&apos;EXR s&apos;écrit en half (16) ou float (32), pas en %1 bits</translation>
    </message>
    <message>
        <source>unknown EXR compression &apos;%1&apos; (%2)</source>
        <translation>compression EXR inconnue « %1 » (%2)</translation>
    </message>
    <message>
        <source>PNG is written with 8 or 16 bits, not %1</source>
        <translation>le PNG s&apos;écrit en 8 ou 16 bits, pas %1</translation>
    </message>
    <message>
        <source>TIFF is written with 8, 16 or 32 bits, not %1</source>
        <translation>le TIFF s&apos;écrit en 8, 16 ou 32 bits, pas %1</translation>
    </message>
    <message>
        <source>DPX is written with 10 or 16 bits, not %1</source>
        <translation>le DPX s&apos;écrit en 10 ou 16 bits, pas %1</translation>
    </message>
    <message>
        <source>DPX export does not carry alpha; use EXR, TIFF or PNG</source>
        <translation>l&apos;export DPX ne porte pas d&apos;alpha ; utilisez EXR, TIFF ou PNG</translation>
    </message>
    <message>
        <source>AOVs need EXR (they are extra channels of the same file)</source>
        <translation>les AOV exigent l&apos;EXR (ce sont des canaux supplémentaires du même fichier)</translation>
    </message>
    <message>
        <source>frame range %1-%2 is empty</source>
        <translation>la plage d&apos;images %1-%2 est vide</translation>
    </message>
    <message>
        <source>the output folder %1 cannot be created</source>
        <translation>le dossier de sortie %1 ne peut pas être créé</translation>
    </message>
    <message>
        <source>the colour configuration has no colour space &apos;sRGB Encoded Rec.709&apos;, the default for %1 files: name one with --colorspace (the config has: %2)</source>
        <translation>la configuration des couleurs n&apos;a pas d&apos;espace colorimétrique « sRGB Encoded Rec.709 », celui par défaut des fichiers %1 : nommez-en un avec --colorspace (la configuration a : %2)</translation>
    </message>
    <message>
        <source>--out &apos;%1&apos; has %2 frame number fields (# runs or %04d) in its file name: it may have only one</source>
        <translation>--out &apos;%1&apos; a %2 champs de numéro d&apos;image (suites de # ou %04d) dans son nom de fichier : un seul est permis</translation>
    </message>
</context>
<context>
    <name>ug::core::Exporter</name>
    <message>
        <source>no shot with id %1</source>
        <translation>aucun plan avec l&apos;id %1</translation>
    </message>
    <message>
        <source>frame range %1-%2 is outside the shot&apos;s frames %3-%4</source>
        <translation>la plage d&apos;images %1-%2 est hors des images %3-%4 du plan</translation>
    </message>
    <message>
        <source>cannot write %1 files: %2</source>
        <translation>impossible d&apos;écrire des fichiers %1 : %2</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1 : écriture impossible : %2</translation>
    </message>
    <message>
        <source>%1: cannot rename the finished frame into place</source>
        <translation>%1 : impossible de renommer l&apos;image terminée à sa place</translation>
    </message>
    <message>
        <source>cancelled after %1 of %2 frames</source>
        <translation>annulé après %1 images sur %2</translation>
    </message>
    <message>
        <source>frame %1: the composite has a value that is not a finite number (%2) in channel %3 at pixel (%4, %5)</source>
        <translation>image %1 : le composite a une valeur qui n&apos;est pas un nombre fini (%2) dans le canal %3 au pixel (%4, %5)</translation>
    </message>
    <message>
        <source>frame %1: the frame to write has a value that is not a finite number (%2) in channel %3 at pixel (%4, %5)</source>
        <translation>image %1 : l&apos;image à écrire a une valeur qui n&apos;est pas un nombre fini (%2) dans le canal %3 au pixel (%4, %5)</translation>
    </message>
    <message>
        <source>%1: cannot create a staging folder: %2</source>
        <translation>%1 : impossible de créer un dossier temporaire : %2</translation>
    </message>
    <message>
        <source>%1: a file of this name appeared while exporting; it is kept, and the export stops here</source>
        <translation>%1 : un fichier de ce nom est apparu pendant l&apos;export ; il est conservé et l&apos;export s&apos;arrête ici</translation>
    </message>
    <message>
        <source>%1: cannot rename the finished frame into place: %2</source>
        <translation>%1 : impossible de renommer l&apos;image terminée à sa place : %2</translation>
    </message>
</context>
<context>
    <name>ug::core::FrameSimulation</name>
    <message>
        <source>layer &apos;%1&apos; is locked</source>
        <translation>le calque « %1 » est verrouillé</translation>
    </message>
    <message>
        <source>layer &apos;%1&apos; has no free pigment slot</source>
        <translation>le calque « %1 » n&apos;a plus d&apos;emplacement de pigment libre</translation>
    </message>
    <message>
        <source>The tool could not act here: %1</source>
        <translation>L&apos;outil n&apos;a pas pu agir ici : %1</translation>
    </message>
</context>
<context>
    <name>ug::core::Guide</name>
    <message>
        <source>guide &apos;%1&apos; has %2 outline points, at most 100000</source>
        <translation>le guide « %1 » a %2 points de contour, au plus 100000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos; has an outline point outside the canvas range</source>
        <translation>le guide « %1 » a un point de contour hors du support</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: keys must be at increasing frames (%2 after %3)</source>
        <translation>guide « %1 » : les clés doivent être sur des images croissantes (%2 après %3)</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: key frame %2 is outside 0..1000000</source>
        <translation>guide « %1 » : l&apos;image clé %2 est hors de 0..1000000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: scale %2 at frame %3 is outside 0..1000</source>
        <translation>guide « %1 » : l&apos;échelle %2 à l&apos;image %3 est hors de 0..1000</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: opacity %2 at frame %3 is outside 0..1</source>
        <translation>guide « %1 » : l&apos;opacité %2 à l&apos;image %3 est hors de 0..1</translation>
    </message>
    <message>
        <source>guide &apos;%1&apos;: key at frame %2 has a non-finite value</source>
        <translation>guide « %1 » : la clé à l&apos;image %2 a une valeur non finie</translation>
    </message>
</context>
<context>
    <name>ug::core::LayerModel</name>
    <message>
        <source>Rename layer</source>
        <translation>Renommer le calque</translation>
    </message>
    <message>
        <source>Show layer</source>
        <translation>Afficher le calque</translation>
    </message>
    <message>
        <source>Hide layer</source>
        <translation>Masquer le calque</translation>
    </message>
    <message>
        <source>Lock layer</source>
        <translation>Verrouiller le calque</translation>
    </message>
    <message>
        <source>Unlock layer</source>
        <translation>Déverrouiller le calque</translation>
    </message>
    <message>
        <source>Layer opacity</source>
        <translation>Opacité du calque</translation>
    </message>
    <message>
        <source>Layer medium</source>
        <translation>Médium du calque</translation>
    </message>
    <message>
        <source>Layer drying speed</source>
        <translation>Vitesse de séchage du calque</translation>
    </message>
    <message>
        <source>Keep layer wet</source>
        <translation>Garder le calque humide</translation>
    </message>
    <message>
        <source>Let layer dry</source>
        <translation>Laisser sécher le calque</translation>
    </message>
    <message>
        <source>Enable mask</source>
        <translation>Activer le masque</translation>
    </message>
    <message>
        <source>Disable mask</source>
        <translation>Désactiver le masque</translation>
    </message>
    <message>
        <source>Invert mask</source>
        <translation>Inverser le masque</translation>
    </message>
</context>
<context>
    <name>ug::core::LiveSessionRecorder</name>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>impossible d&apos;écrire « %1 » : %2</translation>
    </message>
    <message>
        <source>the recording ended where another shot was opened: a session records one shot</source>
        <translation>l&apos;enregistrement s&apos;est arrêté à l&apos;ouverture d&apos;un autre plan : une session enregistre un seul plan</translation>
    </message>
    <message>
        <source>the recording ended where its last frame was deleted</source>
        <translation>l&apos;enregistrement s&apos;est arrêté à la suppression de sa dernière image</translation>
    </message>
    <message>
        <source>the recording ended at frame %1, which was made before the recording began</source>
        <translation>l&apos;enregistrement s&apos;est arrêté à l&apos;image %1, créée avant le début de l&apos;enregistrement</translation>
    </message>
    <message>
        <source>the recording ended where every layer was replaced</source>
        <translation>l&apos;enregistrement s&apos;est arrêté au remplacement de tous les calques</translation>
    </message>
    <message>
        <source>the recording ended at frame %1, a frame it had deleted that came back (undo or redo)</source>
        <translation>l&apos;enregistrement s&apos;est arrêté à l&apos;image %1, une image qu&apos;il avait supprimée et qui est revenue (annuler ou rétablir)</translation>
    </message>
    <message>
        <source>the recording ended where a contact could not be recorded: %1</source>
        <translation>l&apos;enregistrement s&apos;est arrêté là où un contact n&apos;a pas pu être enregistré : %1</translation>
    </message>
    <message>
        <source>the recording could not be written: it is cut short in &apos;%1&apos;, and &apos;%2&apos; was left as it was</source>
        <translation>l&apos;enregistrement n&apos;a pas pu être écrit : il est tronqué dans « %1 », et « %2 » est resté tel quel</translation>
    </message>
    <message>
        <source>cannot rename &apos;%1&apos; to &apos;%2&apos; (%3); the recording is in the first</source>
        <translation>impossible de renommer « %1 » en « %2 » (%3) ; l&apos;enregistrement est dans le premier</translation>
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
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is missing</source>
        <translation>le paramètre de projet « %1 » manque</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is %2, expected %3 to %4</source>
        <translation>le paramètre de projet « %1 » vaut %2, attendu de %3 à %4</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;</source>
        <translation>support inconnu « %1 »</translation>
    </message>
    <message>
        <source>palette entry %1 is out of sequence</source>
        <translation>l&apos;entrée de palette %1 est hors séquence</translation>
    </message>
    <message>
        <source>the palette has more than 256 pigments</source>
        <translation>la palette a plus de 256 pigments</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos; has an invalid value %2</source>
        <translation>le pigment « %1 » a une valeur invalide %2</translation>
    </message>
    <message>
        <source>too many canvas grids</source>
        <translation>trop de grilles de support</translation>
    </message>
    <message>
        <source>grid %1 is %2x%3 cells, the canvas is %4x%5</source>
        <translation>la grille %1 fait %2x%3 cellules, le support %4x%5</translation>
    </message>
    <message>
        <source>grid %1 has %2 channels</source>
        <translation>la grille %1 a %2 canaux</translation>
    </message>
    <message>
        <source>grid %1 has a damaged plane list (%2 bytes declared, %3 expected)</source>
        <translation>la grille %1 a une liste de plans endommagée (%2 octets déclarés, %3 attendus)</translation>
    </message>
    <message>
        <source>grid %1 has a damaged plane list</source>
        <translation>la grille %1 a une liste de plans endommagée</translation>
    </message>
    <message>
        <source>plane %1 is %2 bytes compressed, more than the %3 allowed</source>
        <translation>le plan %1 fait %2 octets compressé, plus que les %3 permis</translation>
    </message>
    <message>
        <source>plane %1 is not compressed data</source>
        <translation>le plan %1 n&apos;est pas une donnée compressée</translation>
    </message>
    <message>
        <source>plane %1 declares %2 bytes uncompressed, expected %3</source>
        <translation>le plan %1 déclare %2 octets non compressés, attendu %3</translation>
    </message>
    <message>
        <source>plane %1 cannot be decompressed: %2</source>
        <translation>le plan %1 ne peut pas être décompressé : %2</translation>
    </message>
    <message>
        <source>short data</source>
        <translation>données trop courtes</translation>
    </message>
    <message>
        <source>plane %1 is damaged (its content does not match its hash)</source>
        <translation>le plan %1 est endommagé (son contenu ne correspond pas à son empreinte)</translation>
    </message>
    <message>
        <source>a plane has a %1-byte key, expected %2</source>
        <translation>un plan a une clé de %1 octets, attendu %2</translation>
    </message>
    <message>
        <source>plane %1 uses unknown codec %2</source>
        <translation>le plan %1 utilise le codec inconnu %2</translation>
    </message>
    <message>
        <source>%1 refers to grid %2, which does not exist</source>
        <translation>%1 fait référence à la grille %2, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>grid %1 has unknown channel &apos;%2&apos;</source>
        <translation>la grille %1 a un canal inconnu « %2 »</translation>
    </message>
    <message>
        <source>plane %1 of %2 is missing</source>
        <translation>le plan %1 de %2 manque</translation>
    </message>
    <message>
        <source>more than 10000 scenes</source>
        <translation>plus de 10000 scènes</translation>
    </message>
    <message>
        <source>the project has no scene</source>
        <translation>le projet n&apos;a aucune scène</translation>
    </message>
    <message>
        <source>more than 100000 shots</source>
        <translation>plus de 100000 plans</translation>
    </message>
    <message>
        <source>the reference image of shot %1 is larger than 512 MB</source>
        <translation>l&apos;image de référence du plan %1 dépasse 512 Mo</translation>
    </message>
    <message>
        <source>shot %1 has reference opacity %2, expected 0 to 1</source>
        <translation>le plan %1 a une opacité de référence %2, attendu de 0 à 1</translation>
    </message>
    <message>
        <source>shot %1 belongs to scene %2, which does not exist</source>
        <translation>le plan %1 appartient à la scène %2, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>scene %1 has no shot</source>
        <translation>la scène %1 n&apos;a aucun plan</translation>
    </message>
    <message>
        <source>too many layers</source>
        <translation>trop de calques</translation>
    </message>
    <message>
        <source>layer %1 belongs to shot %2, which does not exist</source>
        <translation>le calque %1 appartient au plan %2, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>shot %1 has more than 256 layers</source>
        <translation>le plan %1 a plus de 256 calques</translation>
    </message>
    <message>
        <source>layer %1 has unknown medium &apos;%2&apos;</source>
        <translation>le calque %1 a un médium inconnu « %2 »</translation>
    </message>
    <message>
        <source>layer %1 has opacity %2, expected 0 to 1</source>
        <translation>le calque %1 a une opacité %2, attendu de 0 à 1</translation>
    </message>
    <message>
        <source>layer %1 has drying speed %2, expected 0 to 100</source>
        <translation>le calque %1 a une vitesse de séchage %2, attendu de 0 à 100</translation>
    </message>
    <message>
        <source>layer %1 has %2 pigment slots, the project %3</source>
        <translation>le calque %1 a %2 emplacements de pigment, le projet %3</translation>
    </message>
    <message>
        <source>layer %1 refers to pigment %2, which is not in the palette</source>
        <translation>le calque %1 fait référence au pigment %2, absent de la palette</translation>
    </message>
    <message>
        <source>layer id %1 is used twice</source>
        <translation>l&apos;id de calque %1 est utilisé deux fois</translation>
    </message>
    <message>
        <source>too many frames</source>
        <translation>trop d&apos;images</translation>
    </message>
    <message>
        <source>frame %1 belongs to shot %2, which does not exist</source>
        <translation>l&apos;image %1 appartient au plan %2, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>frame %1 has hold %2, expected 1 to 1000</source>
        <translation>l&apos;image %1 a une durée de %2, attendu de 1 à 1000</translation>
    </message>
    <message>
        <source>the recorded input of frame %1 is larger than 256 MB</source>
        <translation>les entrées enregistrées de l&apos;image %1 dépassent 256 Mo</translation>
    </message>
    <message>
        <source>frame id %1 is used twice</source>
        <translation>l&apos;id d&apos;image %1 est utilisé deux fois</translation>
    </message>
    <message>
        <source>shot %1 has no frame</source>
        <translation>le plan %1 n&apos;a aucune image</translation>
    </message>
    <message>
        <source>shot %1 has no layer</source>
        <translation>le plan %1 n&apos;a aucun calque</translation>
    </message>
    <message>
        <source>the mask of layer %1</source>
        <translation>le masque du calque %1</translation>
    </message>
    <message>
        <source>a canvas refers to frame %1, which does not exist</source>
        <translation>un support fait référence à l&apos;image %1, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>a canvas of frame %1 refers to layer %2, which does not exist</source>
        <translation>un support de l&apos;image %1 fait référence au calque %2, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>frame %1 and layer %2 belong to different shots</source>
        <translation>l&apos;image %1 et le calque %2 appartiennent à des plans différents</translation>
    </message>
    <message>
        <source>grid %1 (frame %2, layer %3)</source>
        <translation>grille %1 (image %2, calque %3)</translation>
    </message>
    <message>
        <source>frame %1 has no canvas for layer %2</source>
        <translation>l&apos;image %1 n&apos;a pas de support pour le calque %2</translation>
    </message>
    <message>
        <source>project setting &apos;next_id&apos; is %1, but id %2 is in use</source>
        <translation>le paramètre de projet « next_id » vaut %1, mais l&apos;id %2 est utilisé</translation>
    </message>
    <message>
        <source>project setting &apos;brush_presets&apos; %1</source>
        <translation>paramètre de projet « brush_presets » %1</translation>
    </message>
    <message>
        <source>the guides of shot %1 are larger than 64 MB</source>
        <translation>les guides du plan %1 dépassent 64 Mo</translation>
    </message>
    <message>
        <source>shot %1: %2</source>
        <translation>plan %1 : %2</translation>
    </message>
    <message>
        <source>an integer</source>
        <translation>un entier</translation>
    </message>
    <message>
        <source>a fractional number</source>
        <translation>un nombre fractionnaire</translation>
    </message>
    <message>
        <source>text</source>
        <translation>du texte</translation>
    </message>
    <message>
        <source>binary data</source>
        <translation>des données binaires</translation>
    </message>
    <message>
        <source>nothing (NULL)</source>
        <translation>rien (NULL)</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <source>table &apos;%1&apos;, row %2: column &apos;%3&apos; holds %4, expected %5</source>
        <translation>table « %1 », ligne %2 : la colonne « %3 » contient %4, %5 attendu</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is not text</source>
        <translation>le réglage de projet « %1 » n&apos;est pas du texte</translation>
    </message>
    <message>
        <source>project setting &apos;brush_presets&apos; is not text</source>
        <translation>le réglage de projet « brush_presets » n&apos;est pas du texte</translation>
    </message>
    <message>
        <source>%1 is longer than %2 characters</source>
        <translation>%1 dépasse %2 caractères</translation>
    </message>
    <message>
        <source>project setting &apos;%1&apos; is longer than %2 characters</source>
        <translation>le réglage de projet « %1 » dépasse %2 caractères</translation>
    </message>
    <message>
        <source>the name of pigment %1</source>
        <translation>le nom du pigment %1</translation>
    </message>
    <message>
        <source>grid %1 lists channel &apos;%2&apos; twice</source>
        <translation>la grille %1 liste deux fois le canal « %2 »</translation>
    </message>
    <message>
        <source>grid %1 lacks channel &apos;%2&apos;</source>
        <translation>il manque à la grille %1 le canal « %2 »</translation>
    </message>
    <message>
        <source>the name of scene %1</source>
        <translation>le nom de la scène %1</translation>
    </message>
    <message>
        <source>the name of shot %1</source>
        <translation>le nom du plan %1</translation>
    </message>
    <message>
        <source>the reference image name of shot %1</source>
        <translation>le nom de l&apos;image de référence du plan %1</translation>
    </message>
    <message>
        <source>the name of layer %1</source>
        <translation>le nom du calque %1</translation>
    </message>
    <message>
        <source>the pigment slots of layer %1</source>
        <translation>les emplacements de pigment du calque %1</translation>
    </message>
    <message>
        <source>the key label of frame %1</source>
        <translation>l&apos;étiquette de clé de l&apos;image %1</translation>
    </message>
    <message>
        <source>table &apos;%1&apos;, row %2: column &apos;%3&apos; is %4, expected 0 or 1</source>
        <translation>table &apos;%1&apos;, ligne %2 : la colonne &apos;%3&apos; vaut %4, 0 ou 1 attendu</translation>
    </message>
    <message>
        <source>project setting &apos;save_serial&apos; is longer than 64 characters</source>
        <translation>le réglage du projet &apos;save_serial&apos; dépasse 64 caractères</translation>
    </message>
    <message>
        <source>grid %1 is a layer&apos;s mask but has %2 channels; a mask has one</source>
        <translation>la grille %1 est le masque d&apos;un calque mais a %2 canaux ; un masque en a un</translation>
    </message>
    <message>
        <source>grid %1 has %2 channels, more than the %3 a canvas of this project has</source>
        <translation>la grille %1 a %2 canaux, plus que les %3 d&apos;une toile de ce projet</translation>
    </message>
    <message>
        <source>grid %1 is a layer&apos;s mask and also a canvas</source>
        <translation>la grille %1 est le masque d&apos;un calque et aussi une toile</translation>
    </message>
    <message>
        <source>tile (%1, %2), channel &apos;%3&apos;</source>
        <translation>tuile (%1, %2), canal « %3 »</translation>
    </message>
    <message>
        <source>shot &apos;%1&apos;, the mask of layer &apos;%2&apos;, %3</source>
        <translation>plan « %1 », masque du calque « %2 », %3</translation>
    </message>
    <message>
        <source>shot &apos;%1&apos;, frame %2, layer &apos;%3&apos;, %4</source>
        <translation>plan « %1 », image %2, calque « %3 », %4</translation>
    </message>
    <message>
        <source>scene id %1 is used twice</source>
        <translation>l&apos;identifiant de scène %1 est utilisé deux fois</translation>
    </message>
    <message>
        <source>shot id %1 is used twice</source>
        <translation>l&apos;identifiant de plan %1 est utilisé deux fois</translation>
    </message>
    <message>
        <source>its canvases would take about %1 GiB of memory before any paint, more than this machine&apos;s %2 GiB</source>
        <translation>ses toiles prendraient environ %1 Gio de mémoire avant toute peinture, plus que les %2 Gio de cette machine</translation>
    </message>
</context>
<context>
    <name>ug::core::OnionSkin</name>
    <message>
        <source>onion skin %1 %2 is outside %3</source>
        <translation>pelure d&apos;oignon %1 : %2 est hors de %3</translation>
    </message>
    <message>
        <source>frames before</source>
        <translation>images avant</translation>
    </message>
    <message>
        <source>frames after</source>
        <translation>images après</translation>
    </message>
    <message>
        <source>opacity</source>
        <translation>opacité</translation>
    </message>
    <message>
        <source>falloff</source>
        <translation>atténuation</translation>
    </message>
    <message>
        <source>step</source>
        <translation>pas</translation>
    </message>
    <message>
        <source>tint</source>
        <translation>teinte</translation>
    </message>
</context>
<context>
    <name>ug::core::Palette</name>
    <message>
        <source>not valid JSON at offset %1: %2</source>
        <translation>JSON invalide à la position %1 : %2</translation>
    </message>
    <message>
        <source>a palette is a JSON array of pigments</source>
        <translation>une palette est un tableau JSON de pigments</translation>
    </message>
    <message>
        <source>a palette holds at most 256 pigments, this one %1</source>
        <translation>une palette contient au plus 256 pigments, celle-ci %1</translation>
    </message>
    <message>
        <source>pigment %1 has no name</source>
        <translation>le pigment %1 n&apos;a pas de nom</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be a number from 0 to 1e6</source>
        <translation>pigment « %1 » : %2 doit être un nombre de 0 à 1e6</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be an array of 3 numbers (r, g, b)</source>
        <translation>pigment « %1 » : %2 doit être un tableau de 3 nombres (r, v, b)</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: staining must be in [0.01, 100], got %2</source>
        <translation>pigment « %1 » : la coloration doit être dans [0.01, 100], reçu %2</translation>
    </message>
    <message>
        <source>pigment &apos;%1&apos;: %2 must be in [0, 1], got %3</source>
        <translation>pigment « %1 » : %2 doit être dans [0, 1], reçu %3</translation>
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
        <translation>Plan %1</translation>
    </message>
    <message>
        <source>Layer %1</source>
        <translation>Calque %1</translation>
    </message>
    <message>
        <source>scale %1 makes the %2x%3-cell canvas %4x%5 cells, whose cells are not square (%6 x %7 mm); the nearest scale that keeps them square is %8</source>
        <translation>l&apos;échelle %1 fait du support de %2x%3 cellules un support de %4x%5 cellules, dont les cellules ne sont pas carrées (%6 x %7 mm) ; l&apos;échelle la plus proche qui les garde carrées est %8</translation>
    </message>
    <message>
        <source>%1 scene(s) x %2 shot(s) x %3 frame(s) x %4 layer(s) of %5x%6 cells would take about %7 GiB of memory before any paint (at most %8 GiB)</source>
        <translation>%1 scène(s) x %2 plan(s) x %3 image(s) x %4 calque(s) de %5x%6 cellules prendraient environ %7 Gio de mémoire avant toute peinture (au plus %8 Gio)</translation>
    </message>
</context>
<context>
    <name>ug::core::ProjectStore</name>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>%1: written by a newer Underglass (schema %2); this version reads schemas %3 to %4</source>
        <translation>%1 : écrit par un Underglass plus récent (schéma %2) ; cette version lit les schémas %3 à %4</translation>
    </message>
    <message>
        <source>%1: cannot create: %2</source>
        <translation>%1 : création impossible : %2</translation>
    </message>
    <message>
        <source>%1: is a folder, not a project file</source>
        <translation>%1 : est un dossier, pas un fichier de projet</translation>
    </message>
    <message>
        <source>recorded input</source>
        <translation>entrées enregistrées</translation>
    </message>
    <message>
        <source>%1: shot &apos;%2&apos;, frame %3: %4</source>
        <translation>%1 : plan « %2 », image %3 : %4</translation>
    </message>
    <message>
        <source>%1: not enough memory for this project</source>
        <translation>%1 : mémoire insuffisante pour ce projet</translation>
    </message>
    <message>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1 : le dossier %2 n&apos;existe pas</translation>
    </message>
    <message>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1 : le dossier %2 n&apos;est pas accessible en écriture</translation>
    </message>
    <message>
        <source>%1: changed by another program since it was opened or last saved here; save under another name (Save As) to keep both</source>
        <translation>%1 : modifié par un autre programme depuis son ouverture ou son dernier enregistrement ici ; enregistrez sous un autre nom (Enregistrer sous) pour garder les deux</translation>
    </message>
    <message>
        <source>%1: cannot move the journal %2 aside: %3</source>
        <translation>%1 : impossible de mettre le journal %2 de côté : %3</translation>
    </message>
    <message>
        <source>%1: saved, but its folder could not be synchronised to disk: %2</source>
        <translation>%1 : enregistré, mais son dossier n&apos;a pas pu être synchronisé sur le disque : %2</translation>
    </message>
</context>
<context>
    <name>ug::core::Resimulator</name>
    <message>
        <source>it has no recorded input</source>
        <translation>il n&apos;a pas d&apos;entrées enregistrées</translation>
    </message>
    <message>
        <source>recorded input</source>
        <translation>entrées enregistrées</translation>
    </message>
    <message>
        <source>its recording adds a layer, which re-simulation cannot follow</source>
        <translation>son enregistrement ajoute un calque, ce que le recalcul ne peut pas suivre</translation>
    </message>
    <message>
        <source>no frame %1 in that shot</source>
        <translation>pas d&apos;image %1 dans ce plan</translation>
    </message>
    <message>
        <source>frame %1: %2</source>
        <translation>image %1 : %2</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>Re-run forward from frame %1</source>
        <translation>Recalculer à partir de l&apos;image %1</translation>
    </message>
    <message>
        <source>Layer settings</source>
        <translation>Réglages du calque</translation>
    </message>
    <message>
        <source>Re-simulate</source>
        <translation>Recalculer</translation>
    </message>
    <message>
        <source>no shot with id %1</source>
        <translation>aucun plan avec l&apos;id %1</translation>
    </message>
    <message>
        <source>scale %1 is outside 0..16</source>
        <translation>l&apos;échelle %1 est hors de 0..16</translation>
    </message>
    <message>
        <source>it has no recorded input (a blank or imported frame)</source>
        <translation>elle n&apos;a pas d&apos;entrées enregistrées (une image vierge ou importée)</translation>
    </message>
    <message>
        <source>it was recorded on top of another frame than the one now before it (frames were moved, inserted or deleted since)</source>
        <translation>elle a été enregistrée sur une autre image que celle qui la précède maintenant (des images ont été déplacées, insérées ou supprimées depuis)</translation>
    </message>
    <message>
        <source>it was painted on a visit its recording could not follow (while it stood out of place)</source>
        <translation>elle a été peinte lors d&apos;une visite que son enregistrement ne pouvait pas suivre (quand elle n&apos;était pas à sa place)</translation>
    </message>
    <message>
        <source>the shot&apos;s layers were added, removed or reordered since it was recorded</source>
        <translation>des calques du plan ont été ajoutés, supprimés ou réordonnés depuis son enregistrement</translation>
    </message>
</context>
<context>
    <name>ug::core::Saver</name>
    <message>
        <source>cannot compress canvas data: %1</source>
        <translation>impossible de compresser les données du support : %1</translation>
    </message>
</context>
<context>
    <name>ug::core::SessionReplayer</name>
    <message>
        <source>scale %1 is outside 0..16</source>
        <translation>l&apos;échelle %1 est hors de 0..16</translation>
    </message>
    <message>
        <source>the session&apos;s substrate &apos;%1&apos; is unknown</source>
        <translation>le support « %1 » de la session est inconnu</translation>
    </message>
    <message>
        <source>the session&apos;s layer %1 has unknown medium &apos;%2&apos;</source>
        <translation>le calque %1 de la session a un médium inconnu « %2 »</translation>
    </message>
    <message>
        <source>the session&apos;s canvas cannot be made: %1</source>
        <translation>le support de la session ne peut pas être créé : %1</translation>
    </message>
    <message>
        <source>tool.state names unknown tool &apos;%1&apos;</source>
        <translation>tool.state nomme un outil inconnu « %1 »</translation>
    </message>
    <message>
        <source>tool.state selects layer %1 of %2</source>
        <translation>tool.state choisit le calque %1 sur %2</translation>
    </message>
    <message>
        <source>contact %1 at %2 s: %3</source>
        <translation>contact %1 à %2 s : %3</translation>
    </message>
    <message>
        <source>command &apos;%1&apos; at %2 s: %3</source>
        <translation>commande « %1 » à %2 s : %3</translation>
    </message>
    <message>
        <source>unknown tool &apos;%1&apos;</source>
        <translation>outil inconnu « %1 »</translation>
    </message>
    <message>
        <source>pigment %1 is not in the palette</source>
        <translation>le pigment %1 n&apos;est pas dans la palette</translation>
    </message>
    <message>
        <source>layer %1 does not exist (the shot has %2)</source>
        <translation>le calque %1 n&apos;existe pas (le plan en a %2)</translation>
    </message>
    <message>
        <source>unknown medium &apos;%1&apos;</source>
        <translation>médium inconnu « %1 »</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>Calque</translation>
    </message>
    <message>
        <source>Layer settings</source>
        <translation>Réglages du calque</translation>
    </message>
    <message>
        <source>frame %1 does not exist (the shot has %2)</source>
        <translation>l&apos;image %1 n&apos;existe pas (le plan en a %2)</translation>
    </message>
    <message>
        <source>unknown command</source>
        <translation>commande inconnue</translation>
    </message>
    <message>
        <source>the data is not text</source>
        <translation>les données ne sont pas du texte</translation>
    </message>
    <message>
        <source>&apos;@parts&apos; with no data.part before it</source>
        <translation>« @parts » sans data.part avant</translation>
    </message>
    <message>
        <source>the data is not base64</source>
        <translation>les données ne sont pas du base64</translation>
    </message>
    <message>
        <source>the session&apos;s palette is not valid: %1</source>
        <translation>la palette de la session n&apos;est pas valide : %1</translation>
    </message>
    <message>
        <source>not an array</source>
        <translation>pas un tableau</translation>
    </message>
    <message>
        <source>the session&apos;s brush presets are not valid: %1</source>
        <translation>les préréglages de pinceau de la session ne sont pas valides : %1</translation>
    </message>
    <message>
        <source>the session&apos;s drying speed %1 is outside 0..100</source>
        <translation>la vitesse de séchage %1 de la session est hors de 0..100</translation>
    </message>
    <message>
        <source>tool.state selects brush %1 of %2</source>
        <translation>tool.state choisit le pinceau %1 sur %2</translation>
    </message>
    <message>
        <source>tool.state: the brush&apos;s carried load is not valid</source>
        <translation>tool.state : la charge portée par le pinceau n&apos;est pas valide</translation>
    </message>
    <message>
        <source>layer index %1 is outside 0..%2</source>
        <translation>l&apos;indice de calque %1 est hors de 0..%2</translation>
    </message>
    <message>
        <source>layer %1 cannot be removed (the shot has %2)</source>
        <translation>le calque %1 ne peut pas être supprimé (le plan en a %2)</translation>
    </message>
    <message>
        <source>layer move %1 -&gt; %2 is outside 0..%3</source>
        <translation>le déplacement de calque %1 -&gt; %2 est hors de 0..%3</translation>
    </message>
    <message>
        <source>%1 pigment slots, at most %2</source>
        <translation>%1 emplacements de pigment, au plus %2</translation>
    </message>
    <message>
        <source>pigment slot names palette entry %1, which does not exist</source>
        <translation>un emplacement de pigment nomme l&apos;entrée de palette %1, qui n&apos;existe pas</translation>
    </message>
    <message>
        <source>mask: %1</source>
        <translation>masque : %1</translation>
    </message>
    <message>
        <source>the mask is %1x%2 cells with %3 channels; the canvas is %4x%5</source>
        <translation>le masque fait %1x%2 cellules avec %3 canaux ; le support fait %4x%5</translation>
    </message>
    <message>
        <source>frame index %1 is outside 0..%2</source>
        <translation>l&apos;indice d&apos;image %1 est hors de 0..%2</translation>
    </message>
    <message>
        <source>frame %1 cannot be deleted (the shot has %2)</source>
        <translation>l&apos;image %1 ne peut pas être supprimée (le plan en a %2)</translation>
    </message>
    <message>
        <source>frame move %1 -&gt; %2 is outside 0..%3</source>
        <translation>le déplacement d&apos;image %1 -&gt; %2 est hors de 0..%3</translation>
    </message>
    <message>
        <source>data parts exceed %1 bytes</source>
        <translation>les parties de données dépassent %1 octets</translation>
    </message>
    <message>
        <source>the canvas is %1x%2 cells with %3 pigment slots; the layer&apos;s is %4x%5 with %6</source>
        <translation>le support fait %1x%2 cellules avec %3 emplacements de pigment ; celui du calque fait %4x%5 avec %6</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;</source>
        <translation>support inconnu « %1 »</translation>
    </message>
    <message>
        <source>brush %1 does not exist (there are %2)</source>
        <translation>le pinceau %1 n&apos;existe pas (il y en a %2)</translation>
    </message>
    <message>
        <source>no brush presets</source>
        <translation>aucun préréglage de pinceau</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not text</source>
        <translation>le réglage « %1 » de la session n&apos;est pas du texte</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not a number</source>
        <translation>le réglage « %1 » de la session n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is %2, not a whole number in %3..%4</source>
        <translation>le réglage « %1 » de la session vaut %2, pas un nombre entier de %3..%4</translation>
    </message>
    <message>
        <source>the session&apos;s frame rate %1 is outside 0.001..1000</source>
        <translation>la cadence %1 de la session est hors de 0.001..1000</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not a list</source>
        <translation>le réglage « %1 » de la session n&apos;est pas une liste</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; holds an entry that is not text</source>
        <translation>le réglage « %1 » de la session contient une entrée qui n&apos;est pas du texte</translation>
    </message>
    <message>
        <source>tool.state: the settings of tool &apos;%1&apos; are not an object</source>
        <translation>tool.state : les réglages de l&apos;outil « %1 » ne sont pas un objet</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is missing</source>
        <translation>l&apos;argument « %1 » manque</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not text</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un texte</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a number</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un nombre</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a number in %3..%4</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un nombre dans %3..%4</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a whole number in %3..%4</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un nombre entier dans %3..%4</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a whole number</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un nombre entier</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; is not true or false</source>
        <translation>le réglage « %1 » de la session n&apos;est ni vrai ni faux</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not true or false</source>
        <translation>l&apos;argument « %1 » vaut %2, ni vrai ni faux</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not a list</source>
        <translation>l&apos;argument « %1 » vaut %2, pas une liste</translation>
    </message>
    <message>
        <source>argument &apos;%1&apos; is %2, not an object</source>
        <translation>l&apos;argument « %1 » vaut %2, pas un objet</translation>
    </message>
    <message>
        <source>the session&apos;s setting &apos;%1&apos; has length %2, not the %3 of &apos;layers&apos;</source>
        <translation>le réglage « %1 » de la session a une longueur de %2, pas les %3 de « layers »</translation>
    </message>
    <message>
        <source>tool.state: %1</source>
        <translation>tool.state : %1</translation>
    </message>
    <message>
        <source>tool.state: the settings of tool &apos;%1&apos;: %2</source>
        <translation>tool.state : les réglages de l&apos;outil « %1 » : %2</translation>
    </message>
    <message>
        <source>tool.state: the brush&apos;s carried load: %1</source>
        <translation>tool.state : la charge portée par le pinceau : %1</translation>
    </message>
    <message>
        <source>argument &apos;pigment_slots&apos; holds %1, not a whole number</source>
        <translation>l&apos;argument « pigment_slots » contient %1, pas un nombre entier</translation>
    </message>
    <message>
        <source>tool.state: &apos;locked_layers&apos; holds %1, not a layer of the %2</source>
        <translation>tool.state : &apos;locked_layers&apos; contient %1, qui n&apos;est pas un des %2 calques</translation>
    </message>
    <message>
        <source>the new palette has %1 pigments; layer &apos;%2&apos; holds pigment %3</source>
        <translation>la nouvelle palette a %1 pigments ; le calque &apos;%2&apos; contient le pigment %3</translation>
    </message>
    <message>
        <source>Dry now</source>
        <translation>Sécher maintenant</translation>
    </message>
</context>
<context>
    <name>ug::core::Tools</name>
    <message>
        <source>Brush</source>
        <translation>Pinceau</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Doigt</translation>
    </message>
    <message>
        <source>Palette knife</source>
        <translation>Couteau à peindre</translation>
    </message>
    <message>
        <source>Tissue</source>
        <translation>Mouchoir</translation>
    </message>
    <message>
        <source>Sponge</source>
        <translation>Éponge</translation>
    </message>
    <message>
        <source>Pencil</source>
        <translation>Crayon</translation>
    </message>
    <message>
        <source>Pastel</source>
        <translation>Pastel</translation>
    </message>
    <message>
        <source>Pigment eraser</source>
        <translation>Gomme à pigment</translation>
    </message>
    <message>
        <source>Water eraser</source>
        <translation>Gomme à eau</translation>
    </message>
    <message>
        <source>Dryer</source>
        <translation>Séchoir</translation>
    </message>
    <message>
        <source>Water spray</source>
        <translation>Vaporisateur</translation>
    </message>
    <message>
        <source>Mask brush</source>
        <translation>Pinceau de masque</translation>
    </message>
    <message>
        <source>Mask eraser</source>
        <translation>Gomme de masque</translation>
    </message>
    <message>
        <source>tool %1 %2 is outside %3</source>
        <translation>outil %1 : %2 est hors de %3</translation>
    </message>
</context>
<context>
    <name>ug::input</name>
    <message>
        <source>missing field &apos;%1&apos;</source>
        <translation>champ « %1 » manquant</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a number</source>
        <translation>le champ « %1 » n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a finite number</source>
        <translation>le champ « %1 » n&apos;est pas un nombre fini</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not an integer</source>
        <translation>le champ « %1 » n&apos;est pas un entier</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is out of range (%2)</source>
        <translation>le champ « %1 » est hors limites (%2)</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not a number</source>
        <translation>le réglage « %1 » vaut %2, pas un nombre</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, outside %3..%4</source>
        <translation>le réglage « %1 » vaut %2, hors de %3..%4</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not a whole number</source>
        <translation>le réglage « %1 » vaut %2, pas un nombre entier</translation>
    </message>
    <message>
        <source>unknown setting &apos;%1&apos;</source>
        <translation>réglage inconnu « %1 »</translation>
    </message>
    <message>
        <source>unknown setting &apos;%1&apos; (did you mean &apos;%2&apos;?)</source>
        <translation>réglage inconnu « %1 » (vouliez-vous dire « %2 » ?)</translation>
    </message>
    <message>
        <source>setting &apos;%1&apos; is %2, not true or false</source>
        <translation>le réglage « %1 » vaut %2, ni vrai ni faux</translation>
    </message>
</context>
<context>
    <name>ug::input::ContactJson</name>
    <message>
        <source>missing field &apos;phase&apos;</source>
        <translation>champ « phase » manquant</translation>
    </message>
    <message>
        <source>unknown phase &apos;%1&apos;</source>
        <translation>phase inconnue « %1 »</translation>
    </message>
    <message>
        <source>unknown tool &apos;%1&apos;</source>
        <translation>outil inconnu « %1 »</translation>
    </message>
    <message>
        <source>field &apos;caps&apos; is not an array</source>
        <translation>le champ « caps » n&apos;est pas un tableau</translation>
    </message>
    <message>
        <source>unknown capability &apos;%1&apos;</source>
        <translation>capacité inconnue « %1 »</translation>
    </message>
    <message>
        <source>field &apos;footprint&apos; is not an object</source>
        <translation>le champ « footprint » n&apos;est pas un objet</translation>
    </message>
    <message>
        <source>footprint: %1</source>
        <translation>empreinte : %1</translation>
    </message>
    <message>
        <source>footprint: cell size %1 mm is absurd</source>
        <translation>empreinte : une taille de cellule de %1 mm est absurde</translation>
    </message>
    <message>
        <source>footprint: mask does not hold %1 x %2 cells</source>
        <translation>empreinte : le masque ne contient pas %1 x %2 cellules</translation>
    </message>
    <message>
        <source>field &apos;%1&apos; is not a finite number</source>
        <translation>le champ « %1 » n&apos;est pas un nombre fini</translation>
    </message>
    <message>
        <source>velocity (%1, %2) mm/s is absurd</source>
        <translation>la vitesse (%1, %2) mm/s est absurde</translation>
    </message>
    <message>
        <source>angular velocity %1 rad/s is absurd</source>
        <translation>la vitesse angulaire %1 rad/s est absurde</translation>
    </message>
    <message>
        <source>pressure %1 is outside 0..1</source>
        <translation>la pression %1 est hors de 0..1</translation>
    </message>
    <message>
        <source>tilt (%1, %2) is outside -90..90 degrees</source>
        <translation>l&apos;inclinaison (%1, %2) est hors de -90..90 degrés</translation>
    </message>
    <message>
        <source>footprint: %1 x %2 cells is more than %3 x %3</source>
        <translation>empreinte : %1 x %2 cellules, c&apos;est plus que %3 x %3</translation>
    </message>
    <message>
        <source>position (%1, %2) mm is far outside the %3 x %4 mm canvas</source>
        <translation>la position (%1, %2) mm est très en dehors du support de %3 x %4 mm</translation>
    </message>
    <message>
        <source>footprint at (%1, %2) mm, %3 x %4 mm, is far outside the %5 x %6 mm canvas</source>
        <translation>l&apos;empreinte à (%1, %2) mm, de %3 x %4 mm, est très en dehors du support de %5 x %6 mm</translation>
    </message>
    <message>
        <source>footprint at (%1, %2) mm, %3 x %4 mm, is not near the contact at (%5, %6) mm</source>
        <translation>l&apos;empreinte à (%1, %2) mm, de %3 x %4 mm, n&apos;est pas près du contact à (%5, %6) mm</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirCalibration</name>
    <message>
        <source>the calibration holds a value that is not finite</source>
        <translation>la calibration contient une valeur qui n&apos;est pas finie</translation>
    </message>
    <message>
        <source>the calibration is degenerate (the points are collinear or coincide)</source>
        <translation>la calibration est dégénérée (les points sont alignés ou confondus)</translation>
    </message>
    <message>
        <source>the calibration puts the horizon across the camera frame (the corner (%1, %2) px maps to w = %3, not in front of the camera)</source>
        <translation>la calibration fait passer l&apos;horizon à travers l&apos;image de la caméra (le coin (%1, %2) px donne w = %3, pas devant la caméra)</translation>
    </message>
    <message>
        <source>the calibration folds the camera frame: its corners map to (%1, %2), (%3, %4), (%5, %6), (%7, %8) mm, which is not a convex quadrilateral</source>
        <translation>la calibration replie l&apos;image de la caméra : ses coins donnent (%1, %2), (%3, %4), (%5, %6), (%7, %8) mm, ce qui n&apos;est pas un quadrilatère convexe</translation>
    </message>
    <message>
        <source>the calibration maps the camera frame onto %1 mm², absurd next to the %2 x %3 mm canvas</source>
        <translation>la calibration projette l&apos;image de la caméra sur %1 mm², absurde à côté du support de %2 x %3 mm</translation>
    </message>
    <message>
        <source>the four corners do not form a quadrilateral (touch them in order: top-left, top-right, bottom-right, bottom-left)</source>
        <translation>les quatre coins ne forment pas un quadrilatère (touchez-les dans l&apos;ordre : en haut à gauche, en haut à droite, en bas à droite, en bas à gauche)</translation>
    </message>
    <message>
        <source>a calibration needs at least four point pairs</source>
        <translation>une calibration demande au moins quatre paires de points</translation>
    </message>
    <message>
        <source>no homography fits these points</source>
        <translation>aucune homographie ne correspond à ces points</translation>
    </message>
    <message>
        <source>the calibration has no &apos;%1&apos;</source>
        <translation>la calibration n&apos;a pas de « %1 »</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a number</source>
        <translation>le champ « %1 » de la calibration vaut %2, pas un nombre</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a whole number of pixels from 1 to %3</source>
        <translation>le champ « %1 » de la calibration vaut %2, pas un nombre entier de pixels de 1 à %3</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;%1&apos; is %2, not a size above 0 and up to %3 mm</source>
        <translation>le champ « %1 » de la calibration vaut %2, pas une taille supérieure à 0 et d&apos;au plus %3 mm</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;homography&apos; is %1, not a list of 9 numbers</source>
        <translation>le champ « homography » de la calibration vaut %1, pas une liste de 9 nombres</translation>
    </message>
    <message>
        <source>the calibration homography must have 9 numbers, not %1</source>
        <translation>l&apos;homographie de la calibration doit avoir 9 nombres, pas %1</translation>
    </message>
    <message>
        <source>the calibration homography&apos;s entry %1 is %2, not a finite number</source>
        <translation>l&apos;entrée %1 de l&apos;homographie de la calibration vaut %2, pas un nombre fini</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;fitted&apos; is %1, not true or false</source>
        <translation>le champ « fitted » de la calibration vaut %1, ni vrai ni faux</translation>
    </message>
    <message>
        <source>the calibration&apos;s &apos;residualMm&apos; is %1, not a distance of 0 mm or more</source>
        <translation>le champ « residualMm » de la calibration vaut %1, pas une distance de 0 mm ou plus</translation>
    </message>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1 : lecture impossible : %2</translation>
    </message>
    <message>
        <source>%1: not a JSON calibration: %2</source>
        <translation>%1 : pas une calibration JSON : %2</translation>
    </message>
    <message>
        <source>%1: not a JSON calibration: the file holds no JSON object</source>
        <translation>%1 : pas une calibration JSON : le fichier ne contient aucun objet JSON</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>the calibration is for a %1 x %2 camera, but the camera gives %3 x %4 frames; calibrate again or load a calibration made with this camera</source>
        <translation>la calibration est pour une caméra %1 x %2, mais la caméra donne des images de %3 x %4 ; calibrez à nouveau ou chargez une calibration faite avec cette caméra</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1 : écriture impossible : %2</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirCapture</name>
    <message>
        <source>cannot open camera /dev/video%1 (is it connected, and may this user read it?)</source>
        <translation>impossible d&apos;ouvrir la caméra /dev/video%1 (est-elle connectée, et cet utilisateur a-t-il le droit de la lire ?)</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1 : fichier introuvable</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1 : impossible de lire le fichier</translation>
    </message>
    <message>
        <source>%1: not a video OpenCV can read</source>
        <translation>%1 : pas une vidéo qu&apos;OpenCV sait lire</translation>
    </message>
    <message>
        <source>the video holds no readable frame</source>
        <translation>la vidéo ne contient aucune image lisible</translation>
    </message>
    <message>
        <source>the camera stopped delivering frames (was it unplugged?)</source>
        <translation>la caméra ne fournit plus d&apos;images (a-t-elle été débranchée ?)</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirSettings</name>
    <message>
        <source>setting &apos;hotPixelFilter&apos; is %1: it must be 0 or 1 (off) or an odd aperture</source>
        <translation>le réglage « hotPixelFilter » vaut %1 : il doit valoir 0 ou 1 (désactivé) ou une ouverture impaire</translation>
    </message>
    <message>
        <source>setting &apos;tools&apos; is %1, not an object</source>
        <translation>le réglage « tools » vaut %1, pas un objet</translation>
    </message>
    <message>
        <source>tools: %1</source>
        <translation>tools : %1</translation>
    </message>
</context>
<context>
    <name>ug::input::FtirSource</name>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an FTIR setting (they are %2)</source>
        <translation>« %1 » n&apos;est pas un réglage FTIR (les réglages sont %2)</translation>
    </message>
    <message>
        <source>FTIR tracker settings: not a group of settings</source>
        <translation>réglages du suivi FTIR : pas un groupe de réglages</translation>
    </message>
    <message>
        <source>FTIR tracker settings: %1</source>
        <translation>réglages du suivi FTIR : %1</translation>
    </message>
</context>
<context>
    <name>ug::input::InputRegistry</name>
    <message>
        <source>%1: the plugin metadata has no id</source>
        <translation>%1 : les métadonnées du plugin n&apos;ont pas d&apos;id</translation>
    </message>
    <message>
        <source>%1: input plugin API version %2, this Underglass needs %3</source>
        <translation>%1 : le plugin d&apos;entrée utilise la version %2 de l&apos;API, cet Underglass demande la %3</translation>
    </message>
    <message>
        <source>%1: a plugin with id &apos;%2&apos; is already registered</source>
        <translation>%1 : un plugin d&apos;id « %2 » est déjà enregistré</translation>
    </message>
    <message>
        <source>no input source &apos;%1&apos; is installed</source>
        <translation>aucune source d&apos;entrée « %1 » n&apos;est installée</translation>
    </message>
    <message>
        <source>cannot load input plugin %1: %2</source>
        <translation>impossible de charger le plugin d&apos;entrée %1 : %2</translation>
    </message>
    <message>
        <source>input plugin &apos;%1&apos; does not provide a source factory</source>
        <translation>le plugin d&apos;entrée « %1 » ne fournit pas de fabrique de sources</translation>
    </message>
    <message>
        <source>input plugin &apos;%1&apos; could not create its source</source>
        <translation>le plugin d&apos;entrée « %1 » n&apos;a pas pu créer sa source</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionHeader</name>
    <message>
        <source>not an Underglass session (the header has no &quot;format&quot;: &quot;%1&quot;)</source>
        <translation>pas une session Underglass (l&apos;en-tête n&apos;a pas de &quot;format&quot;: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>invalid format version &apos;%1&apos;</source>
        <translation>version de format invalide « %1 »</translation>
    </message>
    <message>
        <source>session format version %1 is newer than this Underglass reads (%2)</source>
        <translation>la version de format de session %1 est plus récente que celles que lit cet Underglass (%2)</translation>
    </message>
    <message>
        <source>the header has no &apos;canvas&apos;</source>
        <translation>l&apos;en-tête n&apos;a pas de « canvas »</translation>
    </message>
    <message>
        <source>header field &apos;canvas&apos; is %1, not an object</source>
        <translation>le champ d&apos;en-tête « canvas » vaut %1, pas un objet</translation>
    </message>
    <message>
        <source>the canvas has no &apos;%1&apos;</source>
        <translation>le support n&apos;a pas de « %1 »</translation>
    </message>
    <message>
        <source>canvas field &apos;%1&apos; is %2, not a number</source>
        <translation>le champ de support « %1 » vaut %2, pas un nombre</translation>
    </message>
    <message>
        <source>canvas field &apos;%1&apos; is %2, not a whole number</source>
        <translation>le champ de support « %1 » vaut %2, pas un nombre entier</translation>
    </message>
    <message>
        <source>canvas size %1 x %2 mm is absurd</source>
        <translation>une taille de support de %1 x %2 mm est absurde</translation>
    </message>
    <message>
        <source>canvas resolution %1 x %2 cells is absurd</source>
        <translation>une résolution de support de %1 x %2 cellules est absurde</translation>
    </message>
    <message>
        <source>header field &apos;settings&apos; is not an object</source>
        <translation>le champ d&apos;en-tête « settings » n&apos;est pas un objet</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionReader</name>
    <message>
        <source>%1: cannot read: %2</source>
        <translation>%1 : lecture impossible : %2</translation>
    </message>
    <message>
        <source>empty file (no session header)</source>
        <translation>fichier vide (pas d&apos;en-tête de session)</translation>
    </message>
    <message>
        <source>the session header is not a JSON object</source>
        <translation>l&apos;en-tête de session n&apos;est pas un objet JSON</translation>
    </message>
    <message>
        <source>%1: contact %2 is still down at the end of the file (its last event is line %3)</source>
        <translation>%1 : le contact %2 est encore posé à la fin du fichier (son dernier événement est à la ligne %3)</translation>
    </message>
    <message>
        <source>line longer than %1 bytes</source>
        <translation>ligne de plus de %1 octets</translation>
    </message>
    <message>
        <source>empty line</source>
        <translation>ligne vide</translation>
    </message>
    <message>
        <source>the file is cut short: it ends inside this line (the last complete line is %1)</source>
        <translation>le fichier est tronqué : il se termine au milieu de cette ligne (la dernière ligne complète est la %1)</translation>
    </message>
    <message>
        <source>malformed JSON at column %1: %2</source>
        <translation>JSON mal formé à la colonne %1 : %2</translation>
    </message>
    <message>
        <source>an event must be a JSON object</source>
        <translation>un événement doit être un objet JSON</translation>
    </message>
    <message>
        <source>contact %1 goes down twice</source>
        <translation>le contact %1 est posé deux fois</translation>
    </message>
    <message>
        <source>contact %1 %2 before it went down</source>
        <translation>contact %1 : %2 avant d&apos;avoir été posé</translation>
    </message>
    <message>
        <source>command without a valid time &apos;t&apos;</source>
        <translation>commande sans temps « t » valide</translation>
    </message>
    <message>
        <source>command without a &apos;type&apos;</source>
        <translation>commande sans « type »</translation>
    </message>
    <message>
        <source>command &apos;%1&apos;: &apos;args&apos; is not an object</source>
        <translation>commande « %1 » : « args » n&apos;est pas un objet</translation>
    </message>
    <message>
        <source>event without an &apos;event&apos; type</source>
        <translation>événement sans type « event »</translation>
    </message>
    <message>
        <source>unknown event type &apos;%1&apos;</source>
        <translation>type d&apos;événement inconnu « %1 »</translation>
    </message>
    <message>
        <source>timestamp %1 us is earlier than the previous event (%2 us)</source>
        <translation>l&apos;horodatage %1 µs est antérieur à l&apos;événement précédent (%2 µs)</translation>
    </message>
</context>
<context>
    <name>ug::input::SessionWriter</name>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1 : écriture impossible : %2</translation>
    </message>
    <message>
        <source>session header: %1</source>
        <translation>en-tête de session : %1</translation>
    </message>
    <message>
        <source>cannot write the session header: %1</source>
        <translation>impossible d&apos;écrire l&apos;en-tête de session : %1</translation>
    </message>
    <message>
        <source>contact %1 goes down twice</source>
        <translation>le contact %1 est posé deux fois</translation>
    </message>
    <message>
        <source>contact %1 %2 before it went down</source>
        <translation>contact %1 : %2 avant d&apos;avoir été posé</translation>
    </message>
    <message>
        <source>contact %1 at %2 us: %3</source>
        <translation>contact %1 à %2 µs : %3</translation>
    </message>
    <message>
        <source>a command needs a type</source>
        <translation>une commande a besoin d&apos;un type</translation>
    </message>
    <message>
        <source>the session is not open</source>
        <translation>la session n&apos;est pas ouverte</translation>
    </message>
    <message>
        <source>timestamp %1 us is earlier than the previous event (%2 us)</source>
        <translation>l&apos;horodatage %1 µs est antérieur à l&apos;événement précédent (%2 µs)</translation>
    </message>
    <message>
        <source>cannot write the session: %1</source>
        <translation>impossible d&apos;écrire la session : %1</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbDeviceInfo</name>
    <message>
        <source>USB device %1:%2</source>
        <translation>Périphérique USB %1:%2</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbDiscovery</name>
    <message>
        <source>USB devices cannot be listed on this system (%1). Cameras and tablets may still work through their system drivers.</source>
        <translation>Les périphériques USB ne peuvent pas être listés sur ce système (%1). Les caméras et les tablettes peuvent tout de même fonctionner grâce à leurs pilotes système.</translation>
    </message>
    <message>
        <source>No permission to read the USB devices (%1). Install the Underglass udev rules or ask your administrator for access.</source>
        <translation>Pas d&apos;autorisation pour lire les périphériques USB (%1). Installez les règles udev d&apos;Underglass ou demandez l&apos;accès à votre administrateur.</translation>
    </message>
    <message>
        <source>The last USB scan failed (%1); the devices found before stay listed until a scan works again.</source>
        <translation>La dernière recherche USB a échoué (%1) ; les périphériques trouvés auparavant restent listés jusqu&apos;à ce qu&apos;une recherche réussisse à nouveau.</translation>
    </message>
    <message>
        <source>No USB camera or tablet is connected. Connect one and it will appear here.</source>
        <translation>Aucune caméra ni tablette USB n&apos;est connectée. Connectez-en une et elle apparaîtra ici.</translation>
    </message>
    <message numerus="yes">
        <source>%n USB camera(s) connected, no tablet.</source>
        <translation>
            <numerusform>%n caméra USB connectée, aucune tablette.</numerusform>
            <numerusform>%n caméras USB connectées, aucune tablette.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected, no camera.</source>
        <translation>
            <numerusform>%n tablette USB connectée, aucune caméra.</numerusform>
            <numerusform>%n tablettes USB connectées, aucune caméra.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB camera(s) connected.</source>
        <translation>
            <numerusform>%n caméra USB connectée.</numerusform>
            <numerusform>%n caméras USB connectées.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB tablet(s) connected.</source>
        <translation>
            <numerusform>%n tablette USB connectée.</numerusform>
            <numerusform>%n tablettes USB connectées.</numerusform>
        </translation>
    </message>
    <message>
        <source>No permission to open %1; install the Underglass udev rules.</source>
        <translation>Pas d&apos;autorisation pour ouvrir %1 ; installez les règles udev d&apos;Underglass.</translation>
    </message>
</context>
<context>
    <name>ug::input::UsbScan</name>
    <message>
        <source>there is no USB bus here: /dev/bus/usb does not exist</source>
        <translation>il n&apos;y a pas de bus USB ici : /dev/bus/usb n&apos;existe pas</translation>
    </message>
    <message>
        <source>/dev/bus/usb may not be read by this user</source>
        <translation>/dev/bus/usb ne peut pas être lu par cet utilisateur</translation>
    </message>
</context>
<context>
    <name>ug::input::VariantValue</name>
    <message>
        <source>a list</source>
        <translation>une liste</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
</context>
<context>
    <name>ug::ui::BrushPresetDialog</name>
    <message>
        <source>Brushes</source>
        <translation>Pinceaux</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nouveau</translation>
    </message>
    <message>
        <source>A new brush, copied from the selected one</source>
        <translation>Un nouveau pinceau, copié du pinceau choisi</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Valeurs par défaut</translation>
    </message>
    <message>
        <source>Round, flat, filbert, fan, rigger, mop and palette knife as shipped</source>
        <translation>Rond, plat, langue de chat, éventail, traceur, mouilleur et couteau à peindre tels que livrés</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Longueur</translation>
    </message>
    <message>
        <source>Ferrule to tip, at rest, at the default 4 mm size</source>
        <translation>De la virole à la pointe, au repos, à la taille par défaut de 4 mm</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Largeur</translation>
    </message>
    <message>
        <source>Across the wide side at the ferrule</source>
        <translation>En travers du côté large, à la virole</translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation>Épaisseur</translation>
    </message>
    <message>
        <source>Across the thin side (the width, for a round brush)</source>
        <translation>En travers du côté mince (la largeur, pour un pinceau rond)</translation>
    </message>
    <message>
        <source>Taper</source>
        <translation>Effilement</translation>
    </message>
    <message>
        <source>1 comes to a point, 0 stays as wide as the root, below 0 flares like a fan</source>
        <translation>1 se termine en pointe, 0 reste aussi large que la base, en dessous de 0 s&apos;évase en éventail</translation>
    </message>
    <message>
        <source>Tip shape</source>
        <translation>Forme de la pointe</translation>
    </message>
    <message>
        <source>Larger keeps the width further towards the tip</source>
        <translation>Plus grand garde la largeur plus loin vers la pointe</translation>
    </message>
    <message>
        <source>Chisel</source>
        <translation>Biseau</translation>
    </message>
    <message>
        <source>How much thinner the tuft gets towards the tip (a flat&apos;s edge)</source>
        <translation>De combien la touffe s&apos;amincit vers la pointe (le tranchant d&apos;un pinceau plat)</translation>
    </message>
    <message>
        <source>Stiffness</source>
        <translation>Raideur</translation>
    </message>
    <message>
        <source>Bending stiffness; friction is relative to it</source>
        <translation>Raideur en flexion ; le frottement lui est relatif</translation>
    </message>
    <message>
        <source>Flat stiffness</source>
        <translation>Raideur à plat</translation>
    </message>
    <message>
        <source>How many times harder it bends towards its wide side</source>
        <translation>Combien de fois plus difficilement il plie vers son côté large</translation>
    </message>
    <message>
        <source>Rest curve</source>
        <translation>Courbure au repos</translation>
    </message>
    <message>
        <source>The tuft&apos;s set over its length, in radians</source>
        <translation>La courbure acquise de la touffe sur sa longueur, en radians</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>Frottement</translation>
    </message>
    <message>
        <source>Along the bristles: how much the tuft drags</source>
        <translation>Le long des poils : à quel point la touffe traîne</translation>
    </message>
    <message>
        <source>Friction across</source>
        <translation>Frottement transversal</translation>
    </message>
    <message>
        <source>Friction across the bristles, times the friction along them</source>
        <translation>Frottement en travers des poils, en multiple du frottement dans leur longueur</translation>
    </message>
    <message>
        <source>Splay</source>
        <translation>Écartement</translation>
    </message>
    <message>
        <source>How much wider the bundle gets when pressed flat</source>
        <translation>De combien la touffe s&apos;élargit quand elle est écrasée à plat</translation>
    </message>
    <message>
        <source>Press depth</source>
        <translation>Profondeur d&apos;appui</translation>
    </message>
    <message>
        <source>The part of the length the ferrule sinks at full pressure</source>
        <translation>La part de la longueur dont la virole s&apos;enfonce à pleine pression</translation>
    </message>
    <message>
        <source>Capacity</source>
        <translation>Capacité</translation>
    </message>
    <message>
        <source>Water held per volume of tuft</source>
        <translation>Eau retenue par volume de touffe</translation>
    </message>
    <message>
        <source>Streaks</source>
        <translation>Stries</translation>
    </message>
    <message>
        <source>How strongly single bristles show in the stroke</source>
        <translation>À quel point les poils isolés se voient dans le trait</translation>
    </message>
    <message>
        <source>Streaks across the bundle (0: none)</source>
        <translation>Stries sur la largeur de la touffe (0 : aucune)</translation>
    </message>
    <message>
        <source>Bristle streaks</source>
        <translation>Stries de poils</translation>
    </message>
    <message>
        <source>Spine segments of the simulated tuft: more bend more smoothly and cost more</source>
        <translation>Segments de l&apos;axe de la touffe simulée : plus il y en a, plus elle plie en douceur et plus le calcul coûte</translation>
    </message>
    <message>
        <source>Segments</source>
        <translation>Segments</translation>
    </message>
    <message>
        <source>Rigid (a palette knife&apos;s blade)</source>
        <translation>Rigide (la lame d&apos;un couteau à peindre)</translation>
    </message>
    <message>
        <source>Brush %1 has no name.</source>
        <translation>Le pinceau %1 n&apos;a pas de nom.</translation>
    </message>
    <message>
        <source>Two brushes are called &apos;%1&apos;.</source>
        <translation>Deux pinceaux s&apos;appellent « %1 ».</translation>
    </message>
</context>
<context>
    <name>ug::ui::CameraTableDialog</name>
    <message>
        <source>Camera Table</source>
        <translation>Table caméra</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Live camera</source>
        <translation>Caméra en direct</translation>
    </message>
    <message>
        <source>Recorded video</source>
        <translation>Vidéo enregistrée</translation>
    </message>
    <message>
        <source>an infrared recording of the table (.mkv, .avi, .mp4)</source>
        <translation>un enregistrement infrarouge de la table (.mkv, .avi, .mp4)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibration</translation>
    </message>
    <message>
        <source>Calibrate…</source>
        <translation>Calibrer…</translation>
    </message>
    <message>
        <source>Touch the canvas&apos;s corners on the glass in turn: top left, top right, bottom right, bottom left, holding each still for half a second</source>
        <translation>Toucher tour à tour les coins du support sur le verre : en haut à gauche, en haut à droite, en bas à droite, en bas à gauche, en restant immobile une demi-seconde sur chacun</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>Charger…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Enregistrer…</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Réinitialiser</translation>
    </message>
    <message>
        <source>Forget the fit: the whole camera frame maps onto the whole canvas</source>
        <translation>Oublier l&apos;ajustement : toute l&apos;image de la caméra correspond à tout le support</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <source>Infrared Recording</source>
        <translation>Enregistrement infrarouge</translation>
    </message>
    <message>
        <source>Videos (*.mkv *.avi *.mp4 *.mov);;All files (*)</source>
        <translation>Vidéos (*.mkv *.avi *.mp4 *.mov);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>The camera table stopped: %1</source>
        <translation>La table caméra s&apos;est arrêtée : %1</translation>
    </message>
    <message numerus="yes">
        <source>The recording ended after %n touch(es).</source>
        <translation>
            <numerusform>L&apos;enregistrement s&apos;est terminé après %n contact.</numerusform>
            <numerusform>L&apos;enregistrement s&apos;est terminé après %n contacts.</numerusform>
        </translation>
    </message>
    <message>
        <source>no camera found (/dev/video0)</source>
        <translation>aucune caméra trouvée (/dev/video0)</translation>
    </message>
    <message>
        <source>USB cameras: %1</source>
        <translation>Caméras USB : %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a video file</source>
        <translation>« %1 » n&apos;est pas un fichier vidéo</translation>
    </message>
    <message>
        <source>The camera table did not start: %1</source>
        <translation>La table caméra n&apos;a pas démarré : %1</translation>
    </message>
    <message>
        <source>Playing %1 as the table&apos;s camera</source>
        <translation>Lecture de %1 comme caméra de la table</translation>
    </message>
    <message>
        <source>Watching %1</source>
        <translation>Observation via %1</translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n touch(es).</source>
        <translation>
            <numerusform>Arrêté après %n contact.</numerusform>
            <numerusform>Arrêté après %n contacts.</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibrating: touch the top left corner of the canvas on the glass and hold still.</source>
        <translation>Calibration : touchez le coin supérieur gauche du support sur le verre et restez immobile.</translation>
    </message>
    <message>
        <source>Now the top right corner.</source>
        <translation>Maintenant le coin supérieur droit.</translation>
    </message>
    <message>
        <source>Now the bottom right corner.</source>
        <translation>Maintenant le coin inférieur droit.</translation>
    </message>
    <message>
        <source>Now the bottom left corner.</source>
        <translation>Maintenant le coin inférieur gauche.</translation>
    </message>
    <message>
        <source>Corner %1 of 4 taken. %2</source>
        <translation>Coin %1 sur 4 relevé. %2</translation>
    </message>
    <message>
        <source>The corners do not make a canvas (%1); calibrate again.</source>
        <translation>Les coins ne forment pas un support (%1) ; calibrez de nouveau.</translation>
    </message>
    <message>
        <source>Calibrated: the four corners fit within %1 mm.</source>
        <translation>Calibré : les quatre coins concordent à %1 mm près.</translation>
    </message>
    <message>
        <source>Load Calibration</source>
        <translation>Charger une calibration</translation>
    </message>
    <message>
        <source>Calibrations (*.json)</source>
        <translation>Calibrations (*.json)</translation>
    </message>
    <message>
        <source>Calibration loaded from %1</source>
        <translation>Calibration chargée depuis %1</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Enregistrer la calibration</translation>
    </message>
    <message>
        <source>Calibration saved to %1</source>
        <translation>Calibration enregistrée dans %1</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>Calibrated from four corners (mean error %1 mm).</source>
        <translation>Calibré à partir de quatre coins (erreur moyenne %1 mm).</translation>
    </message>
    <message>
        <source>Not calibrated: the whole camera frame is mapped onto the whole canvas. Calibrate for a table whose camera sees more than the canvas or sees it at an angle.</source>
        <translation>Non calibré : toute l&apos;image de la caméra est appliquée à tout le support. Calibrez pour une table dont la caméra voit plus que le support ou le voit de biais.</translation>
    </message>
</context>
<context>
    <name>ug::ui::DryingDock</name>
    <message>
        <source>Drying</source>
        <translation>Séchage</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Vitesse</translation>
    </message>
    <message>
        <source>Pause drying</source>
        <translation>Suspendre le séchage</translation>
    </message>
    <message>
        <source>Active layer stays wet</source>
        <translation>Le calque actif reste humide</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source>Layer drying speed</source>
        <translation>Vitesse de séchage du calque</translation>
    </message>
    <message>
        <source>Layer speed</source>
        <translation>Vitesse du calque</translation>
    </message>
    <message>
        <source>Dry now</source>
        <translation>Sécher maintenant</translation>
    </message>
    <message>
        <source>Dry the active layer of this frame at once (undoable)</source>
        <translation>Sécher tout de suite le calque actif de cette image (annulable)</translation>
    </message>
    <message>
        <source>Layer stays wet</source>
        <translation>Le calque reste humide</translation>
    </message>
    <message>
        <source>Drying paused</source>
        <translation>Séchage suspendu</translation>
    </message>
    <message>
        <source>Drying ×%1</source>
        <translation>Séchage ×%1</translation>
    </message>
    <message>
        <source>Resume drying</source>
        <translation>Reprendre le séchage</translation>
    </message>
    <message>
        <source>Drying speed</source>
        <translation>Vitesse de séchage</translation>
    </message>
    <message>
        <source>Keep layer wet</source>
        <translation>Garder le calque humide</translation>
    </message>
    <message>
        <source>Let layer dry</source>
        <translation>Laisser sécher le calque</translation>
    </message>
</context>
<context>
    <name>ug::ui::ExportDialog</name>
    <message>
        <source>Export Image Sequence</source>
        <translation>Exporter une séquence d&apos;images</translation>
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
        <translation>Par défaut selon le format</translation>
    </message>
    <message>
        <source>Apply a display and view instead</source>
        <translation>Appliquer plutôt un affichage et une vue</translation>
    </message>
    <message>
        <source>Paint over a transparent substrate (alpha)</source>
        <translation>Peinture sur un support transparent (alpha)</translation>
    </message>
    <message>
        <source>Add water, height, wetness and pigment channels (EXR)</source>
        <translation>Ajouter les canaux d&apos;eau, de hauteur, d&apos;humidité et de pigments (EXR)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>to</source>
        <translation>à</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format :</translation>
    </message>
    <message>
        <source>Bit depth:</source>
        <translation>Profondeur de bits :</translation>
    </message>
    <message>
        <source>EXR compression:</source>
        <translation>Compression EXR :</translation>
    </message>
    <message>
        <source>Colour space:</source>
        <translation>Espace colorimétrique :</translation>
    </message>
    <message>
        <source>Display:</source>
        <translation>Affichage :</translation>
    </message>
    <message>
        <source>View:</source>
        <translation>Vue :</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>Images :</translation>
    </message>
    <message>
        <source>Resolution scale:</source>
        <translation>Échelle de résolution :</translation>
    </message>
    <message>
        <source>Files:</source>
        <translation>Fichiers :</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exporter</translation>
    </message>
    <message>
        <source>16-bit half</source>
        <translation>16 bits half</translation>
    </message>
    <message>
        <source>32-bit float</source>
        <translation>32 bits flottant</translation>
    </message>
    <message>
        <source>16-bit</source>
        <translation>16 bits</translation>
    </message>
    <message>
        <source>8-bit</source>
        <translation>8 bits</translation>
    </message>
    <message>
        <source>10-bit</source>
        <translation>10 bits</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Exporter vers</translation>
    </message>
    <message>
        <source>Image sequence (*.%1)</source>
        <translation>Séquence d&apos;images (*.%1)</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) in %1, from frame %2 to %3</source>
        <translation>
            <numerusform>%n image dans %1, de l&apos;image %2 à %3</numerusform>
            <numerusform>%n images dans %1, de l&apos;image %2 à %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exporting %n frame(s)…</source>
        <translation>
            <numerusform>Export de %n image…</numerusform>
            <numerusform>Export de %n images…</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled: %n frame(s) written, each one whole.</source>
        <translation>
            <numerusform>Export annulé : %n image écrite, complète.</numerusform>
            <numerusform>Export annulé : %n images écrites, chacune complète.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) written: %1 … %2</source>
        <translation>
            <numerusform>%n image écrite : %1 … %2</numerusform>
            <numerusform>%n images écrites : %1 … %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Rendering the preview…</source>
        <translation>Rendu de l&apos;aperçu…</translation>
    </message>
    <message numerus="yes">
        <source>%n of the frames to export already exist, the first %1. Replace them?</source>
        <translation>
            <numerusform>%n des images à exporter existe déjà, la première %1. La remplacer ?</numerusform>
            <numerusform>%n des images à exporter existent déjà, la première %1. Les remplacer ?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::FlipbookCache</name>
    <message>
        <source>the frame composited to nothing</source>
        <translation>la composition de l&apos;image n&apos;a rien donné</translation>
    </message>
</context>
<context>
    <name>ug::ui::FootprintPreview</name>
    <message>
        <source>%1 mm in %2 mm</source>
        <translation>%1 mm sur %2 mm</translation>
    </message>
    <message>
        <source>pressure → strength</source>
        <translation>pression → force</translation>
    </message>
</context>
<context>
    <name>ug::ui::FrameOperations</name>
    <message>
        <source>New frame from this one</source>
        <translation>Nouvelle image à partir de celle-ci</translation>
    </message>
    <message>
        <source>Duplicate frame</source>
        <translation>Dupliquer l&apos;image</translation>
    </message>
    <message>
        <source>New blank frame</source>
        <translation>Nouvelle image vierge</translation>
    </message>
    <message>
        <source>No keyframe after this one</source>
        <translation>Aucune image clé après celle-ci</translation>
    </message>
    <message>
        <source>No keyframe before this one</source>
        <translation>Aucune image clé avant celle-ci</translation>
    </message>
    <message>
        <source>No new frame: %1</source>
        <translation>Pas de nouvelle image : %1</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal first</source>
        <translation>Gardez ou abandonnez d&apos;abord l&apos;essai</translation>
    </message>
</context>
<context>
    <name>ug::ui::GuidesDock</name>
    <message>
        <source>Guides</source>
        <translation>Guides</translation>
    </message>
    <message>
        <source>Draw outline</source>
        <translation>Tracer un contour</translation>
    </message>
    <message>
        <source>Click points on the canvas; click again here to close the outline</source>
        <translation>Cliquez des points sur le support ; cliquez de nouveau ici pour fermer le contour</translation>
    </message>
    <message>
        <source>Reference image</source>
        <translation>Image de référence</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Supprimer</translation>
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
        <translation>Linéaire</translation>
    </message>
    <message>
        <source>Ease in and out</source>
        <translation>Lissage à l&apos;entrée et à la sortie</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Maintien</translation>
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
        <translation>Rotation</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Échelle</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <source>To the next key</source>
        <translation>Jusqu&apos;à la clé suivante</translation>
    </message>
    <message>
        <source>Set key here</source>
        <translation>Poser une clé ici</translation>
    </message>
    <message>
        <source>Remove key</source>
        <translation>Supprimer la clé</translation>
    </message>
    <message>
        <source>Show guide</source>
        <translation>Afficher le guide</translation>
    </message>
    <message>
        <source>Hide guide</source>
        <translation>Masquer le guide</translation>
    </message>
    <message>
        <source>Outline %1</source>
        <translation>Contour %1</translation>
    </message>
    <message>
        <source>Add guide</source>
        <translation>Ajouter un guide</translation>
    </message>
    <message>
        <source>Reference %1</source>
        <translation>Référence %1</translation>
    </message>
    <message>
        <source>Remove guide</source>
        <translation>Supprimer le guide</translation>
    </message>
    <message>
        <source>Set guide key</source>
        <translation>Poser une clé de guide</translation>
    </message>
    <message>
        <source>Remove guide key</source>
        <translation>Supprimer la clé de guide</translation>
    </message>
</context>
<context>
    <name>ug::ui::LanguageSetting</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>The language will change the next time Underglass starts.</source>
        <translation>La langue changera au prochain démarrage d&apos;Underglass.</translation>
    </message>
    <message>
        <source>System Language</source>
        <translation>Langue du système</translation>
    </message>
</context>
<context>
    <name>ug::ui::LayersDock</name>
    <message>
        <source>Layers</source>
        <translation>Calques</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>Add a layer above the active one</source>
        <translation>Ajouter un calque au-dessus du calque actif</translation>
    </message>
    <message>
        <source>−</source>
        <translation>−</translation>
    </message>
    <message>
        <source>Delete the active layer</source>
        <translation>Supprimer le calque actif</translation>
    </message>
    <message>
        <source>Dup</source>
        <translation>Dupl.</translation>
    </message>
    <message>
        <source>Duplicate the active layer</source>
        <translation>Dupliquer le calque actif</translation>
    </message>
    <message>
        <source>▲</source>
        <translation>▲</translation>
    </message>
    <message>
        <source>Move the layer up</source>
        <translation>Monter le calque</translation>
    </message>
    <message>
        <source>▼</source>
        <translation>▼</translation>
    </message>
    <message>
        <source>Move the layer down</source>
        <translation>Descendre le calque</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Verrou</translation>
    </message>
    <message>
        <source>Lock the layer against painting</source>
        <translation>Verrouiller le calque contre la peinture</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <source>Medium</source>
        <translation>Médium</translation>
    </message>
    <message>
        <source>Paint mask</source>
        <translation>Peindre le masque</translation>
    </message>
    <message>
        <source>Paint where the paint may not go</source>
        <translation>Peindre là où la peinture ne doit pas aller</translation>
    </message>
    <message>
        <source>Erase mask</source>
        <translation>Gommer le masque</translation>
    </message>
    <message>
        <source>Mask on</source>
        <translation>Masque actif</translation>
    </message>
    <message>
        <source>Inverted</source>
        <translation>Inversé</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Afficher</translation>
    </message>
    <message>
        <source>Show the mask as a red overlay on the canvas</source>
        <translation>Afficher le masque en surimpression rouge sur le support</translation>
    </message>
    <message>
        <source>Layer %1</source>
        <translation>Calque %1</translation>
    </message>
    <message>
        <source>Clear mask</source>
        <translation>Effacer le masque</translation>
    </message>
</context>
<context>
    <name>ug::ui::MainWindow</name>
    <message>
        <source>Underglass projects (*.ugproj)</source>
        <translation>Projets Underglass (*.ugproj)</translation>
    </message>
    <message>
        <source>Save failed</source>
        <translation>Échec de l&apos;enregistrement</translation>
    </message>
    <message>
        <source>Save cancelled; the file on disk is as it was.</source>
        <translation>Enregistrement annulé ; le fichier sur le disque est inchangé.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Ouverture impossible</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 ouvert</translation>
    </message>
    <message>
        <source>Colour configuration: %1</source>
        <translation>Configuration des couleurs : %1</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;ouvert&gt;</translation>
    </message>
    <message>
        <source>&amp;New…</source>
        <translation>&amp;Nouveau…</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>Import &amp;Reference Image…</source>
        <translation>Importer une image de &amp;référence…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>Undo &amp;Memory Budget…</source>
        <translation>&amp;Mémoire pour l&apos;annulation…</translation>
    </message>
    <message>
        <source>&amp;Autosave Interval…</source>
        <translation>Intervalle d&apos;enregistrement &amp;automatique…</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Zoom &amp;avant</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Zoom a&amp;rrière</translation>
    </message>
    <message>
        <source>&amp;Fit Canvas</source>
        <translation>&amp;Ajuster le support</translation>
    </message>
    <message>
        <source>Actual &amp;Size</source>
        <translation>&amp;Taille réelle</translation>
    </message>
    <message>
        <source>Rotate &amp;Left</source>
        <translation>Pivoter à &amp;gauche</translation>
    </message>
    <message>
        <source>Rotate &amp;Right</source>
        <translation>Pivoter à &amp;droite</translation>
    </message>
    <message>
        <source>Reset R&amp;otation</source>
        <translation>Réinitialiser la r&amp;otation</translation>
    </message>
    <message>
        <source>Show &amp;Mask Overlay</source>
        <translation>Afficher la surimpression du &amp;masque</translation>
    </message>
    <message>
        <source>Show R&amp;eference Image</source>
        <translation>Afficher l&apos;image de r&amp;éférence</translation>
    </message>
    <message>
        <source>Reference &amp;Above Paint</source>
        <translation>Référence &amp;au-dessus de la peinture</translation>
    </message>
    <message>
        <source>Reference O&amp;pacity…</source>
        <translation>O&amp;pacité de la référence…</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>&amp;Plein écran</translation>
    </message>
    <message>
        <source>&amp;Pause Simulation</source>
        <translation>Suspendre la &amp;simulation</translation>
    </message>
    <message>
        <source>&amp;Dry Now</source>
        <translation>Sécher &amp;maintenant</translation>
    </message>
    <message>
        <source>Pause Dr&amp;ying</source>
        <translation>Suspendre le sé&amp;chage</translation>
    </message>
    <message>
        <source>&amp;Bigger Tool</source>
        <translation>Outil plus &amp;grand</translation>
    </message>
    <message>
        <source>&amp;Smaller Tool</source>
        <translation>Outil plus &amp;petit</translation>
    </message>
    <message>
        <source>&amp;New Layer</source>
        <translation>&amp;Nouveau calque</translation>
    </message>
    <message>
        <source>&amp;Duplicate Layer</source>
        <translation>&amp;Dupliquer le calque</translation>
    </message>
    <message>
        <source>De&amp;lete Layer</source>
        <translation>&amp;Supprimer le calque</translation>
    </message>
    <message>
        <source>Move Layer &amp;Up</source>
        <translation>&amp;Monter le calque</translation>
    </message>
    <message>
        <source>Move Layer Do&amp;wn</source>
        <translation>D&amp;escendre le calque</translation>
    </message>
    <message>
        <source>&amp;Lock / Unlock Layer</source>
        <translation>&amp;Verrouiller / déverrouiller le calque</translation>
    </message>
    <message>
        <source>&amp;Hide / Show Layer</source>
        <translation>&amp;Masquer / afficher le calque</translation>
    </message>
    <message>
        <source>&amp;Paint Mask</source>
        <translation>&amp;Peindre le masque</translation>
    </message>
    <message>
        <source>&amp;Erase Mask</source>
        <translation>&amp;Gommer le masque</translation>
    </message>
    <message>
        <source>&amp;Invert Mask</source>
        <translation>&amp;Inverser le masque</translation>
    </message>
    <message>
        <source>E&amp;nable Mask</source>
        <translation>&amp;Activer le masque</translation>
    </message>
    <message>
        <source>&amp;Clear Mask</source>
        <translation>&amp;Effacer le masque</translation>
    </message>
    <message>
        <source>&amp;Previous Frame</source>
        <translation>Image &amp;précédente</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>Image &amp;suivante</translation>
    </message>
    <message>
        <source>New Frame from &amp;This One</source>
        <translation>Nouvelle image à partir de &amp;celle-ci</translation>
    </message>
    <message>
        <source>New &amp;Blank Frame</source>
        <translation>Nouvelle image &amp;vierge</translation>
    </message>
    <message>
        <source>&amp;Delete Frame</source>
        <translation>Supprimer l&apos;i&amp;mage</translation>
    </message>
    <message>
        <source>&amp;Flip</source>
        <translation>&amp;Feuilleter</translation>
    </message>
    <message>
        <source>Flip through the shot&apos;s frames at the project&apos;s frame rate</source>
        <translation>Feuilleter les images du plan à la cadence du projet</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Raccourcis clavier</translation>
    </message>
    <message>
        <source>&amp;About Underglass</source>
        <translation>À &amp;propos d&apos;Underglass</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Display Transform</source>
        <translation>&amp;Transformation d&apos;affichage</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>D&amp;ocks</source>
        <translation>&amp;Panneaux</translation>
    </message>
    <message>
        <source>&amp;Canvas</source>
        <translation>&amp;Support</translation>
    </message>
    <message>
        <source>&amp;Layer</source>
        <translation>&amp;Calque</translation>
    </message>
    <message>
        <source>&amp;Mask</source>
        <translation>&amp;Masque</translation>
    </message>
    <message>
        <source>F&amp;rame</source>
        <translation>&amp;Image</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ai&amp;de</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principale</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Annuler : %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rétablir : %1</translation>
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
        <translation>Zoom %1 %</translation>
    </message>
    <message>
        <source> · %1°</source>
        <translation> · %1°</translation>
    </message>
    <message>
        <source>Sim paused</source>
        <translation>Simulation suspendue</translation>
    </message>
    <message>
        <source>Sim at rest</source>
        <translation>Simulation au repos</translation>
    </message>
    <message>
        <source>Sim %1 steps/s</source>
        <translation>Simulation %1 pas/s</translation>
    </message>
    <message>
        <source>Backend: %1</source>
        <translation>Moteur : %1</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>The project has changes that are not saved. Save them first?</source>
        <translation>Le projet a des modifications non enregistrées. Les enregistrer d&apos;abord ?</translation>
    </message>
    <message>
        <source>New project</source>
        <translation>Nouveau projet</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <source>Recover work</source>
        <translation>Récupérer le travail</translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the work autosaved at %1?</source>
        <translation>Underglass ne s&apos;est pas fermé normalement la dernière fois. Récupérer le travail enregistré automatiquement à %1 ?</translation>
    </message>
    <message>
        <source>Import Reference Image</source>
        <translation>Importer une image de référence</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Images (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <source>Reference image</source>
        <translation>Image de référence</translation>
    </message>
    <message>
        <source>%1 is not an image Underglass can read.</source>
        <translation>%1 n&apos;est pas une image qu&apos;Underglass sait lire.</translation>
    </message>
    <message>
        <source>Reference opacity</source>
        <translation>Opacité de la référence</translation>
    </message>
    <message>
        <source>Opacity (%)</source>
        <translation>Opacité (%)</translation>
    </message>
    <message>
        <source>Undo memory budget</source>
        <translation>Mémoire pour l&apos;annulation</translation>
    </message>
    <message>
        <source>Paint kept for undo, in MiB (0: no limit). Now %1 MiB.</source>
        <translation>Peinture conservée pour l&apos;annulation, en Mio (0 : sans limite). Actuellement %1 Mio.</translation>
    </message>
    <message>
        <source>Autosave</source>
        <translation>Enregistrement automatique</translation>
    </message>
    <message>
        <source>Autosave every (seconds, 0: never)</source>
        <translation>Enregistrer automatiquement toutes les (secondes, 0 : jamais)</translation>
    </message>
    <message>
        <source>Only one frame: nothing to flip</source>
        <translation>Une seule image : rien à feuilleter</translation>
    </message>
    <message>
        <source>Middle-drag pans, Shift+middle-drag or right-drag rotates, the wheel zooms (Shift+wheel rotates).</source>
        <translation>Glisser avec le bouton du milieu déplace, Maj+bouton du milieu ou glisser avec le bouton droit fait pivoter, la molette zoome (Maj+molette fait pivoter).</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>About Underglass</source>
        <translation>À propos d&apos;Underglass</translation>
    </message>
    <message>
        <source>&lt;b&gt;Underglass&lt;/b&gt; %1&lt;p&gt;Paint-on-glass animation with physically simulated media.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Underglass&lt;/b&gt; %1&lt;p&gt;Animation de peinture sur verre avec des médiums simulés physiquement.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Rehearsing: strokes are not kept until you choose Keep</source>
        <translation>Essai : les traits ne sont pas conservés tant que vous ne choisissez pas Garder l&apos;essai</translation>
    </message>
    <message>
        <source>&amp;Export Image Sequence…</source>
        <translation>E&amp;xporter une séquence d&apos;images…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Insert Blank Frame Before</source>
        <translation>&amp;Insérer une image vierge avant</translation>
    </message>
    <message>
        <source>D&amp;uplicate Frame</source>
        <translation>D&amp;upliquer l&apos;image</translation>
    </message>
    <message>
        <source>Move Frame &amp;Earlier</source>
        <translation>Déplacer l&apos;image plus &amp;tôt</translation>
    </message>
    <message>
        <source>Move Frame &amp;Later</source>
        <translation>Déplacer l&apos;image plus tar&amp;d</translation>
    </message>
    <message>
        <source>&amp;Hold…</source>
        <translation>Durée d&apos;e&amp;xposition…</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Durée d&apos;exposition</translation>
    </message>
    <message>
        <source>Expose this drawing for (frames)</source>
        <translation>Exposer ce dessin pendant (images)</translation>
    </message>
    <message>
        <source>&amp;Keyframe</source>
        <translation>Image c&amp;lé</translation>
    </message>
    <message>
        <source>Key &amp;Label…</source>
        <translation>Li&amp;bellé de la clé…</translation>
    </message>
    <message>
        <source>Key pose</source>
        <translation>Pose clé</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Libellé</translation>
    </message>
    <message>
        <source>Pre&amp;vious Keyframe</source>
        <translation>Image clé précédent&amp;e</translation>
    </message>
    <message>
        <source>Next Ke&amp;yframe</source>
        <translation>Image clé suiva&amp;nte</translation>
    </message>
    <message>
        <source>&amp;Freeze Time on New Frame</source>
        <translation>Figer le temps à c&amp;haque nouvelle image</translation>
    </message>
    <message>
        <source>Pause the simulation when a new frame is made, instead of letting wet paint dry on</source>
        <translation>Suspendre la simulation à la création d&apos;une nouvelle image, au lieu de laisser la peinture humide continuer à sécher</translation>
    </message>
    <message>
        <source>&amp;Re-run Forward</source>
        <translation>&amp;Recalculer la suite</translation>
    </message>
    <message>
        <source>Re&amp;hearse</source>
        <translation>Essa&amp;yer</translation>
    </message>
    <message>
        <source>Try pushes on a scratch copy of this frame, then keep or discard them</source>
        <translation>Essayer des gestes sur une copie de brouillon de cette image, puis les garder ou les abandonner</translation>
    </message>
    <message>
        <source>&amp;Keep Rehearsal</source>
        <translation>&amp;Garder l&apos;essai</translation>
    </message>
    <message>
        <source>D&amp;iscard Rehearsal</source>
        <translation>&amp;Abandonner l&apos;essai</translation>
    </message>
    <message>
        <source>&amp;Onion Skin</source>
        <translation>Pelure d&apos;&amp;oignon</translation>
    </message>
    <message>
        <source>Camera &apos;%1&apos; connected: Input &gt; Camera Table uses it</source>
        <translation>Caméra « %1 » connectée : Entrée &gt; Table caméra l&apos;utilise</translation>
    </message>
    <message>
        <source>Camera &apos;%1&apos; disconnected</source>
        <translation>Caméra « %1 » déconnectée</translation>
    </message>
    <message>
        <source>Record Session</source>
        <translation>Enregistrer une session</translation>
    </message>
    <message>
        <source>The session recording stopped: %1.
Everything up to there is in %2.</source>
        <translation>L&apos;enregistrement de la session s&apos;est arrêté : %1.
Tout ce qui précède se trouve dans %2.</translation>
    </message>
    <message>
        <source>The brush is loaded again from the palette</source>
        <translation>Le pinceau est rechargé depuis la palette</translation>
    </message>
    <message>
        <source>The brush is clean: the next stroke carries water only</source>
        <translation>Le pinceau est propre : le prochain trait ne porte que de l&apos;eau</translation>
    </message>
    <message>
        <source>Camera &amp;Table…</source>
        <translation>&amp;Table caméra…</translation>
    </message>
    <message>
        <source>Record &amp;Session…</source>
        <translation>Enregistrer une sess&amp;ion…</translation>
    </message>
    <message>
        <source>Record everything you do from this frame on into a session file that underglass-cli replay turns back into the same project</source>
        <translation>Enregistrer tout ce que vous faites à partir de cette image dans un fichier de session dont underglass-cli replay reconstruit le même projet</translation>
    </message>
    <message>
        <source>Simulation &amp;Backend</source>
        <translation>M&amp;oteur de simulation</translation>
    </message>
    <message>
        <source>&amp;Automatic</source>
        <translation>&amp;Automatique</translation>
    </message>
    <message>
        <source>The GPU when it is a real one, else the CPU</source>
        <translation>Le GPU s&apos;il s&apos;agit d&apos;un vrai, sinon le CPU</translation>
    </message>
    <message>
        <source>&amp;CPU (reference)</source>
        <translation>&amp;CPU (référence)</translation>
    </message>
    <message>
        <source>The reference simulator on the processor&apos;s cores</source>
        <translation>Le simulateur de référence sur les cœurs du processeur</translation>
    </message>
    <message>
        <source>&amp;GPU (OpenGL compute)</source>
        <translation>&amp;GPU (calcul OpenGL)</translation>
    </message>
    <message>
        <source>OpenGL 4.3 compute shaders, even on a software renderer</source>
        <translation>Shaders de calcul OpenGL 4.3, même sur un moteur de rendu logiciel</translation>
    </message>
    <message>
        <source>&amp;Input</source>
        <translation>&amp;Entrée</translation>
    </message>
    <message>
        <source>This build has no camera table input</source>
        <translation>Cette version compilée n&apos;a pas d&apos;entrée par table caméra</translation>
    </message>
    <message>
        <source>The simulation runs on %1</source>
        <translation>La simulation tourne sur %1</translation>
    </message>
    <message>
        <source>The simulation runs on %1: %2</source>
        <translation>La simulation tourne sur %1 : %2</translation>
    </message>
    <message>
        <source>Simulation on the CPU: %1</source>
        <translation>Simulation sur le CPU : %1</translation>
    </message>
    <message>
        <source>Edit brushes</source>
        <translation>Modifier les pinceaux</translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation>Impossible d&apos;enregistrer la session : %1</translation>
    </message>
    <message>
        <source>Recording the session to %1</source>
        <translation>Enregistrement de la session dans %1</translation>
    </message>
    <message>
        <source>Session recorded to %1</source>
        <translation>Session enregistrée dans %1</translation>
    </message>
    <message>
        <source>The session recording could not be finished: %1</source>
        <translation>L&apos;enregistrement de la session n&apos;a pas pu être terminé : %1</translation>
    </message>
    <message>
        <source>Underglass sessions (*.ugsession)</source>
        <translation>Sessions Underglass (*.ugsession)</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● REC %1</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Échec de l&apos;enregistrement automatique : %1</translation>
    </message>
    <message>
        <source>%1; using the built-in configuration instead</source>
        <translation>%1 ; la configuration intégrée est utilisée à la place</translation>
    </message>
    <message>
        <source>Finish the stroke before undoing or redoing</source>
        <translation>Terminez le trait avant d&apos;annuler ou de rétablir</translation>
    </message>
    <message>
        <source>%1 already exists. Replace it?</source>
        <translation>%1 existe déjà. Le remplacer ?</translation>
    </message>
    <message>
        <source>Not saved: the project stays open.</source>
        <translation>Non enregistré : le projet reste ouvert.</translation>
    </message>
    <message>
        <source>Save cancelled: the project stays open, and the file on disk is as it was.</source>
        <translation>Enregistrement annulé : le projet reste ouvert, et le fichier sur le disque est tel qu&apos;il était.</translation>
    </message>
    <message>
        <source>A save is under way: open %1 again once it is done.</source>
        <translation>Un enregistrement est en cours : ouvrez %1 à nouveau une fois terminé.</translation>
    </message>
    <message>
        <source>Another project is being opened.</source>
        <translation>Un autre projet est en cours d&apos;ouverture.</translation>
    </message>
    <message>
        <source>A project is being opened: save again once it is open.</source>
        <translation>Un projet est en cours d&apos;ouverture : enregistrez à nouveau une fois qu&apos;il est ouvert.</translation>
    </message>
    <message>
        <source>A save is already under way; the latest changes are saved after it.</source>
        <translation>Un enregistrement est déjà en cours ; les dernières modifications seront enregistrées ensuite.</translation>
    </message>
    <message>
        <source>New</source>
        <comment>toolbar</comment>
        <translation>Nouveau</translation>
    </message>
    <message>
        <source>Open</source>
        <comment>toolbar</comment>
        <translation>Ouvrir</translation>
    </message>
    <message>
        <source>Save</source>
        <comment>toolbar</comment>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <source>Undo</source>
        <comment>toolbar</comment>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Redo</source>
        <comment>toolbar</comment>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>Previous</source>
        <comment>toolbar: previous frame</comment>
        <translation>Précédente</translation>
    </message>
    <message>
        <source>Flip</source>
        <comment>toolbar: play the frames</comment>
        <translation>Feuilleter</translation>
    </message>
    <message>
        <source>Next</source>
        <comment>toolbar: next frame</comment>
        <translation>Suivante</translation>
    </message>
    <message>
        <source>New Frame</source>
        <comment>toolbar: new frame from this one</comment>
        <translation>Nouvelle image</translation>
    </message>
    <message>
        <source>Pause</source>
        <comment>toolbar: pause the simulation</comment>
        <translation>Suspendre</translation>
    </message>
    <message>
        <source>Dry Now</source>
        <comment>toolbar</comment>
        <translation>Sécher</translation>
    </message>
    <message>
        <source>Fit</source>
        <comment>toolbar: fit the canvas in the view</comment>
        <translation>Ajuster</translation>
    </message>
    <message numerus="yes">
        <source>The undo history reached its %1 MiB budget (Edit &gt; Undo Memory Budget): the oldest %n step(s) can no longer be undone</source>
        <translation>
            <numerusform>L&apos;historique d&apos;annulation a atteint son budget de %1 Mio (Édition &gt; Mémoire pour l&apos;annulation) : la plus ancienne étape (%n) ne peut plus être annulée</numerusform>
            <numerusform>L&apos;historique d&apos;annulation a atteint son budget de %1 Mio (Édition &gt; Mémoire pour l&apos;annulation) : les %n étapes les plus anciennes ne peuvent plus être annulées</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame holds still until you paint on it</source>
        <translation>L&apos;image reste immobile jusqu&apos;à ce que vous peigniez dessus</translation>
    </message>
    <message>
        <source>Flipbook waits for drawing %1 to be composited</source>
        <translation>Le flipbook attend que le dessin %1 soit composé</translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the unsaved changes to %1, autosaved at %2? The file itself is as it was last saved.</source>
        <translation>Underglass ne s&apos;est pas fermé normalement la dernière fois. Récupérer les modifications non enregistrées de %1, enregistrées automatiquement le %2 ? Le fichier lui-même est tel qu&apos;il a été enregistré pour la dernière fois.</translation>
    </message>
    <message>
        <source>The flipbook stopped: drawing %1 could not be composited: %2</source>
        <translation>Le flipbook s&apos;est arrêté : le dessin %1 n&apos;a pas pu être composé : %2</translation>
    </message>
    <message>
        <source>Underglass did not close normally while %1 was open: changes to it were autosaved at %2, but the file has been saved since. Recover those changes as a separate, untitled project?</source>
        <translation>Underglass ne s&apos;est pas fermé normalement pendant que %1 était ouvert : des modifications ont été enregistrées automatiquement le %2, mais le fichier a été enregistré depuis. Récupérer ces modifications dans un projet séparé, sans titre ?</translation>
    </message>
    <message>
        <source>Underglass did not close normally while %1 was open: changes to it autosaved at %2 were never saved. Recover them? The file opened as it was last saved.</source>
        <translation>Underglass ne s&apos;est pas fermé normalement pendant que %1 était ouvert : des modifications enregistrées automatiquement le %2 n&apos;ont jamais été enregistrées. Les récupérer ? Le fichier s&apos;est ouvert tel qu&apos;il a été enregistré pour la dernière fois.</translation>
    </message>
    <message numerus="yes">
        <source>%n older autosaved copies are offered at the next start.</source>
        <translation>
            <numerusform>%n copie automatique plus ancienne sera proposée au prochain démarrage.</numerusform>
            <numerusform>%n copies automatiques plus anciennes seront proposées au prochain démarrage.</numerusform>
        </translation>
    </message>
    <message>
        <source>Underglass did not close normally last time. Recover the unsaved changes to %1, autosaved at %2? That file is no longer there.</source>
        <translation>Underglass ne s&apos;est pas fermé normalement la dernière fois. Récupérer les modifications non enregistrées de %1, enregistrées automatiquement le %2 ? Ce fichier n&apos;existe plus.</translation>
    </message>
</context>
<context>
    <name>ug::ui::MediumNames</name>
    <message>
        <source>Watercolour</source>
        <translation>Aquarelle</translation>
    </message>
    <message>
        <source>Gouache</source>
        <translation>Gouache</translation>
    </message>
    <message>
        <source>Impasto</source>
        <translation>Empâtement</translation>
    </message>
    <message>
        <source>Pastel</source>
        <translation>Pastel</translation>
    </message>
    <message>
        <source>Pencil</source>
        <translation>Crayon</translation>
    </message>
    <message>
        <source>Glass over light table</source>
        <translation>Verre sur table lumineuse</translation>
    </message>
    <message>
        <source>Hot-pressed paper</source>
        <translation>Papier satiné</translation>
    </message>
    <message>
        <source>Cold-pressed paper</source>
        <translation>Papier grain fin</translation>
    </message>
    <message>
        <source>Rough paper</source>
        <translation>Papier grain torchon</translation>
    </message>
</context>
<context>
    <name>ug::ui::NewProjectDialog</name>
    <message>
        <source>New Project</source>
        <translation>Nouveau projet</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Canvas</source>
        <translation>Canevas</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Glass</source>
        <translation>Verre</translation>
    </message>
    <message>
        <source>Square cells (height in mm follows the pixels)</source>
        <translation>Cellules carrées (la hauteur en mm suit les pixels)</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> i/s</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Cadence</translation>
    </message>
    <message>
        <source>Substrate</source>
        <translation>Support</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Calques</translation>
    </message>
    <message>
        <source>One cell is %1 mm (%2 cells per mm).</source>
        <translation>Une cellule mesure %1 mm (%2 cellules par mm).</translation>
    </message>
    <message>
        <source>Cells must be square: for %1 x %2 cells over %3 mm the glass is %4 mm high.</source>
        <translation>Les cellules doivent être carrées : pour %1 x %2 cellules sur %3 mm, le verre mesure %4 mm de haut.</translation>
    </message>
</context>
<context>
    <name>ug::ui::OnionSkinDock</name>
    <message>
        <source>Onion Skin</source>
        <translation>Pelure d&apos;oignon</translation>
    </message>
    <message>
        <source>Show onion skin</source>
        <translation>Afficher la pelure d&apos;oignon</translation>
    </message>
    <message>
        <source>Frames before</source>
        <translation>Images avant</translation>
    </message>
    <message>
        <source>Frames after</source>
        <translation>Images après</translation>
    </message>
    <message>
        <source>Opacity</source>
        <translation>Opacité</translation>
    </message>
    <message>
        <source>Falloff per frame</source>
        <translation>Atténuation par image</translation>
    </message>
    <message>
        <source>Every k-th frame</source>
        <translation>Une image sur k</translation>
    </message>
    <message>
        <source>Past tint</source>
        <translation>Teinte passée</translation>
    </message>
    <message>
        <source>Future tint</source>
        <translation>Teinte future</translation>
    </message>
    <message>
        <source>Keyframes only</source>
        <translation>Images clés seulement</translation>
    </message>
    <message>
        <source>Over the live frame</source>
        <translation>Par-dessus l&apos;image en cours</translation>
    </message>
    <message>
        <source>Show the neighbours&apos; wet areas</source>
        <translation>Afficher les zones humides des images voisines</translation>
    </message>
    <message>
        <source>Past frames&apos; tint</source>
        <translation>Teinte des images passées</translation>
    </message>
    <message>
        <source>Future frames&apos; tint</source>
        <translation>Teinte des images futures</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaintLibrary</name>
    <message>
        <source>There is no layer to save.</source>
        <translation>Il n&apos;y a aucun calque à enregistrer.</translation>
    </message>
    <message>
        <source>There is no layer to stamp into.</source>
        <translation>Il n&apos;y a aucun calque où tamponner.</translation>
    </message>
    <message>
        <source>The asset &apos;%1&apos; holds no paint.</source>
        <translation>L&apos;élément « %1 » ne contient pas de peinture.</translation>
    </message>
    <message>
        <source>The asset &apos;%1&apos; is %2 × %3 cells; this canvas is %4 × %5.</source>
        <translation>L&apos;élément « %1 » fait %2 × %3 cellules ; ce support fait %4 × %5.</translation>
    </message>
    <message>
        <source>The pigment &apos;%1&apos; of the asset is not in this project&apos;s palette.</source>
        <translation>Le pigment « %1 » de l&apos;élément n&apos;est pas dans la palette de ce projet.</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; has no free pigment slot for &apos;%2&apos;.</source>
        <translation>Le calque « %1 » n&apos;a pas d&apos;emplacement de pigment libre pour « %2 ».</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaintLibraryDock</name>
    <message>
        <source>Paint Library</source>
        <translation>Bibliothèque de peinture</translation>
    </message>
    <message>
        <source>Save layer…</source>
        <translation>Enregistrer le calque…</translation>
    </message>
    <message>
        <source>Keep the active layer of this frame as an asset</source>
        <translation>Garder le calque actif de cette image comme élément</translation>
    </message>
    <message>
        <source>Stamp</source>
        <translation>Tamponner</translation>
    </message>
    <message>
        <source>Stamp the selected asset into the active layer</source>
        <translation>Tamponner l&apos;élément choisi dans le calque actif</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <source>Save to Paint Library</source>
        <translation>Enregistrer dans la bibliothèque de peinture</translation>
    </message>
    <message>
        <source>Asset name</source>
        <translation>Nom de l&apos;élément</translation>
    </message>
    <message>
        <source>Wash</source>
        <translation>Lavis</translation>
    </message>
    <message>
        <source>Saved &apos;%1&apos; to the paint library</source>
        <translation>« %1 » enregistré dans la bibliothèque de peinture</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; is locked.</source>
        <translation>Le calque « %1 » est verrouillé.</translation>
    </message>
    <message>
        <source>Stamp &apos;%1&apos;</source>
        <translation>Tamponner « %1 »</translation>
    </message>
    <message>
        <source>The paint library already has &apos;%1&apos;. Replace it?</source>
        <translation>La bibliothèque de peinture contient déjà « %1 ». Le remplacer ?</translation>
    </message>
    <message>
        <source>Delete &apos;%1&apos; from the paint library? This cannot be undone.</source>
        <translation>Supprimer « %1 » de la bibliothèque de peinture ? Cette action est irréversible.</translation>
    </message>
    <message>
        <source>Finish the stroke or the rehearsal before stamping.</source>
        <translation>Terminez le trait ou l&apos;essai avant de tamponner.</translation>
    </message>
</context>
<context>
    <name>ug::ui::PaletteDock</name>
    <message>
        <source>Palette</source>
        <translation>Palette</translation>
    </message>
    <message>
        <source>The medium of the active layer</source>
        <translation>Le médium du calque actif</translation>
    </message>
    <message>
        <source>Layer medium</source>
        <translation>Médium du calque</translation>
    </message>
    <message>
        <source>Medium</source>
        <translation>Médium</translation>
    </message>
    <message>
        <source>Substrate</source>
        <translation>Support</translation>
    </message>
    <message>
        <source>New pigment…</source>
        <translation>Nouveau pigment…</translation>
    </message>
    <message>
        <source>%1 (user)</source>
        <translation>%1 (utilisateur)</translation>
    </message>
    <message>
        <source>K %1 %2 %3, S %4 %5 %6</source>
        <translation>K %1 %2 %3, S %4 %5 %6</translation>
    </message>
    <message>
        <source>Add pigment</source>
        <translation>Ajouter un pigment</translation>
    </message>
</context>
<context>
    <name>ug::ui::PigmentDialog</name>
    <message>
        <source>New Pigment</source>
        <translation>Nouveau pigment</translation>
    </message>
    <message>
        <source>My pigment</source>
        <translation>Mon pigment</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>By absorption K and scattering S</source>
        <translation>Par absorption K et diffusion S</translation>
    </message>
    <message>
        <source>By a swatch over white and over black</source>
        <translation>Par un échantillon sur blanc et sur noir</translation>
    </message>
    <message>
        <source>Pick…</source>
        <translation>Choisir…</translation>
    </message>
    <message>
        <source>Over white</source>
        <translation>Sur blanc</translation>
    </message>
    <message>
        <source>Over black</source>
        <translation>Sur noir</translation>
    </message>
    <message>
        <source>Red</source>
        <translation>Rouge</translation>
    </message>
    <message>
        <source>Green</source>
        <translation>Vert</translation>
    </message>
    <message>
        <source>Blue</source>
        <translation>Bleu</translation>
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
        <translation>Densité</translation>
    </message>
    <message>
        <source>Staining</source>
        <translation>Pouvoir tachant</translation>
    </message>
    <message>
        <source>Granulation</source>
        <translation>Granulation</translation>
    </message>
    <message>
        <source>Swatch over white</source>
        <translation>Échantillon sur blanc</translation>
    </message>
    <message>
        <source>Swatch over black</source>
        <translation>Échantillon sur noir</translation>
    </message>
    <message>
        <source>The pigment needs a name.</source>
        <translation>Le pigment doit avoir un nom.</translation>
    </message>
    <message>
        <source>This swatch cannot be a paint layer: %1</source>
        <translation>Cet échantillon ne peut pas être une couche de peinture : %1</translation>
    </message>
    <message>
        <source>K and S cannot all be zero: the pigment would be invisible.</source>
        <translation>K et S ne peuvent pas être tous nuls : le pigment serait invisible.</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rouge</translation>
    </message>
    <message>
        <source>green</source>
        <translation>vert</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>bleu</translation>
    </message>
    <message>
        <source>In %1, the swatch over black must be darker than over white, and neither may be pure black or pure white.</source>
        <translation>Dans le %1, l’échantillon sur noir doit être plus sombre que sur blanc, et aucun des deux ne peut être noir pur ou blanc pur.</translation>
    </message>
</context>
<context>
    <name>ug::ui::ProjectIo</name>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Saving %1…</source>
        <translation>Enregistrement de %1…</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
</context>
<context>
    <name>ug::ui::RippleDiffDialog</name>
    <message>
        <source>What the re-run changed</source>
        <translation>Ce que le recalcul a changé</translation>
    </message>
    <message>
        <source>&lt;b&gt;Frame&lt;/b&gt;</source>
        <translation>&lt;b&gt;Image&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Before&lt;/b&gt;</source>
        <translation>&lt;b&gt;Avant&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;After&lt;/b&gt;</source>
        <translation>&lt;b&gt;Après&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Difference (×4)&lt;/b&gt;</source>
        <translation>&lt;b&gt;Différence (×4)&lt;/b&gt;</translation>
    </message>
    <message>
        <source>No frame changed.</source>
        <translation>Aucune image n&apos;a changé.</translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed none of the %n later frame(s).</source>
        <translation>
            <numerusform>Le recalcul n&apos;a changé aucune des %n image suivante.</numerusform>
            <numerusform>Le recalcul n&apos;a changé aucune des %n images suivantes.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); the first %2 are shown.</source>
        <translation>
            <numerusform>Le recalcul a changé %1 des %n image suivante ; les %2 premières sont montrées.</numerusform>
            <numerusform>Le recalcul a changé %1 des %n images suivantes ; les %2 premières sont montrées.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s).</source>
        <translation>
            <numerusform>Le recalcul a changé %1 de l&apos;image suivante (%n).</numerusform>
            <numerusform>Le recalcul a changé %1 des %n images suivantes.</numerusform>
        </translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v images sur %m</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>&amp;Arrêter</translation>
    </message>
    <message>
        <source>Stop compositing; the frames shown so far stay</source>
        <translation>Arrêter la composition ; les images montrées jusqu&apos;ici restent</translation>
    </message>
    <message>
        <source>Stopping after the frame under way…</source>
        <translation>Arrêt après l&apos;image en cours…</translation>
    </message>
    <message>
        <source>No frame was composited.</source>
        <translation>Aucune image n&apos;a été composée.</translation>
    </message>
    <message>
        <source>Comparing the re-run frames with the ones they replace…</source>
        <translation>Comparaison des images recalculées avec celles qu&apos;elles remplacent…</translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); compositing them…</source>
        <translation>
            <numerusform>Le recalcul a changé %1 des %n image suivante ; composition en cours…</numerusform>
            <numerusform>Le recalcul a changé %1 des %n images suivantes ; composition en cours…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The re-run changed %1 of the %n later frame(s); stopped after %2.</source>
        <translation>
            <numerusform>Le recalcul a changé %1 des %n image suivante ; arrêt après %2.</numerusform>
            <numerusform>Le recalcul a changé %1 des %n images suivantes ; arrêt après %2.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ug::ui::RippleRunner</name>
    <message>
        <source>nothing to re-run</source>
        <translation>rien à recalculer</translation>
    </message>
    <message>
        <source>there are no frames after frame %1</source>
        <translation>il n&apos;y a pas d&apos;images après l&apos;image %1</translation>
    </message>
    <message>
        <source>Re-running frames %1–%2 from their recorded input…</source>
        <translation>Recalcul des images %1–%2 à partir de leurs entrées enregistrées…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Re-run forward</source>
        <translation>Recalculer la suite</translation>
    </message>
    <message>
        <source>the shot changed while its frames were re-run</source>
        <translation>le plan a changé pendant le recalcul de ses images</translation>
    </message>
    <message>
        <source>Frames %1–%2 were re-run. Frame %3 was not: %4. It and the frames after it are left as they were.</source>
        <translation>Les images %1–%2 ont été recalculées. L&apos;image %3 ne l&apos;a pas été : %4. Elle et les images suivantes sont restées telles quelles.</translation>
    </message>
    <message>
        <source>keep or discard the rehearsal first</source>
        <translation>gardez ou abandonnez d&apos;abord l&apos;essai</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal first.</source>
        <translation>Gardez ou abandonnez d&apos;abord l&apos;essai.</translation>
    </message>
    <message>
        <source>the project was closed while its frames were re-run</source>
        <translation>le projet a été fermé pendant que ses images étaient recalculées</translation>
    </message>
</context>
<context>
    <name>ug::ui::SimulationController</name>
    <message>
        <source>Dry now</source>
        <translation>Sécher maintenant</translation>
    </message>
    <message>
        <source>Rehearsal</source>
        <translation>Essai</translation>
    </message>
    <message>
        <source>the recording ended where another document was opened</source>
        <translation>l&apos;enregistrement s&apos;est arrêté à l&apos;ouverture d&apos;un autre document</translation>
    </message>
    <message>
        <source>OpenGL is not available: %1</source>
        <translation>OpenGL n&apos;est pas disponible : %1</translation>
    </message>
    <message>
        <source>OpenGL 4.3 compute is not available: %1</source>
        <translation>le calcul OpenGL 4.3 n&apos;est pas disponible : %1</translation>
    </message>
    <message>
        <source>%1 is a software renderer, slower than the CPU backend (choose GPU to use it anyway)</source>
        <translation>%1 est un moteur de rendu logiciel, plus lent que le moteur CPU (choisissez GPU pour l&apos;utiliser quand même)</translation>
    </message>
    <message>
        <source>this build has no OpenGL backend</source>
        <translation>cette version compilée n&apos;a pas de moteur OpenGL</translation>
    </message>
    <message>
        <source>the OpenGL backend failed: %1</source>
        <translation>le moteur OpenGL a échoué : %1</translation>
    </message>
    <message>
        <source>a session is already being recorded to &apos;%1&apos;</source>
        <translation>une session est déjà en cours d&apos;enregistrement dans « %1 »</translation>
    </message>
    <message>
        <source>there is no frame to record on</source>
        <translation>il n&apos;y a aucune image sur laquelle enregistrer</translation>
    </message>
    <message>
        <source>the frame is not loaded yet; try again</source>
        <translation>l&apos;image n&apos;est pas encore chargée ; réessayez</translation>
    </message>
    <message>
        <source>the recording ended where no frame or layer was left to paint on</source>
        <translation>l&apos;enregistrement s&apos;est arrêté là où il ne restait plus d&apos;image ni de calque où peindre</translation>
    </message>
    <message>
        <source>Keep or discard the rehearsal before changing the simulation backend</source>
        <translation>Gardez ou abandonnez l&apos;essai avant de changer de moteur de simulation</translation>
    </message>
    <message>
        <source>Finish the stroke before changing the simulation backend</source>
        <translation>Terminez le trait avant de changer de moteur de simulation</translation>
    </message>
    <message>
        <source>The layer &apos;%1&apos; is locked: Dry now leaves it wet</source>
        <translation>Le calque « %1 » est verrouillé : Sécher maintenant le laisse humide</translation>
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
        <translation>Ligne temporelle</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Scène</translation>
    </message>
    <message>
        <source>Shot</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Once</source>
        <translation>Une fois</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>En boucle</translation>
    </message>
    <message>
        <source>Ping-pong</source>
        <translation>Aller-retour</translation>
    </message>
    <message>
        <source>First frame the flipbook plays</source>
        <translation>Première image du feuilletage</translation>
    </message>
    <message>
        <source>Last frame the flipbook plays</source>
        <translation>Dernière image du feuilletage</translation>
    </message>
    <message>
        <source>from</source>
        <translation>de</translation>
    </message>
    <message>
        <source>to</source>
        <translation>à</translation>
    </message>
    <message>
        <source>Scene %1</source>
        <translation>Scène %1</translation>
    </message>
    <message>
        <source>Shot %1</source>
        <translation>Plan %1</translation>
    </message>
    <message>
        <source>Frame %1 of %2</source>
        <translation>Image %1 sur %2</translation>
    </message>
    <message>
        <source>Frame %1 of %2 (drawing %3 of %4)</source>
        <translation>Image %1 sur %2 (dessin %3 sur %4)</translation>
    </message>
</context>
<context>
    <name>ug::ui::ToolsDock</name>
    <message>
        <source>Tools</source>
        <translation>Outils</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <source>Below 1 the tool responds to a light touch, above 1 it needs a firm one</source>
        <translation>En dessous de 1 l&apos;outil répond à un toucher léger, au-dessus de 1 il demande un appui ferme</translation>
    </message>
    <message>
        <source>Pressure response</source>
        <translation>Réponse à la pression</translation>
    </message>
    <message>
        <source>How much pigment the tool carries</source>
        <translation>Quantité de pigment que porte l&apos;outil</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Charge</translation>
    </message>
    <message>
        <source>Water</source>
        <translation>Eau</translation>
    </message>
    <message>
        <source>Hardness</source>
        <translation>Dureté</translation>
    </message>
    <message>
        <source>Strength</source>
        <translation>Force</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Pinceau</translation>
    </message>
    <message>
        <source>The virtual brush: its tuft&apos;s shape, stiffness and friction</source>
        <translation>Le pinceau virtuel : forme, raideur et frottement de sa touffe</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Modifier…</translation>
    </message>
    <message>
        <source>Edit the project&apos;s brushes</source>
        <translation>Modifier les pinceaux du projet</translation>
    </message>
    <message>
        <source>Keep paint between strokes</source>
        <translation>Garder la peinture entre les traits</translation>
    </message>
    <message>
        <source>On: the brush carries what is left on it, and what it picked up, into the next stroke until you reload or clean it. Off: every stroke starts freshly loaded.</source>
        <translation>Activé : le pinceau emporte ce qui lui reste, et ce qu&apos;il a ramassé, dans le trait suivant, jusqu&apos;à ce que vous le rechargiez ou le nettoyiez. Désactivé : chaque trait commence fraîchement chargé.</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>Recharger</translation>
    </message>
    <message>
        <source>Dip the brush in the palette: the next stroke starts with the tool&apos;s load and water</source>
        <translation>Tremper le pinceau dans la palette : le prochain trait commence avec la charge et l&apos;eau de l&apos;outil</translation>
    </message>
    <message>
        <source>Clean</source>
        <translation>Nettoyer</translation>
    </message>
    <message>
        <source>Rinse the brush: the next stroke starts with water only, and picks pigment up from the canvas</source>
        <translation>Rincer le pinceau : le prochain trait commence avec de l&apos;eau seulement et reprend du pigment sur le support</translation>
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
        <translation>Langue de chat</translation>
    </message>
    <message>
        <source>Fan</source>
        <translation>Éventail</translation>
    </message>
    <message>
        <source>Rigger</source>
        <translation>Traceur</translation>
    </message>
    <message>
        <source>Mop</source>
        <translation>Mouilleur</translation>
    </message>
    <message>
        <source>Palette knife</source>
        <translation>Couteau à peindre</translation>
    </message>
</context>
</TS>
